// SPDX-License-Identifier: GPL-2.0-or-later
// Bad input is rejected with an error that names the file (and the line or element).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <sys/stat.h>

#include <chrono>
#include <future>
#include <random>
#include <string>

#include "pipeline/mesh/load_meshes.h"
#include "pipeline/mesh/read_mesh.h"
#include "pipeline/mesh/read_vtk_legacy.h"
#include "pipeline/mesh/read_vtp.h"
#include "tests/pipeline/mesh/mesh_fixtures.h"
#include "tests/support/shared_data.h"

namespace ae::mesh {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using test::write_file;

std::string read_error(const std::filesystem::path& p) {
  auto r = read_mesh(p);
  EXPECT_FALSE(r.ok()) << p << " was accepted";
  return r.ok() ? std::string() : r.error().message();
}

std::string prefix(const std::filesystem::path& p) { return fmt::format("failed to read \"{}\": ", p.string()); }

TEST(MeshErrors, TruncatedAsciiVtkNamesLineAndCount) {
  ae::test::TempDir dir;
  std::string s = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 100 float\n";
  for (int i = 0; i < 37; ++i) s += "1 2 3\n";
  write_file(dir / "x.vtk", s);
  EXPECT_EQ(read_error(dir / "x.vtk"), prefix(dir / "x.vtk") + "line 5: POINTS count 100 but file ends after 37 points");
}

TEST(MeshErrors, TruncatedBinaryVtk) {
  ae::test::TempDir dir;
  std::string s = "# vtk DataFile Version 4.0\nt\nBINARY\nDATASET POLYDATA\nPOINTS 10 float\n";
  for (int i = 0; i < 3 * 4; ++i) test::put_be32(s, test::float_bits(1.0f));
  write_file(dir / "x.vtk", s);
  EXPECT_THAT(read_error(dir / "x.vtk"),
              StartsWith(prefix(dir / "x.vtk") + "line 5: POINTS count 10 but file ends after 4 points (offset "));
}

TEST(MeshErrors, TruncatedVtkCells) {
  ae::test::TempDir dir;
  write_file(dir / "x.vtk", "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
                            "POLYGONS 2 8\n3 0 1 2\n3 0");
  EXPECT_EQ(read_error(dir / "x.vtk"), prefix(dir / "x.vtk") + "line 7: POLYGONS size 8 but file ends after 6 values");
}

TEST(MeshErrors, VtkIndexOutOfRange) {
  ae::test::TempDir dir;
  write_file(dir / "x.vtk", "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
                            "POLYGONS 1 4\n3 0 1 7\n");
  EXPECT_EQ(read_error(dir / "x.vtk"),
            prefix(dir / "x.vtk") + "line 7: POLYGONS: cell 0 references point 7 but there are 3 points");
}

TEST(MeshErrors, VtkOtherDatasetAndUnknownKeyword) {
  ae::test::TempDir dir;
  write_file(dir / "grid.vtk", "# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\n");
  EXPECT_EQ(read_error(dir / "grid.vtk"),
            prefix(dir / "grid.vtk") + "line 4: dataset \"STRUCTURED_POINTS\" is not supported (only POLYDATA)");
  write_file(dir / "kw.vtk", "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 1 float\n0 0 0\nBOGUS 3\n");
  EXPECT_EQ(read_error(dir / "kw.vtk"), prefix(dir / "kw.vtk") + "line 7: unknown keyword \"BOGUS\"");
  write_file(dir / "notvtk.vtk", "hello\n");
  EXPECT_THAT(read_error(dir / "notvtk.vtk"), HasSubstr("line 1: not a legacy VTK file"));
}

TEST(MeshErrors, NanCoordinateNamesVertex) {
  ae::test::TempDir dir;
  std::string s = "# vtk DataFile Version 4.0\nt\nBINARY\nDATASET POLYDATA\nPOINTS 3 float\n";
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, nan, 0.f}) test::put_be32(s, test::float_bits(c));
  s += "\nPOLYGONS 1 4\n";
  for (std::uint32_t v : {3u, 0u, 1u, 2u}) test::put_be32(s, v);
  write_file(dir / "nan.vtk", s);
  EXPECT_EQ(read_error(dir / "nan.vtk"), prefix(dir / "nan.vtk") + "vertex 2 has a non-finite coordinate (0, nan, 0)");
}

