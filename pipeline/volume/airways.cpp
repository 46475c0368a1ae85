// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/volume/airways.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numeric>
#include <string>
#include <vector>

#include "common/parallel/parallel_for.h"
#include "pipeline/volume/isosurface.h"
#include "pipeline/volume/smooth_taubin.h"

namespace ae::volume {

namespace {

using Bits = std::vector<std::uint8_t>;

void parallel_slices(int slices, int threads, const std::function<void(int)>& body) {
  parallel::parallel_for(static_cast<std::size_t>(std::max(0, slices)), [&body](std::size_t k) { body(static_cast<int>(k)); },
                         static_cast<unsigned>(std::max(0, threads)));
}

// 6-connected components of `in`; returns labels (0 = background, 1.. = component) and sizes
// (sizes[label], sizes[0] unused).
std::vector<std::uint32_t> label_components(const Bits& in, const std::array<int, 3>& d, std::vector<std::size_t>& sizes) {
  const auto nx = static_cast<std::size_t>(d[0]);
  const std::size_t nxy = nx * static_cast<std::size_t>(d[1]);
  std::vector<std::uint32_t> label(in.size(), 0);
  sizes.assign(1, 0);
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < in.size(); ++seed) {
    if (in[seed] == 0 || label[seed] != 0) continue;
    const auto id = static_cast<std::uint32_t>(sizes.size());
    std::size_t count = 0;
    label[seed] = id;
    stack.push_back(seed);
    while (!stack.empty()) {
      const std::size_t v = stack.back();
      stack.pop_back();
      ++count;
      const std::size_t i = v % nx;
      const std::size_t j = (v / nx) % static_cast<std::size_t>(d[1]);
      const std::size_t k = v / nxy;
      const auto visit = [&](std::size_t w) {
        if (in[w] != 0 && label[w] == 0) {
          label[w] = id;
          stack.push_back(w);
        }
      };
      if (i > 0) visit(v - 1);
      if (i + 1 < nx) visit(v + 1);
      if (j > 0) visit(v - nx);
      if (j + 1 < static_cast<std::size_t>(d[1])) visit(v + nx);
      if (k > 0) visit(v - nxy);
      if (k + 1 < static_cast<std::size_t>(d[2])) visit(v + nxy);
    }
    sizes.push_back(count);
  }
  return label;
}

// Square max (dilate) or min (erode) filter of half-width r over one axial slice.
void filter_slice(std::uint8_t* s, int nx, int ny, int r, bool dilate, Bits& tmp) {
  tmp.assign(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), 0);
  const auto at = [nx](int i, int j) { return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i); };
  for (int pass = 0; pass < 2; ++pass) {  // rows, then columns
    const std::uint8_t* src = pass == 0 ? s : tmp.data();
    std::uint8_t* dst = pass == 0 ? tmp.data() : s;
    Bits copy(src, src + tmp.size());
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        std::uint8_t v = dilate ? 0 : 1;
        for (int o = -r; o <= r; ++o) {
          const int ii = pass == 0 ? i + o : i;
          const int jj = pass == 0 ? j : j + o;
          // Outside the slice counts as empty for dilation and as full for erosion, so the
          // closing does not eat into the border.
          const std::uint8_t w = (ii < 0 || jj < 0 || ii >= nx || jj >= ny) ? (dilate ? 0 : 1) : copy[at(ii, jj)];
          v = dilate ? std::max(v, w) : std::min(v, w);
        }
        dst[at(i, j)] = v;
      }
  }
}

// Fill the holes of one axial slice in place: whatever the border cannot reach through
// 4-connected empty pixels becomes 1.
void fill_slice(std::uint8_t* s, int nx, int ny, std::vector<std::size_t>& stack) {
  const auto n = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  Bits outside(n, 0);
  const auto push = [&](std::size_t p) {
    if (s[p] == 0 && outside[p] == 0) {
      outside[p] = 1;
      stack.push_back(p);
    }
  };
  const auto unx = static_cast<std::size_t>(nx);
  for (int i = 0; i < nx; ++i) {
    push(static_cast<std::size_t>(i));
    push(static_cast<std::size_t>(ny - 1) * unx + static_cast<std::size_t>(i));
  }
  for (int j = 0; j < ny; ++j) {
    push(static_cast<std::size_t>(j) * unx);
    push(static_cast<std::size_t>(j) * unx + unx - 1);
  }
  while (!stack.empty()) {
    const std::size_t p = stack.back();
    stack.pop_back();
    const std::size_t i = p % unx;
    const std::size_t j = p / unx;
    if (i > 0) push(p - 1);
    if (i + 1 < unx) push(p + 1);
    if (j > 0) push(p - unx);
    if (j + 1 < static_cast<std::size_t>(ny)) push(p + unx);
  }
  for (std::size_t p = 0; p < n; ++p) s[p] = outside[p] != 0 ? 0 : 1;
}

