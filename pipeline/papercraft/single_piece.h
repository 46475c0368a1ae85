// SPDX-License-Identifier: GPL-2.0-or-later
// The search towards a single piece (--single-piece): simulated annealing over the edge order that
// island growing visits, each candidate grown in full (so every candidate is overlap-free with tabs);
// energy = pieces + share of faces outside the largest piece. Moves pull a random cut edge between
// two pieces to the front of the order. Stops at one piece, at the iteration cap or at the budget.
#pragma once

#include <cstdint>
#include <vector>

#include "common/clock/clock.h"
#include "pipeline/papercraft/island_growth.h"

namespace ae::papercraft {

struct SinglePieceSearch {
  double time_budget_s = 10;
  std::uint64_t seed = 1;
  int max_iterations = 20000;    // the same seed gives the same net while the budget does not cut in first
  const Clock* clock = nullptr;  // the budget's clock; nullptr: a SteadyClock
};

/// The best growth found (fewest pieces, then the largest largest piece), starting from `order`.
Growth search_single_piece(const GrowthInput& input, std::vector<std::uint32_t> order, const SinglePieceSearch& search);

}  // namespace ae::papercraft
