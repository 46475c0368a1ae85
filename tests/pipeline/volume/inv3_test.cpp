// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/volume/inv3.h"

#include <gmock/gmock.h>
#include <clocale>
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/volume/gunzip.h"
#include "pipeline/volume/plist.h"
#include "pipeline/volume/ustar.h"
#include "tests/support/shared_data.h"

namespace ae::volume {
namespace {

using ::testing::HasSubstr;

// ---- a tiny tar writer, written from the POSIX ustar layout (not from the reader) ----

std::string octal(std::uint64_t v, std::size_t width) {  // width-1 digits + NUL
  std::string s(width - 1, '0');
  for (std::size_t i = width - 1; i-- > 0 && v != 0; v >>= 3) s[i] = static_cast<char>('0' + (v & 7U));
  return s + '\0';
}

std::string header(const std::string& name, std::size_t size, char type) {
  std::string h(512, '\0');
  h.replace(0, std::min<std::size_t>(name.size(), 100), name.substr(0, 100));
  h.replace(100, 8, octal(0644, 8));
  h.replace(108, 8, octal(0, 8));
  h.replace(116, 8, octal(0, 8));
  h.replace(124, 12, octal(size, 12));
  h.replace(136, 12, octal(0, 12));
  h.replace(148, 8, std::string(8, ' '));
  h[156] = type;
  h.replace(257, 6, std::string("ustar\0", 6));
  h.replace(263, 2, "00");
  unsigned sum = 0;
  for (char c : h) sum += static_cast<unsigned char>(c);
  h.replace(148, 7, octal(sum, 7));
  h[155] = ' ';
  return h;
}

std::string padded(const std::string& data) { return data + std::string((512 - data.size() % 512) % 512, '\0'); }

struct Member {
  std::string name;
  std::string data;
};

std::string make_tar(const std::vector<Member>& members, bool gnu_long_names = false) {
  std::string tar;
  for (const Member& m : members) {
    if (gnu_long_names && m.name.size() >= 100) {
      tar += header("././@LongLink", m.name.size() + 1, 'L') + padded(m.name + '\0');
    }
    tar += header(m.name, m.data.size(), '0') + padded(m.data);
  }
  return tar + std::string(1024, '\0');
}

// gzip through zlib's gzopen (a different code path from the reader's inflate).
std::string write_gz(const std::filesystem::path& file, const std::string& bytes) {
  gzFile gz = gzopen(file.string().c_str(), "wb9");
  EXPECT_NE(gz, nullptr);
  EXPECT_EQ(gzwrite(gz, bytes.data(), static_cast<unsigned>(bytes.size())), static_cast<int>(bytes.size()));
  EXPECT_EQ(gzclose(gz), Z_OK);
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  std::string gz_bytes(static_cast<std::size_t>(in.tellg()), '\0');
  in.seekg(0);
  in.read(gz_bytes.data(), static_cast<std::streamsize>(gz_bytes.size()));
  return gz_bytes;
}

void write_file(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary);
  out << bytes;
}

std::string plist(const std::string& body) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<!DOCTYPE plist PUBLIC \"-//Apple Computer//DTD PLIST 1.0//EN\" \"http://www.apple.com/DTDs/PropertyList-1.0.dtd\">\n"
         "<plist version=\"1.0\">\n" + body + "\n</plist>\n";
}

// A 4 x 3 x 2 (x, y, z) project: voxel (i, j, k) = 100 k + 10 j + i - 50.
std::string main_plist(const std::string& shape = "<integer>2</integer><integer>3</integer><integer>4</integer>") {
  return plist(
      "<dict>\n"
      "\t<key>matrix</key>\n\t<dict>\n\t\t<key>dtype</key><string>int16</string>\n"
      "\t\t<key>filename</key><string>matrix.dat</string>\n"
      "\t\t<key>shape</key><array>" + shape + "</array>\n\t</dict>\n"
      "\t<key>modality</key><string>CT</string>\n"
      "\t<key>name</key><string>Tiny &amp; test</string>\n"
      "\t<key>spacing</key><array><real>0.5</real><real>0.75</real><real>1.5</real></array>\n"
      "\t<key>surfaces</key><dict><key>1</key><string>surface_1.plist</string>"
      "<key>0</key><string>surface_0.plist</string></dict>\n"
      "\t<key>masks</key><dict/>\n"
      "</dict>");
}

