// SPDX-License-Identifier: GPL-2.0-or-later
// The Debian example project, read once per test binary (it takes a second or two).
#pragma once

#include <filesystem>
#include <memory>

#include "pipeline/volume/inv3.h"

namespace ae::volume::test {

/// Where Debian installs the example project.
inline constexpr const char* kCraniumInv3 = "/usr/share/doc/invesalius-examples/examples/Cranium.inv3";

inline const std::filesystem::path& cranium_path() {
  static const std::filesystem::path path = kCraniumInv3;
  return path;
}

/// The project, or nullptr when the package is not installed (callers skip first).
inline const Inv3Project* cranium() {
  static const std::unique_ptr<Inv3Project> project = [] {
    if (!std::filesystem::exists(cranium_path())) return std::unique_ptr<Inv3Project>{};
    auto p = read_inv3(cranium_path());
    return p.ok() ? std::make_unique<Inv3Project>(std::move(p).value()) : std::unique_ptr<Inv3Project>{};
  }();
  return project.get();
}

}  // namespace ae::volume::test
