// SPDX-License-Identifier: GPL-2.0-or-later
// Where tests and benchmarks find things: the source tree, the built executables and the real
// data of ../shared/data. Each is the environment variable ctest sets (AE_SOURCE_DIR, AE_BIN_DIR,
// AE_SHARED_DATA), else the value ae_add_test / ae_add_bench compiled in (AE_TEST_SOURCE_DIR,
// AE_TEST_BIN_DIR, AE_TEST_SHARED_DATA), so a test binary also runs by hand. No gtest here.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

namespace ae::test {

namespace detail {
inline std::filesystem::path from_env(const char* name, const char* compiled_in) {
  if (const char* env = std::getenv(name); env != nullptr && *env != '\0') return env;
  return compiled_in;
}
}  // namespace detail

#ifndef AE_TEST_SOURCE_DIR
#define AE_TEST_SOURCE_DIR "."
#endif
#ifndef AE_TEST_BIN_DIR
#define AE_TEST_BIN_DIR "bin"
#endif
#ifndef AE_TEST_SHARED_DATA
#define AE_TEST_SHARED_DATA "../shared/data"
#endif

/// The project's source folder: $AE_SOURCE_DIR, else the one this binary was built from.
inline std::filesystem::path source_dir() { return detail::from_env("AE_SOURCE_DIR", AE_TEST_SOURCE_DIR); }

/// A path below the source folder, e.g. source_path("configs/devices").
inline std::filesystem::path source_path(const std::string& relative) { return source_dir() / relative; }

/// The folder of the project's executables (edutainer, edutainerctl, edutainer-sim): $AE_BIN_DIR.
inline std::filesystem::path bin_dir() { return detail::from_env("AE_BIN_DIR", AE_TEST_BIN_DIR); }

/// One of the project's executables, e.g. executable("edutainer-sim").
inline std::filesystem::path executable(const std::string& name) { return bin_dir() / name; }

/// The shared data folder: $AE_SHARED_DATA, else the build's AE_SHARED_DATA.
inline std::filesystem::path shared_data_dir() { return detail::from_env("AE_SHARED_DATA", AE_TEST_SHARED_DATA); }

/// A path below the shared data folder, e.g. shared_data("spl-abdominal-atlas/Data").
inline std::filesystem::path shared_data(const std::string& relative) { return shared_data_dir() / relative; }

}  // namespace ae::test
