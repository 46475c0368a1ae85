// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/mesh/header_counts.h"

#include <fmt/format.h>

#include <charconv>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace ae::mesh {
namespace {

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; };
  while (i < line.size()) {
    while (i < line.size() && space(line[i])) ++i;
    const std::size_t j = i;
    while (i < line.size() && !space(line[i])) ++i;
    if (i > j) out.push_back(line.substr(j, i - j));
  }
  return out;
}

Result<std::uint64_t> parse_count(std::string_view tok, std::string_view what) {
  std::uint64_t n = 0;
  const auto [p, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), n);
  if (ec != std::errc{} || p != tok.data() + tok.size())
    return fail(ErrorKind::invalid_input, fmt::format("bad {} count \"{}\"", what, tok));
  return n;
}

// n * per, or max when it overflows.
std::uint64_t times(std::uint64_t n, std::uint64_t per) {
  if (per != 0 && n > std::numeric_limits<std::uint64_t>::max() / per) return std::numeric_limits<std::uint64_t>::max();
  return n * per;
}

Error too_many(std::uint64_t n, std::string_view what, std::uint64_t need, std::uint64_t have) {
  return fail(ErrorKind::invalid_input,
              fmt::format("header claims {} {}, which need at least {} bytes, but {} bytes follow the header", n, what,
                          need, have));
}

std::uint64_t ply_type_size(std::string_view t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

Status check_ply(std::string_view bytes) {
  struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::uint64_t min_bytes = 0;  // per element
  };
  std::vector<Element> elements;
  bool binary = false;
  std::size_t pos = 0;
  int line = 0;
  for (;;) {
    if (pos >= bytes.size()) return fail(ErrorKind::invalid_input, "PLY header has no end_header");
    std::size_t nl = bytes.find('\n', pos);
    if (nl == std::string_view::npos) nl = bytes.size();
    const auto w = words(bytes.substr(pos, nl - pos));
    pos = nl + 1;
    ++line;
    if (w.empty()) continue;
    if (line == 1) {
      if (w[0] != "ply") return fail(ErrorKind::invalid_input, "not a PLY file (no \"ply\" on line 1)");
      continue;
    }
    if (w[0] == "end_header") break;
    if (w[0] == "format" && w.size() >= 2) {
      binary = w[1] != "ascii";
    } else if (w[0] == "element") {
      if (w.size() < 3) return fail(ErrorKind::invalid_input, fmt::format("line {}: element without a count", line));
      auto n = parse_count(w[2], std::string(w[1]));
      if (!n) return n.error().context(fmt::format("line {}", line));
      elements.push_back({std::string(w[1]), *n, 0});
    } else if (w[0] == "property" && !elements.empty()) {
      // "property TYPE NAME" or "property list COUNT_TYPE ITEM_TYPE NAME"; an ASCII value is at
      // least one character and a separator.
      std::uint64_t size = 2;
      if (binary) size = w.size() >= 3 && w[1] == "list" ? ply_type_size(w[2]) : (w.size() >= 2 ? ply_type_size(w[1]) : 0);
      elements.back().min_bytes += size;
    }
  }
  const std::uint64_t have = pos >= bytes.size() ? 0 : bytes.size() - pos;
  std::uint64_t need = 0;
  for (const Element& e : elements) {
    // A record of zero bytes (no properties, or an unknown type) cannot be checked: let the reader decide.
    const std::uint64_t per = e.min_bytes == 0 ? 0 : e.min_bytes - (binary ? 0 : 1);  // the last separator may be missing
    const std::uint64_t bytes_for = times(e.count, per);
    if (bytes_for > have) return too_many(e.count, e.name == "vertex" ? "vertices" : e.name + " elements", bytes_for, have);
    need += bytes_for;
    if (need > have) return fail(ErrorKind::invalid_input, fmt::format("header's elements need at least {} bytes, but {} bytes follow the header", need, have));
  }
  return ok();
}

Status check_stl(std::string_view bytes) {
  // ASCII STL starts with "solid" (some binary files do too: those have the exact binary size).
  if (bytes.size() < 84) {
    if (bytes.substr(0, 5) == "solid") return ok();
    return fail(ErrorKind::invalid_input, fmt::format("binary STL needs an 84-byte header, the file has {} bytes", bytes.size()));
  }
  std::uint64_t n = 0;
  for (int i = 3; i >= 0; --i) n = (n << 8) | static_cast<unsigned char>(bytes[80 + static_cast<std::size_t>(i)]);
  const std::uint64_t need = times(n, 50);
  const std::uint64_t have = bytes.size() - 84;
  if (bytes.substr(0, 5) == "solid" && need != have) return ok();  // ASCII
  if (need > have) return too_many(n, "triangles", need, have);
  return ok();
}

Status check_off(std::string_view bytes) {
  // [ST][C][N][4]OFF [BINARY], comments (#), then "nv nf ne".
  std::size_t pos = 0;
  std::vector<std::string_view> w;
  bool binary = false;
  bool seen_keyword = false;
  while (pos < bytes.size()) {
    std::size_t nl = bytes.find('\n', pos);
    if (nl == std::string_view::npos) nl = bytes.size();
    std::string_view l = bytes.substr(pos, nl - pos);
    if (const auto hash = l.find('#'); hash != std::string_view::npos) l = l.substr(0, hash);
    auto t = words(l);
    pos = nl + 1;
    if (t.empty()) continue;
    if (!seen_keyword && t[0].size() >= 3 && t[0].substr(t[0].size() - 3) == "OFF") {
      seen_keyword = true;
      binary = t.size() > 1 && t[1] == "BINARY";
      t.erase(t.begin(), t.begin() + (binary ? 2 : 1));
      if (t.empty()) continue;
    }
    if (binary) return ok();  // counts are binary too; OpenMesh reads them
    w = std::move(t);
    break;
  }
  if (w.size() < 2) return ok();  // OpenMesh reports a missing header
  auto nv = parse_count(w[0], "vertex");
  if (!nv) return nv.error();
  auto nf = parse_count(w[1], "face");
  if (!nf) return nf.error();
  const std::uint64_t have = pos >= bytes.size() ? 0 : bytes.size() - pos;
  // A vertex is at least "0 0 0" and a newline (6 bytes), a face at least "0" and a newline; the
  // last newline may be missing.
  const std::uint64_t need = times(*nv, 6) + times(*nf, 2);
  if (need > have + 1)
    return fail(ErrorKind::invalid_input,
                fmt::format("header claims {} vertices and {} faces, which need at least {} bytes, but {} bytes "
                            "follow the header",
                            *nv, *nf, need, have));
  return ok();
}

}  // namespace

Status check_header_counts(std::string_view bytes, std::string_view ext) {
  if (ext == ".ply") return check_ply(bytes);
  if (ext == ".stl") return check_stl(bytes);
  if (ext == ".off") return check_off(bytes);
  return ok();
}

}  // namespace ae::mesh
