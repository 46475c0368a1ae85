// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/volume/volume_source.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "pipeline/mesh/check.h"
#include "pipeline/mesh/read_vtp.h"
#include "pipeline/mesh/remove_degenerate.h"
#include "pipeline/mesh/weld.h"
#include "pipeline/volume/isosurface.h"
#include "pipeline/volume/make_manifold.h"
#include "pipeline/volume/patient_frame.h"

namespace ae::volume {

namespace {

struct Piece {
  std::size_t vertices = 0, near_body = 0;
  bool touches_border = false;
  double area_mm2 = 0.0, volume_mm3 = 0.0;
  bool keep = true;
};

// Index coordinates of a position, and the voxel nearest to it.
std::array<double, 3> to_index(const mesh::Vec3f& p, const std::array<double, 3>& scale, const std::array<double, 3>& offset) {
  return {p[0] * scale[0] + offset[0], p[1] * scale[1] + offset[1], p[2] * scale[2] + offset[2]};
}

bool near_mask(const Mask& mask, const std::array<double, 3>& g) {
  constexpr int kReach = 2;  // voxels: surface vertices sit on the body's boundary
  std::array<int, 3> c{};
  for (std::size_t a = 0; a < 3; ++a) {
    if (!std::isfinite(g[a]) || std::abs(g[a]) > 1e9) return false;
    c[a] = static_cast<int>(std::lround(g[a]));
  }
  for (int dk = -kReach; dk <= kReach; ++dk)
    for (int dj = -kReach; dj <= kReach; ++dj)
      for (int di = -kReach; di <= kReach; ++di) {
        const int i = c[0] + di, j = c[1] + dj, k = c[2] + dk;
        if (i < 0 || j < 0 || k < 0 || i >= mask.dims[0] || j >= mask.dims[1] || k >= mask.dims[2]) continue;
        const std::size_t at = (static_cast<std::size_t>(k) * static_cast<std::size_t>(mask.dims[1]) + static_cast<std::size_t>(j)) *
                                   static_cast<std::size_t>(mask.dims[0]) + static_cast<std::size_t>(i);
        if (mask.in[at] != 0) return true;
      }
  return false;
}

bool at_border(const Volume& ct, const std::array<double, 3>& g) {
  for (std::size_t a = 0; a < 3; ++a)
    if (!(g[a] > 0.5 && g[a] < ct.dims[a] - 1.5)) return true;  // NaN counts as outside
  return false;
}

// Weld, cleaning and manifold repair, as every layer gets them.
mesh::TriMesh finish(mesh::TriMesh m, const std::string& name) {
  m = make_manifold(mesh::remove_degenerate(m));
  m.source = name;
  return m;
}

}  // namespace

mesh::TriMesh filter_pieces(const mesh::TriMesh& m, const PieceFilter& filter, const Volume& ct,
                            const std::array<double, 3>& scale, const std::array<double, 3>& offset, PieceReport* report) {
  const std::vector<std::uint32_t> piece_of = mesh::piece_labels(m);
  std::vector<std::uint8_t> used(m.positions.size(), 0);
  for (const mesh::Triangle& t : m.triangles) used[t[0]] = used[t[1]] = used[t[2]] = 1;
  const Mask body = filter.body_hu ? head_mask(ct, *filter.body_hu) : Mask{};
  std::vector<Piece> pieces(m.positions.size());
  for (std::uint32_t v = 0; v < m.positions.size(); ++v) {
    if (used[v] == 0) continue;
    Piece& p = pieces[piece_of[v]];
    ++p.vertices;
    const std::array<double, 3> g = to_index(m.positions[v], scale, offset);
    if (filter.body_hu && near_mask(body, g)) ++p.near_body;
    if (filter.drop_border && at_border(ct, g)) p.touches_border = true;
  }
  for (const mesh::Triangle& t : m.triangles) {
    Piece& p = pieces[piece_of[t[0]]];
    const mesh::Vec3f &a = m.positions[t[0]], &b = m.positions[t[1]], &c = m.positions[t[2]];
    const double ux = double{b[0]} - a[0], uy = double{b[1]} - a[1], uz = double{b[2]} - a[2];
    const double vx = double{c[0]} - a[0], vy = double{c[1]} - a[1], vz = double{c[2]} - a[2];
    const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    p.area_mm2 += 0.5 * std::sqrt(nx * nx + ny * ny + nz * nz);
    p.volume_mm3 += (a[0] * (double{b[1]} * c[2] - double{b[2]} * c[1]) + a[1] * (double{b[2]} * c[0] - double{b[0]} * c[2]) +
                     a[2] * (double{b[0]} * c[1] - double{b[1]} * c[0])) / 6.0;
  }
  std::size_t found = 0;
  std::uint32_t largest = 0;
  double largest_area = -1.0;
  for (std::uint32_t r = 0; r < pieces.size(); ++r) {
    Piece& p = pieces[r];
    if (p.vertices == 0) continue;
    ++found;
    if (filter.body_hu && 2 * p.near_body < p.vertices) p.keep = false;
    if (p.touches_border) p.keep = false;
    if (filter.min_volume_mm3 > 0.0 && !(std::abs(p.volume_mm3) >= filter.min_volume_mm3)) p.keep = false;
    if (p.keep && p.area_mm2 > largest_area) largest_area = p.area_mm2, largest = r;
  }
  if (filter.keep_largest)
    for (std::uint32_t r = 0; r < pieces.size(); ++r) pieces[r].keep = pieces[r].keep && r == largest;
  mesh::TriMesh out;
  out.source = m.source;
  out.positions = m.positions;
  for (const mesh::Triangle& t : m.triangles)
    if (pieces[piece_of[t[0]]].keep) out.triangles.push_back(t);
  if (report != nullptr) {
    report->found = found;
    report->dropped = 0;
    for (const Piece& p : pieces) report->dropped += (p.vertices > 0 && !p.keep) ? 1 : 0;
  }
  return out;
}

Result<mesh::TriMesh> load_volume_source(const Inv3Project& project, const VolumeSource& source, const std::string& name,
                                         PieceReport* pieces, AirwayReport* airway_report) {
  const Volume& ct = project.ct;
  if (ct.count() == 0 || ct.voxels.size() != ct.count()) return fail(ErrorKind::invalid_input, fmt::format("failed to read {}: the project has no CT volume", name));
  // Index coordinates of the two frames a surface comes in (patient_frame.h).
  const std::array<double, 3> grid_scale = {1.0 / ct.spacing_mm[0], 1.0 / ct.spacing_mm[1], 1.0 / ct.spacing_mm[2]};
  const std::array<double, 3> grid_offset = {-ct.origin_mm[0] * grid_scale[0], -ct.origin_mm[1] * grid_scale[1],
                                             -ct.origin_mm[2] * grid_scale[2]};
  const std::array<double, 3> inv3_scale = {grid_scale[0], -grid_scale[1], grid_scale[2]};  // y_inv3 = -y_grid
  const std::array<double, 3> inv3_offset = {0.0, 0.0, 0.0};
  const auto filtered = [&](mesh::TriMesh m, bool inv3_frame) {
    if (!source.pieces.active()) {
      if (pieces != nullptr) *pieces = {};
      return m;
    }
    return filter_pieces(m, source.pieces, ct, inv3_frame ? inv3_scale : grid_scale, inv3_frame ? inv3_offset : grid_offset, pieces);
  };

  switch (source.kind) {
    case SourceKind::stored_surface: {
      const std::string label = fmt::format("{}:surface_{}.vtp", name, source.surface);
      if (source.surface >= project.surface_vtp.size())
        return fail(ErrorKind::invalid_input,
                    fmt::format("failed to read {}: the project has {} surface{}", label, project.surface_vtp.size(),
                                project.surface_vtp.size() == 1 ? "" : "s"));
      auto surface = mesh::read_vtp_buffer(project.surface_vtp[source.surface], label);
      if (!surface.ok()) return surface.error();
      mesh::TriMesh m = filtered(mesh::weld(*surface, source.weld_tolerance_mm), true);
      return finish(to_patient_frame(std::move(m), patient_from_inv3(project)), label);
    }
    case SourceKind::isosurface: {
      const std::string label = fmt::format("{}#{:g}HU", name, source.threshold_hu);
      if (!std::isfinite(source.threshold_hu))
        return fail(ErrorKind::invalid_input, fmt::format("failed to extract an isosurface from {}: the threshold is not a finite number", name));
      mesh::TriMesh m = isosurface(ct, source.threshold_hu, {Solid::above, 0});
      if (m.triangles.empty())
        return fail(ErrorKind::invalid_input,
                    fmt::format("failed to extract an isosurface at {:g} HU from {}: no voxel reaches it", source.threshold_hu, name));
      m = filtered(std::move(m), false);
      if (m.triangles.empty())
        return fail(ErrorKind::invalid_input,
                    fmt::format("failed to extract an isosurface at {:g} HU from {}: the piece filter dropped every piece", source.threshold_hu, name));
      return finish(to_patient_frame(std::move(m), patient_from_grid(project)), label);
    }
    case SourceKind::airways: {
      auto airways = extract_airways(ct, source.airways, airway_report);
      if (!airways.ok()) return airways.error().context(fmt::format("failed to extract the airways from {}", name));
      mesh::TriMesh m = filtered(std::move(airways).value(), false);
      return finish(mesh::weld(to_patient_frame(std::move(m), patient_from_grid(project)), source.weld_tolerance_mm), "airways");
    }
  }
  return fail(fmt::format("failed to read {}: unknown source kind", name));
}

}  // namespace ae::volume
