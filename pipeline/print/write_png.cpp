// SPDX-License-Identifier: GPL-2.0-or-later
// OpenCV's PNG encoder (libpng with adaptive filters) makes the pixels; it cannot store a
// resolution, so a pHYs chunk is spliced in after IHDR. That is 9 bytes plus a CRC from zlib and
// avoids a second PNG code path or a direct libpng dependency.
#include "pipeline/print/write_png.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include <fmt/format.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <zlib.h>

#include "firmware_iface/core/bytes.h"
#include "pipeline/print/output_set.h"

namespace ae::print {

namespace {

constexpr std::array<std::uint8_t, 8> kPngSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

// One PNG chunk: length, type, data, CRC-32 over type and data (PNG spec §5.3).
void append_chunk(ByteWriter& out, const char (&type)[5], std::span<const std::uint8_t> data) {
  ByteWriter body;
  for (int i = 0; i < 4; ++i) body.u8(static_cast<std::uint8_t>(type[i]));
  body.bytes(data);
  const auto crc = ::crc32(0L, body.view().data(), static_cast<uInt>(body.size()));
  out.u32be(static_cast<std::uint32_t>(data.size())).bytes(body.view()).u32be(static_cast<std::uint32_t>(crc));
}

// Rewrite the chunk list with our pHYs right after IHDR (any pHYs already there is dropped).
Result<std::string> with_phys(const std::vector<std::uint8_t>& png, int dpi) {
  ByteReader in{png};
  for (std::uint8_t expected : kPngSignature) {
    auto b = in.u8();
    if (!b.ok() || *b != expected) return fail("failed to add the resolution: the encoder did not return a png");
  }
  ByteWriter out;
  out.bytes(kPngSignature);
  bool seen_ihdr = false;
  while (in.remaining() > 0) {
    const std::size_t start = in.offset();
    auto length = in.u32be();
    if (!length.ok()) return length.error().context("failed to add the resolution: bad chunk");
    auto rest = in.skip(std::size_t{4} + *length + 4);  // type, data, crc
    if (!rest.ok()) return rest.error().context("failed to add the resolution: bad chunk");
    const auto chunk = std::span<const std::uint8_t>(png).subspan(start, in.offset() - start);
    const std::string type(chunk.begin() + 4, chunk.begin() + 8);
    if (type == "pHYs") continue;
    out.bytes(chunk);
    if (type == "IHDR" && !seen_ihdr) {
      seen_ihdr = true;
      const auto ppm = static_cast<std::uint32_t>(std::lround(dpi / 0.0254));
      ByteWriter phys;
      phys.u32be(ppm).u32be(ppm).u8(1);  // x, y pixels per unit; unit 1 = metre
      append_chunk(out, "pHYs", phys.view());
    }
  }
  if (!seen_ihdr) return fail("failed to add the resolution: no IHDR chunk");
  const auto bytes = out.view();
  return std::string(bytes.begin(), bytes.end());
}

Result<std::string> encode(const cv::Mat& bgr8, int dpi) {
  std::vector<std::uint8_t> png;
  try {
    // Fast zlib level with run-length matching: prints are large flat areas of paper and ink,
    // so this is both quicker and smaller than the default strategy.
    if (!cv::imencode(".png", bgr8, png, {cv::IMWRITE_PNG_COMPRESSION, 1, cv::IMWRITE_PNG_STRATEGY, cv::IMWRITE_PNG_STRATEGY_RLE}))
      return fail("failed to encode png: opencv refused the image");
  } catch (const cv::Exception& e) {
    return fail(fmt::format("failed to encode png: {}", e.what()));
  }
  if (dpi == 0) return std::string(png.begin(), png.end());
  return with_phys(png, dpi);
}

Status check_image(const cv::Mat& image, int dpi) {
  if (image.empty()) return fail("failed to encode png: the image is empty");
  if (dpi < 0) return fail(fmt::format("failed to encode png: dpi {} is negative", dpi));
  return ok();
}

}  // namespace

Result<std::string> encode_png_rgb(const cv::Mat& rgb, int dpi) {
  AE_TRY(check_image(rgb, dpi), "failed to encode rgb png");
  if (rgb.type() != CV_32FC3)
    return fail(fmt::format("failed to encode rgb png: expected a CV_32FC3 image, got type {}", rgb.type()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  cv::patchNaNs(bgr, 0.0);
  cv::Mat bgr8;
  bgr.convertTo(bgr8, CV_8U, 255.0);  // saturating, rounds to nearest
  return encode(bgr8, dpi);
}

Result<std::string> encode_png_gray(const cv::Mat& gray, int dpi) {
  AE_TRY(check_image(gray, dpi), "failed to encode grey png");
  if (gray.type() == CV_8UC1) return encode(gray, dpi);
  if (gray.type() != CV_32FC1)
    return fail(fmt::format("failed to encode grey png: expected CV_8UC1 or CV_32FC1, got type {}", gray.type()));
  cv::Mat g = gray.clone();
  cv::patchNaNs(g, 0.0);
  cv::Mat g8;
  g.convertTo(g8, CV_8U, 255.0);
  return encode(g8, dpi);
}

Status write_png_rgb(const std::filesystem::path& file, const cv::Mat& rgb, int dpi) {
  auto png = encode_png_rgb(rgb, dpi);
  if (!png.ok()) return png.error().context("failed to write " + file.string());
  return write_file_atomically(file, *png);
}

Status write_png_gray(const std::filesystem::path& file, const cv::Mat& gray, int dpi) {
  auto png = encode_png_gray(gray, dpi);
  if (!png.ok()) return png.error().context("failed to write " + file.string());
  return write_file_atomically(file, *png);
}

}  // namespace ae::print
