// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/closest_point.h"

#include <fmt/format.h>

// CGAL is a system header (imported target), so our -Werror warnings do not reach it; the pragmas
// keep it that way should it ever be found through a plain include path.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#pragma GCC diagnostic pop

#include <cmath>
#include <utility>

namespace ae::papercraft {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Triangle3 = Kernel::Triangle_3;
using Point3 = Kernel::Point_3;
using Iterator = std::vector<Triangle3>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

bool finite(const mesh::Vec3f& p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }

}  // namespace

struct SurfaceIndex::Impl {
  std::vector<Triangle3> triangles;  // the tree holds iterators into this vector: never resized after build
  Tree tree;
};

SurfaceIndex::SurfaceIndex(std::unique_ptr<Impl> impl) : impl_{std::move(impl)} {}
SurfaceIndex::SurfaceIndex(SurfaceIndex&&) noexcept = default;
SurfaceIndex& SurfaceIndex::operator=(SurfaceIndex&&) noexcept = default;
SurfaceIndex::~SurfaceIndex() = default;

Result<SurfaceIndex> SurfaceIndex::build(const std::vector<const mesh::TriMesh*>& meshes, const std::string& name) {
  auto impl = std::make_unique<Impl>();
  std::size_t total = 0;
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    if (meshes[m] == nullptr) return fail(ErrorKind::invalid_input, fmt::format("{}: mesh {} is missing", name, m));
    total += meshes[m]->triangles.size();
  }
  impl->triangles.reserve(total);
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const mesh::TriMesh& mesh = *meshes[m];
    for (std::size_t v = 0; v < mesh.positions.size(); ++v)
      if (!finite(mesh.positions[v]))
        return fail(
            ErrorKind::invalid_input,
            fmt::format("{}: \"{}\" vertex {} has a coordinate that is not a finite number", name, mesh.source, v));
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
      const mesh::Triangle& t = mesh.triangles[f];
      if (t[0] >= mesh.positions.size() || t[1] >= mesh.positions.size() || t[2] >= mesh.positions.size())
        return fail(ErrorKind::invalid_input,
                    fmt::format("{}: \"{}\" triangle {} has a vertex index out of range", name, mesh.source, f));
      const auto& a = mesh.positions[t[0]];
      const auto& b = mesh.positions[t[1]];
      const auto& c = mesh.positions[t[2]];
      Triangle3 tri{Point3{a[0], a[1], a[2]}, Point3{b[0], b[1], b[2]}, Point3{c[0], c[1], c[2]}};
      if (tri.is_degenerate()) continue;  // no surface, and CGAL's distance code expects proper triangles
      impl->triangles.push_back(tri);
    }
  }
  if (impl->triangles.empty())
    return fail(ErrorKind::invalid_input, fmt::format("{} has no triangle with an area", name));
  impl->tree.insert(impl->triangles.cbegin(), impl->triangles.cend());
  impl->tree.build();
  impl->tree.accelerate_distance_queries();
  return SurfaceIndex{std::move(impl)};
}

ClosestHit SurfaceIndex::closest(const Vec3d& p) const {
  const Point3 q{p[0], p[1], p[2]};
  const Point3 c = impl_->tree.closest_point(q);
  return {{c.x(), c.y(), c.z()}, CGAL::squared_distance(q, c)};
}

ClosestHit SurfaceIndex::closest(const Vec3d& p, const Vec3d& hint) const {
  const Point3 q{p[0], p[1], p[2]};
  const Point3 c = impl_->tree.closest_point(q, Point3{hint[0], hint[1], hint[2]});
  return {{c.x(), c.y(), c.z()}, CGAL::squared_distance(q, c)};
}

std::size_t SurfaceIndex::size() const { return impl_->triangles.size(); }

}  // namespace ae::papercraft
