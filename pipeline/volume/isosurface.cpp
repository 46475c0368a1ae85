// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/volume/isosurface.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "common/parallel/parallel_for.h"

namespace ae::volume {

namespace {

// Cube corners: corner c sits at offset (c & 1, (c >> 1) & 1, (c >> 2) & 1).
constexpr int corner_bit(int c, int axis) { return (c >> axis) & 1; }

// Edge e joins corners edge_c0[e] and edge_c0[e] | (1 << edge_axis[e]); 4 edges per axis.
struct CubeEdges {
  std::array<int, 12> c0{};
  std::array<int, 12> axis{};
};
constexpr CubeEdges make_edges() {
  CubeEdges e{};
  int n = 0;
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 8; ++c)
      if (corner_bit(c, a) == 0) {
        e.c0[static_cast<std::size_t>(n)] = c;
        e.axis[static_cast<std::size_t>(n)] = a;
        ++n;
      }
  return e;
}
constexpr CubeEdges kEdges = make_edges();

constexpr int edge_between(int p, int q) {
  const int lo = p < q ? p : q;
  const int diff = p ^ q;
  const int a = diff == 1 ? 0 : (diff == 2 ? 1 : 2);
  for (int e = 0; e < 12; ++e)
    if (kEdges.c0[static_cast<std::size_t>(e)] == lo && kEdges.axis[static_cast<std::size_t>(e)] == a) return e;
  return -1;
}

// Faces: f = 2 * axis + side. `ccw` lists the corners counter-clockwise seen from outside the
// cube; `canon` lists them as (u, v) = (0,0), (1,0), (1,1), (0,1) over the two other axes in
// increasing order, so that both cells sharing a face read its values in the same order.
struct CubeFaces {
  std::array<std::array<int, 4>, 6> ccw{};
  std::array<std::array<int, 4>, 6> canon{};
};
constexpr CubeFaces make_faces() {
  CubeFaces f{};
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side) {
      const int u = (a + 1) % 3;
      const int v = (a + 2) % 3;
      const int base = side << a;
      // (u, v, a) is a right-handed cyclic frame, so (0,0)->(1,0)->(1,1)->(0,1) is
      // counter-clockwise seen from +a and clockwise seen from -a.
      const std::array<int, 4> ring = {base, base | (1 << u), base | (1 << u) | (1 << v), base | (1 << v)};
      auto& ccw = f.ccw[static_cast<std::size_t>(2 * a + side)];
      if (side == 1) {
        ccw = ring;
      } else {
        ccw = {ring[0], ring[3], ring[2], ring[1]};
      }
      const int lo = u < v ? u : v;
      const int hi = u < v ? v : u;
      f.canon[static_cast<std::size_t>(2 * a + side)] = {base, base | (1 << lo), base | (1 << lo) | (1 << hi), base | (1 << hi)};
    }
  return f;
}
constexpr CubeFaces kFaces = make_faces();

constexpr int kMaxTriangles = 12;
constexpr int kCentre = 12;  // vertex refs >= kCentre name the centre vertex of loop (ref - kCentre)

struct CaseEntry {
  std::uint8_t count = 0;                                // triangles
  std::array<std::uint8_t, 3 * kMaxTriangles> refs{};   // cube edge (0..11) or kCentre + centre index
  std::uint8_t centres = 0;                              // loops triangulated around a centre vertex
  std::array<std::uint8_t, 4> centre_start{};           // into centre_edges
  std::array<std::uint8_t, 4> centre_len{};
  std::array<std::uint8_t, 12> centre_edges{};
};

// True when cube edges a and b lie on a common cube face.
bool share_face(int a, int b) {
  for (int f = 0; f < 6; ++f) {
    const auto& ring = kFaces.ccw[static_cast<std::size_t>(f)];
    bool has_a = false;
    bool has_b = false;
    for (int s = 0; s < 4; ++s) {
      const int e = edge_between(ring[static_cast<std::size_t>(s)], ring[static_cast<std::size_t>((s + 1) % 4)]);
      has_a = has_a || e == a;
      has_b = has_b || e == b;
    }
    if (has_a && has_b) return true;
  }
  return false;
}