// Box dilation (separable max filter) with half-widths r[axis] voxels.
Bits dilate_box(const Bits& in, const std::array<int, 3>& d, const std::array<int, 3>& r) {
  Bits cur = in;
  Bits next(in.size(), 0);
  const std::array<std::size_t, 3> stride = {1, static_cast<std::size_t>(d[0]),
                                             static_cast<std::size_t>(d[0]) * static_cast<std::size_t>(d[1])};
  for (std::size_t a = 0; a < 3; ++a) {
    if (r[a] <= 0) continue;
    std::fill(next.begin(), next.end(), std::uint8_t{0});
    for (std::size_t v = 0; v < cur.size(); ++v) {
      if (cur[v] == 0) continue;
      const auto c = static_cast<int>((v / stride[a]) % static_cast<std::size_t>(d[a]));
      const int lo = std::max(0, c - r[a]);
      const int hi = std::min(d[a] - 1, c + r[a]);
      const std::size_t base = v - static_cast<std::size_t>(c) * stride[a];
      for (int o = lo; o <= hi; ++o) next[base + static_cast<std::size_t>(o) * stride[a]] = 1;
    }
    std::swap(cur, next);
  }
  return cur;
}

}  // namespace

Mask head_mask(const Volume& ct, float tissue_hu) {
  Mask m;
  m.dims = ct.dims;
  m.spacing_mm = ct.spacing_mm;
  m.origin_mm = ct.origin_mm;
  m.in.assign(ct.count(), 0);
  if (ct.voxels.size() != ct.count()) return m;
  for (std::size_t v = 0; v < m.in.size(); ++v) m.in[v] = static_cast<float>(ct.voxels[v]) >= tissue_hu ? 1 : 0;
  std::vector<std::size_t> sizes;
  const std::vector<std::uint32_t> label = label_components(m.in, ct.dims, sizes);
  if (sizes.size() < 2) return m;
  const auto head = static_cast<std::uint32_t>(std::max_element(sizes.begin() + 1, sizes.end()) - sizes.begin());
  for (std::size_t v = 0; v < m.in.size(); ++v) m.in[v] = label[v] == head ? 1 : 0;
  return m;
}

