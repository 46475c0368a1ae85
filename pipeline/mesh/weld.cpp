// SPDX-License-Identifier: GPL-2.0-or-later
// Open-addressing hash grid over integer cell coordinates; each cell keeps a chain of the kept
// vertices inside it. Greedy: a vertex joins the first kept vertex within tolerance.
#include "pipeline/mesh/weld.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace ae::mesh {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

struct Cell {
  std::int64_t x, y, z;
  bool operator==(const Cell&) const = default;
};

std::uint64_t hash_cell(const Cell& c) {
  std::uint64_t h = static_cast<std::uint64_t>(c.x) * 0x9E3779B97F4A7C15ull;
  h ^= static_cast<std::uint64_t>(c.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
  h ^= static_cast<std::uint64_t>(c.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
  return h ^ (h >> 29);
}

class CellTable {
 public:
  explicit CellTable(std::size_t expected) {
    std::size_t cap = 16;
    while (cap < expected * 2) cap <<= 1;
    slots_.assign(cap, Slot{});
    mask_ = cap - 1;
  }
  /// Head of the chain of cell c (kNone if absent).
  std::uint32_t find(const Cell& c) const {
    for (std::size_t i = hash_cell(c) & mask_;; i = (i + 1) & mask_) {
      if (slots_[i].head == kNone) return kNone;
      if (slots_[i].cell == c) return slots_[i].head;
    }
  }
  /// Slot of cell c, created if absent; returns a reference to its chain head.
  std::uint32_t& head(const Cell& c) {
    for (std::size_t i = hash_cell(c) & mask_;; i = (i + 1) & mask_) {
      if (slots_[i].head == kNone) {
        slots_[i].cell = c;
        return slots_[i].head;
      }
      if (slots_[i].cell == c) return slots_[i].head;
    }
  }

 private:
  struct Slot {
    Cell cell{0, 0, 0};
    std::uint32_t head = kNone;
  };
  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
};

}  // namespace

TriMesh weld(const TriMesh& mesh, float tolerance_mm) {
  TriMesh out;
  out.source = mesh.source;
  const std::size_t nv = mesh.positions.size();
  // Only vertices that some triangle uses take part (that also drops unused vertices).
  std::vector<std::uint32_t> remap(nv, kNone);
  std::vector<std::uint32_t> next;  // chain of kept vertices within a cell
  out.positions.reserve(nv);
  next.reserve(nv);
  CellTable table{nv};
  const double tol = tolerance_mm > 0.0f ? static_cast<double>(tolerance_mm) : 0.0;
  const double tol2 = tol * tol;

  // Cells are 4 × tolerance wide, so a point needs the neighbouring cell on an axis only when
  // it lies within the tolerance of that side: usually just its own cell is searched.
  const double cell = 4.0 * tol;
  const double inv = tol > 0.0 ? 1.0 / cell : 0.0;
  auto cell_of = [&](const Vec3f& p) -> Cell {
    if (tol <= 0.0)  // exact: the bit pattern is the cell (+0 and -0 merged)
      return Cell{std::bit_cast<std::int32_t>(p[0] == 0.0f ? 0.0f : p[0]),
                  std::bit_cast<std::int32_t>(p[1] == 0.0f ? 0.0f : p[1]),
                  std::bit_cast<std::int32_t>(p[2] == 0.0f ? 0.0f : p[2])};
    return Cell{static_cast<std::int64_t>(std::floor(p[0] * inv)), static_cast<std::int64_t>(std::floor(p[1] * inv)),
                static_cast<std::int64_t>(std::floor(p[2] * inv))};
  };
  auto close = [&](const Vec3f& a, const Vec3f& b) {
    if (tol <= 0.0) return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
    const double dx = double{a[0]} - b[0], dy = double{a[1]} - b[1], dz = double{a[2]} - b[2];
    return dx * dx + dy * dy + dz * dz <= tol2;
  };
  auto search = [&](const Cell& c, const Vec3f& p) -> std::uint32_t {
    for (std::uint32_t k = table.find(c); k != kNone; k = next[k])
      if (close(out.positions[k], p)) return k;
    return kNone;
  };

  auto find_or_add = [&](std::uint32_t v) -> std::uint32_t {
    const Vec3f& p = mesh.positions[v];
    const Cell c = cell_of(p);
    if (const std::uint32_t k = search(c, p); k != kNone) return k;
    if (tol > 0.0) {
      // Which neighbours per axis: -1, +1 or none (0), by distance to the cell's sides.
      std::int64_t side[3] = {0, 0, 0};
      const std::int64_t base[3] = {c.x, c.y, c.z};
      for (int i = 0; i < 3; ++i) {
        const double lo = static_cast<double>(base[i]) * cell;
        if (double{p[i]} - lo <= tol) side[i] = -1;
        else if (lo + cell - double{p[i]} <= tol) side[i] = 1;
      }
      for (std::int64_t dx = 0; dx <= (side[0] != 0 ? 1 : 0); ++dx)
        for (std::int64_t dy = 0; dy <= (side[1] != 0 ? 1 : 0); ++dy)
          for (std::int64_t dz = 0; dz <= (side[2] != 0 ? 1 : 0); ++dz) {
            if (dx == 0 && dy == 0 && dz == 0) continue;
            const Cell n{c.x + dx * side[0], c.y + dy * side[1], c.z + dz * side[2]};
            if (const std::uint32_t k = search(n, p); k != kNone) return k;
          }
    }
    const auto id = static_cast<std::uint32_t>(out.positions.size());
    out.positions.push_back(p);
    std::uint32_t& h = table.head(c);
    next.push_back(h);
    h = id;
    return id;
  };

  out.triangles.reserve(mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) {
    Triangle w{};
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t v = t[static_cast<std::size_t>(i)];
      if (remap[v] == kNone) remap[v] = find_or_add(v);
      w[static_cast<std::size_t>(i)] = remap[v];
    }
    out.triangles.push_back(w);
  }
  out.positions.shrink_to_fit();
  return out;
}

}  // namespace ae::mesh
