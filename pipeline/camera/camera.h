// SPDX-License-Identifier: GPL-2.0-or-later
// Cameras for prints: the six radiological named views, small rotations on top of them, explicit
// directions, and a fit that frames every structure of a scene with a margin.
//
// Patient frame (as the meshes): +x = patient's right, +y = anterior, +z = superior, millimetres.
//
// Named views (radiological convention: the viewer faces the patient). "looks along" is the viewing
// direction (from the eye to the target); "image right" is the patient direction that appears on the
// right-hand side of the image.
//
//   view       | eye on the side | looks along | image up | image right            | patient's right appears
//   -----------+-----------------+-------------+----------+------------------------+------------------------
//   anterior   | +y (in front)   | -y          | +z       | -x (patient's left)    | on the image's LEFT
//   posterior  | -y (behind)     | +y          | +z       | +x (patient's right)   | on the image's right
//   left       | -x (pat. left)  | +x          | +z       | -y (posterior)         | facing away (anterior on the left)
//   right      | +x (pat. right) | -x          | +z       | +y (anterior)          | facing away (anterior on the right)
//   superior   | +z (above head) | -z          | +y       | +x (patient's right)   | on the image's right, anterior at the top
//   inferior   | -z (below feet) | +z          | +y       | -x (patient's left)    | on the image's LEFT, anterior at the top (as CT axial slices)
//
// Image conventions: row 0 is the top of the page, column 0 the left. In GL clip space +y_ndc is the
// top of the image and +x_ndc its right. image right = looks_along × image_up.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "firmware_iface/core/result.h"
#include "pipeline/mesh/tri_mesh.h"

namespace ae::camera {

using Vec3d = std::array<double, 3>;

enum class Projection { orthographic, perspective };

enum class NamedView { anterior, posterior, left, right, superior, inferior };

/// "anterior", "posterior", "left", "right", "superior", "inferior" (lowercase, exact); nullopt otherwise.
[[nodiscard]] std::optional<NamedView> parse_named_view(std::string_view text);

/// The lowercase name of a view (the inverse of parse_named_view).
[[nodiscard]] std::string_view name(NamedView view);

/// What the user asks for. Rotations are applied on top of the base view (named, or explicit), in
/// this order, all in degrees and right-handed:
///   1. azimuth: the eye orbits the target about the base view's up axis (positive = counter-clockwise
///      seen from above that axis, so in the anterior view +90 moves the eye to the patient's left);
///   2. elevation: the eye rises toward the up axis (positive = camera above, looking down);
///   3. roll: the camera turns about its viewing direction (positive = the image content turns
///      clockwise on the page, i.e. the camera's up vector turns counter-clockwise as seen by the camera).
struct ViewSpec {
  NamedView named = NamedView::anterior;
  double azimuth_deg = 0, elevation_deg = 0, roll_deg = 0;  // applied on top of the named view
  std::optional<std::array<double, 3>> view_direction, up;  // explicit (patient frame), override named
  Projection projection = Projection::orthographic;
  double fit_margin = 0.05;  // fraction of the image size left free on each side, in [0, 0.5)
  double fov_deg = 30;       // vertical field of view (perspective only)
};

/// A fitted camera. Directions are unit vectors in the patient frame, positions in mm.
struct Camera {
  Vec3d eye{0, 1000, 0};
  Vec3d target{0, 0, 0};
  Vec3d up{0, 0, 1};                   // exactly orthogonal to (target - eye)
  Projection projection = Projection::orthographic;
  double ortho_half_height = 100;      // mm, half the visible height (orthographic)
  double fov_deg = 30;                 // vertical field of view (perspective)
  double near = 1, far = 2000;         // mm along the viewing direction from the eye
  double aspect = 1;                   // image width / height

  /// Unit viewing direction (eye → target).
  [[nodiscard]] Vec3d forward() const;
  /// Unit image-right direction (forward × up).
  [[nodiscard]] Vec3d right() const;

  /// Projection × view, column-major (OpenGL layout: element [c * 4 + r]), mapping patient mm to GL
  /// clip space (x_ndc right, y_ndc top of the image, z_ndc -1 at near, +1 at far).
  [[nodiscard]] std::array<float, 16> view_projection() const;
  /// The same in double precision (used by the CPU renderer).
  [[nodiscard]] std::array<double, 16> view_projection_d() const;

  /// Millimetres per image pixel for an image `image_height` pixels high: exact for orthographic
  /// cameras (what the print's scale bar needs); for perspective it is the scale in the plane through
  /// the target, orthogonal to the viewing direction. 0 when image_height <= 0.
  [[nodiscard]] double mm_per_pixel(int image_height) const;
};

/// Frame a scene: the camera looks at the centre of `bounds` from the view's direction, and everything
/// inside `bounds` lands inside the image, leaving `spec.fit_margin` × the image size free on every
/// side (orthographic: exact for the 8 box corners; perspective: for the box's bounding sphere).
/// @param[in] spec    view to set up
/// @param[in] bounds  box around all structures, mm (patient frame)
/// @param[in] aspect  image width / height (> 0)
/// @return the camera, or an error for empty bounds, a bad aspect/margin/fov, a zero view direction,
///         or an up vector parallel to the view direction
[[nodiscard]] Result<Camera> fit_camera(const ViewSpec& spec, const mesh::Box3& bounds, double aspect);

}  // namespace ae::camera
