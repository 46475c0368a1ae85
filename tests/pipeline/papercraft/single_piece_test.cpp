// SPDX-License-Identifier: GPL-2.0-or-later
// The single-piece search with the 10 s budget on the 320-face icosphere (label slow): fewer
// pieces than the greedy growth (17 -> 7 on an idle machine; the count depends on the iterations the
// budget allows), one tab per cut edge. One piece is out of reach with real tabs (README "## Unfolding").
#include <gtest/gtest.h>

#include "pipeline/papercraft/unfold.h"
#include "tests/support/icosphere.h"

namespace ae::papercraft {
namespace {

TEST(SinglePiece, Icosphere320FewerPiecesWithinTenSeconds) {
  const mesh::TriMesh m = test::icosphere(2, 50);
  auto greedy = unfold(m, {});
  ASSERT_TRUE(greedy.ok());
  UnfoldOptions o;
  o.single_piece = true;
  o.time_budget_s = 10;
  auto searched = unfold(m, o);
  ASSERT_TRUE(searched.ok()) << searched.error().message();
  std::printf("greedy %zu pieces, search %zu pieces\n", greedy->pieces.size(), searched->pieces.size());
  EXPECT_LT(searched->pieces.size(), greedy->pieces.size());  // 17 -> 7 here on an idle machine
  std::size_t cuts = 0;
  for (const NetEdge& e : searched->edges) cuts += e.kind == EdgeKind::cut;
  EXPECT_EQ(searched->tabs.size(), cuts);
}

}  // namespace
}  // namespace ae::papercraft