TEST(MeshErrors, NanCoordinateInOff) {
  ae::test::TempDir dir;
  write_file(dir / "nan.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 inf\n3 0 1 2\n");
  EXPECT_EQ(read_error(dir / "nan.off"), prefix(dir / "nan.off") + "line 5: vertex 2 has a non-finite coordinate \"inf\"");
  write_file(dir / "nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(read_error(dir / "nan.obj"), prefix(dir / "nan.obj") + "line 2: vertex 1 has a non-finite coordinate \"nan\"");
}

TEST(MeshErrors, BinaryGarbageNamedObj) {
  ae::test::TempDir dir;
  std::mt19937 rng{42};
  std::string s;
  for (int i = 0; i < 4096; ++i) s.push_back(static_cast<char>(rng() & 0xFF));
  write_file(dir / "garbage.obj", s);
  EXPECT_EQ(read_error(dir / "garbage.obj"), prefix(dir / "garbage.obj") + "no triangles");
}

TEST(MeshErrors, ObjWithoutFacesHasNoTriangles) {
  ae::test::TempDir dir;
  write_file(dir / "points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  EXPECT_EQ(read_error(dir / "points.obj"), prefix(dir / "points.obj") + "no triangles");
}

TEST(MeshErrors, ObjIndexOutOfRange) {
  ae::test::TempDir dir;
  write_file(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  EXPECT_EQ(read_error(dir / "bad.obj"), prefix(dir / "bad.obj") + "line 4: face references vertex 9 but the file has 3 vertices");
  write_file(dir / "bad.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  EXPECT_EQ(read_error(dir / "bad.off"), prefix(dir / "bad.off") + "line 6: face 0 references vertex 3 but there are 3 vertices");
}

TEST(MeshErrors, AMalformedFileIsAnInputError) {
  ae::test::TempDir dir;
  for (const char* name : {"bad.vtk", "bad.vtp", "bad.ply", "bad.off", "bad.obj"}) {
    write_file(dir / name, "garbage\n");
    auto r = read_mesh(dir / name);
    ASSERT_FALSE(r.ok()) << name;
    EXPECT_EQ(r.error().kind(), ErrorKind::invalid_input) << name << ": " << r.error().message();
  }
  auto missing = read_mesh(dir / "absent.ply");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind(), ErrorKind::not_found);
}

TEST(MeshErrors, MissingFileAndUnknownExtension) {
  ae::test::TempDir dir;
  EXPECT_EQ(read_error(dir / "absent.vtk"), prefix(dir / "absent.vtk") + "no such file");
  write_file(dir / "mesh.xyz", "1 2 3\n");
  EXPECT_EQ(read_error(dir / "mesh.xyz"),
            prefix(dir / "mesh.xyz") + "unknown extension \".xyz\" (expected .obj .stl .ply .off .vtk .vtp)");
  EXPECT_EQ(read_error(dir.path()), prefix(dir.path()) + "is a folder, not a regular file");
}

TEST(MeshErrors, AFifoAFolderAndASymlinkLoopSayWhatTheyAre) {
  ae::test::TempDir dir;
  // A FIFO with no writer: opening it for reading would block for ever.
  ASSERT_EQ(::mkfifo((dir / "pipe.ply").c_str(), 0600), 0);
  auto done = std::async(std::launch::async, [&] { return read_error(dir / "pipe.ply"); });
  ASSERT_EQ(done.wait_for(std::chrono::seconds(10)), std::future_status::ready) << "read_mesh blocked on a FIFO";
  EXPECT_EQ(done.get(), prefix(dir / "pipe.ply") + "is a FIFO, not a regular file");
  std::filesystem::create_directory(dir / "folder.stl");
  EXPECT_EQ(read_error(dir / "folder.stl"), prefix(dir / "folder.stl") + "is a folder, not a regular file");
  std::filesystem::create_symlink(dir / "b.vtk", dir / "a.vtk");
  std::filesystem::create_symlink(dir / "a.vtk", dir / "b.vtk");
  EXPECT_EQ(read_error(dir / "a.vtk"), prefix(dir / "a.vtk") + "is a symlink loop");
  std::filesystem::create_symlink(dir / "a.vtk", dir / "loop");  // no extension: still named
  EXPECT_EQ(read_error(dir / "loop"), prefix(dir / "loop") + "is a symlink loop");
}

TEST(MeshErrors, PlyHeaderClaimingBillionsOfVerticesIsRefusedBeforeAllocating) {
  ae::test::TempDir dir;
  const std::string body = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  write_file(dir / "huge.ply", "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
                               "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n" + body);
  EXPECT_EQ(read_error(dir / "huge.ply"),
            prefix(dir / "huge.ply") + "header claims 4000000000 vertices, which need at least 20000000000 bytes, but " +
                std::to_string(body.size()) + " bytes follow the header");
  std::string bin = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 4000000000\nproperty list uchar int vertex_indices\nend_header\n";
  bin += std::string(36, '\0');
  write_file(dir / "faces.ply", bin);
  EXPECT_EQ(read_error(dir / "faces.ply"),
            prefix(dir / "faces.ply") + "header claims 4000000000 face elements, which need at least 4000000000 bytes, "
                                        "but 36 bytes follow the header");
  write_file(dir / "neg.ply", "ply\nformat ascii 1.0\nelement vertex -3\nproperty float x\nend_header\n");
  EXPECT_EQ(read_error(dir / "neg.ply"), prefix(dir / "neg.ply") + "line 3: bad vertex count \"-3\"");
  write_file(dir / "noend.ply", "ply\nformat ascii 1.0\nelement vertex 3\n");
  EXPECT_EQ(read_error(dir / "noend.ply"), prefix(dir / "noend.ply") + "PLY header has no end_header");
}

TEST(MeshErrors, StlAndOffCountsAreCheckedAgainstTheFile) {
  ae::test::TempDir dir;
  std::string stl(80, ' ');
  for (std::uint32_t b : {0x00u, 0x28u, 0x6Bu, 0xEEu}) stl.push_back(static_cast<char>(b));  // 4 000 000 000
  stl += std::string(50, '\0');
  write_file(dir / "huge.stl", stl);
  EXPECT_EQ(read_error(dir / "huge.stl"), prefix(dir / "huge.stl") +
                                              "header claims 4000000000 triangles, which need at least 200000000000 "
                                              "bytes, but 50 bytes follow the header");
  write_file(dir / "huge.off", "OFF\n4000000000 1 0\n0 0 0\n");
  EXPECT_EQ(read_error(dir / "huge.off"), prefix(dir / "huge.off") +
                                              "header claims 4000000000 vertices and 1 faces, which need at least "
                                              "24000000002 bytes, but 6 bytes follow the header");
}

TEST(MeshErrors, VtpBadBase64) {
  const std::string doc = "<VTKFile type='PolyData'><PolyData><Piece NumberOfPoints='1' NumberOfPolys='0'><Points>\n"
                          "<DataArray type='Float32' NumberOfComponents='3' format='binary'>AAAA*AAA</DataArray>"
                          "</Points></Piece></PolyData></VTKFile>";
  auto r = read_vtp_buffer(doc, "b.vtp");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "failed to read \"b.vtp\": line 2: Points: bad base64 character '*'");
}

TEST(MeshErrors, VtpShortZlibBlock) {
  // Header claims one block of 96 bytes compressed to 200 bytes, but only a few bytes follow.
  std::string h;
  test::put_le32(h, 1);
  test::put_le32(h, 96);
  test::put_le32(h, 96);
  test::put_le32(h, 200);
  const std::string doc =
      "<VTKFile type='PolyData' compressor='vtkZLibDataCompressor'><PolyData><Piece NumberOfPoints='8'>"
      "<Points><DataArray type='Float32' NumberOfComponents='3' format='binary'>" + test::base64(h) +
      test::base64(test::zlib_compress(std::string(96, '\0')).substr(0, 5)) +
      "</DataArray></Points></Piece></PolyData></VTKFile>";
  auto r = read_vtp_buffer(doc, "z.vtp");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(),
            "failed to read \"z.vtp\": line 1: Points: zlib block 0 of 1: needs 200 bytes but at most 9 are left");
}