// One entry per (corner case, per-face choice bits): bit f set = on an ambiguous face f the two
// "above" corners are joined (saddle value >= iso).
CaseEntry build_entry(int cube_case, int join_bits) {
  // next[e] = the cut edge that follows e along the boundary of the solid, seen from outside.
  std::array<int, 12> next{};
  next.fill(-1);
  const auto above = [&](int c) { return ((cube_case >> c) & 1) != 0; };
  for (int f = 0; f < 6; ++f) {
    const auto& ring = kFaces.ccw[static_cast<std::size_t>(f)];
    std::array<int, 2> exits{};
    std::array<int, 2> entries{};
    std::array<int, 2> exit_pos{};
    std::array<int, 2> entry_pos{};
    int n_exit = 0;
    int n_entry = 0;
    for (int s = 0; s < 4; ++s) {
      const int p = ring[static_cast<std::size_t>(s)];
      const int q = ring[static_cast<std::size_t>((s + 1) % 4)];
      if (above(p) && !above(q)) {
        exits[static_cast<std::size_t>(n_exit)] = edge_between(p, q);
        exit_pos[static_cast<std::size_t>(n_exit++)] = s;
      } else if (!above(p) && above(q)) {
        entries[static_cast<std::size_t>(n_entry)] = edge_between(p, q);
        entry_pos[static_cast<std::size_t>(n_entry++)] = s;
      }
    }
    if (n_exit == 1) {
      next[static_cast<std::size_t>(exits[0])] = entries[0];
    } else if (n_exit == 2) {
      // Joined above corners: each exit pairs with the next entry counter-clockwise (cutting off
      // a below corner); separated: with the previous entry (cutting off an above corner).
      const bool join = ((join_bits >> f) & 1) != 0;
      for (int x = 0; x < 2; ++x) {
        const int xp = exit_pos[static_cast<std::size_t>(x)];
        int best = -1;
        int best_d = 5;
        for (int y = 0; y < 2; ++y) {
          const int ep = entry_pos[static_cast<std::size_t>(y)];
          const int d = join ? (ep - xp + 4) % 4 : (xp - ep + 4) % 4;
          if (d < best_d) {
            best_d = d;
            best = y;
          }
        }
        next[static_cast<std::size_t>(exits[static_cast<std::size_t>(x)])] = entries[static_cast<std::size_t>(best)];
      }
    }
  }
  // Chain the segments into loops and fan-triangulate them. The face segments run with the solid
  // on their left seen from outside the cube, so the iso patch bounded by them, oriented by the
  // same loops, faces into the solid; emit the fans reversed to face out of it.
  CaseEntry entry;
  std::array<bool, 12> used{};
  for (int start = 0; start < 12; ++start) {
    if (next[static_cast<std::size_t>(start)] < 0 || used[static_cast<std::size_t>(start)]) continue;
    std::array<int, 12> loop{};
    int n = 0;
    for (int e = start; !used[static_cast<std::size_t>(e)]; e = next[static_cast<std::size_t>(e)]) {
      used[static_cast<std::size_t>(e)] = true;
      loop[static_cast<std::size_t>(n++)] = e;
    }
    // A fan diagonal between two vertices of one face could also be built by the cell across
    // that face (only possible when the loop crosses an ambiguous face twice): such loops are
    // triangulated around a centre vertex of their own instead.
    bool needs_centre = false;
    for (int a = 0; a < n && !needs_centre; ++a)
      for (int b = a + 2; b < n; ++b)
        if (!(a == 0 && b == n - 1) &&
            share_face(loop[static_cast<std::size_t>(a)], loop[static_cast<std::size_t>(b)])) {
          needs_centre = true;
          break;
        }
    const auto emit = [&entry](int r0, int r1, int r2) {
      auto* tri = &entry.refs[static_cast<std::size_t>(3 * entry.count)];
      tri[0] = static_cast<std::uint8_t>(r0);
      tri[1] = static_cast<std::uint8_t>(r1);
      tri[2] = static_cast<std::uint8_t>(r2);
      ++entry.count;
    };
    if (needs_centre) {
      const int c = entry.centres++;
      int at = 0;
      for (int m = 0; m < c; ++m) at += entry.centre_len[static_cast<std::size_t>(m)];
      entry.centre_start[static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(at);
      entry.centre_len[static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(n);
      for (int t = 0; t < n; ++t) {
        entry.centre_edges[static_cast<std::size_t>(at + t)] = static_cast<std::uint8_t>(loop[static_cast<std::size_t>(t)]);
        emit(kCentre + c, loop[static_cast<std::size_t>((t + 1) % n)], loop[static_cast<std::size_t>(t)]);
      }
    } else {
      for (int t = 1; t + 1 < n; ++t)
        emit(loop[0], loop[static_cast<std::size_t>(t + 1)], loop[static_cast<std::size_t>(t)]);
    }
  }
  return entry;
}

const std::vector<CaseEntry>& case_table() {
  static const std::vector<CaseEntry> table = [] {
    std::vector<CaseEntry> t(256 * 64);
    for (int c = 0; c < 256; ++c)
      for (int j = 0; j < 64; ++j) t[static_cast<std::size_t>(c * 64 + j)] = build_entry(c, j);
    return t;
  }();
  return table;
}

// The padded field: one layer of `outside` around the input, so every surface closes.
struct Grid {
  std::array<int, 3> n{};  // padded dims
  std::array<double, 3> spacing{};
  std::array<double, 3> origin{};  // position of padded index 0
  std::vector<float> v;            // "solid" is v >= iso
  float iso = 0.0f;

  [[nodiscard]] std::size_t at(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(n[1]) + static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(n[0]) +
           static_cast<std::size_t>(i);
  }
};

template <typename T>
Grid pad_field(const std::array<int, 3>& dims, const std::array<double, 3>& spacing,
               const std::array<double, 3>& origin, const std::vector<T>& values, float iso, Solid solid) {
  Grid g;
  const float sign = solid == Solid::above ? 1.0f : -1.0f;
  g.iso = sign * iso;
  for (int a = 0; a < 3; ++a) {
    const auto ua = static_cast<std::size_t>(a);
    g.n[ua] = dims[ua] + 2;
    g.spacing[ua] = spacing[ua];
    g.origin[ua] = origin[ua] - spacing[ua];
  }
  float lowest = g.iso;
  for (const T& x : values) lowest = std::min(lowest, sign * static_cast<float>(x));
  const float outside = lowest - 1.0f;
  g.v.assign(static_cast<std::size_t>(g.n[0]) * static_cast<std::size_t>(g.n[1]) * static_cast<std::size_t>(g.n[2]), outside);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j) {
      const std::size_t src = (static_cast<std::size_t>(k) * static_cast<std::size_t>(dims[1]) + static_cast<std::size_t>(j)) *
                              static_cast<std::size_t>(dims[0]);
      float* dst = &g.v[g.at(1, j + 1, k + 1)];
      for (int i = 0; i < dims[0]; ++i) dst[i] = sign * static_cast<float>(values[src + static_cast<std::size_t>(i)]);
    }
  return g;
}

// Slabs of at least 4 cell layers, one per worker; nested inside another parallel call, one.
int worker_count(int requested, int layers) {
  const auto slabs = static_cast<std::size_t>(std::max(1, layers / 4));
  return static_cast<int>(std::max(1u, parallel::workers_for(slabs, static_cast<unsigned>(std::max(0, requested)))));
}

// The surface of one slab of cell layers [k0, k1), with local vertex numbering. The vertices of
// plane k0 come first and those of plane k1 last, both in the same scan order, so neighbouring
// slabs can be stitched by position in those blocks.
struct Slab {
  std::vector<mesh::Vec3f> positions;
  std::vector<mesh::Triangle> triangles;
  std::uint32_t first_plane_count = 0;  // vertices of plane k0 (local 0 ..)
  std::uint32_t last_plane_start = 0;   // vertices of plane k1 start here
  std::uint32_t last_plane_count = 0;
};

class SlabWorker {
 public:
  SlabWorker(const Grid& g, Slab& out) : g_{g}, out_{out} {
    const std::size_t plane = static_cast<std::size_t>(g.n[0]) * static_cast<std::size_t>(g.n[1]);
    lo_x_.assign(plane, 0);
    lo_y_.assign(plane, 0);
    hi_x_.assign(plane, 0);
    hi_y_.assign(plane, 0);
    mid_z_.assign(plane, 0);
  }

  void run(int k0, int k1) {
    const auto& table = case_table();
    make_plane(k0, lo_x_, lo_y_);
    out_.first_plane_count = static_cast<std::uint32_t>(out_.positions.size());
    for (int k = k0; k < k1; ++k) {
      make_z_edges(k);
      const auto start = static_cast<std::uint32_t>(out_.positions.size());
      make_plane(k + 1, hi_x_, hi_y_);
      out_.last_plane_start = start;
      out_.last_plane_count = static_cast<std::uint32_t>(out_.positions.size()) - start;
      emit_layer(k, table);
      std::swap(lo_x_, hi_x_);
      std::swap(lo_y_, hi_y_);
    }
  }

 private:
  const Grid& g_;
  Slab& out_;
  std::vector<std::uint32_t> lo_x_, lo_y_, hi_x_, hi_y_, mid_z_;  // vertex of the edge from (i, j)

  [[nodiscard]] std::size_t pidx(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(g_.n[0]) + static_cast<std::size_t>(i);
  }

  void add_vertex(int i, int j, int k, int axis, float va, float vb, std::vector<std::uint32_t>& slot) {
    // Nudge off the grid points so that no two edge vertices coincide.
    constexpr float kMinT = 1e-3f;
    float t = (g_.iso - va) / (vb - va);
    t = std::clamp(t, kMinT, 1.0f - kMinT);
    std::array<double, 3> p = {static_cast<double>(i), static_cast<double>(j), static_cast<double>(k)};
    p[static_cast<std::size_t>(axis)] += static_cast<double>(t);
    mesh::Vec3f pos{};
    for (std::size_t a = 0; a < 3; ++a) pos[a] = static_cast<float>(g_.origin[a] + p[a] * g_.spacing[a]);
    slot[pidx(i, j)] = static_cast<std::uint32_t>(out_.positions.size());
    out_.positions.push_back(pos);
  }

  void make_plane(int k, std::vector<std::uint32_t>& xs, std::vector<std::uint32_t>& ys) {
    const float iso = g_.iso;
    for (int j = 0; j < g_.n[1]; ++j) {
      const float* row = &g_.v[g_.at(0, j, k)];
      const float* up = j + 1 < g_.n[1] ? &g_.v[g_.at(0, j + 1, k)] : nullptr;
      for (int i = 0; i < g_.n[0]; ++i) {
        const float v = row[i];
        const bool in = v >= iso;
        if (i + 1 < g_.n[0] && in != (row[i + 1] >= iso)) add_vertex(i, j, k, 0, v, row[i + 1], xs);
        if (up != nullptr && in != (up[i] >= iso)) add_vertex(i, j, k, 1, v, up[i], ys);
      }
    }
  }

  void make_z_edges(int k) {
    const float iso = g_.iso;
    for (int j = 0; j < g_.n[1]; ++j) {
      const float* row = &g_.v[g_.at(0, j, k)];
      const float* top = &g_.v[g_.at(0, j, k + 1)];
      for (int i = 0; i < g_.n[0]; ++i)
        if ((row[i] >= iso) != (top[i] >= iso)) add_vertex(i, j, k, 2, row[i], top[i], mid_z_);
    }
  }

  [[nodiscard]] std::uint32_t edge_vertex(int e, int i, int j) const {
    const int c = kEdges.c0[static_cast<std::size_t>(e)];
    const int ii = i + corner_bit(c, 0);
    const int jj = j + corner_bit(c, 1);
    const bool top = corner_bit(c, 2) != 0;
    switch (kEdges.axis[static_cast<std::size_t>(e)]) {
      case 0: return (top ? hi_x_ : lo_x_)[pidx(ii, jj)];
      case 1: return (top ? hi_y_ : lo_y_)[pidx(ii, jj)];
      default: return mid_z_[pidx(ii, jj)];
    }
  }

  // Corner bits of one grid column (x fixed): bit b = y + 2 z, spread to cube-corner bits 2 b.
  static constexpr std::array<int, 16> kSpread = {0x00, 0x01, 0x04, 0x05, 0x10, 0x11, 0x14, 0x15,
                                                  0x40, 0x41, 0x44, 0x45, 0x50, 0x51, 0x54, 0x55};

  void emit_layer(int k, const std::vector<CaseEntry>& table) {
    const float iso = g_.iso;
    std::array<float, 8> val{};
    for (int j = 0; j + 1 < g_.n[1]; ++j) {
      // Rows of corners (y, z) = (0,0), (1,0), (0,1), (1,1): corner c = x + 2 (y + 2 z).
      const std::array<const float*, 4> rows = {&g_.v[g_.at(0, j, k)], &g_.v[g_.at(0, j + 1, k)],
                                                &g_.v[g_.at(0, j, k + 1)], &g_.v[g_.at(0, j + 1, k + 1)]};
      const auto column = [&rows, iso](int i) {
        return (rows[0][i] >= iso ? 1 : 0) | (rows[1][i] >= iso ? 2 : 0) | (rows[2][i] >= iso ? 4 : 0) |
               (rows[3][i] >= iso ? 8 : 0);
      };
      int left = column(0);
      for (int i = 0; i + 1 < g_.n[0]; ++i) {
        const int right = column(i + 1);
        const int cube_case = kSpread[static_cast<std::size_t>(left)] | (kSpread[static_cast<std::size_t>(right)] << 1);
        left = right;
        if (cube_case == 0 || cube_case == 255) continue;
        for (int c = 0; c < 8; ++c) val[static_cast<std::size_t>(c)] = rows[static_cast<std::size_t>(c >> 1)][i + (c & 1)];
        int join = 0;
        for (int f = 0; f < 6; ++f) {
          const auto& q = kFaces.canon[static_cast<std::size_t>(f)];
          const bool a0 = ((cube_case >> q[0]) & 1) != 0;
          const bool a1 = ((cube_case >> q[1]) & 1) != 0;
          const bool a2 = ((cube_case >> q[2]) & 1) != 0;
          const bool a3 = ((cube_case >> q[3]) & 1) != 0;
          if (a0 != a2 || a1 != a3 || a0 == a1) continue;  // not ambiguous
          // Asymptotic decider: the bilinear interpolant's saddle value, same bits on both sides.
          const float d00 = val[static_cast<std::size_t>(q[0])];
          const float d10 = val[static_cast<std::size_t>(q[1])];
          const float d11 = val[static_cast<std::size_t>(q[2])];
          const float d01 = val[static_cast<std::size_t>(q[3])];
          const float num = d00 * d11 - d10 * d01;
          const float den = (d00 + d11) - (d10 + d01);
          const bool joined = den > 0.0f ? num >= iso * den : num <= iso * den;
          if (joined) join |= 1 << f;
        }
        const CaseEntry& entry = table[static_cast<std::size_t>(cube_case * 64 + join)];
        std::array<std::uint32_t, 4> centre{};
        for (int m = 0; m < entry.centres; ++m) {
          std::array<double, 3> sum{0.0, 0.0, 0.0};
          const int len = entry.centre_len[static_cast<std::size_t>(m)];
          for (int t = 0; t < len; ++t) {
            const int e = entry.centre_edges[static_cast<std::size_t>(entry.centre_start[static_cast<std::size_t>(m)] + t)];
            const mesh::Vec3f& p = out_.positions[edge_vertex(e, i, j)];
            for (std::size_t a = 0; a < 3; ++a) sum[a] += static_cast<double>(p[a]);
          }
          centre[static_cast<std::size_t>(m)] = static_cast<std::uint32_t>(out_.positions.size());
          out_.positions.push_back({static_cast<float>(sum[0] / len), static_cast<float>(sum[1] / len),
                                    static_cast<float>(sum[2] / len)});
        }
        for (int t = 0; t < entry.count; ++t) {
          mesh::Triangle tri{};
          for (int v = 0; v < 3; ++v) {
            const int r = entry.refs[static_cast<std::size_t>(3 * t + v)];
            tri[static_cast<std::size_t>(v)] =
                r >= kCentre ? centre[static_cast<std::size_t>(r - kCentre)] : edge_vertex(r, i, j);
          }
          out_.triangles.push_back(tri);
        }
      }
    }
  }
};

mesh::TriMesh extract(const Grid& g, int threads) {
  mesh::TriMesh mesh;
  const int layers = g.n[2] - 1;
  if (layers < 1) return mesh;
  const int workers = worker_count(threads, layers);
  std::vector<Slab> slabs(static_cast<std::size_t>(workers));
  (void)case_table();  // build the table before the workers race for it
  parallel::parallel_for(slabs.size(), [&](std::size_t w) {
    const int k0 = layers * static_cast<int>(w) / workers;
    const int k1 = layers * (static_cast<int>(w) + 1) / workers;
    SlabWorker(g, slabs[w]).run(k0, k1);
  }, static_cast<unsigned>(workers));

  // Stitch: slab w's first plane is slab w-1's last plane, vertex for vertex.
  std::vector<std::uint32_t> base(slabs.size(), 0);  // global index of slab w's first own vertex
  std::size_t total_v = 0;
  std::size_t total_f = 0;
  for (std::size_t w = 0; w < slabs.size(); ++w) {
    const std::uint32_t shared = w == 0 ? 0 : slabs[w].first_plane_count;
    base[w] = static_cast<std::uint32_t>(total_v);
    total_v += slabs[w].positions.size() - shared;
    total_f += slabs[w].triangles.size();
  }
  mesh.positions.reserve(total_v);
  mesh.triangles.reserve(total_f);
  for (std::size_t w = 0; w < slabs.size(); ++w) {
    const Slab& s = slabs[w];
    const std::uint32_t shared = w == 0 ? 0 : s.first_plane_count;
    std::uint32_t prev_last = 0;  // global index of the previous slab's last-plane block
    if (w > 0) {
      const std::uint32_t prev_shared = w == 1 ? 0 : slabs[w - 1].first_plane_count;
      prev_last = base[w - 1] + slabs[w - 1].last_plane_start - prev_shared;
    }
    const auto global = [&](std::uint32_t l) { return l < shared ? prev_last + l : base[w] + (l - shared); };
    mesh.positions.insert(mesh.positions.end(), s.positions.begin() + shared, s.positions.end());
    for (const mesh::Triangle& t : s.triangles) mesh.triangles.push_back({global(t[0]), global(t[1]), global(t[2])});
  }
  return mesh;
}

}  // namespace

