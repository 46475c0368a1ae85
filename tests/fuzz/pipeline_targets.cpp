// SPDX-License-Identifier: GPL-2.0-or-later
// Fuzz targets for the parsers of user files in pipeline/: legacy VTK, VTP, the header-count
// checks of PLY/STL/OFF, plist, tar, gzip and whole .inv3 projects. Each must never crash, hang or
// trip a sanitizer; an accepted mesh must satisfy the readers' promises (triangles, finite
// coordinates, indices in range).
#include <cmath>
#include <string>

#include "pipeline/mesh/header_counts.h"
#include "pipeline/mesh/read_vtk_legacy.h"
#include "pipeline/mesh/read_vtp.h"
#include "pipeline/volume/gunzip.h"
#include "pipeline/volume/inv3.h"
#include "pipeline/volume/plist.h"
#include "pipeline/volume/ustar.h"
#include "tests/fuzz/fuzz_input.h"

namespace ae::fuzz {
namespace {

// Inflated data above this is refused, so a gzip bomb stays inside libFuzzer's memory limit.
constexpr std::size_t kMaxInflated = std::size_t{64} << 20;

void check_mesh(const Result<mesh::TriMesh>& m) {
  if (!m.ok()) {
    require(!m.error().message().empty());
    return;
  }
  require(!m->triangles.empty());
  for (const auto& p : m->positions)
    for (float c : p) require(std::isfinite(c));
  for (const auto& t : m->triangles)
    for (auto i : t) require(i < m->positions.size());
}

}  // namespace

void mesh_vtk_legacy(Input in) { check_mesh(mesh::read_vtk_legacy_buffer(as_text(in), "fuzz.vtk")); }

void mesh_vtp(Input in) { check_mesh(mesh::read_vtp_buffer(as_text(in), "fuzz.vtp")); }

void mesh_header_counts(Input in) {
  // The first byte picks the format, the rest is the file.
  if (in.empty()) return;
  static constexpr const char* kExt[] = {".ply", ".stl", ".off"};
  const char* ext = kExt[in[0] % 3];
  const std::string_view bytes = as_text(in.subspan(1));
  (void)mesh::check_header_counts(bytes, ext);
}

void volume_plist(Input in) {
  auto v = volume::parse_plist(as_text(in));
  if (!v.ok()) return;
  (void)volume::plist_string(*v, "name");
  (void)volume::plist_numbers(*v, "spacing", 3);
}

void volume_tar(Input in) {
  const std::string_view tar = as_text(in);
  auto entries = volume::read_tar(tar);
  if (!entries.ok()) return;
  for (const auto& e : *entries) {
    // Every entry's bytes lie inside the archive.
    require(e.data.empty() || (e.data.data() >= tar.data() && e.data.data() + e.data.size() <= tar.data() + tar.size()));
    require(volume::find_entry(*entries, e.name) != nullptr);
  }
}

void volume_gunzip(Input in) {
  auto out = volume::gunzip(as_text(in), 0, kMaxInflated);
  if (out.ok()) require(out->size() <= kMaxInflated);
}

void volume_inv3(Input in) {
  // Mostly reaches gunzip's checks; seeded with real projects it goes on into tar and plist.
  (void)volume::read_inv3_buffer(as_text(in), "fuzz.inv3");
}

}  // namespace ae::fuzz
