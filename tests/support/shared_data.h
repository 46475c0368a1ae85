// SPDX-License-Identifier: GPL-2.0-or-later
// The real data of ../shared/data (never copied into the project; located by paths.h), a way to
// skip cleanly where it is absent, and a temporary folder per test.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <unistd.h>

#include "tests/support/paths.h"  // shared_data_dir(), shared_data(), source_dir(), bin_dir()

namespace ae::test {

/// A fresh empty temporary folder for one test, removed by the destructor.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info != nullptr ? std::string(info->test_suite_name()) + "." + info->name() : "ae";
    path_ = std::filesystem::temp_directory_path() / ("ae-test-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

}  // namespace ae::test

/// Skip the current test with a clear message when `path` does not exist.
#define AE_SKIP_UNLESS_EXISTS(path)                                                      \
  do {                                                                                   \
    if (!std::filesystem::exists(path))                                                  \
      GTEST_SKIP() << "shared test data not found at " << (path)                        \
                   << " (set AE_SHARED_DATA to the shared/data folder)";                 \
  } while (false)
