// SPDX-License-Identifier: GPL-2.0-or-later
#include "optics/separation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "common/parallel/parallel_for.h"

namespace ae::optics {

namespace {

using Vec3 = std::array<double, 3>;

constexpr double kLn10 = 2.302585092994046;
// Luminance floor: block dyes reach 0, whose density is infinite.
constexpr double kMinS = 1e-9;
// The fallback's weakest contrast: below it nothing worth printing is left.
constexpr double kLeastContrast = 1.05;

// The forward model of one light as densities: D = −n·log10 S, S the Demichel (trilinear) mix of
// the primaries' 1/n powers at the printed coverages.
struct LightDensity {
  Primaries q{};  // L_i^{1/n}, in Primary order
  double n = 1.0;

  double s(const Vec3& e) const {
    const auto w = demichel(e[0], e[1], e[2]);
    double sum = 0;
    for (std::size_t i = 0; i < kPrimaryCount; ++i) sum += w[i] * q[i];
    return std::max(sum, kMinS);
  }
  // dS/de for the printed coverages e = (c', m', y').
  Vec3 ds(const Vec3& e) const {
    using P = Primary;
    const auto at = [&](P p) { return q[static_cast<std::size_t>(p)]; };
    const double c = e[0], m = e[1], y = e[2];
    return {(1 - m) * (1 - y) * (at(P::c) - at(P::paper)) + m * (1 - y) * (at(P::cm) - at(P::m)) +
                (1 - m) * y * (at(P::cy) - at(P::y)) + m * y * (at(P::cmy) - at(P::my)),
            (1 - c) * (1 - y) * (at(P::m) - at(P::paper)) + c * (1 - y) * (at(P::cm) - at(P::c)) +
                (1 - c) * y * (at(P::my) - at(P::y)) + c * y * (at(P::cmy) - at(P::cy)),
            (1 - c) * (1 - m) * (at(P::y) - at(P::paper)) + c * (1 - m) * (at(P::cy) - at(P::c)) +
                (1 - c) * m * (at(P::my) - at(P::m)) + c * m * (at(P::cmy) - at(P::cm))};
  }
};

// The three lights' densities of file amounts x, with the dot gain of the model.
struct Forward {
  std::array<LightDensity, 3> lights;
  Vec3 tvi{};

  Vec3 printed(const Vec3& x) const {
    return {effective_coverage(x[0], tvi[0]), effective_coverage(x[1], tvi[1]), effective_coverage(x[2], tvi[2])};
  }
  Vec3 density(const Vec3& x) const {
    const Vec3 e = printed(x);
    Vec3 d{};
    for (std::size_t l = 0; l < 3; ++l) d[l] = -lights[l].n * std::log10(lights[l].s(e));
    return d;
  }
  // Densities and their Jacobian J[l][j] = ∂D_l/∂x_j.
  Vec3 density(const Vec3& x, std::array<Vec3, 3>& jacobian) const {
    const Vec3 e = printed(x);
    Vec3 de{};  // de_j/dx_j
    for (std::size_t j = 0; j < 3; ++j) de[j] = 1.0 + 4.0 * tvi[j] * (1.0 - 2.0 * std::clamp(x[j], 0.0, 1.0));
    Vec3 d{};
    for (std::size_t l = 0; l < 3; ++l) {
      const double s = lights[l].s(e);
      const Vec3 g = lights[l].ds(e);
      d[l] = -lights[l].n * std::log10(s);
      for (std::size_t j = 0; j < 3; ++j) jacobian[l][j] = -lights[l].n / (kLn10 * s) * g[j] * de[j];
    }
    return d;
  }
};

Forward make_forward(const LightSet& set, InkModelKind kind, const ModelOptions& model) {
  Forward f;
  const double n = kind == InkModelKind::measured ? model.yule_nielsen_n : 1.0;
  if (kind == InkModelKind::measured) f.tvi = model.tvi_at_50;
  for (std::size_t l = 0; l < 3; ++l) {
    const Primaries p = model_primaries(set.by_primary.at(kSeparationPrimaries[l]), kind);
    f.lights[l].n = n;
    for (std::size_t i = 0; i < kPrimaryCount; ++i) f.lights[l].q[i] = std::pow(std::max(p[i], 0.0), 1.0 / n);
  }
  return f;
}

double max_abs(const Vec3& v) { return std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])}); }