mesh::TriMesh isosurface(const ScalarField& field, float iso, const IsosurfaceOptions& options) {
  if (field.values.size() != field.count() || field.count() == 0) return {};
  return extract(pad_field(field.dims, field.spacing_mm, field.origin_mm, field.values, iso, options.solid),
                 options.threads);
}

mesh::TriMesh isosurface(const Volume& volume, float iso, const IsosurfaceOptions& options) {
  if (volume.voxels.size() != volume.count() || volume.count() == 0) return {};
  return extract(pad_field(volume.dims, volume.spacing_mm, volume.origin_mm, volume.voxels, iso, options.solid),
                 options.threads);
}

void smooth_binomial(ScalarField& field, int passes, int threads) {
  const auto& d = field.dims;
  if (field.values.size() != field.count() || field.count() == 0) return;
  std::vector<float> tmp(field.values.size());
  const std::array<std::size_t, 3> stride = {1, static_cast<std::size_t>(d[0]),
                                             static_cast<std::size_t>(d[0]) * static_cast<std::size_t>(d[1])};
  for (int pass = 0; pass < passes; ++pass)
    for (int axis = 0; axis < 3; ++axis) {
      const std::size_t st = stride[static_cast<std::size_t>(axis)];
      const int n_axis = d[static_cast<std::size_t>(axis)];
      const std::vector<float>& src = field.values;
      const auto run = [&](int k0, int k1) {
        for (int k = k0; k < k1; ++k)
          for (int j = 0; j < d[1]; ++j)
            for (int i = 0; i < d[0]; ++i) {
              const std::array<int, 3> ijk = {i, j, k};
              const int c = ijk[static_cast<std::size_t>(axis)];
              const std::size_t at = static_cast<std::size_t>(k) * stride[2] + static_cast<std::size_t>(j) * stride[1] +
                                     static_cast<std::size_t>(i);
              const float mid = src[at];
              const float lo = c > 0 ? src[at - st] : mid;
              const float hi = c + 1 < n_axis ? src[at + st] : mid;
              tmp[at] = 0.25f * lo + 0.5f * mid + 0.25f * hi;
            }
      };
      parallel::parallel_for(static_cast<std::size_t>(d[2]), [&run](std::size_t k) { run(static_cast<int>(k), static_cast<int>(k) + 1); },
                             static_cast<unsigned>(std::max(0, threads)));
      field.values.swap(tmp);
    }
}

