// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/mesh/read_mesh.h"

#include <fmt/format.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string_view>
#include <vector>
#include <mutex>
#include <string>

#include "common/files/read_file.h"
#include "pipeline/mesh/header_counts.h"
#include "pipeline/mesh/read_vtk_legacy.h"
#include "pipeline/mesh/read_vtp.h"
#include "pipeline/mesh/validate_mesh.h"

namespace ae::mesh {
namespace {

using OmMesh = OpenMesh::TriMesh_ArrayKernelT<>;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}


// OpenMesh's readers are process-wide singletons with per-read member state, and its log
// streams are global: one read at a time.
std::mutex& openmesh_mutex() {
  static std::mutex m;
  return m;
}

// OpenMesh drops faces with bad indices and stops at "nan" without saying where; these scans
// of the text formats find such problems first and name the line.
std::vector<std::string_view> split_ws(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i])) != 0) ++i;
    const std::size_t j = i;
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i])) == 0) ++i;
    if (i > j) out.push_back(line.substr(j, i - j));
  }
  return out;
}

template <typename Fn>
Status for_each_line(std::string_view text, Fn&& fn) {
  int line = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    ++line;
    std::string_view l = text.substr(pos, nl - pos);
    if (const std::size_t hash = l.find('#'); hash != std::string_view::npos) l = l.substr(0, hash);
    if (Status st = fn(line, l); !st) return st;
    pos = nl + 1;
  }
  return ok();
}

bool is_non_finite_number(std::string_view tok) {
  double v = 0.0;
  const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  return r.ec == std::errc{} && !std::isfinite(v);
}

Status scan_obj(std::string_view text) {
  std::int64_t vertices = 0;
  std::int64_t bad_index = 0;
  int bad_line = 0;
  Status st = for_each_line(text, [&](int line, std::string_view l) -> Status {
    const auto t = split_ws(l);
    if (t.empty()) return ok();
    if (t[0] == "v") {
      for (std::size_t i = 1; i < t.size() && i <= 3; ++i)
        if (is_non_finite_number(t[i]))
          return fail(fmt::format("line {}: vertex {} has a non-finite coordinate \"{}\"", line, vertices, t[i]));
      ++vertices;
    } else if (t[0] == "f" && bad_line == 0) {
      for (std::size_t i = 1; i < t.size(); ++i) {
        std::int64_t idx = 0;
        const auto r = std::from_chars(t[i].data(), t[i].data() + t[i].size(), idx);
        if (r.ec != std::errc{}) continue;  // OpenMesh reports what it cannot parse
        const std::int64_t resolved = idx < 0 ? vertices + idx + 1 : idx;
        if (idx == 0 || resolved < 1) {
          bad_index = idx;
          bad_line = line;
        } else if (resolved > vertices) {
          // Forward references are legal OBJ; check them against the final count below.
          bad_index = std::max(bad_index, resolved);
          if (bad_line == 0) bad_line = -line;
        }
      }
    }
    return ok();
  });
  if (!st) return st;
  if (bad_line > 0) return fail(fmt::format("line {}: face index {} is out of range", bad_line, bad_index));
  if (bad_line < 0 && bad_index > vertices)
    return fail(fmt::format("line {}: face references vertex {} but the file has {} vertices", -bad_line, bad_index, vertices));
  return ok();
}