Result<Mask> airway_mask(const Volume& ct, const AirwayOptions& options, AirwayReport* report) {
  const std::string what = "failed to find the airways";
  if (ct.voxels.size() != ct.count() || ct.count() == 0) return fail(what + ": empty or inconsistent volume");
  const auto& d = ct.dims;
  const std::size_t n = ct.count();
  const std::size_t slice = static_cast<std::size_t>(d[0]) * static_cast<std::size_t>(d[1]);
  AirwayReport rep;

  // 1. The head: largest 6-connected component of tissue and bone.
  Mask head = head_mask(ct, options.air_below_hu);
  Bits& body = head.in;
  rep.body_voxels = static_cast<std::size_t>(std::count(body.begin(), body.end(), std::uint8_t{1}));
  if (rep.body_voxels == 0) return fail(what + ": no tissue above " + std::to_string(options.air_below_hu) + " HU");
  std::vector<std::size_t> sizes;
  std::vector<std::uint32_t> label;

  // 2. Fill each axial slice (after an optional closing that seals small openings).
  Bits filled = body;
  parallel_slices(d[2], options.threads, [&](int k) {
    std::uint8_t* s = filled.data() + static_cast<std::size_t>(k) * slice;
    Bits tmp;
    if (options.closing_radius_vox > 0) {
      filter_slice(s, d[0], d[1], options.closing_radius_vox, true, tmp);
      filter_slice(s, d[0], d[1], options.closing_radius_vox, false, tmp);
    }
    std::vector<std::size_t> stack;
    fill_slice(s, d[0], d[1], stack);
  });
  rep.filled_voxels = static_cast<std::size_t>(std::count(filled.begin(), filled.end(), std::uint8_t{1}));

  // 3. Inside air, filtered by component size.
  Bits inside(n, 0);
  for (std::size_t v = 0; v < n; ++v)
    inside[v] = filled[v] != 0 && body[v] == 0 && static_cast<float>(ct.voxels[v]) < options.air_below_hu ? 1 : 0;
  rep.inside_air_voxels = static_cast<std::size_t>(std::count(inside.begin(), inside.end(), std::uint8_t{1}));
  label = label_components(inside, d, sizes);
  rep.components_found = sizes.size() - 1;
  const double voxel_mm3 = ct.voxel_volume_mm3();
  std::vector<std::uint32_t> order(sizes.size() - 1);
  std::iota(order.begin(), order.end(), 1U);
  std::stable_sort(order.begin(), order.end(), [&sizes](std::uint32_t a, std::uint32_t b) { return sizes[a] > sizes[b]; });
  std::vector<std::uint8_t> keep(sizes.size(), 0);
  // Components near the largest: those touching its dilation by attach_within_mm.
  std::vector<std::uint8_t> near(sizes.size(), 1);
  if (options.attach_within_mm >= 0.0 && !order.empty()) {
    std::fill(near.begin(), near.end(), std::uint8_t{0});
    Bits main(n, 0);
    for (std::size_t v = 0; v < n; ++v) main[v] = label[v] == order[0] ? 1 : 0;
    std::array<int, 3> r{};
    for (std::size_t a = 0; a < 3; ++a)
      r[a] = static_cast<int>(std::ceil(options.attach_within_mm / ct.spacing_mm[a]));
    main = dilate_box(main, d, r);
    for (std::size_t v = 0; v < n; ++v)
      if (main[v] != 0) near[label[v]] = 1;
  }
  for (std::size_t r = 0; r < order.size(); ++r) {
    if (options.max_components > 0 && rep.component_mm3.size() >= static_cast<std::size_t>(options.max_components)) break;
    const double mm3 = static_cast<double>(sizes[order[r]]) * voxel_mm3;
    if (mm3 < options.min_component_mm3) break;
    if (near[order[r]] == 0) {
      ++rep.components_dropped_far;
      continue;
    }
    keep[order[r]] = 1;
    rep.component_mm3.push_back(mm3);
  }
  Mask mask;
  mask.dims = d;
  mask.spacing_mm = ct.spacing_mm;
  mask.origin_mm = ct.origin_mm;
  mask.in.assign(n, 0);
  std::vector<std::array<double, 3>> sum(sizes.size(), {0.0, 0.0, 0.0});
  for (std::size_t v = 0; v < n; ++v) {
    mask.in[v] = keep[label[v]];
    if (keep[label[v]] == 0) continue;
    ++rep.airway_voxels;
    const std::array<std::size_t, 3> ijk = {v % static_cast<std::size_t>(d[0]), (v / static_cast<std::size_t>(d[0])) % static_cast<std::size_t>(d[1]), v / slice};
    for (std::size_t a = 0; a < 3; ++a) sum[label[v]][a] += static_cast<double>(ijk[a]);
  }
  for (std::size_t r = 0; r < rep.component_mm3.size(); ++r) {
    std::uint32_t id = 0;
    for (std::size_t q = 0, seen = 0; q < order.size(); ++q)
      if (keep[order[q]] != 0 && seen++ == r) {
        id = order[q];
        break;
      }
    std::array<double, 3> c{};
    for (std::size_t a = 0; a < 3; ++a)
      c[a] = ct.origin_mm[a] + ct.spacing_mm[a] * sum[id][a] / static_cast<double>(sizes[id]);
    rep.component_centroid_mm.push_back(c);
  }
  rep.airway_mm3 = static_cast<double>(rep.airway_voxels) * voxel_mm3;
  if (report != nullptr) *report = rep;
  if (rep.airway_voxels == 0)
    return fail(what + ": no air inside the head (" + std::to_string(rep.components_found) +
                " inside-air components, none of at least " + std::to_string(options.min_component_mm3) + " mm³)");
  return mask;
}

Result<mesh::TriMesh> extract_airways(const Volume& ct, const AirwayOptions& options, AirwayReport* report) {
  auto mask = airway_mask(ct, options, report);
  if (!mask.ok()) return mask.error();
  // Clear the grid's outer voxels: where the airway leaves the scan (the pharynx at the lowest
  // slice) the surface is then capped inside the scanned box rather than half a voxel beyond.
  const auto& d = mask->dims;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
        if (i == 0 || j == 0 || k == 0 || i == d[0] - 1 || j == d[1] - 1 || k == d[2] - 1)
          mask->in[(static_cast<std::size_t>(k) * static_cast<std::size_t>(d[1]) + static_cast<std::size_t>(j)) *
                       static_cast<std::size_t>(d[0]) + static_cast<std::size_t>(i)] = 0;
  mesh::TriMesh surface = isosurface(*mask, MaskSurfaceOptions{options.mask_smoothing_passes, options.threads});
  surface = smooth_taubin(std::move(surface), TaubinOptions{options.taubin_iterations, 0.5f, -0.53f});
  surface.source = "airways";
  return surface;
}

}  // namespace ae::volume
