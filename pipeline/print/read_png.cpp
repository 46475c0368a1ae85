// SPDX-License-Identifier: GPL-2.0-or-later
// libpng's simplified reading API: it does the format conversions and reports errors in
// png_image::message instead of jumping.
#include "pipeline/print/read_png.h"

#include <png.h>

#include <fmt/format.h>

#include <cstdint>
#include <system_error>

namespace ae::print {

namespace {
constexpr png_uint_32 kMaxSide = 32768;  // 1200 dpi A3 is 14031 x 19843; a larger file is not ours
// Deflate expands at most 1032:1: a header claiming more pixels than its file can hold is refused
// before the image is allocated.
constexpr std::uintmax_t kMaxDeflateRatio = 1032;
}

Result<cv::Mat> read_png(const std::filesystem::path& file, PngPixels pixels) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&image, file.c_str()) == 0)
    return fail(fmt::format("failed to read image \"{}\": {}", file.string(), image.message));
  if (image.width > kMaxSide || image.height > kMaxSide) {
    png_image_free(&image);
    return fail(fmt::format("failed to read image \"{}\": {} x {} pixels is larger than any print", file.string(),
                            image.width, image.height));
  }
  std::error_code ec;
  const std::uintmax_t file_bytes = std::filesystem::file_size(file, ec);
  const std::uintmax_t pixel_bytes = std::uintmax_t{image.width} * image.height;  // at least one byte each, 8-bit gray
  if (ec || pixel_bytes / kMaxDeflateRatio > file_bytes) {
    png_image_free(&image);
    return fail(ErrorKind::invalid_input, fmt::format("failed to read image \"{}\": {} x {} pixels is more than its "
                                                      "{} bytes can hold", file.string(), image.width, image.height,
                                                      ec ? 0 : file_bytes));
  }
  image.format = pixels == PngPixels::gray ? PNG_FORMAT_GRAY : PNG_FORMAT_RGB;
  cv::Mat out(static_cast<int>(image.height), static_cast<int>(image.width), pixels == PngPixels::gray ? CV_8UC1 : CV_8UC3);
  if (png_image_finish_read(&image, nullptr, out.data, static_cast<png_int_32>(out.step), nullptr) == 0) {
    png_image_free(&image);
    return fail(fmt::format("failed to read image \"{}\": {}", file.string(), image.message));
  }
  return out;
}

}  // namespace ae::print
