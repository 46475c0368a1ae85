// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/mesh/decimate.h"

#include <fmt/format.h>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include <cmath>
#include <limits>
#include <numeric>

#include "common/parallel/parallel_for.h"
#include "pipeline/mesh/check.h"

namespace ae::mesh {
namespace {

// OpenMesh's TriConnectivity::is_collapse_ok lives in the shared library, which Debian builds
// with assertions on: each property access there builds and compares a type-name string, and
// that check dominated decimation time. The decimater is a template over the mesh type and
// calls mesh_.is_collapse_ok(), so this type supplies the same test inline: edge and vertices
// alive, no two boundary edges at vl/vr, vl != vr, the one-rings of v0 and v1 share only vl
// and vr (link condition), no collapse of a tetrahedron, no interior edge between two boundary
// vertices.
struct OmMesh : OpenMesh::TriMesh_ArrayKernelT<> {
  // Same reason: the decimater's legality test calls these for every candidate.
  [[nodiscard]] OpenMesh::SmartHalfedgeHandle find_halfedge(VertexHandle from, VertexHandle to) const {
    const HalfedgeHandle start = halfedge_handle(from);
    if (start.is_valid()) {
      HalfedgeHandle h = start;
      do {
        if (to_vertex_handle(h) == to) return make_smart(h, this);
        h = next_halfedge_handle(opposite_halfedge_handle(h));  // next outgoing half-edge
      } while (h != start);
    }
    return make_smart(HalfedgeHandle(), this);
  }
  [[nodiscard]] unsigned valence(VertexHandle v) const {
    unsigned n = 0;
    const HalfedgeHandle start = halfedge_handle(v);
    if (!start.is_valid()) return 0;
    HalfedgeHandle h = start;
    do {
      ++n;
      h = next_halfedge_handle(opposite_halfedge_handle(h));
    } while (h != start);
    return n;
  }

  bool is_collapse_ok(HalfedgeHandle v0v1) {
    if (status(edge_handle(v0v1)).deleted()) return false;
    const HalfedgeHandle v1v0 = opposite_halfedge_handle(v0v1);
    const VertexHandle v0 = to_vertex_handle(v1v0);
    const VertexHandle v1 = to_vertex_handle(v0v1);
    if (status(v0).deleted() || status(v1).deleted()) return false;
    VertexHandle vl, vr;
    if (!is_boundary(v0v1)) {
      const HalfedgeHandle h1 = next_halfedge_handle(v0v1);
      const HalfedgeHandle h2 = next_halfedge_handle(h1);
      vl = to_vertex_handle(h1);
      if (is_boundary(opposite_halfedge_handle(h1)) && is_boundary(opposite_halfedge_handle(h2))) return false;
    }
    if (!is_boundary(v1v0)) {
      const HalfedgeHandle h1 = next_halfedge_handle(v1v0);
      const HalfedgeHandle h2 = next_halfedge_handle(h1);
      vr = to_vertex_handle(h1);
      if (is_boundary(opposite_halfedge_handle(h1)) && is_boundary(opposite_halfedge_handle(h2))) return false;
    }
    if (vl == vr) return false;
    constexpr int kMaxValence = 64;
    VertexHandle ring1[kMaxValence];
    int n1 = 0;
    // Hand-rolled circulation (next outgoing = next(opposite(h))): the circulators cost more.
    const HalfedgeHandle s1 = halfedge_handle(v1);
    HalfedgeHandle h = s1;
    do {
      if (n1 == kMaxValence) return false;  // keep such rare vertices as they are
      ring1[n1++] = to_vertex_handle(h);
      h = next_halfedge_handle(opposite_halfedge_handle(h));
    } while (h != s1);
    int n0 = 0;
    const HalfedgeHandle s0 = halfedge_handle(v0);
    h = s0;
    do {
      ++n0;
      const VertexHandle w = to_vertex_handle(h);
      h = next_halfedge_handle(opposite_halfedge_handle(h));
      if (w == vl || w == vr) continue;
      for (int k = 0; k < n1; ++k)
        if (ring1[k] == w) return false;
    } while (h != s0);
    if (n0 == 3 && n1 == 3 && vl.is_valid() && vr.is_valid()) return false;  // a closed tetrahedron
    if (is_boundary(v0) && is_boundary(v1) && !is_boundary(v0v1) && !is_boundary(v1v0)) return false;
    return true;
  }
};


/// ModQuadric's priority with the normal-flip guard folded in: a collapse is illegal when a
/// face around v0 (other than the two that vanish) would turn by more than the allowed angle.
/// Unlike ModNormalFlipping it needs no stored face normals (both normals are computed from
/// the positions, without square roots), and it runs only for collapses that are
/// topologically legal and cheaper than the best one found so far for the same vertex:
/// DecimaterT::heap_vertex evaluates the outgoing half-edges of one vertex in a row and keeps
/// the strictly cheapest, so a dearer candidate is never chosen whatever the guard says.
/// Runs of one vertex are told apart by v0; postprocess_collapse starts a new round, because
/// the support vertices re-evaluated after a collapse may include the last vertex evaluated.
template <typename MeshT>
class ModQuadricNoFlipT : public OpenMesh::Decimater::ModQuadricT<MeshT> {
 public:
  DECIMATING_MODULE(ModQuadricNoFlipT, MeshT, QuadricNoFlip);
  using Quadric = OpenMesh::Decimater::ModQuadricT<MeshT>;