// Solve A δ = b for the free variables (A symmetric 3 × 3); fixed variables get δ = 0.
Vec3 solve_free(std::array<Vec3, 3> a, Vec3 b, const std::array<bool, 3>& free) {
  for (std::size_t i = 0; i < 3; ++i)
    if (!free[i]) {
      for (std::size_t j = 0; j < 3; ++j) a[i][j] = a[j][i] = 0.0;
      a[i][i] = 1.0;
      b[i] = 0.0;
    }
  // Gaussian elimination with partial pivoting.
  std::array<std::size_t, 3> row{0, 1, 2};
  for (std::size_t k = 0; k < 3; ++k) {
    std::size_t p = k;
    for (std::size_t i = k + 1; i < 3; ++i)
      if (std::abs(a[row[i]][k]) > std::abs(a[row[p]][k])) p = i;
    std::swap(row[k], row[p]);
    const double pivot = a[row[k]][k];
    if (std::abs(pivot) < 1e-300) return {0, 0, 0};
    for (std::size_t i = k + 1; i < 3; ++i) {
      const double f = a[row[i]][k] / pivot;
      for (std::size_t j = k; j < 3; ++j) a[row[i]][j] -= f * a[row[k]][j];
      b[row[i]] -= f * b[row[k]];
    }
  }
  Vec3 x{};
  for (std::size_t k = 3; k-- > 0;) {
    double sum = b[row[k]];
    for (std::size_t j = k + 1; j < 3; ++j) sum -= a[row[k]][j] * x[j];
    x[k] = sum / a[row[k]][k];
  }
  return x;
}

struct Solved {
  Vec3 x{};
  double error = 0;  // max |D − target| over the lights
};

