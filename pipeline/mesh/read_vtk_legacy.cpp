// SPDX-License-Identifier: GPL-2.0-or-later
// A pointer parser over the whole file: header lines are text, data blocks are either
// whitespace-separated numbers (ASCII) or big-endian binary that starts right after the
// header line's newline. Line numbers count text lines only (binary blocks have no lines),
// so binary-data errors also give a byte offset.
#include "pipeline/mesh/read_vtk_legacy.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

#include "common/files/read_file.h"
#include "pipeline/mesh/validate_mesh.h"
#include "pipeline/mesh/vtk_data.h"

namespace ae::mesh {
namespace {

using Scalar = VtkScalar;

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::optional<Scalar> parse_scalar(std::string_view name) {
  const std::string t = upper(name);
  if (t == "CHAR") return Scalar::int8;
  if (t == "UNSIGNED_CHAR") return Scalar::uint8;
  if (t == "SHORT") return Scalar::int16;
  if (t == "UNSIGNED_SHORT") return Scalar::uint16;
  if (t == "INT") return Scalar::int32;
  if (t == "UNSIGNED_INT") return Scalar::uint32;
  if (t == "LONG" || t == "VTKTYPEINT64" || t == "VTKIDTYPE") return Scalar::int64;
  if (t == "UNSIGNED_LONG" || t == "VTKTYPEUINT64") return Scalar::uint64;
  if (t == "FLOAT") return Scalar::float32;
  if (t == "DOUBLE") return Scalar::float64;
  if (t == "BIT") return Scalar::bit;
  return std::nullopt;
}

class Parser {
 public:
  Parser(std::string_view bytes, const std::string& name) : begin_{bytes.data()}, p_{bytes.data()},
      end_{bytes.data() + bytes.size()}, name_{name} {}

  Result<TriMesh> run();

 private:
  using Tokens = std::vector<std::string_view>;

  Error err(const std::string& what) const { return fail(fmt::format("line {}: {}", line_, what)); }
  Error err_at(int line, const std::string& what) const { return fail(fmt::format("line {}: {}", line, what)); }

  bool at_end() const { return p_ >= end_; }

  /// Whether `n` values can possibly follow (each takes at least one byte, text or binary).
  bool fits(std::int64_t n) const { return n <= end_ - p_; }

  /// Skip whitespace and blank lines (text only).
  void skip_space() {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\r' || *p_ == '\n' || *p_ == '\f' || *p_ == '\v')) {
      if (*p_ == '\n') ++line_;
      ++p_;
    }
  }

  /// The next line (without its end of line); p_ moves past the newline, so binary data that
  /// follows a header line starts at p_.
  std::string_view read_line() {
    const char* start = p_;
    const void* nl = std::memchr(p_, '\n', static_cast<std::size_t>(end_ - p_));
    const char* stop = nl != nullptr ? static_cast<const char*>(nl) : end_;
    p_ = nl != nullptr ? stop + 1 : end_;
    ++line_;
    std::string_view s(start, static_cast<std::size_t>(stop - start));
    while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
  }

  /// The next non-blank line, tokenised; current_line_ is its number.
  Tokens next_tokens() {
    skip_space();
    current_line_ = line_;
    return split(read_line());
  }

  static Tokens split(std::string_view s) {
    Tokens out;
    std::size_t i = 0;
    while (i < s.size()) {
      while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
      const std::size_t j = i;
      while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
      if (i > j) out.push_back(s.substr(j, i - j));
    }
    return out;
  }

  Result<std::int64_t> count(const Tokens& t, std::size_t i, const char* what) const {
    std::int64_t v = -1;
    if (i >= t.size()) return err_at(current_line_, fmt::format("{} has no {}", t[0], what));
    const auto r = std::from_chars(t[i].data(), t[i].data() + t[i].size(), v);
    if (r.ec != std::errc{} || r.ptr != t[i].data() + t[i].size() || v < 0)
      return err_at(current_line_, fmt::format("{} {} \"{}\" is not a count", t[0], what, t[i]));
    if (v > (std::int64_t{1} << 40)) return err_at(current_line_, fmt::format("{} {} {} is too large", t[0], what, v));
    return v;
  }

