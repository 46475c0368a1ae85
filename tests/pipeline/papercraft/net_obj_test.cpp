// SPDX-License-Identifier: GPL-2.0-or-later
// net.obj and paper.obj as the issue words them, read back line by line.
#include "pipeline/papercraft/net_obj.h"

#include <gtest/gtest.h>

#include <sstream>

#include "pipeline/papercraft/pack.h"
#include "tests/pipeline/papercraft/net_fixtures.h"
#include "tests/support/icosphere.h"

namespace ae::test {
namespace {

using namespace papercraft;

TEST(NetObj, EveryFaceInPaperOrderWithItsOwnVerticesGroupedByPage) {
  Net net = unfold_along(icosphere(2, 50), join_none);
  ASSERT_TRUE(pack_pieces(net).ok());
  ASSERT_GT(net.pages, 1);
  std::istringstream in(net_obj_text(net));
  std::vector<Vec2d> v;
  std::vector<std::array<int, 3>> faces;
  std::vector<int> face_group;
  int group = 0, groups = 0;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string tag;
    l >> tag;
    if (tag == "v") {
      double x = 0, y = 0, z = 1;
      l >> x >> y >> z;
      v.push_back({x, y});
      EXPECT_EQ(z, 0.0);
    } else if (tag == "g") {
      std::string name;
      l >> name;
      ASSERT_EQ(name.rfind("page-", 0), 0u) << line;
      group = std::stoi(name.substr(5));
      ++groups;
    } else if (tag == "f") {
      std::array<int, 3> f{};
      l >> f[0] >> f[1] >> f[2];
      faces.push_back(f);
      face_group.push_back(group);
    } else {
      EXPECT_TRUE(tag.empty() || tag[0] == '#') << line;
    }
  }
  ASSERT_EQ(faces.size(), net.corners.size());
  ASSERT_EQ(v.size(), 3 * net.corners.size());
  EXPECT_GE(groups, net.pages);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    EXPECT_EQ(face_group[f], net.pieces[net.face_piece[f]].page) << "face " << f;
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(faces[f][k], static_cast<int>(3 * f + k + 1));
      EXPECT_NEAR(v[3 * f + k][0], net.corners[f][k][0], 1e-6);
      EXPECT_NEAR(v[3 * f + k][1], net.corners[f][k][1], 1e-6);
    }
  }
}

TEST(NetObj, PaperObjReadsBackBitExact) {
  const mesh::TriMesh paper = icosphere(1, 33.3);
  std::istringstream in(paper_obj_text(paper));
  std::vector<mesh::Vec3f> v;
  std::vector<mesh::Triangle> t;
  std::string tag;
  while (in >> tag) {
    if (tag == "v") {
      mesh::Vec3f p{};
      in >> p[0] >> p[1] >> p[2];
      v.push_back(p);
    } else if (tag == "f") {
      mesh::Triangle f{};
      in >> f[0] >> f[1] >> f[2];
      t.push_back({f[0] - 1, f[1] - 1, f[2] - 1});
    } else {
      std::getline(in, tag);
    }
  }
  EXPECT_EQ(v, paper.positions);
  EXPECT_EQ(t, paper.triangles);
}

}  // namespace
}  // namespace ae::test