// Bounded least squares in density: Levenberg–Marquardt with the active bounds held fixed
// (a variable at a bound whose gradient points outward), steps projected onto [0, 1]³.
Solved solve_entry(const Forward& f, const Vec3& target, Vec3 x, double tolerance, int iterations = 25) {
  std::array<Vec3, 3> j{};
  Vec3 r{};
  {
    const Vec3 d = f.density(x, j);
    for (std::size_t l = 0; l < 3; ++l) r[l] = d[l] - target[l];
  }
  double cost = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
  double lambda = 1e-4;
  const double stop = 0.05 * tolerance;  // well inside the tolerance, so neighbours interpolate well
  for (int it = 0; it < iterations && max_abs(r) > stop; ++it) {
    std::array<Vec3, 3> jtj{};
    Vec3 g{};
    for (std::size_t a = 0; a < 3; ++a) {
      for (std::size_t l = 0; l < 3; ++l) g[a] += j[l][a] * r[l];
      for (std::size_t b = 0; b < 3; ++b)
        for (std::size_t l = 0; l < 3; ++l) jtj[a][b] += j[l][a] * j[l][b];
    }
    std::array<bool, 3> free{};
    for (std::size_t a = 0; a < 3; ++a) free[a] = !((x[a] <= 0.0 && g[a] > 0.0) || (x[a] >= 1.0 && g[a] < 0.0));
    if (!free[0] && !free[1] && !free[2]) break;  // a corner of the cube is the bounded optimum
    bool improved = false, stalled = false;
    for (int tries = 0; tries < 5 && !improved; ++tries) {
      std::array<Vec3, 3> a = jtj;
      for (std::size_t k = 0; k < 3; ++k) a[k][k] += lambda * std::max(jtj[k][k], 1e-9);
      const Vec3 step = solve_free(a, {-g[0], -g[1], -g[2]}, free);
      Vec3 xn{};
      for (std::size_t k = 0; k < 3; ++k) xn[k] = std::clamp(x[k] + step[k], 0.0, 1.0);
      std::array<Vec3, 3> jn{};
      const Vec3 dn = f.density(xn, jn);
      Vec3 rn{};
      for (std::size_t l = 0; l < 3; ++l) rn[l] = dn[l] - target[l];
      const double cn = rn[0] * rn[0] + rn[1] * rn[1] + rn[2] * rn[2];
      if (cn < cost) {
        stalled = cn > cost * 0.98 && max_abs(rn) > tolerance;  // creeping along a bound, far off
        x = xn, r = rn, j = jn, cost = cn;
        lambda = std::max(lambda * 0.1, 1e-9);
        improved = true;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved || stalled) break;  // no step lowers the cost (much): a bounded minimum out of reach
  }
  return {x, max_abs(r)};
}

// Targets D_bg + a · log10 k for coverages a.
Vec3 target_for(const Vec3& background_density, const Vec3& log_k, const Vec3& a) {
  return {background_density[0] + a[0] * log_k[0], background_density[1] + a[1] * log_k[1],
          background_density[2] + a[2] * log_k[2]};
}

// Solve one entry from a warm start; an unreached one is retried from the pedestal and from the
// cube's centre, keeping the best.
Solved solve_with_retries(const Forward& f, const Vec3& target, const Vec3& warm, const Vec3& pedestal, double tol) {
  Solved best = solve_entry(f, target, warm, tol);
  if (best.error <= tol) return best;
  for (const Vec3& start : {pedestal, Vec3{0.5, 0.5, 0.5}}) {
    const Solved s = solve_entry(f, target, start, tol);
    if (s.error < best.error) best = s;
    if (best.error <= tol) break;
  }
  return best;
}

struct Table {
  std::vector<cv::Vec3f> amounts;
  std::vector<std::uint8_t> reached;
  std::size_t unreached = 0;         // of all entries
  std::size_t needed_unreached = 0;  // of the needed ones
  std::size_t needed = 0;
  std::vector<std::uint8_t> needed_flags;
};

// Which entries of an n-grid are needed: the corners of the n-cells that overlap a used cell.
std::vector<std::uint8_t> needed_entries(const CoverageUse* use, int n) {
  const auto un = static_cast<std::size_t>(n);
  if (use == nullptr) return std::vector<std::uint8_t>(un * un * un, 1);
  std::vector<std::uint8_t> needed(un * un * un, 0);
  const auto um = static_cast<std::size_t>(use->grid - 1);  // cells per axis of the use
  const double cells_n = double(n - 1);
  // The n-cells j overlapping [lo, hi]: j/(n−1) < hi and (j+1)/(n−1) > lo.
  const auto range = [&](std::size_t i) {
    const double lo = double(i) / double(um), hi = double(i + 1) / double(um);
    const auto first = static_cast<std::size_t>(std::max(0.0, std::floor(lo * cells_n + 1e-9)));
    const auto last = static_cast<std::size_t>(std::min(cells_n - 1, std::ceil(hi * cells_n - 1e-9) - 1));
    return std::pair{first, std::max(first, last)};
  };
  for (std::size_t b = 0; b < um; ++b)
    for (std::size_t g = 0; g < um; ++g)
      for (std::size_t r = 0; r < um; ++r) {
        if (!use->cells[(b * um + g) * um + r]) continue;
        const auto [b0, b1] = range(b);
        const auto [g0, g1] = range(g);
        const auto [r0, r1] = range(r);
        for (std::size_t eb = b0; eb <= b1 + 1; ++eb)
          for (std::size_t eg = g0; eg <= g1 + 1; ++eg)
            for (std::size_t er = r0; er <= r1 + 1; ++er) needed[(eb * un + eg) * un + er] = 1;
      }
  return needed;
}

// The N³ table, each entry warm-started from its neighbour along r, or along g / b at a row's
// start. Needed entries that miss are retried from other starts; the others get one try, so an
// unreachable corner of the cube nobody prints costs little.
Table solve_table(const Forward& f, const Vec3& pedestal, const Vec3& log_k, int n, double tol,
                  const std::vector<std::uint8_t>& needed) {
  const auto un = static_cast<std::size_t>(n);
  Table t;
  t.amounts.assign(un * un * un, cv::Vec3f(0, 0, 0));
  t.reached.assign(un * un * un, 0);
  const Vec3 bg = f.density(pedestal);
  t.needed_flags = needed;
  std::vector<Vec3> solved(un * un * un);
  const double step = 1.0 / double(n - 1);
  for (std::size_t ib = 0; ib < un; ++ib)
    for (std::size_t ig = 0; ig < un; ++ig)
      for (std::size_t ir = 0; ir < un; ++ir) {
        const std::size_t i = (ib * un + ig) * un + ir;
        const Vec3 warm = ir > 0 ? solved[i - 1] : ig > 0 ? solved[i - un] : ib > 0 ? solved[i - un * un] : pedestal;
        const Vec3 a{double(ir) * step, double(ig) * step, double(ib) * step};
        const Vec3 target = target_for(bg, log_k, a);
        const Solved s =
            needed[i] ? solve_with_retries(f, target, warm, pedestal, tol) : solve_entry(f, target, warm, tol, 6);
        solved[i] = s.x;
        t.amounts[i] = cv::Vec3f(float(s.x[0]), float(s.x[1]), float(s.x[2]));
        t.reached[i] = s.error <= tol ? 1 : 0;
        t.needed += needed[i];
        if (!t.reached[i]) {
          ++t.unreached;
          t.needed_unreached += needed[i];
        }
      }
  return t;
}

// The needed entries of a coarse grid, hardest first (most coverage: they ask the most of the
// inks), as the cheap first test of a pedestal.
std::vector<Vec3> coarse_targets(const CoverageUse* use, int n) {
  const std::vector<std::uint8_t> needed = needed_entries(use, n);
  const auto un = static_cast<std::size_t>(n);
  std::vector<Vec3> out;
  for (std::size_t b = 0; b < un; ++b)
    for (std::size_t g = 0; g < un; ++g)
      for (std::size_t r = 0; r < un; ++r)
        if (needed[(b * un + g) * un + r] && (r | g | b) != 0)
          out.push_back({double(r) / double(n - 1), double(g) / double(n - 1), double(b) / double(n - 1)});
  std::stable_sort(out.begin(), out.end(),
                   [](const Vec3& x, const Vec3& y) { return x[0] + x[1] + x[2] > y[0] + y[1] + y[2]; });
  return out;
}

bool all_reachable(const Forward& f, const Vec3& pedestal, const Vec3& log_k, const std::vector<Vec3>& coverages,
                   double tol) {
  const Vec3 bg = f.density(pedestal);
  for (const Vec3& a : coverages)
    if (solve_with_retries(f, target_for(bg, log_k, a), pedestal, pedestal, tol).error > tol) return false;
  return true;
}

struct Candidate {
  Vec3 pedestal{};
  double total = 0;
  double mean_background = 0;
};

std::vector<Candidate> pedestal_candidates(const Forward& f, double max_pedestal, double step) {
  std::vector<double> levels;
  for (int i = 0;; ++i) {
    const double v = i * step;
    if (v > max_pedestal + 1e-9) break;
    levels.push_back(std::min(v, 1.0));
  }
  std::vector<Candidate> out;
  out.reserve(levels.size() * levels.size() * levels.size());
  for (double c : levels)
    for (double m : levels)
      for (double y : levels) {
        const Vec3 d = f.density({c, m, y});
        const double mean_bg = (std::pow(10.0, -d[0]) + std::pow(10.0, -d[1]) + std::pow(10.0, -d[2])) / 3.0;
        out.push_back({{c, m, y}, c + m + y, mean_bg});
      }
  std::stable_sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) {
    if (std::abs(a.total - b.total) > 1e-9) return a.total < b.total;
    return a.mean_background > b.mean_background;
  });
  return out;
}