std::string surface_plist(int index) {
  return plist("<dict><key>colour</key><array><real>0.25</real><integer>1</integer><real>0.5</real></array>"
               "<key>name</key><string>Superf&#237;cie " + std::to_string(index + 1) + "</string>"
               "<key>polydata</key><string>surface_" + std::to_string(index) + ".vtp</string>"
               "<key>visible</key><true/></dict>");
}

std::string matrix_bytes() {
  std::string raw;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i) {
        const auto v = static_cast<std::uint16_t>(static_cast<std::int16_t>(100 * k + 10 * j + i - 50));
        raw += static_cast<char>(v & 0xFF);  // little-endian
        raw += static_cast<char>(v >> 8);
      }
  return raw;
}

std::vector<Member> project_members(const std::string& folder = "tmpabc/") {
  return {{folder + "main.plist", main_plist()},
          {folder + "matrix.dat", matrix_bytes()},
          {folder + "surface_0.plist", surface_plist(0)},
          {folder + "surface_0.vtp", "<VTKFile type=\"PolyData\">zero</VTKFile>"},
          {folder + "surface_1.plist", surface_plist(1)},
          {folder + "surface_1.vtp", "<VTKFile type=\"PolyData\">one</VTKFile>"}};
}

TEST(VolumeInv3, ReadsATinyProject) {
  test::TempDir dir;
  write_gz(dir / "tiny.inv3", make_tar(project_members()));
  auto p = read_inv3(dir / "tiny.inv3");
  ASSERT_TRUE(p.ok()) << p.error().message();
  EXPECT_EQ(p->name, "Tiny & test");
  EXPECT_EQ(p->modality, "CT");
  EXPECT_EQ(p->ct.dims, (std::array<int, 3>{4, 3, 2}));
  EXPECT_EQ(p->ct.spacing_mm, (std::array<double, 3>{0.5, 0.75, 1.5}));
  ASSERT_EQ(p->ct.voxels.size(), 24u);
  EXPECT_EQ(p->ct.voxels[p->ct.index(0, 0, 0)], -50);
  EXPECT_EQ(p->ct.voxels[p->ct.index(3, 2, 1)], 100 + 20 + 3 - 50);
  EXPECT_EQ(p->ct.voxels[p->ct.index(1, 2, 0)], 20 + 1 - 50);
  ASSERT_EQ(p->surface_names.size(), 2u);
  EXPECT_EQ(p->surface_names[0], "Superf\xC3\xAD" "cie 1");  // &#237; = U+00ED in UTF-8
  EXPECT_EQ(p->surface_vtp[0], "<VTKFile type=\"PolyData\">zero</VTKFile>");
  EXPECT_EQ(p->surface_vtp[1], "<VTKFile type=\"PolyData\">one</VTKFile>");
  EXPECT_EQ(p->surface_colours[0], (std::array<double, 3>{0.25, 1.0, 0.5}));
}

TEST(VolumeInv3, ReadsGnuLongNames) {
  const std::string folder = std::string(120, 'f') + "/";
  test::TempDir dir;
  write_gz(dir / "long.inv3", make_tar(project_members(folder), true));
  auto p = read_inv3(dir / "long.inv3");
  ASSERT_TRUE(p.ok()) << p.error().message();
  EXPECT_EQ(p->surface_vtp.size(), 2u);
}

TEST(VolumeInv3, TruncatedGzipNamesTheFile) {
  test::TempDir dir;
  const std::string gz = write_gz(dir / "full.inv3", make_tar(project_members()));
  write_file(dir / "cut.inv3", gz.substr(0, gz.size() / 2));
  auto p = read_inv3(dir / "cut.inv3");
  ASSERT_FALSE(p.ok());
  EXPECT_THAT(p.error().message(), HasSubstr("failed to read " + (dir / "cut.inv3").string()));
  EXPECT_THAT(p.error().message(), HasSubstr("truncated gzip stream"));
}

