// SPDX-License-Identifier: GPL-2.0-or-later
// The staff page in a real headless chromium (staff_page_browser.py drives it through selenium)
// against an HttpApi over a FakeControl: a click reaches Control, the page shows the new state.
// Needs chromium, chromium-driver and python3-selenium: skipped without them, FAILS under CI=true.
#include <gtest/gtest.h>

#include "daemon/api/http_api.h"
#include "daemon/api/staff_page.h"
#include "tests/daemon/api/fake_control.h"
#include "tests/support/paths.h"
#include "tests/support/peers.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace ae::daemon {
namespace {

TEST(StaffPage, IsSelfContained) {
  const std::string_view page = staff_page();
  EXPECT_TRUE(page.starts_with("<!DOCTYPE html>"));
  EXPECT_EQ(page.find("http://"), std::string_view::npos);  // nothing fetched from elsewhere
  EXPECT_EQ(page.find("https://"), std::string_view::npos);
  EXPECT_EQ(page.find("<script src"), std::string_view::npos);
  EXPECT_EQ(page.find("<link"), std::string_view::npos);
  for (const char* attr : {"data-station", "data-light", "data-action", "\"cycle\"", "\"blackout\"", "/api/v1/state"})
    EXPECT_NE(page.find(attr), std::string_view::npos) << attr;
}

TEST(StaffPage, ClickInHeadlessChromium) {
  AE_REQUIRE_BROWSER();
  test::FakeControl control;
  show::ApiConfig c;
  c.listen = "127.0.0.1:0";
  HttpApi api{control, c};
  ASSERT_TRUE(api.start().ok());
  ae::test::TempDir dir;
  const auto script = ae::test::source_path("tests/daemon/api/staff_page_browser.py");
  const auto r = ae::test::run(
      {ae::test::kSystemPython, script.string(), "http://" + api.address() + "/", (dir.path() / "profile").string()},
      dir.path(), "browser", std::chrono::seconds{90});
  ASSERT_TRUE(r.code.has_value()) << "the browser test did not finish in 90 s\n" << r.err;
  EXPECT_EQ(*r.code, 0) << r.out << r.err;

  // What the daemon was asked, in order: the click, the keyboard, the blackout.
  const auto calls = control.calls();
  ASSERT_GE(calls.size(), 3u);
  EXPECT_EQ(calls[0].what, "reveal");
  EXPECT_EQ(calls[0].station, "skull");
  EXPECT_EQ(calls[0].reveal.light, "blue");
  EXPECT_EQ(calls[1].what, "cycle");
  EXPECT_EQ(calls[1].station, "knee");
  EXPECT_EQ(calls[2].what, "blackout");
  EXPECT_GE(control.state_calls(), 2);  // it polled
}

}  // namespace
}  // namespace ae::daemon
