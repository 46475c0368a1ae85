// SPDX-License-Identifier: GPL-2.0-or-later
// The listen address and the bearer token file, with every wrong value a technician might write.
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>

#include <gtest/gtest.h>

#include "daemon/api/access.h"
#include "tests/support/shared_data.h"

namespace ae::daemon {
namespace {

std::filesystem::path write_file(const std::filesystem::path& p, const std::string& text, mode_t mode) {
  std::ofstream(p) << text;
  ::chmod(p.c_str(), mode);
  return p;
}

TEST(ListenAddress, ParsesHostAndPort) {
  auto a = parse_listen("127.0.0.1:8470");
  ASSERT_TRUE(a.ok()) << a.error().message();
  EXPECT_EQ(a->host, "127.0.0.1");
  EXPECT_EQ(a->port, 8470);
  auto v6 = parse_listen("[::1]:0");
  ASSERT_TRUE(v6.ok()) << v6.error().message();
  EXPECT_EQ(v6->host, "::1");
  EXPECT_EQ(v6->port, 0);
  EXPECT_TRUE(parse_listen("0.0.0.0:65535").ok());
}

TEST(ListenAddress, RefusesMalformed) {
  for (const char* bad : {"", "127.0.0.1", "127.0.0.1:", ":8470", "127.0.0.1:65536", "127.0.0.1:-1", "127.0.0.1:84x0",
                          "127.0.0.1:99999999999999999999", "::1:8470", "[::1]8470", "[::1", "host name:80", "a/b:80",
                          "127.0.0.1: 8470"}) {
    auto a = parse_listen(bad);
    EXPECT_FALSE(a.ok()) << bad;
    if (!a.ok()) {
      EXPECT_EQ(a.error().kind(), ErrorKind::invalid_input) << bad;
      EXPECT_NE(a.error().message().find("listen address"), std::string::npos) << a.error().message();
    }
  }
}

TEST(ListenAddress, KnowsLoopback) {
  EXPECT_TRUE(is_loopback("127.0.0.1"));
  EXPECT_TRUE(is_loopback("127.1.2.3"));
  EXPECT_TRUE(is_loopback("::1"));
  EXPECT_TRUE(is_loopback("localhost"));
  EXPECT_FALSE(is_loopback("0.0.0.0"));
  EXPECT_FALSE(is_loopback("::"));
  EXPECT_FALSE(is_loopback("192.168.1.10"));
  EXPECT_FALSE(is_loopback("127.evil.example"));
  EXPECT_FALSE(is_loopback(""));
}

TEST(TokenFile, ReadsOneTrimmedLine) {
  ae::test::TempDir dir;
  auto t = read_token_file(write_file(dir.path() / "token", "  s3cret-token\n", 0600));
  ASSERT_TRUE(t.ok()) << t.error().message();
  EXPECT_EQ(*t, "s3cret-token");
  EXPECT_TRUE(read_token_file(write_file(dir.path() / "group", "abc", 0640)).ok());
}

TEST(TokenFile, RefusesMissingEmptyWorldReadableAndNotFiles) {
  ae::test::TempDir dir;
  const auto expect_refused = [](const std::filesystem::path& p, const std::string& needle) {
    auto t = read_token_file(p);
    ASSERT_FALSE(t.ok()) << p;
    EXPECT_NE(t.error().message().find(needle), std::string::npos) << t.error().message();
    EXPECT_NE(t.error().message().find(p.string()), std::string::npos) << t.error().message();
  };
  expect_refused(dir.path() / "missing", "missing");
  EXPECT_EQ(read_token_file(dir.path() / "missing").error().kind(), ErrorKind::not_found);
  expect_refused(write_file(dir.path() / "empty", "", 0600), "empty");
  expect_refused(write_file(dir.path() / "blank", " \n\t\n", 0600), "empty");
  expect_refused(write_file(dir.path() / "world", "abc", 0644), "readable by everyone (mode 644)");
  expect_refused(write_file(dir.path() / "two", "abc def", 0600), "one word");
  expect_refused(write_file(dir.path() / "big", std::string(kMaxTokenFileBytes + 1, 'a'), 0600), "limit");
  expect_refused(dir.path(), "folder");
  const auto fifo = dir.path() / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_refused(fifo, "FIFO");  // named, never opened (would block)
}

TEST(TokenFile, RequiredOffLoopbackOnly) {
  ae::test::TempDir dir;
  auto loop = required_token({"127.0.0.1", 8470}, std::nullopt);
  ASSERT_TRUE(loop.ok());
  EXPECT_FALSE(loop->has_value());

  auto open = required_token({"0.0.0.0", 8470}, std::nullopt);
  ASSERT_FALSE(open.ok());
  EXPECT_NE(open.error().message().find("token_file"), std::string::npos) << open.error().message();

  const auto file = write_file(dir.path() / "token", "abc", 0600);
  auto with = required_token({"0.0.0.0", 8470}, file);
  ASSERT_TRUE(with.ok()) << with.error().message();
  EXPECT_EQ(**with, "abc");
  auto loop_with = required_token({"127.0.0.1", 8470}, file);  // configured: required everywhere
  ASSERT_TRUE(loop_with.ok());
  EXPECT_EQ(**loop_with, "abc");
  EXPECT_FALSE(required_token({"0.0.0.0", 8470}, dir.path() / "missing").ok());
}

}  // namespace
}  // namespace ae::daemon
