// SPDX-License-Identifier: GPL-2.0-or-later
// Apple XML property lists (parsed by pugixml) (the metadata files of InVesalius projects):
// dict, key, string, integer, real, array, true, false (date and data are kept as strings).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "firmware_iface/core/result.h"

namespace ae::volume {

struct PlistValue {
  enum class Kind { string, integer, real, boolean, array, dict };
  // Declared here, defaulted in plist.cpp: the members hold PlistValue itself, which is only
  // complete after this definition (clang rejects the implicit members otherwise).
  PlistValue();
  ~PlistValue();
  PlistValue(const PlistValue&);
  PlistValue(PlistValue&&) noexcept;
  PlistValue& operator=(const PlistValue&);
  PlistValue& operator=(PlistValue&&) noexcept;

  Kind kind = Kind::string;
  std::string text;                                    // string (and date, data) contents
  std::int64_t integer = 0;
  double real = 0.0;                                   // also set for integers
  bool boolean = false;
  std::vector<PlistValue> items;                       // array
  std::vector<std::pair<std::string, PlistValue>> entries;  // dict, in file order

  /// The dict entry `key`, or nullptr (also when this is not a dict).
  [[nodiscard]] const PlistValue* find(std::string_view key) const;
  [[nodiscard]] bool is_number() const { return kind == Kind::integer || kind == Kind::real; }
};

/// Values nested deeper than this are refused (InVesalius writes at most 3 levels).
inline constexpr int max_plist_depth = 64;

/// Parse an XML property list.
/// @param[in] xml  the document (<?xml?>, <!DOCTYPE>, comments allowed; one top-level value
///                 inside <plist>)
/// @return the top-level value, or an error without file context ("line 12: expected <key> in
///         <dict>, found <string>"; "line 3: values nested deeper than 64 levels"); callers
///         prepend the member file
[[nodiscard]] Result<PlistValue> parse_plist(std::string_view xml);

/// A <real>'s text as a number, whatever the C locale ("2.5" is 2.5 under de_DE too).
/// @param[in] text  the element's text; surrounding whitespace and a leading '+' allowed
[[nodiscard]] Result<double> parse_plist_real(std::string_view text);

/// Typed look-ups with errors naming the key ("key "spacing": expected an array of 3 numbers").
[[nodiscard]] Result<std::string> plist_string(const PlistValue& dict, std::string_view key);
[[nodiscard]] Result<std::vector<double>> plist_numbers(const PlistValue& dict, std::string_view key,
                                                        std::size_t count);

}  // namespace ae::volume