Status scan_off(std::string_view text) {
  std::vector<std::pair<int, std::vector<std::string_view>>> rows;
  Status st = for_each_line(text, [&](int line, std::string_view l) -> Status {
    auto t = split_ws(l);
    if (!t.empty()) rows.emplace_back(line, std::move(t));
    return ok();
  });
  if (!st || rows.empty()) return st;
  std::size_t r = 0;
  std::string_view head = rows[0].second[0];
  if (head.size() >= 3 && head.substr(head.size() - 3) == "OFF") {
    if (rows[0].second.size() > 1 && rows[0].second[1] == "BINARY") return ok();  // OpenMesh alone
    if (rows[0].second.size() == 1) ++r;
    else rows[0].second.erase(rows[0].second.begin());
  }
  if (r >= rows.size() || rows[r].second.size() < 2) return ok();
  std::int64_t nv = 0, nf = 0;
  const auto& counts = rows[r].second;
  if (std::from_chars(counts[0].data(), counts[0].data() + counts[0].size(), nv).ec != std::errc{} ||
      std::from_chars(counts[1].data(), counts[1].data() + counts[1].size(), nf).ec != std::errc{})
    return ok();
  ++r;
  for (std::int64_t v = 0; v < nv && r < rows.size(); ++v, ++r)
    for (std::size_t i = 0; i < rows[r].second.size() && i < 3; ++i)
      if (is_non_finite_number(rows[r].second[i]))
        return fail(fmt::format("line {}: vertex {} has a non-finite coordinate \"{}\"", rows[r].first, v,
                                rows[r].second[i]));
  for (std::int64_t f = 0; f < nf && r < rows.size(); ++f, ++r) {
    const auto& t = rows[r].second;
    std::int64_t n = 0;
    if (std::from_chars(t[0].data(), t[0].data() + t[0].size(), n).ec != std::errc{}) return ok();
    for (std::int64_t k = 1; k <= n && k < static_cast<std::int64_t>(t.size()); ++k) {
      std::int64_t idx = 0;
      const auto& tok = t[static_cast<std::size_t>(k)];
      if (std::from_chars(tok.data(), tok.data() + tok.size(), idx).ec != std::errc{}) continue;
      if (idx < 0 || idx >= nv)
        return fail(fmt::format("line {}: face {} references vertex {} but there are {} vertices", rows[r].first, f,
                                idx, nv));
    }
  }
  return ok();
}

Result<TriMesh> read_with_openmesh(const std::filesystem::path& file, const std::string& ext) {
  const std::string name = file.string();
  {
    // Checked in memory first: OpenMesh reserves what a header claims and drops bad faces silently.
    auto bytes = files::read_file(file);
    if (!bytes) return bytes.error();
    Status st = check_header_counts(*bytes, ext);
    if (st && ext == ".obj") st = scan_obj(*bytes);
    if (st && ext == ".off") st = scan_off(*bytes);
    if (!st) return files::content_error(st.error().context(fmt::format("failed to read \"{}\"", name)));
  }
  OmMesh om;
  bool read_ok = false;
  {
    const std::lock_guard<std::mutex> lock{openmesh_mutex()};
    // OpenMesh reports problems on its own streams; our error carries the message instead.
    omerr().disable();
    omlog().disable();
    OpenMesh::IO::Options opt;
    read_ok = OpenMesh::IO::read_mesh(om, name, opt);
    omerr().enable();
    omlog().enable();
  }
  if (!read_ok)
    return fail(ErrorKind::invalid_input, fmt::format("failed to read \"{}\": not a valid {} file", name, file.extension().string()));
  TriMesh mesh;
  mesh.source = name;
  mesh.positions.reserve(om.n_vertices());
  for (const auto vh : om.vertices()) {
    const auto& p = om.point(vh);
    mesh.positions.push_back({p[0], p[1], p[2]});
  }
  mesh.triangles.reserve(om.n_faces());
  for (const auto fh : om.faces()) {
    Triangle t{};
    std::size_t k = 0;
    for (const auto vh : om.fv_range(fh)) {
      if (k < 3) t[k] = static_cast<std::uint32_t>(vh.idx());
      ++k;
    }
    if (k == 3) mesh.triangles.push_back(t);
  }
  if (Status st = validate_mesh(mesh); !st)
    return files::content_error(st.error().context(fmt::format("failed to read \"{}\"", name)));
  return mesh;
}


}  // namespace

Result<TriMesh> read_mesh(const std::filesystem::path& file) {
  const std::string name = file.string();
  // A folder, a FIFO, a device or a symlink loop is named as what it is, whatever its extension.
  if (files::describe_path(file) != "a regular file") {
    auto not_regular = files::read_file(file, 0);
    if (!not_regular) return not_regular.error();
  }
  const std::string ext = lower(file.extension().string());
  if (ext == ".vtk") return read_vtk_legacy(file);
  if (ext == ".vtp") return read_vtp(file);
  if (ext == ".obj" || ext == ".stl" || ext == ".ply" || ext == ".off") return read_with_openmesh(file, ext);
  return fail(ErrorKind::invalid_input, fmt::format("failed to read \"{}\": unknown extension \"{}\" (expected .obj .stl .ply .off .vtk .vtp)",
                          name, file.extension().string()));
}

}  // namespace ae::mesh