mesh::TriMesh isosurface(const Mask& mask, const MaskSurfaceOptions& options) {
  if (mask.in.size() != mask.count() || mask.count() == 0) return {};
  // Pad by one voxel of 0 first, so the smoothing does not smear the mask along the border.
  ScalarField f;
  for (std::size_t a = 0; a < 3; ++a) {
    f.dims[a] = mask.dims[a] + 2;
    f.spacing_mm[a] = mask.spacing_mm[a];
    f.origin_mm[a] = mask.origin_mm[a] - mask.spacing_mm[a];
  }
  f.values.assign(f.count(), 0.0f);
  for (int k = 0; k < mask.dims[2]; ++k)
    for (int j = 0; j < mask.dims[1]; ++j)
      for (int i = 0; i < mask.dims[0]; ++i) {
        const std::size_t src = (static_cast<std::size_t>(k) * static_cast<std::size_t>(mask.dims[1]) + static_cast<std::size_t>(j)) *
                                    static_cast<std::size_t>(mask.dims[0]) + static_cast<std::size_t>(i);
        const std::size_t dst = (static_cast<std::size_t>(k + 1) * static_cast<std::size_t>(f.dims[1]) + static_cast<std::size_t>(j + 1)) *
                                    static_cast<std::size_t>(f.dims[0]) + static_cast<std::size_t>(i + 1);
        f.values[dst] = mask.in[src] != 0 ? 1.0f : 0.0f;
      }
  smooth_binomial(f, options.smoothing_passes, options.threads);
  return isosurface(f, 0.5f, IsosurfaceOptions{Solid::above, options.threads});
}

}  // namespace ae::volume