  explicit ModQuadricNoFlipT(MeshT& mesh) : Quadric(mesh) {}

  void set_max_normal_deviation_deg(double deg) { min_cos_ = std::cos(deg * M_PI / 180.0); }

  void postprocess_collapse(const CollapseInfo& ci) override {
    Quadric::postprocess_collapse(ci);
    run_vertex_ = typename Mesh::VertexHandle();
  }

  float collapse_priority(const CollapseInfo& ci) override {
    const float prio = Quadric::collapse_priority(ci);
    if (prio < 0.0f) return prio;
    if (ci.v0 != run_vertex_) {
      run_vertex_ = ci.v0;
      run_best_ = std::numeric_limits<float>::max();
    }
    if (prio >= run_best_) return prio;  // cannot win: heap_vertex keeps the strictly cheapest
    const Mesh& m = Base::mesh();
    const auto p0 = m.point(ci.v0);
    const auto p1 = m.point(ci.v1);
    // Faces around v0 are (v0, to(h), to(next(h))) for each outgoing half-edge h.
    const auto start = m.halfedge_handle(ci.v0);
    auto h = start;
    do {
      const auto f = m.face_handle(h);
      if (f.is_valid() && f != ci.fl && f != ci.fr) {
        const auto& a = m.point(m.to_vertex_handle(h));
        const auto& b = m.point(m.to_vertex_handle(m.next_halfedge_handle(h)));
        const auto before = cross(a - p0, b - p0);
        const auto after = cross(a - p1, b - p1);
        const double d = dot(before, after);
        const double b2 = sqrnorm(before), a2 = sqrnorm(after);
        if (a2 <= 0.0) return Base::ILLEGAL_COLLAPSE;  // the face would have no area
        // cos(angle) = d / (|b| |a|) must be at least min_cos_ (min_cos_ >= 0 here).
        if (d <= 0.0 || d * d < min_cos_ * min_cos_ * b2 * a2) return Base::ILLEGAL_COLLAPSE;
      }
      h = m.next_halfedge_handle(m.opposite_halfedge_handle(h));
    } while (h != start);
    run_best_ = prio;
    return prio;
  }

 private:
  double min_cos_ = 0.5;  // 60 degrees
  typename Mesh::VertexHandle run_vertex_;
  float run_best_ = std::numeric_limits<float>::max();
};

Result<std::size_t> target_count(std::size_t n, const DecimateTarget& t) {
  if (t.triangles && t.ratio) return fail("set either a triangle count or a ratio, not both");
  if (t.triangles) {
    if (*t.triangles == 0) return fail("target of 0 triangles");
    return *t.triangles;
  }
  if (t.ratio) {
    if (!(*t.ratio > 0.0 && *t.ratio <= 1.0)) return fail(fmt::format("ratio {} is not in (0, 1]", *t.ratio));
    return std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(*t.ratio * static_cast<double>(n))));
  }
  return fail("no target (set a triangle count or a ratio)");
}