struct Found {
  Vec3 pedestal{};
  Table table;
};

// The first pedestal in candidate order whose needed entries are all reachable for these contrasts.
std::optional<Found> find_pedestal(const Forward& f, const std::vector<Candidate>& candidates, const Vec3& log_k, int n,
                                   double tol, const CoverageUse* use) {
  constexpr int kFullBuilds = 6;  // bounds the cost when coarse checks pass but fine ones fail
  const std::vector<Vec3> coarse = coarse_targets(use, std::min(n, 5));
  const std::vector<std::uint8_t> needed = needed_entries(use, n);
  int full_builds = 0;
  for (const Candidate& c : candidates) {
    if (!all_reachable(f, c.pedestal, log_k, coarse, tol)) continue;
    Table full = solve_table(f, c.pedestal, log_k, n, tol, needed);
    if (full.needed_unreached == 0) return Found{c.pedestal, std::move(full)};
    if (++full_builds >= kFullBuilds) break;
  }
  return std::nullopt;
}

Status check_light_set(const LightSet& lights) {
  for (const char* primary : kSeparationPrimaries) {
    const auto it = lights.by_primary.find(primary);
    if (it == lights.by_primary.end())
      return fail(ErrorKind::invalid_input, fmt::format("the light set \"{}\" has no {} light (a separation needs "
                                                        "red, green and blue)",
                                                        lights.name, primary));
    if (it->second.reveals != primary)
      return fail(ErrorKind::invalid_input,
                  fmt::format("the light set \"{}\" gives \"{}\" as its {} light, but it reveals {}", lights.name,
                              it->second.name, primary, it->second.reveals));
  }
  return ok();
}