TEST(VolumeInv3, TruncatedTarNamesTheMember) {
  std::string tar = make_tar(project_members());
  tar.resize(512 + padded(main_plist()).size() + 512 + 20);  // cut inside matrix.dat
  test::TempDir dir;
  write_gz(dir / "cut.inv3", tar);
  auto p = read_inv3(dir / "cut.inv3");
  ASSERT_FALSE(p.ok());
  EXPECT_THAT(p.error().message(), HasSubstr("cut.inv3"));
  EXPECT_THAT(p.error().message(), HasSubstr("member \"tmpabc/matrix.dat\": truncated: needs 48 bytes, 20 left"));
}

TEST(VolumeInv3, NotAGzipFile) {
  auto p = read_inv3_buffer("plain text, not gzip at all", "x.inv3");
  ASSERT_FALSE(p.ok());
  EXPECT_THAT(p.error().message(), HasSubstr("failed to read x.inv3: not a gzip stream"));
  EXPECT_EQ(p.error().kind(), ErrorKind::invalid_input);
}

TEST(VolumeInv3, MissingMemberIsNamed) {
  auto members = project_members();
  members.erase(members.begin() + 3);  // surface_0.vtp
  test::TempDir dir;
  auto p = read_inv3_buffer(write_gz(dir / "m.inv3", make_tar(members)), "m.inv3");
  ASSERT_FALSE(p.ok());
  EXPECT_THAT(p.error().message(), HasSubstr("missing member \"tmpabc/surface_0.vtp\""));
  EXPECT_THAT(p.error().message(), HasSubstr("member \"tmpabc/surface_0.plist\""));
}

TEST(VolumeInv3, NoMainPlist) {
  test::TempDir dir;
  auto p = read_inv3_buffer(write_gz(dir / "n.inv3", make_tar({{"a/other.txt", "x"}})), "n.inv3");
  ASSERT_FALSE(p.ok());
  EXPECT_THAT(p.error().message(), HasSubstr("missing member main.plist"));
}

TEST(VolumeInv3, ShapeAndSizeMismatch) {
  auto members = project_members();
  members[0].data = main_plist("<integer>3</integer><integer>3</integer><integer>4</integer>");
  test::TempDir dir;
  auto p = read_inv3_buffer(write_gz(dir / "s.inv3", make_tar(members)), "s.inv3");
  ASSERT_FALSE(p.ok());
  EXPECT_THAT(p.error().message(),
              HasSubstr("member \"tmpabc/matrix.dat\": expected 72 bytes for shape [3, 3, 4] int16, found 48"));
}

TEST(VolumeInv3, BadPlistNamesMemberAndLine) {
  auto members = project_members();
  members[0].data = "<?xml version=\"1.0\"?>\n<plist>\n<dict>\n<string>oops</string>\n</dict>\n</plist>\n";
  test::TempDir dir;
  auto p = read_inv3_buffer(write_gz(dir / "b.inv3", make_tar(members)), "b.inv3");
  ASSERT_FALSE(p.ok());
  EXPECT_THAT(p.error().message(),
              HasSubstr("b.inv3: member \"tmpabc/main.plist\": line 4: expected <key> in <dict>, found <string>"));
}

TEST(VolumeTar, BadChecksumIsReported) {
  std::string tar = make_tar({{"a.txt", "hello"}});
  tar[0] = 'b';
  auto entries = read_tar(tar);
  ASSERT_FALSE(entries.ok());
  EXPECT_THAT(entries.error().message(), HasSubstr("header at byte 0: bad checksum"));
}

TEST(VolumeTar, ListsRegularFilesAndSkipsDirectories) {
  std::string tar = header("dir/", 0, '5') + make_tar({{"dir/a.txt", "hello"}, {"dir/b.bin", std::string(600, 'x')}});
  auto entries = read_tar(tar);
  ASSERT_TRUE(entries.ok()) << entries.error().message();
  ASSERT_EQ(entries->size(), 2u);
  EXPECT_EQ((*entries)[0].name, "dir/a.txt");
  EXPECT_EQ((*entries)[0].data, "hello");
  EXPECT_EQ((*entries)[1].data.size(), 600u);
  EXPECT_NE(find_entry(*entries, "dir/b.bin"), nullptr);
  EXPECT_EQ(find_entry(*entries, "dir/c"), nullptr);
}

