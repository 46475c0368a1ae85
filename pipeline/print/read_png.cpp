// SPDX-License-Identifier: GPL-2.0-or-later
// libpng's simplified reading API: it does the format conversions and reports errors in
// png_image::message instead of jumping.
#include "pipeline/print/read_png.h"

#include <png.h>

#include <fmt/format.h>

namespace ae::print {

namespace {
constexpr png_uint_32 kMaxSide = 32768;  // 1200 dpi A3 is 14031 x 19843; a larger file is not ours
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
  image.format = pixels == PngPixels::gray ? PNG_FORMAT_GRAY : PNG_FORMAT_RGB;
  cv::Mat out(static_cast<int>(image.height), static_cast<int>(image.width), pixels == PngPixels::gray ? CV_8UC1 : CV_8UC3);
  if (png_image_finish_read(&image, nullptr, out.data, static_cast<png_int_32>(out.step), nullptr) == 0) {
    png_image_free(&image);
    return fail(fmt::format("failed to read image \"{}\": {}", file.string(), image.message));
  }
  return out;
}

}  // namespace ae::print
