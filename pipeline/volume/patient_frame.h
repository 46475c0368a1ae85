// SPDX-License-Identifier: GPL-2.0-or-later
// Frames of an InVesalius project and the project's patient frame (+x right, +y anterior,
// +z superior, mm; pipeline/mesh/tri_mesh.h).
//
// Three frames meet here:
//   grid     origin + (i, j, k) * spacing, i.e. matrix.dat's own axes (isosurface.h outputs it)
//   inv3     InVesalius' world frame, in which surface_N.vtp is stored:
//              x = i * sx,  y = -j * sy,  z = k * sz
//   patient  RAS, centred on the middle of the CT box:
//              x = -(x_inv3 - cx),  y = -(y_inv3 - cy),  z = z_inv3 - cz
//            so inv3 is DICOM's LPS (x left, y posterior, z superior) with a zero origin.
//
// Evidence, measured on Debian's Cranium.inv3 (tests/pipeline/volume/patient_frame_test.cpp):
//   * grid -> inv3: the bone isosurface of matrix.dat at 226 HU (mask_0's lower threshold) has
//     x in [12.03, 237.26], y (grid) in [-0.22, 214.74], z in [-1.03, 158.19] mm; surface_0.vtp
//     has x in [12.03, 237.26], y in [-214.55, 0.02], z in [-0.01, 158.19]: x and z agree
//     as they are, y agrees negated. The other candidates are far off: x mirrored gives
//     [6.8, 232.0], y shifted instead of negated gives [-244.3, -29.3], z mirrored [2.3, 161.5].
//     Sampling the CT (trilinear) at surface_0.vtp's vertices mapped back through this rule gives
//     HU quartiles of 222 / 231 / 246, i.e. the vertices sit on InVesalius' 226 HU threshold;
//     the alternatives give medians of 22 (rows shifted), 64 (x mirrored), 24 HU (z mirrored).
//     Our own closed bone isosurface at 226 HU encloses 661.0 cm³; InVesalius' surface_0.plist
//     states 657.7 cm³.
//   * anterior = +j (= -y_inv3): the nose is the skin's extreme at high j, on the midline, and the
//     airways (nasal cavity, sinuses) lie on that side; the scanner's head rest (a thin arc of
//     plastic) lies at low j, behind the head of a supine patient.
//   * superior = +k (= +z_inv3): the teeth and maxilla are in the lowest slices (k = 0 ..), the
//     skull cap and its vertex in the highest; the head's cross-section shrinks towards high k.
//   * left/right cannot be read off a nearly symmetric head. We take InVesalius' frame to be
//     DICOM LPS, which is what its y flip of the image rows produces (DICOM rows run anterior ->
//     posterior for a supine patient, as here, and columns run right -> left). So +i = left.
//     The grid -> patient map is then a mirror (det -1) and the inv3 -> patient map a rotation
//     of 180 degrees about z (det +1).
#pragma once

#include <array>

#include "pipeline/mesh/tri_mesh.h"
#include "pipeline/volume/inv3.h"
#include "pipeline/volume/volume.h"

namespace ae::volume {

/// A 4x4 affine transform, row-major; the last row is (0, 0, 0, 1).
struct Affine {
  std::array<double, 16> m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

  [[nodiscard]] std::array<double, 3> apply(const std::array<double, 3>& p) const;
  [[nodiscard]] mesh::Vec3f apply(const mesh::Vec3f& p) const;
  /// Determinant of the linear part; negative for a mirror.
  [[nodiscard]] double det3() const;
  /// This transform after `rhs`: (a * b).apply(p) = a.apply(b.apply(p)).
  [[nodiscard]] Affine operator*(const Affine& rhs) const;
};

/// Grid frame (origin + index * spacing) to InVesalius' world frame (the VTP surfaces' frame).
/// @param[in] ct  the project's volume
[[nodiscard]] Affine inv3_from_grid(const Volume& ct);

/// InVesalius' world frame to the patient frame (RAS, mm, origin at the centre of the CT box).
/// @param[in] project  the project (only its volume's dims and spacing are used)
[[nodiscard]] Affine patient_from_inv3(const Inv3Project& project);

/// Grid frame to the patient frame: patient_from_inv3 * inv3_from_grid (a mirror).
[[nodiscard]] Affine patient_from_grid(const Inv3Project& project);

/// Move a mesh into another frame. Where the transform mirrors (det3 < 0) every triangle's
/// winding is reversed, so that triangles stay counter-clockwise seen from outside.
/// @param[in] mesh  #V positions (mm) and #F triangles
/// @param[in] xf    the transform
/// @return the transformed mesh (same source)
[[nodiscard]] mesh::TriMesh to_patient_frame(mesh::TriMesh mesh, const Affine& xf);

}  // namespace ae::volume
