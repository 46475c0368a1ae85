// SPDX-License-Identifier: GPL-2.0-or-later
// Every reader on a unit cube it writes itself: OBJ, STL (ASCII, binary), PLY, OFF, legacy VTK
// (ASCII and binary; POLYGONS and TRIANGLE_STRIPS; classic and 5.1 cell layouts), VTP (ascii,
// base64 binary, zlib, appended raw and base64). After welding each must be the closed,
// outward-oriented cube: 8 vertices, 12 triangles, area 6, volume 1.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <string>

#include "pipeline/mesh/check.h"
#include "pipeline/mesh/read_mesh.h"
#include "pipeline/mesh/read_vtp.h"
#include "pipeline/mesh/weld.h"
#include "tests/pipeline/mesh/mesh_fixtures.h"
#include "tests/support/shared_data.h"

namespace ae::mesh {
namespace {

using test::base64;
using test::cube_points;
using test::cube_quads;
using test::cube_strips;
using test::write_file;

void expect_unit_cube(const TriMesh& raw) {
  const MeshReport r = check(weld(raw));
  SCOPED_TRACE(describe(r));
  EXPECT_EQ(r.vertices, 8u);
  EXPECT_EQ(r.triangles, 12u);
  EXPECT_TRUE(r.closed);
  EXPECT_TRUE(r.manifold);
  EXPECT_TRUE(r.oriented);
  EXPECT_EQ(r.inconsistent_edges, 0u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_NEAR(r.area_mm2, 6.0, 1e-9);
  EXPECT_NEAR(r.volume_mm3, 1.0, 1e-9);
}

TriMesh read_ok(const std::filesystem::path& p) {
  auto r = read_mesh(p);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
  if (!r.ok()) return {};
  EXPECT_EQ(r->source, p.string());
  return std::move(r).value();
}

std::string cube_obj() {
  std::string s = "# cube\n";
  for (const auto& p : cube_points()) s += fmt::format("v {} {} {}\n", p[0], p[1], p[2]);
  for (const auto& q : cube_quads()) s += fmt::format("f {} {} {} {}\n", q[0] + 1, q[1] + 1, q[2] + 1, q[3] + 1);
  return s;
}

TEST(MeshReaders, ObjQuadsAreTriangulated) {
  ae::test::TempDir dir;
  write_file(dir / "cube.obj", cube_obj());
  expect_unit_cube(read_ok(dir / "cube.obj"));
}

TEST(MeshReaders, ExtensionIsCaseInsensitive) {
  ae::test::TempDir dir;
  write_file(dir / "CUBE.OBJ", cube_obj());
  expect_unit_cube(read_ok(dir / "CUBE.OBJ"));
}

std::vector<std::array<Vec3f, 3>> cube_triangles() {
  std::vector<std::array<Vec3f, 3>> out;
  const auto p = cube_points();
  for (const auto& q : cube_quads()) {
    out.push_back({p[std::size_t(q[0])], p[std::size_t(q[1])], p[std::size_t(q[2])]});
    out.push_back({p[std::size_t(q[0])], p[std::size_t(q[2])], p[std::size_t(q[3])]});
  }
  return out;
}

TEST(MeshReaders, StlAscii) {
  ae::test::TempDir dir;
  std::string s = "solid cube\n";
  for (const auto& t : cube_triangles()) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (const auto& v : t) s += fmt::format("   vertex {} {} {}\n", v[0], v[1], v[2]);
    s += "  endloop\n endfacet\n";
  }
  s += "endsolid cube\n";
  write_file(dir / "cube.stl", s);
  expect_unit_cube(read_ok(dir / "cube.stl"));
}

TEST(MeshReaders, StlBinary) {
  ae::test::TempDir dir;
  std::string s(80, ' ');
  s.replace(0, 11, "binary cube");  // must not start with "solid"
  const auto tris = cube_triangles();
  test::put_le32(s, static_cast<std::uint32_t>(tris.size()));
  for (const auto& t : tris) {
    for (int i = 0; i < 3; ++i) test::put_le32(s, test::float_bits(0.0f));  // normal
    for (const auto& v : t)
      for (float c : v) test::put_le32(s, test::float_bits(c));
    s += std::string(2, '\0');  // attribute byte count
  }
  write_file(dir / "cube.stl", s);
  expect_unit_cube(read_ok(dir / "cube.stl"));
}

TEST(MeshReaders, PlyAscii) {
  ae::test::TempDir dir;
  std::string s = "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
                  "element face 6\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& p : cube_points()) s += fmt::format("{} {} {}\n", p[0], p[1], p[2]);
  for (const auto& q : cube_quads()) s += fmt::format("4 {} {} {} {}\n", q[0], q[1], q[2], q[3]);
  write_file(dir / "cube.ply", s);
  expect_unit_cube(read_ok(dir / "cube.ply"));
}

TEST(MeshReaders, Off) {
  ae::test::TempDir dir;
  std::string s = "OFF\n8 6 0\n";
  for (const auto& p : cube_points()) s += fmt::format("{} {} {}\n", p[0], p[1], p[2]);
  for (const auto& q : cube_quads()) s += fmt::format("4 {} {} {} {}\n", q[0], q[1], q[2], q[3]);
  write_file(dir / "cube.off", s);
  expect_unit_cube(read_ok(dir / "cube.off"));
}

// ---- legacy VTK ----------------------------------------------------------------------------

std::string vtk_ascii(bool strips) {
  std::string s = "# vtk DataFile Version 3.0\ncube\nASCII\nDATASET POLYDATA\nPOINTS 8 float\n";
  for (const auto& p : cube_points()) s += fmt::format("{} {} {}\n", p[0], p[1], p[2]);
  const auto cells = strips ? cube_strips() : cube_quads();
  std::size_t size = 0;
  for (const auto& c : cells) size += c.size() + 1;
  s += fmt::format("\n{} {} {}\n", strips ? "TRIANGLE_STRIPS" : "POLYGONS", cells.size(), size);
  for (const auto& c : cells) {
    s += std::to_string(c.size());
    for (int i : c) s += " " + std::to_string(i);
    s += "\n";
  }
  // Attributes the reader must step over.
  s += "POINT_DATA 8\nNORMALS Normals float\n";
  for (int i = 0; i < 8; ++i) s += "0 0 1\n";
  s += "SCALARS temp double 1\nLOOKUP_TABLE default\n0 1 2 3 4 5 6 7\n";
  s += fmt::format("CELL_DATA {}\nFIELD FieldData 1\nids 1 {} int\n", cells.size(), cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) s += std::to_string(i) + " ";
  s += "\n";
  return s;
}

std::string vtk_binary(bool strips, bool doubles) {
  std::string s = "# vtk DataFile Version 4.0\nvtk output\nBINARY\nDATASET POLYDATA\n";
  s += fmt::format("POINTS 8 {}\n", doubles ? "double" : "float");
  for (const auto& p : cube_points())
    for (float c : p) {
      if (doubles) {
        const double d = c;
        std::uint64_t u = 0;
        std::memcpy(&u, &d, 8);
        test::put_be32(s, static_cast<std::uint32_t>(u >> 32));
        test::put_be32(s, static_cast<std::uint32_t>(u));
      } else {
        test::put_be32(s, test::float_bits(c));
      }
    }
  const auto cells = strips ? cube_strips() : cube_quads();
  std::size_t size = 0;
  for (const auto& c : cells) size += c.size() + 1;
  s += fmt::format("\n{} {} {}\n", strips ? "TRIANGLE_STRIPS" : "POLYGONS", cells.size(), size);
  for (const auto& c : cells) {
    test::put_be32(s, static_cast<std::uint32_t>(c.size()));
    for (int i : c) test::put_be32(s, static_cast<std::uint32_t>(i));
  }
  // As in the SPL atlas: POINT_DATA NORMALS in big-endian float32.
  s += "\nPOINT_DATA 8\nNORMALS Normals float\n";
  for (int i = 0; i < 24; ++i) test::put_be32(s, test::float_bits(0.5f));
  s += "\n";
  return s;
}

TEST(MeshReaders, VtkAsciiPolygons) {
  ae::test::TempDir dir;
  write_file(dir / "cube.vtk", vtk_ascii(false));
  expect_unit_cube(read_ok(dir / "cube.vtk"));
}

TEST(MeshReaders, VtkAsciiStripsGetConsistentWinding) {
  ae::test::TempDir dir;
  write_file(dir / "cube.vtk", vtk_ascii(true));
  const TriMesh m = read_ok(dir / "cube.vtk");
  EXPECT_EQ(m.triangles.size(), 12u) << "the 4 stitching triangles with repeated indices are dropped";
  expect_unit_cube(m);
}

TEST(MeshReaders, VtkBinaryPolygons) {
  ae::test::TempDir dir;
  write_file(dir / "cube.vtk", vtk_binary(false, false));
  expect_unit_cube(read_ok(dir / "cube.vtk"));
}

TEST(MeshReaders, VtkBinaryStripsWithNormals) {
  ae::test::TempDir dir;
  write_file(dir / "cube.vtk", vtk_binary(true, false));
  expect_unit_cube(read_ok(dir / "cube.vtk"));
}

TEST(MeshReaders, VtkBinaryDoublePoints) {
  ae::test::TempDir dir;
  write_file(dir / "cube.vtk", vtk_binary(false, true));
  expect_unit_cube(read_ok(dir / "cube.vtk"));
}

TEST(MeshReaders, VtkStripWindingIsFlippedOnOddTriangles) {
  // One strip 0 1 2 3 over a unit square in z = 0: triangles (0,1,2) and (2,1,3) both face +z.
  ae::test::TempDir dir;
  write_file(dir / "strip.vtk", "# vtk DataFile Version 3.0\nstrip\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n"
                                "0 0 0  1 0 0  0 1 0  1 1 0\nTRIANGLE_STRIPS 1 5\n4 0 1 2 3\n");
  const TriMesh m = read_ok(dir / "strip.vtk");
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(m.triangles[1], (Triangle{2, 1, 3}));
}

TEST(MeshReaders, Vtk51OffsetsConnectivity) {
  ae::test::TempDir dir;
  std::string s = "# vtk DataFile Version 5.1\ncube\nASCII\nDATASET POLYDATA\nPOINTS 8 float\n";
  for (const auto& p : cube_points()) s += fmt::format("{} {} {} ", p[0], p[1], p[2]);
  s += "\nMETADATA\nINFORMATION 0\n\nPOLYGONS 7 24\nOFFSETS vtktypeint64\n0 4 8 12 16 20 24\nCONNECTIVITY vtktypeint64\n";
  for (const auto& q : cube_quads()) s += fmt::format("{} {} {} {}\n", q[0], q[1], q[2], q[3]);
  write_file(dir / "cube.vtk", s);
  expect_unit_cube(read_ok(dir / "cube.vtk"));
}

TEST(MeshReaders, Vtk51BinaryStrips) {
  ae::test::TempDir dir;
  std::string s = "# vtk DataFile Version 5.1\ncube\nBINARY\nDATASET POLYDATA\nPOINTS 8 float\n";
  for (const auto& p : cube_points())
    for (float c : p) test::put_be32(s, test::float_bits(c));
  const auto strips = cube_strips();
  s += "\nTRIANGLE_STRIPS 3 20\nOFFSETS vtktypeint64\n";
  for (std::uint32_t o : {0u, 10u, 20u}) {
    test::put_be32(s, 0);
    test::put_be32(s, o);
  }
  s += "\nCONNECTIVITY vtktypeint64\n";
  for (const auto& c : strips)
    for (int i : c) {
      test::put_be32(s, 0);
      test::put_be32(s, static_cast<std::uint32_t>(i));
    }
  s += "\n";
  write_file(dir / "cube.vtk", s);
  expect_unit_cube(read_ok(dir / "cube.vtk"));
}

// ---- VTP ---------------------------------------------------------------------------------

std::string le_floats(const std::vector<Vec3f>& pts) {
  std::string s;
  for (const auto& p : pts)
    for (float c : p) test::put_le32(s, test::float_bits(c));
  return s;
}
std::string le_int64(const std::vector<std::int64_t>& v) {
  std::string s;
  for (auto x : v) test::put_le64(s, static_cast<std::uint64_t>(x));
  return s;
}

struct CubeArrays {
  std::vector<std::int64_t> conn, offsets;
};
CubeArrays cube_polys() {
  CubeArrays a;
  for (const auto& q : cube_quads()) {
    for (int i : q) a.conn.push_back(i);
    a.offsets.push_back(static_cast<std::int64_t>(a.conn.size()));
  }
  return a;
}

std::string vtp_doc(const std::string& root_attrs, const std::string& points, const std::string& conn,
                     const std::string& offsets, const std::string& appended = "") {
  return "<?xml version=\"1.0\"?>\n<!-- written by the mesh tests -->\n<VTKFile type=\"PolyData\" version=\"1.0\" " +
         root_attrs + ">\n  <PolyData>\n    <Piece NumberOfPoints=\"8\" NumberOfVerts=\"0\" NumberOfLines=\"0\" "
         "NumberOfStrips=\"0\" NumberOfPolys=\"6\">\n      <PointData Normals=\"Normals\">\n"
         "        <DataArray type=\"Float32\" Name=\"Normals\" NumberOfComponents=\"3\" format=\"ascii\">"
         "0 0 1 0 0 1 0 0 1 0 0 1 0 0 1 0 0 1 0 0 1 0 0 1</DataArray>\n      </PointData>\n      <Points>\n" +
         points + "\n      </Points>\n      <Polys>\n" + conn + "\n" + offsets +
         "\n      </Polys>\n    </Piece>\n  </PolyData>\n" + appended + "</VTKFile>\n";
}

std::string data_array(const std::string& type, const std::string& name, int comps, const std::string& format,
                       const std::string& body) {
  return fmt::format("        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"{}\"{}>{}</DataArray>",
                     type, name, comps, format, "", body);
}

TEST(MeshReaders, VtpAscii) {
  ae::test::TempDir dir;
  std::string pts, conn, offs;
  for (const auto& p : cube_points()) pts += fmt::format("{} {} {} ", p[0], p[1], p[2]);
  const CubeArrays a = cube_polys();
  for (auto v : a.conn) conn += std::to_string(v) + " ";
  for (auto v : a.offsets) offs += std::to_string(v) + " ";
  write_file(dir / "cube.vtp", vtp_doc("byte_order=\"LittleEndian\"", data_array("Float32", "Points", 3, "ascii", pts),
                                       data_array("Int64", "connectivity", 1, "ascii", conn),
                                       data_array("Int64", "offsets", 1, "ascii", offs)));
  expect_unit_cube(read_ok(dir / "cube.vtp"));
}

// Uncompressed binary: base64 of [UInt32 byte count][data] in one stream.
std::string b64_plain(const std::string& data) {
  std::string h;
  test::put_le32(h, static_cast<std::uint32_t>(data.size()));
  return base64(h + data);
}

TEST(MeshReaders, VtpBase64Binary) {
  ae::test::TempDir dir;
  const CubeArrays a = cube_polys();
  write_file(dir / "cube.vtp",
             vtp_doc("byte_order=\"LittleEndian\" header_type=\"UInt32\"",
                     data_array("Float32", "Points", 3, "binary", b64_plain(le_floats(cube_points()))),
                     data_array("Int64", "connectivity", 1, "binary", b64_plain(le_int64(a.conn))),
                     data_array("Int64", "offsets", 1, "binary", b64_plain(le_int64(a.offsets)))));
  expect_unit_cube(read_ok(dir / "cube.vtp"));
}

// zlib: header [nblocks, blocksize, lastblocksize, compsizes...] base64-encoded on its own,
// then the compressed blocks as a second base64 stream (as VTK writes it). UInt64 headers.
std::string b64_zlib(const std::string& data, std::size_t block) {
  std::vector<std::string> blocks;
  for (std::size_t i = 0; i < data.size(); i += block) blocks.push_back(test::zlib_compress(data.substr(i, block)));
  std::string h;
  test::put_le64(h, blocks.size());
  test::put_le64(h, block);
  test::put_le64(h, data.size() % block);
  std::string body;
  for (const auto& b : blocks) {
    test::put_le64(h, b.size());
    body += b;
  }
  return base64(h) + base64(body);
}

std::string vtp_zlib_cube(std::size_t block) {
  const CubeArrays a = cube_polys();
  return vtp_doc("byte_order=\"LittleEndian\" header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\"",
                 data_array("Float32", "Points", 3, "binary", b64_zlib(le_floats(cube_points()), block)),
                 data_array("Int64", "connectivity", 1, "binary", b64_zlib(le_int64(a.conn), block)),
                 data_array("Int64", "offsets", 1, "binary", b64_zlib(le_int64(a.offsets), block)));
}

TEST(MeshReaders, VtpZlibCompressedSeveralBlocks) {
  ae::test::TempDir dir;
  write_file(dir / "cube.vtp", vtp_zlib_cube(40));  // 96-byte points: blocks of 40, 40, 16
  expect_unit_cube(read_ok(dir / "cube.vtp"));
}

TEST(MeshReaders, VtpAppendedRaw) {
  ae::test::TempDir dir;
  const CubeArrays a = cube_polys();
  std::string appended;
  std::vector<std::size_t> offsets;
  for (const std::string& d : {le_floats(cube_points()), le_int64(a.conn), le_int64(a.offsets)}) {
    offsets.push_back(appended.size());
    test::put_le32(appended, static_cast<std::uint32_t>(d.size()));
    appended += d;
  }
  auto arr = [&](const char* type, const char* name, int comps, std::size_t off) {
    return fmt::format("        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"appended\" offset=\"{}\"/>",
                       type, name, comps, off);
  };
  // The raw section contains '<' bytes by chance or not; the reader must not scan it as XML.
  write_file(dir / "cube.vtp", vtp_doc("byte_order=\"LittleEndian\"", arr("Float32", "Points", 3, offsets[0]),
                                       arr("Int64", "connectivity", 1, offsets[1]), arr("Int64", "offsets", 1, offsets[2]),
                                       "  <AppendedData encoding=\"raw\">\n   _" + appended + "\n  </AppendedData>\n"));
  expect_unit_cube(read_ok(dir / "cube.vtp"));
}

TEST(MeshReaders, VtpAppendedBase64Zlib) {
  ae::test::TempDir dir;
  const CubeArrays a = cube_polys();
  std::string appended;
  std::vector<std::size_t> offsets;
  for (const std::string& d : {le_floats(cube_points()), le_int64(a.conn), le_int64(a.offsets)}) {
    offsets.push_back(appended.size());
    appended += b64_zlib(d, 32768);
  }
  auto arr = [&](const char* type, const char* name, int comps, std::size_t off) {
    return fmt::format("        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"appended\" offset=\"{}\"/>",
                       type, name, comps, off);
  };
  write_file(dir / "cube.vtp",
             vtp_doc("byte_order=\"LittleEndian\" header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\"",
                     arr("Float32", "Points", 3, offsets[0]), arr("Int64", "connectivity", 1, offsets[1]),
                     arr("Int64", "offsets", 1, offsets[2]),
                     "  <AppendedData encoding=\"base64\">\n   _" + appended + "\n  </AppendedData>\n"));
  expect_unit_cube(read_ok(dir / "cube.vtp"));
}

TEST(MeshReaders, VtpStripsAndBufferEntryPoint) {
  std::string conn, offs;
  std::size_t end = 0;
  for (const auto& s : cube_strips()) {
    for (int i : s) conn += std::to_string(i) + " ";
    end += s.size();
    offs += std::to_string(end) + " ";
  }
  std::string pts;
  for (const auto& p : cube_points()) pts += fmt::format("{} {} {} ", p[0], p[1], p[2]);
  const std::string doc =
      "<VTKFile type='PolyData' version='0.1' byte_order='LittleEndian'><PolyData>"
      "<Piece NumberOfPoints='8' NumberOfStrips='2' NumberOfPolys='0'>"
      "<Points><DataArray type='Float64' NumberOfComponents='3' format='ascii'>" + pts + "</DataArray></Points>"
      "<Strips><DataArray type='Int32' Name='connectivity' format='ascii'>" + conn + "</DataArray>"
      "<DataArray type='Int32' Name='offsets' format='ascii'>" + offs + "</DataArray></Strips>"
      "<Polys><DataArray type='Int32' Name='connectivity' format='ascii'></DataArray>"
      "<DataArray type='Int32' Name='offsets' format='ascii'></DataArray></Polys>"
      "</Piece></PolyData></VTKFile>";
  auto m = read_vtp_buffer(doc, "archive.inv3/surface_0.vtp");
  ASSERT_TRUE(m.ok()) << m.error().message();
  EXPECT_EQ(m->source, "archive.inv3/surface_0.vtp");
  expect_unit_cube(*m);
}

TEST(MeshReaders, VtpTwoPiecesAreConcatenated) {
  std::string pts, conn, offs;
  for (const auto& p : cube_points()) pts += fmt::format("{} {} {} ", p[0], p[1], p[2]);
  const CubeArrays a = cube_polys();
  for (auto v : a.conn) conn += std::to_string(v) + " ";
  for (auto v : a.offsets) offs += std::to_string(v) + " ";
  const std::string piece = "<Piece NumberOfPoints='8' NumberOfPolys='6'><Points><DataArray type='Float32' "
                            "NumberOfComponents='3' format='ascii'>" + pts + "</DataArray></Points><Polys>"
                            "<DataArray type='Int64' Name='connectivity' format='ascii'>" + conn + "</DataArray>"
                            "<DataArray type='Int64' Name='offsets' format='ascii'>" + offs + "</DataArray></Polys></Piece>";
  auto m = read_vtp_buffer("<VTKFile type='PolyData'><PolyData>" + piece + piece + "</PolyData></VTKFile>", "two");
  ASSERT_TRUE(m.ok()) << m.error().message();
  EXPECT_EQ(m->positions.size(), 16u);
  EXPECT_EQ(m->triangles.size(), 24u);
  EXPECT_EQ(check(*m).components, 2u);
}

}  // namespace
}  // namespace ae::mesh
