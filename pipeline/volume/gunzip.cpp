// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/volume/gunzip.h"

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <limits>

namespace ae::volume {

namespace {

// Bytes of the gzip member header: magic 1f 8b, method 8 (deflate).
constexpr unsigned char kGzipMagic0 = 0x1f;
constexpr unsigned char kGzipMagic1 = 0x8b;
constexpr std::size_t kChunk = std::size_t{1} << 20;

// zlib takes const-less pointers and uInt sizes; feed at most this much per call.
constexpr std::size_t kMaxFeed = std::numeric_limits<uInt>::max() / 2;

}  // namespace

Result<std::string> gunzip(std::string_view gz, std::size_t size_hint, std::size_t max_bytes) {
  if (gz.size() < 18 || static_cast<unsigned char>(gz[0]) != kGzipMagic0 ||
      static_cast<unsigned char>(gz[1]) != kGzipMagic1)
    return fail(ErrorKind::invalid_input, "not a gzip stream (no 1f 8b magic)");

  std::string out;
  out.reserve(std::min(max_bytes, size_hint > 0 ? size_hint : gz.size() * 4));
  std::size_t in_pos = 0;

  // One pass per gzip member; trailing zero padding after the last member is tolerated.
  while (in_pos < gz.size()) {
    if (static_cast<unsigned char>(gz[in_pos]) != kGzipMagic0) {
      if (std::all_of(gz.begin() + static_cast<std::ptrdiff_t>(in_pos), gz.end(), [](char c) { return c == 0; }))
        break;
      return fail(ErrorKind::invalid_input, "corrupt gzip stream: garbage after member at byte " + std::to_string(in_pos));
    }
    z_stream zs{};
    if (inflateInit2(&zs, 16 + MAX_WBITS) != Z_OK) return fail("failed to initialise zlib");
    int rc = Z_OK;
    while (rc != Z_STREAM_END) {
      if (zs.avail_in == 0) {
        if (in_pos >= gz.size()) {
          inflateEnd(&zs);
          return fail(ErrorKind::invalid_input, "truncated gzip stream after " + std::to_string(out.size()) + " inflated bytes");
        }
        const std::size_t feed = std::min(kMaxFeed, gz.size() - in_pos);
        // zlib's API is not const-correct; it never writes through next_in.
        zs.next_in = const_cast<Bytef*>(reinterpret_cast<const Bytef*>(gz.data() + in_pos));
        zs.avail_in = static_cast<uInt>(feed);
        in_pos += feed;
      }
      const std::size_t old_size = out.size();
      out.resize(old_size + kChunk);
      zs.next_out = reinterpret_cast<Bytef*>(out.data() + old_size);
      zs.avail_out = static_cast<uInt>(kChunk);
      rc = inflate(&zs, Z_NO_FLUSH);
      out.resize(old_size + (kChunk - zs.avail_out));
      if (out.size() > max_bytes) {
        inflateEnd(&zs);
        return fail(ErrorKind::invalid_input, "gzip stream inflates to more than the limit of " + std::to_string(max_bytes) + " bytes");
      }
      if (rc == Z_BUF_ERROR && zs.avail_in == 0) continue;  // needs more input
      if (rc != Z_OK && rc != Z_STREAM_END) {
        const std::string why = zs.msg != nullptr ? zs.msg : ("zlib error " + std::to_string(rc));
        inflateEnd(&zs);
        return fail(ErrorKind::invalid_input, "corrupt gzip stream: " + why);
      }
    }
    in_pos -= zs.avail_in;  // unread bytes belong to the next member
    inflateEnd(&zs);
  }
  return out;
}

}  // namespace ae::volume