  Result<Scalar> scalar(const Tokens& t, std::size_t i) const {
    if (i >= t.size()) return err_at(current_line_, fmt::format("{} has no data type", t[0]));
    const auto s = parse_scalar(t[i]);
    if (!s) return err_at(current_line_, fmt::format("{}: unsupported data type \"{}\"", t[0], t[i]));
    return *s;
  }

  /// Read `n` numbers of type `s` and hand each to sink(index, value). `what` names the
  /// block in errors ("POINTS count 100 but file ends after 37 points" style via `unit`).
  template <typename Sink>
  Status read_values(std::int64_t n, Scalar s, const std::string& what, std::int64_t per_unit, const char* unit,
                     Sink&& sink) {
    const int header_line = current_line_;
    const auto total = static_cast<std::size_t>(n);
    if (binary_) {
      if (s == Scalar::bit) return err_at(header_line, what + ": bit arrays are only skipped, not read");
      const std::size_t size = vtk_scalar_size(s);
      const auto avail = static_cast<std::size_t>(end_ - p_) / size;
      if (avail < total)
        return err_at(header_line, fmt::format("{} {} but file ends after {} {} (offset {})", what, n / per_unit,
                                               static_cast<std::int64_t>(avail) / per_unit, unit, p_ - begin_));
      const auto* u = reinterpret_cast<const unsigned char*>(p_);  // NOLINT: byte view of char data
      for (std::size_t i = 0; i < total; ++i) sink(i, load_vtk_scalar(u + i * size, s, true));
      p_ += total * size;
      return ok();
    }
    for (std::size_t i = 0; i < total; ++i) {
      skip_space();
      const char* tok = p_;
      while (p_ < end_ && !std::isspace(static_cast<unsigned char>(*p_))) ++p_;
      if (tok == p_)
        return err_at(header_line, fmt::format("{} {} but file ends after {} {}", what, n / per_unit,
                                               static_cast<std::int64_t>(i) / per_unit, unit));
      double v = 0.0;
      auto r = std::from_chars(tok, p_, v);
      if (r.ec == std::errc::result_out_of_range) r.ec = std::errc{};  // denormals: keep the rounded value
      if (r.ec != std::errc{} || r.ptr != p_) {
        // from_chars does not take "nan"/"inf" spellings like "1.#QNAN"; those are errors anyway.
        return err(fmt::format("{}: \"{}\" is not a number", what, std::string_view(tok, static_cast<std::size_t>(p_ - tok))));
      }
      sink(i, v);
    }
    return ok();
  }

  /// Skip `n` values of type `s` (attributes we do not use).
  Status skip_values(std::int64_t n, Scalar s, const std::string& what) {
    if (binary_) {
      const std::size_t bytes = s == Scalar::bit ? (static_cast<std::size_t>(n) + 7) / 8
                                                  : static_cast<std::size_t>(n) * vtk_scalar_size(s);
      if (static_cast<std::size_t>(end_ - p_) < bytes)
        return err_at(current_line_, fmt::format("{} needs {} bytes but file ends after {} (offset {})", what, bytes,
                                                 end_ - p_, p_ - begin_));
      p_ += bytes;
      return ok();
    }
    return read_values(n, s == Scalar::bit ? Scalar::uint8 : s, what, 1, "values", [](std::size_t, auto) {});
  }

  Status read_points(const Tokens& t);
  Status read_cells(const Tokens& t, bool keep, bool strips);
  Status read_attributes(const Tokens& t, std::int64_t n);
  Status skip_metadata();
  void emit_polygon(const std::int64_t* ids, std::size_t n);
  void emit_strip(const std::int64_t* ids, std::size_t n);