TEST(MeshErrors, VtpArrayHeadersAreCheckedBeforeAllocating) {
  // An uncompressed array claiming 32 GiB (old limit 64 GiB: std::bad_alloc).
  std::string h;
  test::put_le32(h, 0);
  test::put_le32(h, 8);  // UInt64 header: 0x800000000 = 32 GiB
  const std::string doc =
      "<VTKFile type='PolyData' header_type='UInt64'><PolyData><Piece NumberOfPoints='8'>"
      "<Points><DataArray type='Float32' NumberOfComponents='3' format='binary'>" + test::base64(h + std::string(12, '\0')) +
      "</DataArray></Points></Piece></PolyData></VTKFile>";
  auto r = read_vtp_buffer(doc, "big.vtp");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(),
            "failed to read \"big.vtp\": line 1: Points: array data: header claims 34359738368 bytes but at most 16 are left");
  // A zlib block claiming to inflate 4 GiB from 8 bytes.
  std::string z;
  test::put_le32(z, 1);
  test::put_le32(z, 0xFFFFFFFFu);
  test::put_le32(z, 0xFFFFFFFFu);
  test::put_le32(z, 8);
  const std::string zdoc =
      "<VTKFile type='PolyData' compressor='vtkZLibDataCompressor'><PolyData><Piece NumberOfPoints='8'>"
      "<Points><DataArray type='Float32' NumberOfComponents='3' format='binary'>" + test::base64(z) +
      test::base64("12345678") + "</DataArray></Points></Piece></PolyData></VTKFile>";
  r = read_vtp_buffer(zdoc, "bomb.vtp");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(),
            "failed to read \"bomb.vtp\": line 1: Points: zlib block 0 of 1: 8 compressed bytes cannot inflate to 4294967295 bytes");
}

