// SPDX-License-Identifier: GPL-2.0-or-later
// Explicit, bounds-checked byte writers and readers for wire layouts (house rule R4): no packed
// structs, no memcpy into structs, no reinterpret_cast over buffers.
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "firmware_iface/core/result.h"

namespace ae {

using Bytes = std::vector<std::uint8_t>;

/// Appends fields to a buffer, optionally zero-padded to a fixed report size.
class ByteWriter {
 public:
  ByteWriter() = default;
  /// Reserve a fixed-size report; `bytes()` returns exactly `size` bytes, zero padded.
  explicit ByteWriter(std::size_t size) : fixed_size_{size} { buffer_.reserve(size); }

  ByteWriter& u8(std::uint8_t v) {
    if (fixed_size_ != 0 && buffer_.size() >= fixed_size_) {
      ++overflow_;  // never grows past a fixed report: counted, see take()
      return *this;
    }
    buffer_.push_back(v);
    return *this;
  }
  ByteWriter& u16be(std::uint16_t v) { return u8(std::uint8_t(v >> 8)).u8(std::uint8_t(v)); }
  ByteWriter& u16le(std::uint16_t v) { return u8(std::uint8_t(v)).u8(std::uint8_t(v >> 8)); }
  ByteWriter& u32be(std::uint32_t v) { return u16be(std::uint16_t(v >> 16)).u16be(std::uint16_t(v)); }
  ByteWriter& u32le(std::uint32_t v) { return u16le(std::uint16_t(v)).u16le(std::uint16_t(v >> 16)); }
  ByteWriter& u64be(std::uint64_t v) { return u32be(std::uint32_t(v >> 32)).u32be(std::uint32_t(v)); }
  ByteWriter& bytes(std::span<const std::uint8_t> v) {
    for (const std::uint8_t b : v) u8(b);
    return *this;
  }
  /// Zero bytes up to absolute offset `offset` (no-op if already past it).
  ByteWriter& pad_to(std::size_t offset) {
    while (buffer_.size() < offset) {
      if (fixed_size_ != 0 && buffer_.size() >= fixed_size_) {
        overflow_ += offset - buffer_.size();
        break;
      }
      buffer_.push_back(0);
    }
    return *this;
  }

  [[nodiscard]] std::size_t size() const { return buffer_.size(); }
  /// Overwrite a byte already written (checksums computed over the finished body).
  void set(std::size_t offset, std::uint8_t v) { buffer_.at(offset) = v; }
  [[nodiscard]] std::span<const std::uint8_t> view() const { return buffer_; }

  /// Bytes that did not fit a fixed-size report and were not written (0 for a correct encoder).
  [[nodiscard]] std::size_t overflow() const { return overflow_; }

  /// The finished buffer; never throws (this layer has no exceptions). A fixed-size writer
  /// returns exactly its size, zero padded; bytes written past it were dropped and counted in
  /// overflow(). The encoders' sizes are static, so an overflow is a programming error: debug
  /// and sanitizer builds stop on it here, and the encoders' byte-vector tests catch it in any
  /// build. Encoders whose size depends on input check it first and return an Error.
  [[nodiscard]] Bytes take() {
    assert(overflow_ == 0 && "ByteWriter: write past a fixed-size report");
    if (fixed_size_ != 0) buffer_.resize(fixed_size_, 0);
    return std::move(buffer_);
  }

 private:
  std::size_t fixed_size_ = 0;
  std::size_t overflow_ = 0;
  Bytes buffer_;
};

/// Reads fields from a received buffer; every read is bounds checked and returns a Result
/// naming the offset, so a truncated reply is an error, never a crash.
class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> data) : data_{data} {}

  [[nodiscard]] std::size_t offset() const { return offset_; }
  [[nodiscard]] std::size_t remaining() const { return data_.size() - offset_; }

  [[nodiscard]] Result<std::uint8_t> u8() {
    if (remaining() < 1) return short_read(1);
    return data_[offset_++];
  }
  [[nodiscard]] Result<std::uint16_t> u16be() {
    if (remaining() < 2) return short_read(2);
    const auto v = std::uint16_t((data_[offset_] << 8) | data_[offset_ + 1]);
    offset_ += 2;
    return v;
  }
  [[nodiscard]] Result<std::uint16_t> u16le() {
    if (remaining() < 2) return short_read(2);
    const auto v = std::uint16_t(data_[offset_] | (data_[offset_ + 1] << 8));
    offset_ += 2;
    return v;
  }
  [[nodiscard]] Result<std::uint32_t> u32be() {
    if (remaining() < 4) return short_read(4);
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | data_[offset_++];
    return v;
  }
  [[nodiscard]] Result<std::uint32_t> u32le() {
    if (remaining() < 4) return short_read(4);
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= std::uint32_t(data_[offset_++]) << (8 * i);
    return v;
  }
  [[nodiscard]] Status skip(std::size_t n) {
    if (remaining() < n) return short_read(n);
    offset_ += n;
    return ok();
  }

 private:
  [[nodiscard]] Error short_read(std::size_t wanted) const {
    return fail("truncated at byte " + std::to_string(offset_) + ": wanted " + std::to_string(wanted) +
                " more, have " + std::to_string(remaining()));
  }

  std::span<const std::uint8_t> data_;
  std::size_t offset_ = 0;
};

/// "01 63 ff" for logs, `edutainerctl encode` and test diffs.
[[nodiscard]] inline std::string to_hex(std::span<const std::uint8_t> bytes) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  out.reserve(bytes.size() * 3);
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    if (i != 0) out.push_back(' ');
    out.push_back(kDigits[bytes[i] >> 4]);
    out.push_back(kDigits[bytes[i] & 0xF]);
  }
  return out;
}

}  // namespace ae
