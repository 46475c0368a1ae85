// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/volume/ustar.h"

#include <algorithm>
#include <cstdint>
#include <optional>

namespace ae::volume {

namespace {

constexpr std::size_t kBlock = 512;

// Header field offsets and widths (POSIX.1-1988 ustar).
constexpr std::size_t kNameOff = 0, kNameLen = 100;
constexpr std::size_t kSizeOff = 124, kSizeLen = 12;
constexpr std::size_t kChksumOff = 148, kChksumLen = 8;
constexpr std::size_t kTypeOff = 156;
constexpr std::size_t kMagicOff = 257;
constexpr std::size_t kPrefixOff = 345, kPrefixLen = 155;

std::string field_string(std::string_view header, std::size_t off, std::size_t len) {
  std::string_view f = header.substr(off, len);
  const auto nul = f.find('\0');
  return std::string(f.substr(0, nul));
}

// Octal number, space or NUL padded; GNU base-256 (high bit set) for sizes of 8 GiB and more.
std::optional<std::uint64_t> field_number(std::string_view header, std::size_t off, std::size_t len) {
  std::string_view f = header.substr(off, len);
  if (!f.empty() && (static_cast<unsigned char>(f[0]) & 0x80U) != 0) {
    std::uint64_t v = static_cast<unsigned char>(f[0]) & 0x7FU;
    for (std::size_t i = 1; i < f.size(); ++i) v = (v << 8) | static_cast<unsigned char>(f[i]);
    return v;
  }
  std::uint64_t v = 0;
  bool any = false;
  for (char c : f) {
    if (c == ' ' || c == '\0') {
      if (any) break;
      continue;
    }
    if (c < '0' || c > '7') return std::nullopt;
    v = v * 8 + static_cast<std::uint64_t>(c - '0');
    any = true;
  }
  if (!any) return std::nullopt;
  return v;
}

bool is_zero_block(std::string_view block) {
  return std::all_of(block.begin(), block.end(), [](char c) { return c == '\0'; });
}

bool checksum_ok(std::string_view header, std::uint64_t stored) {
  std::uint64_t unsigned_sum = 0;
  std::int64_t signed_sum = 0;  // some old tars summed signed chars
  for (std::size_t i = 0; i < kBlock; ++i) {
    const bool in_field = i >= kChksumOff && i < kChksumOff + kChksumLen;
    const char c = in_field ? ' ' : header[i];
    unsigned_sum += static_cast<unsigned char>(c);
    signed_sum += static_cast<signed char>(c);
  }
  return stored == unsigned_sum || static_cast<std::int64_t>(stored) == signed_sum;
}

// The "path" record of a pax extended header ("<len> path=<value>\n" records).
std::optional<std::string> pax_path(std::string_view records) {
  std::size_t pos = 0;
  while (pos < records.size()) {
    const auto space = records.find(' ', pos);
    if (space == std::string_view::npos) break;
    std::size_t len = 0;
    for (std::size_t i = pos; i < space; ++i) {
      if (records[i] < '0' || records[i] > '9') return std::nullopt;
      len = len * 10 + static_cast<std::size_t>(records[i] - '0');
    }
    if (len == 0 || pos + len > records.size()) return std::nullopt;
    std::string_view rec = records.substr(space + 1, pos + len - space - 1);
    if (!rec.empty() && rec.back() == '\n') rec.remove_suffix(1);
    if (rec.substr(0, 5) == "path=") return std::string(rec.substr(5));
    pos += len;
  }
  return std::nullopt;
}

std::string at_byte(std::size_t pos) { return "header at byte " + std::to_string(pos); }

}  // namespace

Result<std::vector<TarEntry>> read_tar(std::string_view tar) {
  std::vector<TarEntry> entries;
  std::optional<std::string> long_name;  // from a GNU 'L' or pax 'x' header, for the next member
  std::size_t pos = 0;
  bool saw_end = false;
  while (pos + kBlock <= tar.size()) {
    const std::string_view header = tar.substr(pos, kBlock);
    if (is_zero_block(header)) {
      saw_end = true;  // end of archive: one or two zero blocks
      break;
    }
    const auto stored_sum = field_number(header, kChksumOff, kChksumLen);
    if (!stored_sum || !checksum_ok(header, *stored_sum))
      return fail(at_byte(pos) + ": bad checksum (not a tar archive or corrupt)");
    const auto size = field_number(header, kSizeOff, kSizeLen);
    if (!size) return fail(at_byte(pos) + ": bad size field");

    std::string name = field_string(header, kNameOff, kNameLen);
    if (header.substr(kMagicOff, 5) == "ustar") {
      const std::string prefix = field_string(header, kPrefixOff, kPrefixLen);
      if (!prefix.empty()) name = prefix + "/" + name;
    }
    if (long_name) {
      name = *long_name;
      long_name.reset();
    }

    const std::size_t data_pos = pos + kBlock;
    const std::size_t left = tar.size() - data_pos;
    if (*size > left)
      return fail("member \"" + name + "\": truncated: needs " + std::to_string(*size) + " bytes, " +
                  std::to_string(left) + " left");
    const std::string_view data = tar.substr(data_pos, static_cast<std::size_t>(*size));
    const char type = header[kTypeOff];
    if (type == 'L') {  // GNU long name for the next member
      long_name = std::string(data.substr(0, data.find('\0')));
    } else if (type == 'x') {  // pax extended header for the next member
      if (auto p = pax_path(data)) long_name = std::move(*p);
    } else if (type == '0' || type == '\0' || type == '7') {
      entries.push_back(TarEntry{std::move(name), data});
    }  // directories, links, global pax headers: nothing to keep
    const std::size_t padded = (static_cast<std::size_t>(*size) + kBlock - 1) / kBlock * kBlock;
    pos = data_pos + std::min(padded, left);
  }
  if (!saw_end && pos != tar.size())
    return fail("truncated tar archive: " + std::to_string(tar.size() - pos) + " stray bytes at byte " +
                std::to_string(pos));
  if (long_name) return fail("truncated tar archive: long name \"" + *long_name + "\" has no member");
  return entries;
}

const TarEntry* find_entry(const std::vector<TarEntry>& entries, std::string_view name) {
  for (const TarEntry& e : entries)
    if (e.name == name) return &e;
  return nullptr;
}

}  // namespace ae::volume
