// SPDX-License-Identifier: GPL-2.0-or-later
// Third-party peers of the interoperability tests (mbpoll, socat, pymodbus, poppler-utils):
// a test that needs a missing one skips on a developer machine and FAILS under CI=true, where
// scripts/setup.sh has installed every peer and a skip would hide a broken set-up.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "tests/support/process.h"

namespace ae::test {

/// True when the environment says this is CI (CI=true or CI=1, as CI services set it).
inline bool in_ci() {
  const char* ci = std::getenv("CI");
  if (ci == nullptr) return false;
  const std::string v = ci;
  return v == "true" || v == "1" || v == "yes";
}

/// Debian's python3 (the tests run the peers with it, not whatever python3 is first on PATH).
inline constexpr const char* kSystemPython = "/usr/bin/python3";

/// pymodbus's client and server import (python3-pymodbus needs python3-serial-asyncio for both).
inline bool have_pymodbus() {
  return run_command(std::string(kSystemPython) + " -c 'import pymodbus.client, pymodbus.server'").exit_code == 0;
}

/// python3-selenium's webdriver imports (the staff page's browser tests drive chromium with it).
inline bool have_selenium() {
  return run_command(std::string(kSystemPython) + " -c 'import selenium.webdriver'").exit_code == 0;
}

}  // namespace ae::test

/// Skip the current test (FAIL it under CI=true) unless `available`; `what` names the peer.
/// Use in a TEST body or SetUp(): like GTEST_SKIP it returns from the function.
#define AE_REQUIRE_PEER_IF(available, what)                                                       \
  do {                                                                                            \
    if (!(available)) {                                                                           \
      if (::ae::test::in_ci())                                                                    \
        FAIL() << (what) << " is missing; under CI=true a missing peer fails (scripts/setup.sh)"; \
      else                                                                                        \
        GTEST_SKIP() << (what) << " is not installed (scripts/setup.sh installs it)";             \
    }                                                                                             \
  } while (false)

/// AE_REQUIRE_PEER_IF for a program on PATH, e.g. AE_REQUIRE_PROGRAM("mbpoll").
#define AE_REQUIRE_PROGRAM(name) AE_REQUIRE_PEER_IF(::ae::test::have_program(name), name)

/// Headless chromium, its driver and python3-selenium: what the staff page's browser tests need.
#define AE_REQUIRE_BROWSER()                                             \
  do {                                                                   \
    AE_REQUIRE_PROGRAM("chromium");                                      \
    AE_REQUIRE_PROGRAM("chromedriver");                                  \
    AE_REQUIRE_PEER_IF(::ae::test::have_selenium(), "python3-selenium"); \
  } while (false)

/// AE_REQUIRE_PEER_IF for python3-pymodbus (client and server).
#define AE_REQUIRE_PYMODBUS() AE_REQUIRE_PEER_IF(::ae::test::have_pymodbus(), "python3-pymodbus (client and server)")