Status check_common(const LightSet& lights, InkModelKind kind, const ModelOptions& model,
                    const SeparationOptions& options) {
  AE_TRY(check_light_set(lights), "failed to check the separation's lights");
  if (kind == InkModelKind::measured) AE_TRY(check_model_options(model), "failed to check the separation's ink model");
  if (options.grid < 2 || options.grid > 129)
    return fail(ErrorKind::invalid_input,
                fmt::format("the separation table's grid must be 2 to 129 entries per axis, got {}", options.grid));
  if (!std::isfinite(options.tolerance) || options.tolerance <= 0 || options.tolerance > 0.5)
    return fail(
        ErrorKind::invalid_input,
        fmt::format("the separation's density tolerance must be a number in (0, 0.5], got {}", options.tolerance));
  return ok();
}

Status check_contrasts(const std::array<double, 3>& contrast, const char* what) {
  for (std::size_t l = 0; l < 3; ++l)
    if (!std::isfinite(contrast[l]) || contrast[l] <= 1.0 || contrast[l] > 100.0)
      return fail(ErrorKind::invalid_input, fmt::format("{} under the {} light must be a number in (1, 100], got {}",
                                                        what, kSeparationPrimaries[l], contrast[l]));
  return ok();
}

// Fill the figures of a separation from its table.
Separation finish(const LightSet& set, InkModelKind kind, const ModelOptions& model, const Forward& f, int n,
                  const Vec3& pedestal, const Vec3& asked, const Vec3& log_k, Table table) {
  Separation s;
  s.light_set = set.name;
  s.light_set_label = set.label;
  for (std::size_t l = 0; l < 3; ++l) s.lights[l] = set.by_primary.at(kSeparationPrimaries[l]).name;
  s.kind = kind;
  s.model = model;
  s.grid = n;
  s.pedestal = pedestal;
  const Vec3 bg = f.density(pedestal);
  const auto un = static_cast<std::size_t>(n);
  // The contrast reached under light l: the worst over the needed entries with a_l >= 1/2 of the
  // contrast their density implies, 10^((D_l − D_bg,l) / a_l): at a_l = 1, background ÷ luminance.
  std::array<double, 3> worst{HUGE_VAL, HUGE_VAL, HUGE_VAL};
  const double step = 1.0 / double(n - 1);
  for (std::size_t ib = 0; ib < un; ++ib)
    for (std::size_t ig = 0; ig < un; ++ig)
      for (std::size_t ir = 0; ir < un; ++ir) {
        const std::size_t i = (ib * un + ig) * un + ir;
        if (!table.needed_flags[i]) continue;
        const Vec3 a{double(ir) * step, double(ig) * step, double(ib) * step};
        const cv::Vec3f& x = table.amounts[i];
        const Vec3 d = f.density({x[0], x[1], x[2]});
        for (std::size_t l = 0; l < 3; ++l)
          if (a[l] >= 0.5) worst[l] = std::min(worst[l], (d[l] - bg[l]) / a[l]);
      }
  for (std::size_t l = 0; l < 3; ++l) {
    s.background[l] = std::pow(10.0, -bg[l]);
    s.contrast_asked[l] = asked[l];
    s.contrast_target[l] = std::pow(10.0, log_k[l]);
    // No needed entry shows this light's layer at half coverage or more: the table's own target.
    s.contrast[l] = std::pow(10.0, std::isfinite(worst[l]) ? worst[l] : log_k[l]);
  }
  s.unreachable_entries = double(table.unreached) / double(table.amounts.size());
  s.unreachable_needed = table.needed == 0 ? 0.0 : double(table.needed_unreached) / double(table.needed);
  s.table = std::move(table.amounts);
  s.reached = std::move(table.reached);
  return s;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Result<CoverageUse> coverage_use(const cv::Mat& cmy, int grid) {
  if (grid < 2 || grid > 129)
    return fail(ErrorKind::invalid_input, fmt::format("failed to find the coverages used: the grid must be 2 to 129 "
                                                      "entries per axis, got {}",
                                                      grid));
  if (cmy.empty() || cmy.type() != CV_32FC3)
    return fail(ErrorKind::invalid_input, "failed to find the coverages used: the image must be a non-empty CV_32FC3");
  if (!cv::checkRange(cmy))
    return fail(ErrorKind::invalid_input, "failed to find the coverages used: the image holds NaN or infinite amounts");
  const auto cells = static_cast<std::size_t>(grid - 1);
  const auto rows = static_cast<std::size_t>(cmy.rows);
  // One flag grid per band of rows, or'ed together: no shared writes.
  const std::size_t bands = std::min<std::size_t>(rows, 16);
  std::vector<std::vector<std::uint8_t>> used(bands, std::vector<std::uint8_t>(cells * cells * cells, 0));
  parallel::parallel_for(bands, [&](std::size_t band) {
    auto& flags = used[band];
    for (std::size_t r = band * rows / bands; r < (band + 1) * rows / bands; ++r) {
      const auto* p = cmy.ptr<cv::Vec3f>(static_cast<int>(r));
      for (int col = 0; col < cmy.cols; ++col) {
        std::array<std::size_t, 3> cell{};
        for (int k = 0; k < 3; ++k)
          cell[k] = std::min(static_cast<std::size_t>(std::clamp(p[col][k], 0.0F, 1.0F) * float(cells)), cells - 1);
        flags[(cell[2] * cells + cell[1]) * cells + cell[0]] = 1;
      }
    }
  });
  CoverageUse out{grid, std::move(used[0])};
  for (std::size_t b = 1; b < bands; ++b)
    for (std::size_t i = 0; i < out.cells.size(); ++i) out.cells[i] |= used[b][i];
  return out;
}

bool Separation::meets_request() const {
  if (unreachable_needed > 0) return false;
  for (std::size_t l = 0; l < 3; ++l)
    if (contrast_target[l] < contrast_asked[l] * (1 - 1e-9)) return false;
  return true;
}

Result<Separation> build_separation_table(const LightSet& lights, InkModelKind kind, const ModelOptions& model,
                                          const std::array<double, 3>& pedestal, const std::array<double, 3>& contrast,
                                          const SeparationOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  AE_TRY(check_common(lights, kind, model, options), "failed to build the separation table");
  AE_TRY(check_contrasts(contrast, "the contrast"), "failed to build the separation table");
  for (std::size_t i = 0; i < 3; ++i)
    if (!std::isfinite(pedestal[i]) || pedestal[i] < 0 || pedestal[i] > 1)
      return fail(ErrorKind::invalid_input,
                  fmt::format("failed to build the separation table: the pedestal's {} must be "
                              "an amount in [0, 1], got {}",
                              std::array{"cyan", "magenta", "yellow"}[i], pedestal[i]));
  const Forward f = make_forward(lights, kind, model);
  const Vec3 log_k{std::log10(contrast[0]), std::log10(contrast[1]), std::log10(contrast[2])};
  Table table = solve_table(f, pedestal, log_k, options.grid, options.tolerance, needed_entries(nullptr, options.grid));
  Separation s = finish(lights, kind, model, f, options.grid, pedestal, contrast, log_k, std::move(table));
  s.build_seconds = seconds_since(start);
  return s;
}

Result<Separation> build_separation(const LightSet& lights, InkModelKind kind, const ModelOptions& model,
                                    const SeparationOptions& options, const CoverageUse* use) {
  const auto start = std::chrono::steady_clock::now();
  AE_TRY(check_common(lights, kind, model, options), "failed to build the separation");
  if (use != nullptr &&
      (use->grid < 2 || use->cells.size() != std::size_t(use->grid - 1) * (use->grid - 1) * (use->grid - 1)))
    return fail(ErrorKind::invalid_input, "failed to build the separation: the coverage use is malformed");
  AE_TRY(check_contrasts(options.min_contrast, "min_contrast"), "failed to build the separation");
  if (!std::isfinite(options.max_pedestal) || options.max_pedestal < 0 || options.max_pedestal > 1)
    return fail(ErrorKind::invalid_input, fmt::format("failed to build the separation: max_pedestal must be an amount "
                                                      "in [0, 1], got {}",
                                                      options.max_pedestal));
  if (!std::isfinite(options.pedestal_step) || options.pedestal_step <= 0 || options.pedestal_step > 1)
    return fail(ErrorKind::invalid_input, fmt::format("failed to build the separation: the pedestal step must be a "
                                                      "number in (0, 1], got {}",
                                                      options.pedestal_step));
  const Forward f = make_forward(lights, kind, model);
  const std::vector<Candidate> candidates = pedestal_candidates(f, options.max_pedestal, options.pedestal_step);
  const Vec3 asked = options.min_contrast;
  const Vec3 log_asked{std::log10(asked[0]), std::log10(asked[1]), std::log10(asked[2])};
  const auto scaled = [&](double s) { return Vec3{s * log_asked[0], s * log_asked[1], s * log_asked[2]}; };

  std::optional<Found> found = find_pedestal(f, candidates, log_asked, options.grid, options.tolerance, use);
  double scale = 1.0;
  if (!found) {
    // Nothing reaches the asked contrast: the largest common scale of log k that some pedestal
    // reaches, by bisection between the weakest contrast worth printing and the asked one.
    const double least = std::log10(kLeastContrast) / std::min({log_asked[0], log_asked[1], log_asked[2]});
    double lo = std::min(least, 1.0), hi = 1.0;
    found = find_pedestal(f, candidates, scaled(lo), options.grid, options.tolerance, use);
    if (!found) {
      const auto names = lights.light_names();
      return fail(ErrorKind::invalid_input,
                  fmt::format("failed to build the separation: under {} ({}) no pedestal up to {} of each ink reaches "
                              "even contrast {} with every density reachable (asked {:.2f} / {:.2f} / {:.2f}); allow "
                              "a larger max_pedestal or print direct",
                              lights.name, fmt::format("{}, {}, {}", names[0], names[1], names[2]),
                              options.max_pedestal, kLeastContrast, asked[0], asked[1], asked[2]));
    }
    scale = lo;
    for (int i = 0; i < 7; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (auto better = find_pedestal(f, candidates, scaled(mid), options.grid, options.tolerance, use)) {
        found = std::move(better);
        lo = scale = mid;
      } else {
        hi = mid;
      }
    }
  }
  Separation s =
      finish(lights, kind, model, f, options.grid, found->pedestal, asked, scaled(scale), std::move(found->table));
  s.build_seconds = seconds_since(start);
  return s;
}

cv::Vec3f separate_pixel(const Separation& s, const cv::Vec3f& coverage) {
  const int n = s.grid;
  std::array<int, 3> i0{};
  std::array<float, 3> t{};
  for (int k = 0; k < 3; ++k) {
    const float x = std::clamp(coverage[k], 0.0F, 1.0F) * float(n - 1);
    i0[k] = std::min(static_cast<int>(x), n - 2);
    t[k] = x - float(i0[k]);
  }
  const auto at = [&](int r, int g, int b) { return s.table[(std::size_t(b) * n + g) * n + r]; };
  cv::Vec3f out(0, 0, 0);
  for (int corner = 0; corner < 8; ++corner) {
    const int dr = corner & 1, dg = (corner >> 1) & 1, db = (corner >> 2) & 1;
    const float w = (dr ? t[0] : 1 - t[0]) * (dg ? t[1] : 1 - t[1]) * (db ? t[2] : 1 - t[2]);
    if (w != 0.0F) out += w * at(i0[0] + dr, i0[1] + dg, i0[2] + db);
  }
  return out;
}

Result<SeparationApplied> apply_separation(const Separation& s, cv::Mat cmy) {
  const auto un = static_cast<std::size_t>(s.grid);
  if (s.grid < 2 || s.table.size() != un * un * un || s.reached.size() != s.table.size())
    return fail(ErrorKind::invalid_input, "failed to apply the separation: its table is empty or malformed");
  if (cmy.empty()) return fail(ErrorKind::invalid_input, "failed to apply the separation: the image is empty");
  if (cmy.type() != CV_32FC3)
    return fail(
        ErrorKind::invalid_input,
        fmt::format("failed to apply the separation: the image must be CV_32FC3 (C, M, Y), got depth {} with {} "
                    "channels",
                    cmy.depth(), cmy.channels()));
  if (!cv::checkRange(cmy))
    return fail(ErrorKind::invalid_input, "failed to apply the separation: the image holds NaN or infinite amounts");
  // A cell is unreachable when one of its corners is.
  const std::size_t cells = un - 1;
  std::vector<std::uint8_t> bad_cell(cells * cells * cells, 0);
  for (std::size_t b = 0; b < cells; ++b)
    for (std::size_t g = 0; g < cells; ++g)
      for (std::size_t r = 0; r < cells; ++r)
        for (int corner = 0; corner < 8; ++corner) {
          const std::size_t e = ((b + ((corner >> 2) & 1)) * un + g + ((corner >> 1) & 1)) * un + r + (corner & 1);
          if (!s.reached[e]) bad_cell[(b * cells + g) * cells + r] = 1;
        }
  const cv::Vec3f pedestal = s.table[0];
  const bool pedestal_bad = bad_cell[0] != 0;
  std::vector<std::size_t> unreached(static_cast<std::size_t>(cmy.rows), 0);
  parallel::parallel_for(static_cast<std::size_t>(cmy.rows), [&](std::size_t row) {
    auto* p = cmy.ptr<cv::Vec3f>(static_cast<int>(row));
    std::size_t count = 0;
    for (int col = 0; col < cmy.cols; ++col) {
      cv::Vec3f& v = p[col];
      if (v[0] <= 0.0F && v[1] <= 0.0F && v[2] <= 0.0F) {  // no layer here: the pedestal, the most common pixel
        v = pedestal;
        count += pedestal_bad ? 1 : 0;
        continue;
      }
      std::array<std::size_t, 3> cell{};
      for (int k = 0; k < 3; ++k)
        cell[k] = std::min(static_cast<std::size_t>(std::clamp(v[k], 0.0F, 1.0F) * float(cells)), cells - 1);
      count += bad_cell[(cell[2] * cells + cell[1]) * cells + cell[0]];
      v = separate_pixel(s, v);
    }
    unreached[row] = count;
  });
  SeparationApplied out;
  out.pixels = cmy.total();
  out.unreachable_pixels = std::accumulate(unreached.begin(), unreached.end(), std::size_t{0});
  return out;
}

}  // namespace ae::optics
