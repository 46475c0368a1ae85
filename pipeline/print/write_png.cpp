// SPDX-License-Identifier: GPL-2.0-or-later
// PNG encoding through libpng, which stores the resolution (pHYs) itself. Rows are converted
// from float one at a time, so no page-sized 8-bit copy is made.
#include "pipeline/print/write_png.h"

#include <png.h>
#include <zlib.h>

#include <cmath>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <new>
#include <vector>

#include <fmt/format.h>
#include <opencv2/core.hpp>

#include "pipeline/print/output_set.h"

namespace ae::print {

namespace {

// libpng reports errors through a callback that must not return; the message is kept here and
// the callback jumps back to encode_rows' setjmp.
struct PngError {
  char message[200] = "unknown libpng error";
};

[[noreturn]] void on_png_error(png_structp png, png_const_charp message) {
  auto* error = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(error->message, sizeof error->message, "%s", message);
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}  // nothing libpng warns about here matters to a print

void append_to_string(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  try {
    out->append(reinterpret_cast<const char*>(data), length);
  } catch (const std::bad_alloc&) {
    png_error(png, "out of memory");  // an exception must not unwind through libpng's C frames
  }
}

void flush_nothing(png_structp) {}

// Rows come from `row` into a buffer made before setjmp (see below). `out` receives the file.
Status encode_rows(int width, int height, int channels, int dpi, const PngRowSource& row, std::string& out) {
  PngError error;
  std::vector<std::uint8_t> buffer(static_cast<std::size_t>(width) * static_cast<std::size_t>(channels));
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, on_png_error, on_png_warning);
  if (png == nullptr) return fail("failed to encode png: libpng could not start");
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return fail("failed to encode png: libpng could not start");
  }
  // No object with a destructor may be alive in a libpng call between here and the end: a
  // longjmp back here would skip its destructor.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return fail(fmt::format("failed to encode png: {}", error.message));
  }
  png_set_write_fn(png, &out, append_to_string, flush_nothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (dpi > 0) {
    const auto ppm = static_cast<png_uint_32>(std::lround(dpi / 0.0254));  // pixels per metre
    png_set_pHYs(png, info, ppm, ppm, PNG_RESOLUTION_METER);
  }
  // Prints are large flat areas of paper and ink: the fast zlib level with run-length matching
  // after the "up" filter is both quicker and smaller than the defaults here.
  png_set_compression_level(png, 1);
  png_set_compression_strategy(png, Z_RLE);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) {
    row(y, buffer.data());
    png_write_row(png, buffer.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return ok();
}

// 8-bit rows as they are; float rows scaled by 255, rounded and clamped, NaN to 0 (the
// conversion's saturating rounding maps it there on every platform OpenCV supports; a test holds it).
Result<std::string> encode(const cv::Mat& image, int dpi) {
  return encode_png_rows(image.cols, image.rows, image.channels(), dpi, [&image](int y, std::uint8_t* dst) {
    cv::Mat row8(1, image.cols, CV_MAKETYPE(CV_8U, image.channels()), dst);
    if (image.depth() == CV_8U) image.row(y).copyTo(row8);
    else image.row(y).convertTo(row8, CV_8U, 255.0);
  });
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
  return encode(rgb, dpi);
}

Result<std::string> encode_png_gray(const cv::Mat& gray, int dpi) {
  AE_TRY(check_image(gray, dpi), "failed to encode grey png");
  if (gray.type() != CV_8UC1 && gray.type() != CV_32FC1)
    return fail(fmt::format("failed to encode grey png: expected CV_8UC1 or CV_32FC1, got type {}", gray.type()));
  return encode(gray, dpi);
}

Result<std::string> encode_png_rows(int width, int height, int channels, int dpi, const PngRowSource& row) {
  if (width <= 0 || height <= 0) return fail(fmt::format("failed to encode png: {} x {} pixels", width, height));
  if (channels != 1 && channels != 3) return fail(fmt::format("failed to encode png: {} channels (1 or 3)", channels));
  if (dpi < 0) return fail(fmt::format("failed to encode png: dpi {} is negative", dpi));
  std::string out;
  out.reserve(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) / 16 + 1024);
  if (Status s = encode_rows(width, height, channels, dpi, row, out); !s) return s.error();
  return out;
}

Status write_png_rows(const std::filesystem::path& file, int width, int height, int channels, int dpi,
                      const PngRowSource& row) {
  auto png = encode_png_rows(width, height, channels, dpi, row);
  if (!png.ok()) return png.error().context("failed to write " + file.string());
  return write_file_atomically(file, *png);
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
