// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/volume/patient_frame.h"

#include <utility>

namespace ae::volume {

std::array<double, 3> Affine::apply(const std::array<double, 3>& p) const {
  std::array<double, 3> out{};
  for (std::size_t r = 0; r < 3; ++r) out[r] = m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3];
  return out;
}

mesh::Vec3f Affine::apply(const mesh::Vec3f& p) const {
  const auto q = apply(std::array<double, 3>{p[0], p[1], p[2]});
  return {static_cast<float>(q[0]), static_cast<float>(q[1]), static_cast<float>(q[2])};
}

double Affine::det3() const {
  return m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) + m[2] * (m[4] * m[9] - m[5] * m[8]);
}

Affine Affine::operator*(const Affine& rhs) const {
  Affine out;
  for (std::size_t r = 0; r < 4; ++r)
    for (std::size_t c = 0; c < 4; ++c) {
      double s = 0.0;
      for (std::size_t k = 0; k < 4; ++k) s += m[4 * r + k] * rhs.m[4 * k + c];
      out.m[4 * r + c] = s;
    }
  return out;
}

Affine inv3_from_grid([[maybe_unused]] const Volume& ct) {
  // InVesalius flips the image rows: y_inv3 = -y_grid (origin_mm is 0 for .inv3 volumes).
  Affine a;
  a.m[5] = -1.0;
  return a;
}

Affine patient_from_inv3(const Inv3Project& project) {
  const Volume& ct = project.ct;
  // Centre of the CT box in the inv3 frame.
  const double cx = 0.5 * (ct.dims[0] - 1) * ct.spacing_mm[0];
  const double cy = -0.5 * (ct.dims[1] - 1) * ct.spacing_mm[1];
  const double cz = 0.5 * (ct.dims[2] - 1) * ct.spacing_mm[2];
  // LPS -> RAS: negate x and y.
  Affine a;
  a.m = {-1, 0, 0, cx, 0, -1, 0, cy, 0, 0, 1, -cz, 0, 0, 0, 1};
  return a;
}

Affine patient_from_grid(const Inv3Project& project) { return patient_from_inv3(project) * inv3_from_grid(project.ct); }

mesh::TriMesh to_patient_frame(mesh::TriMesh mesh, const Affine& xf) {
  for (mesh::Vec3f& p : mesh.positions) p = xf.apply(p);
  if (xf.det3() < 0.0)
    for (mesh::Triangle& t : mesh.triangles) std::swap(t[1], t[2]);
  return mesh;
}

}  // namespace ae::volume
