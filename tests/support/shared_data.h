// SPDX-License-Identifier: GPL-2.0-or-later
// Where tests find the real data of ../shared/data (never copied into the project), and a way
// to skip cleanly where it is absent.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

namespace ae::test {

/// The shared data folder: $AE_SHARED_DATA, else ../shared/data beside the checkout.
inline std::filesystem::path shared_data_dir() {
  if (const char* env = std::getenv("AE_SHARED_DATA"); env != nullptr && *env != '\0') return env;
#ifdef AE_TEST_SHARED_DATA
  return AE_TEST_SHARED_DATA;  // the build's AE_SHARED_DATA, compiled in by ae_add_test
#else
  return std::filesystem::path("..") / "shared" / "data";
#endif
}

/// A path below the shared data folder, e.g. shared_data("spl-abdominal-atlas/Data").
inline std::filesystem::path shared_data(const std::string& relative) { return shared_data_dir() / relative; }

/// The folder of the project's executables (edutainer, edutainerctl, ...), from $AE_BIN_DIR.
inline std::filesystem::path bin_dir() {
  if (const char* env = std::getenv("AE_BIN_DIR"); env != nullptr && *env != '\0') return env;
#ifdef AE_TEST_BIN_DIR
  return AE_TEST_BIN_DIR;
#else
  return "bin";
#endif
}

/// The project's source folder: $AE_SOURCE_DIR, else the one this test was built from.
inline std::filesystem::path source_dir() {
  if (const char* env = std::getenv("AE_SOURCE_DIR"); env != nullptr && *env != '\0') return env;
#ifdef AE_TEST_SOURCE_DIR
  return AE_TEST_SOURCE_DIR;
#else
  return ".";
#endif
}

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