TEST(VolumeGunzip, ConcatenatedMembersAreJoined) {
  test::TempDir dir;
  const std::string a = write_gz(dir / "a.gz", "first ");
  const std::string b = write_gz(dir / "b.gz", "second");
  auto out = gunzip(a + b);
  ASSERT_TRUE(out.ok()) << out.error().message();
  EXPECT_EQ(*out, "first second");
}

TEST(VolumeGunzip, AGzipBombStopsAtTheLimit) {
  test::TempDir dir;
  const std::string gz = write_gz(dir / "bomb.gz", std::string(std::size_t{8} << 20, '\0'));  // 8 MiB of zeros, ~8 kB
  auto out = gunzip(gz, 0, std::size_t{1} << 20);
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.error().message(), "gzip stream inflates to more than the limit of 1048576 bytes");
  EXPECT_EQ(out.error().kind(), ErrorKind::invalid_input);
  auto whole = gunzip(gz, 0, std::size_t{8} << 20);
  ASSERT_TRUE(whole.ok()) << whole.error().message();
  EXPECT_EQ(whole->size(), std::size_t{8} << 20);
}

TEST(VolumeGunzip, CorruptStream) {
  test::TempDir dir;
  std::string gz = write_gz(dir / "a.gz", std::string(5000, 'q') + "tail");
  gz[12] = static_cast<char>(gz[12] ^ 0x55);
  gz[13] = static_cast<char>(gz[13] ^ 0x55);
  auto out = gunzip(gz);
  ASSERT_FALSE(out.ok());
  EXPECT_THAT(out.error().message(), HasSubstr("gzip stream"));
}

TEST(VolumePlist, ParsesNestedValues) {
  auto v = parse_plist(plist(
      "<dict><key>a</key><array><integer>-3</integer><real>2.5e1</real><true/><false/><array/></array>"
      "<key>d</key><dict><key>s</key><string>x &lt;y&gt; &quot;z&quot;</string><key>e</key><string/></dict>"
      "<!-- a comment --><key>date</key><date>2012-09-14T15:12:08Z</date></dict>"));
  ASSERT_TRUE(v.ok()) << v.error().message();
  const PlistValue* a = v->find("a");
  ASSERT_NE(a, nullptr);
  ASSERT_EQ(a->items.size(), 5u);
  EXPECT_EQ(a->items[0].integer, -3);
  EXPECT_DOUBLE_EQ(a->items[1].real, 25.0);
  EXPECT_TRUE(a->items[2].boolean);
  EXPECT_FALSE(a->items[3].boolean);
  EXPECT_EQ(a->items[4].kind, PlistValue::Kind::array);
  const PlistValue* d = v->find("d");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->find("s")->text, "x <y> \"z\"");
  EXPECT_EQ(d->find("e")->text, "");
  EXPECT_EQ(v->find("date")->text, "2012-09-14T15:12:08Z");
  EXPECT_EQ(v->find("missing"), nullptr);
}

TEST(VolumePlist, ErrorsCarryTheLine) {
  auto v = parse_plist("<plist>\n<dict>\n<key>n</key>\n<integer>12x</integer>\n</dict>\n</plist>");
  ASSERT_FALSE(v.ok());
  EXPECT_THAT(v.error().message(), HasSubstr("line 4: bad integer \"12x\""));
  auto unterminated = parse_plist("<plist>\n<array>\n<string>a</string>\n");
  ASSERT_FALSE(unterminated.ok());
  EXPECT_THAT(unterminated.error().message(), HasSubstr("malformed XML"));
}

TEST(VolumePlist, DeepNestingIsAClearErrorNotACrash) {
  // 200 000 nested arrays overflowed the stack of the hand-written recursive parser.
  std::string deep = "<plist>";
  for (int i = 0; i < 200000; ++i) deep += "<array>";
  for (int i = 0; i < 200000; ++i) deep += "</array>";
  deep += "</plist>";
  auto v = parse_plist(deep);
  ASSERT_FALSE(v.ok());
  EXPECT_EQ(v.error().message(), "line 1: values nested deeper than 64 levels");
  EXPECT_EQ(v.error().kind(), ErrorKind::invalid_input);
  // Within the limit is fine.
  std::string ok_depth = "<plist>";
  for (int i = 0; i < max_plist_depth; ++i) ok_depth += "<array>";
  for (int i = 0; i < max_plist_depth; ++i) ok_depth += "</array>";
  ok_depth += "</plist>";
  EXPECT_TRUE(parse_plist(ok_depth).ok());
}