TEST(MeshErrors, VtpMalformedXmlAndRawAppendedData) {
  auto r = read_vtp_buffer("<VTKFile type='PolyData'>\n<PolyData x='1></PolyData></VTKFile>", "m.vtp");
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error().message(), StartsWith("failed to read \"m.vtp\": line 2: malformed XML: "));
  r = read_vtp_buffer("", "e.vtp");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "failed to read \"e.vtp\": no <VTKFile> element");
  // Raw appended payload holding '<' and '&' bytes: never seen by the XML parser.
  const std::uint32_t odd = 0x3F3C263Cu;  // bytes 3C 26 3C 3F in the file: '<', '&', '<', '?'
  std::string payload;
  test::put_le32(payload, 36);
  for (std::uint32_t c : {test::float_bits(0.f), test::float_bits(0.f), test::float_bits(0.f), test::float_bits(1.f),
                          test::float_bits(0.f), test::float_bits(0.f), test::float_bits(0.f), odd, test::float_bits(0.f)})
    test::put_le32(payload, c);
  test::put_le32(payload, 12);
  for (std::uint32_t v : {0u, 1u, 2u}) test::put_le32(payload, v);
  test::put_le32(payload, 4);
  test::put_le32(payload, 3);
  const std::string raw =
      "<VTKFile type='PolyData' byte_order='LittleEndian'><PolyData><Piece NumberOfPoints='3' NumberOfPolys='1'>"
      "<Points><DataArray type='Float32' NumberOfComponents='3' format='appended' offset='0'/></Points>"
      "<Polys><DataArray type='Int32' Name='connectivity' format='appended' offset='40'/>"
      "<DataArray type='Int32' Name='offsets' format='appended' offset='56'/></Polys></Piece></PolyData>"
      "<AppendedData encoding='raw'>\n_" + payload + "\n</AppendedData></VTKFile>\n";
  auto m = read_vtp_buffer(raw, "raw.vtp");
  ASSERT_TRUE(m.ok()) << m.error().message();
  ASSERT_EQ(m->triangles.size(), 1u);
  EXPECT_EQ(test::float_bits(m->positions[2][1]), odd);
}

TEST(MeshErrors, HugeOrNanCellValuesAreRangeErrors) {
  // Found by fuzz_mesh_vtk_legacy: a 1.4e71 point index was converted to int64 (undefined behaviour).
  auto r = read_vtk_legacy_buffer("# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n"
                                  "0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 1444444444444444444444444444444444444444444444444444444444444444444444444\n",
                                  "huge.vtk");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(),
            "failed to read \"huge.vtk\": line 7: POLYGONS: cell 0 references point 4611686018427387904 but there are 3 points");
  // NaN passed both "< 0" and ">= n" checks of the VTP reader.
  auto v = read_vtp_buffer(
      "<VTKFile type='PolyData'><PolyData><Piece NumberOfPoints='3' NumberOfPolys='1'><Points>"
      "<DataArray type='Float32' NumberOfComponents='3' format='ascii'>0 0 0 1 0 0 0 1 0</DataArray></Points><Polys>"
      "<DataArray type='Float64' Name='connectivity' format='ascii'>0 1 nan</DataArray>"
      "<DataArray type='Float64' Name='offsets' format='ascii'>3</DataArray></Polys></Piece></PolyData></VTKFile>",
      "nan.vtp");
  ASSERT_FALSE(v.ok());
  EXPECT_EQ(v.error().message(), "failed to read \"nan.vtp\": line 1: Polys cell 0 references point nan but the piece has 3 points");
  // NumberOfPoints * 3 wrapped around and let the reader index past the Points array.
  v = read_vtp_buffer(
      "<VTKFile type='PolyData'><PolyData><Piece NumberOfPoints='6148914691236517206'><Points>"
      "<DataArray type='Float32' NumberOfComponents='3' format='ascii'>0 0 0 1 0 0 0 1 0</DataArray></Points>"
      "</Piece></PolyData></VTKFile>",
      "wrap.vtp");
  ASSERT_FALSE(v.ok());
  EXPECT_EQ(v.error().message(),
            "failed to read \"wrap.vtp\": line 1: Points hold 9 values but the piece has 6148914691236517206 points");
}

