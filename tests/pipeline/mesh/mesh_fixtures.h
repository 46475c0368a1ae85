// SPDX-License-Identifier: GPL-2.0-or-later
// Small meshes and file writers for the mesh tests. The writers are written independently of
// the readers (byte order, base64 and zlib framing done by hand here).
#pragma once

#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/mesh/tri_mesh.h"
#include "tests/support/icosphere.h"

namespace ae::mesh::test {

/// Unit cube corners: 0(0,0,0) 1(1,0,0) 2(1,1,0) 3(0,1,0) 4(0,0,1) 5(1,0,1) 6(1,1,1) 7(0,1,1).
inline std::vector<Vec3f> cube_points() {
  return {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
}

/// The six faces as quads, counter-clockwise seen from outside.
inline std::vector<std::vector<int>> cube_quads() {
  return {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}};
}

/// The cube as two triangle strips whose odd triangles are stored clockwise, as VTK does:
/// a band around the four sides, and top + bottom joined by repeated-index stitching triangles.
inline std::vector<std::vector<int>> cube_strips() {
  return {{4, 0, 5, 1, 6, 2, 7, 3, 4, 0}, {4, 5, 7, 6, 6, 0, 0, 3, 1, 2}};
}

inline TriMesh cube_mesh() {
  TriMesh m;
  m.positions = cube_points();
  for (const auto& q : cube_quads()) {
    m.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[1]), std::uint32_t(q[2])});
    m.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[2]), std::uint32_t(q[3])});
  }
  m.source = "cube";
  return m;
}

/// Regular tetrahedron-like: 4 vertices, 4 outward triangles.
inline TriMesh tetrahedron() {
  TriMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  m.source = "tetrahedron";
  return m;
}

/// Icosphere of radius r (default 10): 20·4^level triangles, closed, outward.
using ae::test::icosphere;

inline void write_file(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream f(p, std::ios::binary);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline void put_be32(std::string& s, std::uint32_t v) {
  for (int i = 3; i >= 0; --i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
inline void put_le32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
inline void put_le64(std::string& s, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
inline std::uint32_t float_bits(float f) {
  std::uint32_t u = 0;
  std::memcpy(&u, &f, 4);
  return u;
}

inline std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const std::uint32_t w = (std::uint32_t(std::uint8_t(in[i])) << 16) | (std::uint32_t(std::uint8_t(in[i + 1])) << 8) |
                            std::uint8_t(in[i + 2]);
    out += {k[w >> 18], k[(w >> 12) & 63], k[(w >> 6) & 63], k[w & 63]};
  }
  if (i + 1 == in.size()) {
    const std::uint32_t w = std::uint32_t(std::uint8_t(in[i])) << 16;
    out += {k[w >> 18], k[(w >> 12) & 63], '=', '='};
  } else if (i + 2 == in.size()) {
    const std::uint32_t w = (std::uint32_t(std::uint8_t(in[i])) << 16) | (std::uint32_t(std::uint8_t(in[i + 1])) << 8);
    out += {k[w >> 18], k[(w >> 12) & 63], k[(w >> 6) & 63], '='};
  }
  return out;
}

inline std::string zlib_compress(const std::string& in) {
  uLongf n = compressBound(static_cast<uLong>(in.size()));
  std::string out(n, '\0');
  compress(reinterpret_cast<Bytef*>(out.data()), &n, reinterpret_cast<const Bytef*>(in.data()),
           static_cast<uLong>(in.size()));
  out.resize(n);
  return out;
}

}  // namespace ae::mesh::test
