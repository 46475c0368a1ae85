// SPDX-License-Identifier: GPL-2.0-or-later
// read_file: what a path is, said before opening it; sizes checked before allocating.
#include "common/files/read_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <future>

#include "tests/support/shared_data.h"

namespace ae::files {
namespace {

using ::testing::HasSubstr;

std::string quoted(const std::filesystem::path& p) { return "\"" + p.string() + "\""; }

void write(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out << bytes;
}

TEST(ReadFile, ReadsARegularFileAndASymlinkToIt) {
  ae::test::TempDir dir;
  std::string bytes(200000, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 7);
  write(dir / "a.bin", bytes);
  std::filesystem::create_symlink(dir / "a.bin", dir / "link");
  auto r = read_file(dir / "a.bin");
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(*r, bytes);
  auto l = read_file(dir / "link");
  ASSERT_TRUE(l.ok()) << l.error().message();
  EXPECT_EQ(*l, bytes);
  write(dir / "empty", "");
  auto e = read_file(dir / "empty");
  ASSERT_TRUE(e.ok());
  EXPECT_EQ(*e, "");
  EXPECT_EQ(describe_path(dir / "a.bin"), "a regular file");
}

TEST(ReadFile, AMissingFileIsNotFound) {
  ae::test::TempDir dir;
  auto r = read_file(dir / "nothing.vtk");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "failed to read " + quoted(dir / "nothing.vtk") + ": no such file");
  EXPECT_EQ(r.error().kind(), ErrorKind::not_found);
  EXPECT_EQ(describe_path(dir / "nothing.vtk"), "missing");
}

TEST(ReadFile, AFolderIsNamedAsOne) {
  ae::test::TempDir dir;
  auto r = read_file(dir.path());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "failed to read " + quoted(dir.path()) + ": is a folder, not a regular file");
  EXPECT_EQ(r.error().kind(), ErrorKind::invalid_input);
}

TEST(ReadFile, AFifoIsNamedAndDoesNotBlock) {
  ae::test::TempDir dir;
  const auto fifo = dir / "pipe.ply";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // No writer ever opens the FIFO: a reader that opened it would wait forever.
  auto done = std::async(std::launch::async, [&] { return read_file(fifo); });
  ASSERT_EQ(done.wait_for(std::chrono::seconds(5)), std::future_status::ready) << "read_file blocked on a FIFO";
  auto r = done.get();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "failed to read " + quoted(fifo) + ": is a FIFO, not a regular file");
  EXPECT_EQ(r.error().kind(), ErrorKind::invalid_input);
  EXPECT_EQ(describe_path(fifo), "a FIFO");
}

TEST(ReadFile, ASymlinkLoopIsNamedAsOne) {
  ae::test::TempDir dir;
  std::filesystem::create_symlink(dir / "b", dir / "a");
  std::filesystem::create_symlink(dir / "a", dir / "b");
  auto r = read_file(dir / "a");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "failed to read " + quoted(dir / "a") + ": is a symlink loop");
  EXPECT_EQ(r.error().kind(), ErrorKind::invalid_input);
  EXPECT_EQ(describe_path(dir / "a"), "a symlink loop");
}

TEST(ReadFile, ADeviceAndASocketAreNamed) {
  auto r = read_file("/dev/zero");  // would never end if read
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "failed to read \"/dev/zero\": is a character device, not a regular file");

  ae::test::TempDir dir;
  const auto sock = dir / "s";
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (sock.string().size() >= sizeof addr.sun_path) GTEST_SKIP() << "temp path too long for a socket";
  std::strncpy(addr.sun_path, sock.c_str(), sizeof addr.sun_path - 1);
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  auto s = read_file(sock);
  ::close(fd);
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(s.error().message(), HasSubstr(": is a socket, not a regular file"));
}

TEST(ReadFile, AFileAboveTheLimitIsRefusedBeforeReading) {
  ae::test::TempDir dir;
  write(dir / "big", std::string(1000, 'x'));
  auto r = read_file(dir / "big", 999);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "failed to read " + quoted(dir / "big") + ": is 1000 bytes, more than the limit of 999 bytes");
  EXPECT_EQ(r.error().kind(), ErrorKind::invalid_input);
  auto at = read_file(dir / "big", 1000);
  ASSERT_TRUE(at.ok());
  EXPECT_EQ(at->size(), 1000u);
  // A sparse file claiming far more than memory: refused at once by the default limit.
  {
    std::ofstream out(dir / "sparse", std::ios::binary);
    out.seekp(static_cast<std::streamoff>(default_max_bytes) + 10);
    out << 'x';
  }
  auto s = read_file(dir / "sparse");
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(s.error().message(), HasSubstr("more than the limit"));
}

TEST(ReadFile, AnUnreadableFileIsAnIoError) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads every file";
  ae::test::TempDir dir;
  write(dir / "secret", "x");
  std::filesystem::permissions(dir / "secret", std::filesystem::perms::none);
  auto r = read_file(dir / "secret");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "failed to read " + quoted(dir / "secret") + ": permission denied");
  EXPECT_EQ(r.error().kind(), ErrorKind::io);
}

TEST(ReadFile, AFileWithoutASizeIsReadToItsEnd) {
  // /proc files report size 0 but have content.
  auto r = read_file("/proc/self/status");
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_THAT(*r, HasSubstr("Name:"));
}

}  // namespace
}  // namespace ae::files
