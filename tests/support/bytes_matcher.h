// SPDX-License-Identifier: GPL-2.0-or-later
// BytesAre(expected): compares byte buffers and prints a per-byte diff on failure (house rule R3).
#pragma once

#include <gmock/gmock.h>

#include <cstdint>
#include <algorithm>
#include <cstdio>
#include <ostream>
#include <span>
#include <string>
#include <vector>

namespace ae::test {

class BytesAreMatcher {
 public:
  using is_gtest_matcher = void;
  explicit BytesAreMatcher(std::vector<std::uint8_t> expected) : expected_{std::move(expected)} {}

  template <typename Container>
  bool MatchAndExplain(const Container& actual_c, std::ostream* os) const {
    const std::vector<std::uint8_t> actual(std::begin(actual_c), std::end(actual_c));
    if (actual == expected_) return true;
    if (os == nullptr) return false;
    *os << "\n  size: expected " << expected_.size() << ", actual " << actual.size() << "\n";
    const std::size_t n = std::max(actual.size(), expected_.size());
    for (std::size_t i = 0; i < n; ++i) {
      const bool has_e = i < expected_.size();
      const bool has_a = i < actual.size();
      if (has_e && has_a && expected_[i] == actual[i]) continue;
      char line[96];
      std::snprintf(line, sizeof line, "  byte %3zu: expected %s, actual %s\n", i,
                    has_e ? hex(expected_[i]).c_str() : "--", has_a ? hex(actual[i]).c_str() : "--");
      *os << line;
    }
    return false;
  }
  void DescribeTo(std::ostream* os) const { *os << "equals " << expected_.size() << " expected bytes"; }
  void DescribeNegationTo(std::ostream* os) const { *os << "differs from the expected bytes"; }

 private:
  static std::string hex(std::uint8_t b) {
    char s[8];
    std::snprintf(s, sizeof s, "0x%02x", b);
    return s;
  }
  std::vector<std::uint8_t> expected_;
};

template <typename Container>
inline BytesAreMatcher BytesAre(const Container& expected) {
  return BytesAreMatcher(std::vector<std::uint8_t>(std::begin(expected), std::end(expected)));
}
inline BytesAreMatcher BytesAre(std::initializer_list<std::uint8_t> expected) {
  return BytesAreMatcher(std::vector<std::uint8_t>(expected));
}

}  // namespace ae::test
