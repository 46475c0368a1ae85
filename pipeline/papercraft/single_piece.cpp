// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/single_piece.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace ae::papercraft {
namespace {

double energy(const Growth& g, std::size_t faces) {
  return static_cast<double>(g.islands) + 1.0 - static_cast<double>(g.largest) / static_cast<double>(faces);
}

/// The cut edges between two different pieces: the ones a move may try to join earlier.
std::vector<std::uint32_t> seams(const Growth& g, const MeshTopology& topo) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t e = 0; e < topo.edges.size(); ++e)
    if (!g.joined[e] && g.island[topo.edges[e].faces[0]] != g.island[topo.edges[e].faces[1]]) out.push_back(e);
  return out;
}

}  // namespace

Growth search_single_piece(const GrowthInput& input, std::vector<std::uint32_t> order,
                           const SinglePieceSearch& search) {
  SteadyClock steady;
  const Clock& clock = search.clock != nullptr ? *search.clock : steady;
  const ClockTime start = clock.now();
  const std::size_t faces = input.triangles->size();
  Growth best = grow_with_tabs(input, order);
  if (best.islands <= 1) return best;
  Growth current = best;
  double current_energy = energy(current, faces), best_energy = current_energy;
  std::mt19937_64 rng{search.seed};
  std::uniform_real_distribution<double> unit{0.0, 1.0};
  for (int it = 0; it < search.max_iterations; ++it) {
    if (seconds(clock.now() - start) >= search.time_budget_s) break;
    const std::vector<std::uint32_t> cut = seams(current, *input.topology);
    if (cut.empty()) break;
    // Move: a seam edge to a random earlier place in the order (mostly near the front), or a fold to
    // a random later place (mostly near the end), so the growth cuts somewhere else instead.
    std::vector<std::uint32_t> candidate = order;
    bool earlier = unit(rng) < 0.5;
    std::uint32_t edge = cut[std::uniform_int_distribution<std::size_t>{0, cut.size() - 1}(rng)];
    if (!earlier) {
      // A random fold: a few draws suffice, a net is mostly folds (else keep the seam move).
      std::uint32_t fold = edge;
      for (int draw = 0; draw < 64 && !current.joined[fold]; ++draw)
        fold = static_cast<std::uint32_t>(std::uniform_int_distribution<std::size_t>{0, candidate.size() - 1}(rng));
      earlier = !current.joined[fold];
      if (!earlier) edge = fold;
    }
    const auto from = static_cast<std::size_t>(std::find(candidate.begin(), candidate.end(), edge) - candidate.begin());
    const double r = unit(rng) * unit(rng);
    const auto to =
        earlier ? static_cast<std::size_t>(std::floor(static_cast<double>(from) * r))
                : candidate.size() - 1 -
                      static_cast<std::size_t>(std::floor(static_cast<double>(candidate.size() - 1 - from) * r));
    candidate.erase(candidate.begin() + static_cast<std::ptrdiff_t>(from));
    candidate.insert(candidate.begin() + static_cast<std::ptrdiff_t>(to), edge);
    Growth g = grow_with_tabs(input, candidate);
    const double e = energy(g, faces);
    const double temperature = 0.5 * (1.0 - static_cast<double>(it) / search.max_iterations) + 1e-3;
    if (e <= current_energy || unit(rng) < std::exp((current_energy - e) / temperature)) {
      order = std::move(candidate);
      current_energy = e;
      if (e < best_energy) {
        best_energy = e;
        best = g;
      }
      current = std::move(g);
      if (best.islands <= 1) break;
    }
  }
  return best;
}

}  // namespace ae::papercraft