Result<TriMesh> decimate_impl(const TriMesh& mesh, const DecimateTarget& target) {
  auto want = target_count(mesh.triangles.size(), target);
  if (!want) return want.error();
  if (*want >= mesh.triangles.size()) return mesh;

  // Refuse non-manifold edges here with a clear count (OpenMesh would log and refuse a face).
  if (const MeshReport r = check(mesh); !r.manifold)
    return fail(fmt::format("the mesh is non-manifold ({} edges with more than two triangles)", r.nonmanifold_edges));

  OmMesh om;
  om.reserve(mesh.positions.size(), mesh.triangles.size() * 3 / 2, mesh.triangles.size());
  std::vector<OmMesh::VertexHandle> vh;
  vh.reserve(mesh.positions.size());
  for (const Vec3f& p : mesh.positions) vh.push_back(om.add_vertex(OmMesh::Point(p[0], p[1], p[2])));
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    if (t[0] >= vh.size() || t[1] >= vh.size() || t[2] >= vh.size())
      return fail(fmt::format("triangle {} has an index out of range", f));
    if (!om.add_face(vh[t[0]], vh[t[1]], vh[t[2]]).is_valid())
      return fail(fmt::format("triangle {} ({}, {}, {}) makes the mesh non-manifold or is degenerate "
                              "(weld and remove degenerate triangles first)", f, t[0], t[1], t[2]));
  }
  bool closed = true;
  for (const auto he : om.halfedges())
    if (om.is_boundary(he)) {
      closed = false;
      break;
    }
  if (closed && *want < 4)
    return fail(fmt::format("cannot reduce a closed mesh to {} triangles (a closed mesh needs at least 4)", *want));

  OpenMesh::Decimater::DecimaterT<OmMesh> dec{om};
  ModQuadricNoFlipT<OmMesh>::Handle quadric;
  dec.add(quadric);
  dec.module(quadric).unset_max_err();
  dec.module(quadric).set_max_normal_deviation_deg(60.0);
  if (!dec.initialize()) return fail("failed to initialise the OpenMesh decimater");
  dec.decimate_to_faces(0, *want);
  om.garbage_collection();

  const std::size_t got = om.n_faces();
  const auto slack = std::max<std::size_t>(1, *want / 100);
  if (got > *want + slack || got + slack < *want)
    return fail(fmt::format("could only reach {} triangles for a target of {}", got, *want));

  TriMesh out;
  out.source = mesh.source;
  out.positions.reserve(om.n_vertices());
  for (const auto v : om.vertices()) {
    const auto& p = om.point(v);
    out.positions.push_back({p[0], p[1], p[2]});
  }
  out.triangles.reserve(got);
  for (const auto f : om.faces()) {
    Triangle t{};
    std::size_t k = 0;
    for (const auto v : om.fv_range(f)) t[k++ % 3] = static_cast<std::uint32_t>(v.idx());
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace

Result<TriMesh> decimate(const TriMesh& mesh, const DecimateTarget& target) {
  return decimate_impl(mesh, target).context(fmt::format("failed to decimate \"{}\"", mesh.source));
}

Result<std::vector<TriMesh>> decimate_all(const std::vector<TriMesh>& meshes, const DecimateTarget& target,
                                          unsigned threads) {
  // Largest first, so that no big mesh starts last and leaves the other threads idle.
  std::vector<std::size_t> order(meshes.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return meshes[a].triangles.size() > meshes[b].triangles.size();
  });
  std::vector<TriMesh> out(meshes.size());
  Status st = parallel::parallel_for_status(meshes.size(), [&](std::size_t k) -> Status {
    const std::size_t i = order[k];
    auto r = decimate(meshes[i], target);
    if (!r) return r.error();
    out[i] = std::move(r).value();
    return ok();
  }, threads);
  if (!st) return st.error();
  return out;
}

}  // namespace ae::mesh