TEST(MeshErrors, VtpCorruptZlibBlock) {
  std::string h;
  test::put_le32(h, 1);
  test::put_le32(h, 96);
  test::put_le32(h, 96);
  test::put_le32(h, 8);
  const std::string doc =
      "<VTKFile type='PolyData' compressor='vtkZLibDataCompressor'><PolyData><Piece NumberOfPoints='8'>"
      "<Points><DataArray type='Float32' NumberOfComponents='3' format='binary'>" + test::base64(h) +
      test::base64("notzlib!") + "</DataArray></Points></Piece></PolyData></VTKFile>";
  auto r = read_vtp_buffer(doc, "z.vtp");
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error().message(), StartsWith("failed to read \"z.vtp\": line 1: Points: zlib block 0 of 1: zlib data error"));
}

TEST(MeshErrors, VtpMissingAttributes) {
  auto r = read_vtp_buffer("<VTKFile byte_order='LittleEndian'></VTKFile>", "a.vtp");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "failed to read \"a.vtp\": line 1: <VTKFile> has no type attribute");
  r = read_vtp_buffer("<VTKFile type='PolyData'>\n<PolyData>\n<Piece NumberOfPolys='1'>", "b.vtp");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "failed to read \"b.vtp\": line 3: <Piece> has no NumberOfPoints attribute");
  r = read_vtp_buffer("<VTKFile type='PolyData'><PolyData><Piece NumberOfPoints='1'><Points>"
                      "<DataArray NumberOfComponents='3' format='ascii'>0 0 0</DataArray>", "c.vtp");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "failed to read \"c.vtp\": line 1: <DataArray> has no type attribute");
  r = read_vtp_buffer("<VTKFile type='UnstructuredGrid'>", "d.vtp");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "failed to read \"d.vtp\": line 1: VTKFile type \"UnstructuredGrid\" is not PolyData");
  r = read_vtp_buffer("<VTKFile type='PolyData' compressor='vtkLZ4DataCompressor'>", "e.vtp");
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error().message(), HasSubstr("unsupported compressor \"vtkLZ4DataCompressor\""));
  r = read_vtp_buffer("<VTKFile type='PolyData'><PolyData><Piece NumberOfPoints='1' NumberOfPolys='1'>"
                      "<Points><DataArray type='Float32' NumberOfComponents='3' format='ascii'>0 0 0</DataArray></Points>"
                      "</Piece></PolyData></VTKFile>", "f.vtp");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "failed to read \"f.vtp\": line 1: piece has 1 Polys but no connectivity/offsets arrays");
}

TEST(MeshErrors, VtpIndexOutOfRange) {
  auto r = read_vtp_buffer(
      "<VTKFile type='PolyData'><PolyData><Piece NumberOfPoints='3' NumberOfPolys='1'>"
      "<Points><DataArray type='Float32' NumberOfComponents='3' format='ascii'>0 0 0 1 0 0 0 1 0</DataArray></Points>"
      "<Polys><DataArray type='Int32' Name='connectivity' format='ascii'>0 1 3</DataArray>"
      "<DataArray type='Int32' Name='offsets' format='ascii'>3</DataArray></Polys></Piece></PolyData></VTKFile>",
      "i.vtp");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(),
            "failed to read \"i.vtp\": line 1: Polys cell 0 references point 3 but the piece has 3 points");
}

TEST(MeshErrors, LoadMeshesReportsTheFirstFailingFileInInputOrder) {
  ae::test::TempDir dir;
  const std::string good = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n"
                           "0 0 0 1 0 0 0 1 0 0 0 1\nPOLYGONS 4 16\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  std::vector<std::filesystem::path> files;
  for (int i = 0; i < 12; ++i) {
    const auto p = dir / fmt::format("m{:02}.vtk", i);
    write_file(p, i == 7 || i == 9 ? std::string("# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 9 float\n")
                                   : good);
    files.push_back(p);
  }
  LoadOptions opt;
  opt.threads = 3;
  auto r = load_meshes(files, opt);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), prefix(files[7]) + "line 5: POINTS count 9 but file ends after 0 points");
}

}  // namespace
}  // namespace ae::mesh