TEST(VolumePlist, DeepNestingInAProjectNamesTheMember) {
  auto members = project_members();
  std::string deep = "<plist><dict><key>spacing</key>";
  for (int i = 0; i < 100000; ++i) deep += "<array>";
  deep += "</plist>";
  members[0].data = deep;
  test::TempDir dir;
  auto p = read_inv3_buffer(write_gz(dir / "deep.inv3", make_tar(members)), "deep.inv3");
  ASSERT_FALSE(p.ok());
  EXPECT_THAT(p.error().message(), HasSubstr("failed to read deep.inv3: member \"tmpabc/main.plist\": line 1: malformed XML"));
}

TEST(VolumePlist, RealsRefuseWhatStrtodAccepts) {
  auto v = parse_plist("<plist><array><real>2.5</real><real> -1e-3 </real><real>+7</real></array></plist>");
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_DOUBLE_EQ(v->items[0].real, 2.5);
  EXPECT_DOUBLE_EQ(v->items[1].real, -0.001);
  EXPECT_DOUBLE_EQ(v->items[2].real, 7.0);
  // strtod takes hex floats (and its decimal point from the locale); a plist <real> is decimal.
  for (const char* bad : {"0x1p3", "2,5", "2.5abc", "", " ", "1e"}) EXPECT_FALSE(parse_plist_real(bad).ok()) << bad;
  auto hex = parse_plist("<plist><real>0x1p3</real></plist>");
  ASSERT_FALSE(hex.ok());
  EXPECT_EQ(hex.error().message(), "line 1: bad real \"0x1p3\"");
}

TEST(VolumePlist, RealsDoNotDependOnTheLocale) {
  // strtod reads "2.5" as 2 under a comma-decimal locale; std::from_chars never looks at it.
  const char* set = nullptr;
  for (const char* n : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "pt_BR.UTF-8", "ru_RU.UTF-8"})
    if ((set = std::setlocale(LC_NUMERIC, n)) != nullptr) break;
  if (set == nullptr) GTEST_SKIP() << "no comma-decimal locale installed (RealsRefuseWhatStrtodAccepts still runs)";
  auto v = parse_plist("<plist><array><real>2.5</real><real>-0.125</real></array></plist>");
  std::setlocale(LC_NUMERIC, "C");
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_DOUBLE_EQ(v->items[0].real, 2.5);
  EXPECT_DOUBLE_EQ(v->items[1].real, -0.125);
}

TEST(VolumeInv3, ReadsTheDebianCraniumExample) {
  const std::filesystem::path file = "/usr/share/doc/invesalius-examples/examples/Cranium.inv3";
  AE_SKIP_UNLESS_EXISTS(file);
  auto p = read_inv3(file);
  ASSERT_TRUE(p.ok()) << p.error().message();
  EXPECT_EQ(p->ct.dims, (std::array<int, 3>{256, 256, 108}));
  EXPECT_NEAR(p->ct.spacing_mm[0], 0.957, 0.001);
  EXPECT_DOUBLE_EQ(p->ct.spacing_mm[2], 1.5);
  EXPECT_EQ(p->modality, "CT");
  ASSERT_EQ(p->surface_vtp.size(), 2u);
  EXPECT_THAT(p->surface_vtp[0], HasSubstr("<VTKFile type=\"PolyData\""));
  const auto [lo, hi] = std::minmax_element(p->ct.voxels.begin(), p->ct.voxels.end());
  EXPECT_EQ(*lo, -1024);  // main.plist scalar_range is [-1024, 3033]; the stored voxels stay inside it
  EXPECT_LE(*hi, 3033);
  EXPECT_GT(*hi, 2000);  // dense bone and teeth
}

}  // namespace
}  // namespace ae::volume