  const char* begin_;
  const char* p_;
  const char* end_;
  const std::string& name_;
  int line_ = 1;
  int current_line_ = 1;
  bool binary_ = false;
  TriMesh mesh_;
};

Status Parser::read_points(const Tokens& t) {
  auto n = count(t, 1, "count");
  if (!n) return n.error();
  auto s = scalar(t, 2);
  if (!s) return s.error();
  // A count larger than the bytes left cannot be satisfied: report it without allocating.
  if (!fits(*n * 3)) return read_values(*n * 3, *s, "POINTS count", 3, "points", [](std::size_t, double) {});
  mesh_.positions.assign(static_cast<std::size_t>(*n), Vec3f{});
  float* out = mesh_.positions.empty() ? nullptr : mesh_.positions[0].data();
  return read_values(*n * 3, *s, "POINTS count", 3, "points",
                     [out](std::size_t i, double v) { out[i] = static_cast<float>(v); });
}

void Parser::emit_polygon(const std::int64_t* ids, std::size_t n) {
  append_polygon(mesh_.triangles, n, [ids](std::size_t k) { return ids[k]; });
}

void Parser::emit_strip(const std::int64_t* ids, std::size_t n) {
  append_strip(mesh_.triangles, n, [ids](std::size_t k) { return ids[k]; });
}

Status Parser::read_cells(const Tokens& t, bool keep, bool strips) {
  auto ncells = count(t, 1, "cell count");
  if (!ncells) return ncells.error();
  auto size = count(t, 2, "size");
  if (!size) return size.error();
  const std::string kw(t[0]);
  const int header_line = current_line_;

  // VTK 5.1: "POLYGONS <offsets> <connectivity>" then OFFSETS and CONNECTIVITY blocks.
  const char* save_p = p_;
  const int save_line = line_;
  skip_space();
  const bool modern = static_cast<std::size_t>(end_ - p_) >= 7 && std::string_view(p_, 7) == "OFFSETS";
  if (modern) {
    Tokens ot = next_tokens();
    auto ots = scalar(ot, 1);
    if (!ots) return ots.error();
    if (!fits(*ncells) || !fits(*size))
      return err_at(header_line, fmt::format("{}: counts {} and {} are larger than the rest of the file", kw, *ncells, *size));
    std::vector<std::int64_t> offsets(static_cast<std::size_t>(*ncells));
    auto* o = offsets.data();
    Status st = read_values(*ncells, *ots, kw + " OFFSETS count", 1, "offsets",
                                [o](std::size_t i, double v) { o[i] = vtk_index(v); });
    if (!st) return st;
    Tokens ct = next_tokens();
    if (ct.empty() || upper(ct[0]) != "CONNECTIVITY") return err_at(current_line_, kw + ": expected CONNECTIVITY after OFFSETS");
    auto cts = scalar(ct, 1);
    if (!cts) return cts.error();
    std::vector<std::int64_t> conn(static_cast<std::size_t>(*size));
    auto* c = conn.data();
    st = read_values(*size, *cts, kw + " CONNECTIVITY count", 1, "indices",
                         [c](std::size_t i, double v) { c[i] = vtk_index(v); });
    if (!st) return st;
    if (!keep) return ok();
    for (std::size_t i = 0; i + 1 < offsets.size(); ++i) {
      const std::int64_t a = offsets[i];
      const std::int64_t b = offsets[i + 1];
      if (a < 0 || b < a || b > *size)
        return err_at(header_line, fmt::format("{}: cell {} has bad offsets {}..{} (connectivity size {})", kw, i, a, b, *size));
      for (std::int64_t k = a; k < b; ++k) {
        if (conn[static_cast<std::size_t>(k)] < 0 ||
            conn[static_cast<std::size_t>(k)] >= static_cast<std::int64_t>(mesh_.positions.size()))
          return err_at(header_line, fmt::format("{}: cell {} references point {} but there are {} points", kw, i,
                                                 conn[static_cast<std::size_t>(k)], mesh_.positions.size()));
      }
      const auto n = static_cast<std::size_t>(b - a);
      if (strips) emit_strip(conn.data() + a, n); else emit_polygon(conn.data() + a, n);
    }
    return ok();
  }
  p_ = save_p;
  line_ = save_line;

  // Classic layout: per cell "n i0 ... i(n-1)", `size` integers in total (int32 when binary).
  if (!fits(*size))
    return read_values(*size, binary_ ? Scalar::int32 : Scalar::int64, kw + " size", 1, "values",
                       [](std::size_t, double) {});
  std::vector<std::int64_t> data(static_cast<std::size_t>(*size));
  auto* d = data.data();
  Status st = read_values(*size, binary_ ? Scalar::int32 : Scalar::int64, kw + " size", 1, "values",
                                    [d](std::size_t i, double v) { d[i] = vtk_index(v); });
  if (!st) return st;
  if (!keep) return ok();
  const auto npts = static_cast<std::int64_t>(mesh_.positions.size());
  std::size_t pos = 0;
  for (std::int64_t cell = 0; cell < *ncells; ++cell) {
    if (pos >= data.size())
      return err_at(header_line, fmt::format("{}: {} cells declared but the data holds only {}", kw, *ncells, cell));
    const std::int64_t n = data[pos++];
    if (n < 0 || static_cast<std::size_t>(n) > data.size() - pos)
      return err_at(header_line, fmt::format("{}: cell {} has {} points, more than the data holds", kw, cell, n));
    for (std::int64_t k = 0; k < n; ++k) {
      const std::int64_t id = data[pos + static_cast<std::size_t>(k)];
      if (id < 0 || id >= npts)
        return err_at(header_line, fmt::format("{}: cell {} references point {} but there are {} points", kw, cell, id, npts));
    }
    if (strips) emit_strip(data.data() + pos, static_cast<std::size_t>(n));
    else emit_polygon(data.data() + pos, static_cast<std::size_t>(n));
    pos += static_cast<std::size_t>(n);
  }
  return ok();
}

Status Parser::skip_metadata() {
  // METADATA blocks (VTK >= 8) are text and end at an empty line.
  for (;;) {
    if (at_end()) return ok();
    const std::string_view l = read_line();
    if (l.empty()) return ok();
  }
}

Status Parser::read_attributes(const Tokens& t, std::int64_t n) {
  const std::string kw = upper(t[0]);
  const std::string what = std::string(t[0]) + (t.size() > 1 ? " " + std::string(t[1]) : std::string());
  if (kw == "SCALARS") {
    auto s = scalar(t, 2);
    if (!s) return s.error();
    std::int64_t comps = 1;
    if (t.size() > 3) {
      auto c = count(t, 3, "component count");
      if (!c) return c.error();
      comps = *c;
    }
    // The LOOKUP_TABLE line is required by the format; tolerate its absence.
    const char* save_p = p_;
    const int save_line = line_;
    Tokens lt = next_tokens();
    if (lt.empty() || upper(lt[0]) != "LOOKUP_TABLE") {
      p_ = save_p;
      line_ = save_line;
    }
    return skip_values(n * comps, *s, what);
  }
  if (kw == "COLOR_SCALARS") {
    auto c = count(t, 2, "component count");
    if (!c) return c.error();
    return skip_values(n * *c, binary_ ? Scalar::uint8 : Scalar::float32, what);
  }
  if (kw == "LOOKUP_TABLE") {
    auto c = count(t, 2, "size");
    if (!c) return c.error();
    return skip_values(*c * 4, binary_ ? Scalar::uint8 : Scalar::float32, what);
  }
  if (kw == "VECTORS" || kw == "NORMALS") {
    auto s = scalar(t, 2);
    if (!s) return s.error();
    return skip_values(n * 3, *s, what);
  }
  if (kw == "TEXTURE_COORDINATES") {
    auto d = count(t, 2, "dimension");
    if (!d) return d.error();
    auto s = scalar(t, 3);
    if (!s) return s.error();
    return skip_values(n * *d, *s, what);
  }
  if (kw == "TENSORS" || kw == "TENSORS6") {
    auto s = scalar(t, 2);
    if (!s) return s.error();
    return skip_values(n * (kw == "TENSORS" ? 9 : 6), *s, what);
  }
  if (kw == "GLOBAL_IDS" || kw == "PEDIGREE_IDS") {
    auto s = scalar(t, 2);
    if (!s) return s.error();
    return skip_values(n, *s, what);
  }
  if (kw == "FIELD") {
    auto arrays = count(t, 2, "array count");
    if (!arrays) return arrays.error();
    for (std::int64_t a = 0; a < *arrays; ++a) {
      Tokens at = next_tokens();
      if (at.empty()) return err_at(current_line_, fmt::format("FIELD: file ends before array {}", a));
      if (upper(at[0]) == "METADATA") {
        if (Status st = skip_metadata(); !st) return st;
        --a;
        continue;
      }
      auto comps = count(at, 1, "component count");
      if (!comps) return comps.error();
      auto tuples = count(at, 2, "tuple count");
      if (!tuples) return tuples.error();
      auto s = scalar(at, 3);
      if (!s) return s.error();
      if (Status st = skip_values(*comps * *tuples, *s, "FIELD array " + std::string(at[0])); !st) return st;
    }
    return ok();
  }
  return err_at(current_line_, fmt::format("unknown keyword \"{}\"", t[0]));
}

Result<TriMesh> Parser::run() {
  mesh_.source = name_;
  // Header: version line, title line, ASCII|BINARY, DATASET POLYDATA.
  if (at_end()) return err("empty file");
  const std::string_view version = read_line();
  if (version.rfind("# vtk DataFile Version", 0) != 0 && version.rfind("# vtk DataFile", 0) != 0)
    return err_at(1, "not a legacy VTK file (first line is not \"# vtk DataFile Version x.y\")");
  if (at_end()) return err_at(2, "file ends after the version line");
  (void)read_line();  // title
  Tokens fmt_line = next_tokens();
  if (fmt_line.empty()) return err_at(current_line_, "file ends before ASCII/BINARY");
  const std::string format = upper(fmt_line[0]);
  if (format == "BINARY") binary_ = true;
  else if (format != "ASCII") return err_at(current_line_, fmt::format("expected ASCII or BINARY, found \"{}\"", fmt_line[0]));
  Tokens ds = next_tokens();
  if (ds.size() < 2 || upper(ds[0]) != "DATASET")
    return err_at(current_line_, "expected DATASET POLYDATA");
  if (upper(ds[1]) != "POLYDATA")
    return err_at(current_line_, fmt::format("dataset \"{}\" is not supported (only POLYDATA)", ds[1]));

  bool have_points = false;
  std::int64_t attribute_count = -1;  // set by POINT_DATA / CELL_DATA
  for (;;) {
    skip_space();
    if (at_end()) break;
    Tokens t = next_tokens();
    if (t.empty()) continue;
    const std::string kw = upper(t[0]);
    Status st = ok();
    if (kw == "POINTS") {
      if (have_points) return err_at(current_line_, "second POINTS block");
      have_points = true;
      st = read_points(t);
    } else if (kw == "POLYGONS" || kw == "TRIANGLE_STRIPS" || kw == "VERTICES" || kw == "LINES") {
      if (!have_points && (kw == "POLYGONS" || kw == "TRIANGLE_STRIPS"))
        return err_at(current_line_, kw + " before POINTS");
      st = read_cells(t, kw == "POLYGONS" || kw == "TRIANGLE_STRIPS", kw == "TRIANGLE_STRIPS");
    } else if (kw == "POINT_DATA" || kw == "CELL_DATA") {
      auto n = count(t, 1, "count");
      if (!n) return n.error();
      attribute_count = *n;
    } else if (kw == "METADATA") {
      st = skip_metadata();
    } else if (kw == "FIELD" && attribute_count < 0) {
      st = read_attributes(t, 0);  // dataset-level field data
    } else if (attribute_count >= 0) {
      st = read_attributes(t, attribute_count);
    } else {
      return err_at(current_line_, fmt::format("unknown keyword \"{}\"", t[0]));
    }
    if (!st) return st.error();
  }
  if (!have_points) return err("no POINTS block");
  if (Status st = validate_mesh(mesh_); !st) return st.error();
  return std::move(mesh_);
}

}  // namespace

Result<TriMesh> read_vtk_legacy_buffer(std::string_view bytes, const std::string& name) {
  Parser parser{bytes, name};
  auto mesh = parser.run();
  if (!mesh) return files::content_error(mesh.error().context(fmt::format("failed to read \"{}\"", name)));
  return mesh;
}

Result<TriMesh> read_vtk_legacy(const std::filesystem::path& file) {
  auto bytes = files::read_file(file);
  if (!bytes) return bytes.error();
  return read_vtk_legacy_buffer(*bytes, file.string());
}

}  // namespace ae::mesh
