// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/net_report.h"

#include <gtest/gtest.h>

#include "tests/pipeline/papercraft/net_fixtures.h"

namespace ae::test {
namespace {

using namespace papercraft;

TEST(NetReport, CountsFromTheNetFiguresFromTheCallerNullWhenNotMeasured) {
  NetReport r = net_counts(unfold_along(cube(), join_all));
  EXPECT_EQ(r.faces, 12);
  EXPECT_EQ(r.pieces, 1);
  EXPECT_EQ(r.cut_edges + r.mountain_folds + r.valley_folds + r.flat_folds, 18);
  EXPECT_EQ(r.cut_edges, 7);  // a spanning tree of 12 faces joins 11 of the 18 edges
  EXPECT_EQ(r.tabs, 7);
  r.tab_collisions = 0;
  r.seconds = 0.25;
  r.flattened_triangles = {3, 4};
  const nlohmann::json j = net_report_json(r);
  for (const char* key : {"faces", "pieces", "pages", "cut_edges", "tabs", "tab_collisions", "overlap_area_mm2",
                          "max_edge_length_error", "flattened_triangles", "seconds"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["faces"], 12);
  EXPECT_EQ(j["tab_collisions"], 0);
  EXPECT_TRUE(j["overlap_area_mm2"].is_null());
  EXPECT_EQ(j["flattened_triangles"], nlohmann::json({3, 4}));
  EXPECT_EQ(j["seconds"], 0.25);
  EXPECT_EQ(j["sheet"]["name"], "A4");
}

}  // namespace
}  // namespace ae::test
