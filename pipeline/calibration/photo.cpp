// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/calibration/photo.h"

#include <fmt/format.h>
// jpeglib.h needs size_t and FILE declared before it.
#include <jpeglib.h>
#include <cstddef>
#include <cstdio>

#include <array>
#include <cmath>
#include <csetjmp>
#include <cstdlib>
#include <cstring>

#include "common/files/read_file.h"
#include "pipeline/print/read_png.h"

namespace ae::calibration {
namespace {

// libjpeg reports errors through error_exit, which must not return: it jumps back to the decoder
// (no C++ object with a destructor lives between setjmp and the jump).
struct JpegError {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void on_jpeg_error(j_common_ptr info) {
  auto* error = reinterpret_cast<JpegError*>(info->err);
  (*info->err->format_message)(info, error->message);
  std::longjmp(error->jump, 1);
}

void on_jpeg_message(j_common_ptr /*info*/, int /*level*/) {}  // warnings (e.g. extraneous bytes) are not errors

// Returns 0 on success, else fills `message`. `pixels` must hold width * height * 3 bytes after
// the header step, so decoding runs in two calls: header (sizes) then pixels.
int jpeg_header(const unsigned char* data, std::size_t size, int* width, int* height, char* message) {
  jpeg_decompress_struct info{};
  JpegError error{};
  info.err = jpeg_std_error(&error.mgr);
  error.mgr.error_exit = on_jpeg_error;
  error.mgr.emit_message = on_jpeg_message;
  if (setjmp(error.jump) != 0) {
    std::memcpy(message, error.message, sizeof(error.message));
    jpeg_destroy_decompress(&info);
    return 1;
  }
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, data, static_cast<unsigned long>(size));
  jpeg_read_header(&info, TRUE);
  *width = static_cast<int>(info.image_width);
  *height = static_cast<int>(info.image_height);
  jpeg_destroy_decompress(&info);
  return 0;
}

int jpeg_pixels(const unsigned char* data, std::size_t size, unsigned char* pixels, int width, int height,
                char* message) {
  jpeg_decompress_struct info{};
  JpegError error{};
  info.err = jpeg_std_error(&error.mgr);
  error.mgr.error_exit = on_jpeg_error;
  error.mgr.emit_message = on_jpeg_message;
  if (setjmp(error.jump) != 0) {
    std::memcpy(message, error.message, sizeof(error.message));
    jpeg_destroy_decompress(&info);
    return 1;
  }
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, data, static_cast<unsigned long>(size));
  jpeg_read_header(&info, TRUE);
  info.out_color_space = JCS_RGB;
  jpeg_start_decompress(&info);
  if (static_cast<int>(info.output_width) != width || static_cast<int>(info.output_height) != height ||
      info.output_components != 3) {
    std::snprintf(message, JMSG_LENGTH_MAX, "unexpected output size");
    jpeg_destroy_decompress(&info);
    return 1;
  }
  while (info.output_scanline < info.output_height) {
    JSAMPROW row = pixels + static_cast<std::size_t>(info.output_scanline) * static_cast<std::size_t>(width) * 3;
    jpeg_read_scanlines(&info, &row, 1);
  }
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  return 0;
}

int jpeg_encode(const unsigned char* pixels, int width, int height, int quality, unsigned char** out,
                unsigned long* out_size, char* message) {
  jpeg_compress_struct info{};
  JpegError error{};
  info.err = jpeg_std_error(&error.mgr);
  error.mgr.error_exit = on_jpeg_error;
  error.mgr.emit_message = on_jpeg_message;
  if (setjmp(error.jump) != 0) {
    std::memcpy(message, error.message, sizeof(error.message));
    jpeg_destroy_compress(&info);
    return 1;
  }
  jpeg_create_compress(&info);
  jpeg_mem_dest(&info, out, out_size);
  info.image_width = static_cast<JDIMENSION>(width);
  info.image_height = static_cast<JDIMENSION>(height);
  info.input_components = 3;
  info.in_color_space = JCS_RGB;
  jpeg_set_defaults(&info);  // YCbCr with 2 x 2 chroma subsampling
  jpeg_set_quality(&info, quality, TRUE);
  jpeg_start_compress(&info, TRUE);
  while (info.next_scanline < info.image_height) {
    auto* row = const_cast<JSAMPROW>(pixels + static_cast<std::size_t>(info.next_scanline) *
                                                  static_cast<std::size_t>(width) * 3);
    jpeg_write_scanlines(&info, &row, 1);
  }
  jpeg_finish_compress(&info);
  jpeg_destroy_compress(&info);
  return 0;
}

bool starts_with(const std::string& bytes, std::string_view magic) {
  return bytes.size() >= magic.size() && std::memcmp(bytes.data(), magic.data(), magic.size()) == 0;
}

}  // namespace

Result<cv::Mat> decode_jpeg(const std::string& bytes, const std::string& what) {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  std::array<char, JMSG_LENGTH_MAX> message{};
  int width = 0, height = 0;
  if (jpeg_header(data, bytes.size(), &width, &height, message.data()) != 0)
    return fail(ErrorKind::invalid_input, fmt::format("failed to read the JPEG {}: {}", what, message.data()));
  if (width <= 0 || height <= 0 || static_cast<long long>(width) * height > kMaxPhotoPixels)
    return fail(ErrorKind::invalid_input,
                fmt::format("failed to read the JPEG {}: {} x {} pixels (at most {} megapixels)", what, width, height,
                            kMaxPhotoPixels / 1'000'000));
  cv::Mat rgb(height, width, CV_8UC3);
  if (jpeg_pixels(data, bytes.size(), rgb.data, width, height, message.data()) != 0)
    return fail(ErrorKind::invalid_input, fmt::format("failed to read the JPEG {}: {}", what, message.data()));
  return rgb;
}

Result<cv::Mat> read_photo(const std::filesystem::path& file) {
  auto bytes = files::read_file(file, kMaxPhotoBytes);
  if (!bytes) return bytes.error().context("failed to read the photo");
  const std::string what = "\"" + file.string() + "\"";
  if (starts_with(*bytes, "\xFF\xD8\xFF")) return decode_jpeg(*bytes, what);
  if (starts_with(*bytes, "\x89PNG\r\n\x1A\n")) {
    auto png = print::read_png(file, print::PngPixels::rgb);
    if (!png) return fail(ErrorKind::invalid_input, png.error().context("failed to read the photo").message());
    return png;
  }
  return fail(ErrorKind::invalid_input,
              fmt::format("failed to read the photo {}: neither a JPEG nor a PNG file", what));
}

Result<std::string> encode_jpeg(const cv::Mat& rgb8, int quality) {
  if (rgb8.empty() || rgb8.type() != CV_8UC3)
    return fail(ErrorKind::invalid_input, "failed to encode a JPEG: the image is not 8-bit R, G, B");
  if (quality < 1 || quality > 100)
    return fail(ErrorKind::invalid_input, fmt::format("failed to encode a JPEG: quality {} is not in 1..100", quality));
  const cv::Mat packed = rgb8.isContinuous() ? rgb8 : rgb8.clone();
  unsigned char* out = nullptr;
  unsigned long size = 0;
  std::array<char, JMSG_LENGTH_MAX> message{};
  const int rc = jpeg_encode(packed.data, packed.cols, packed.rows, quality, &out, &size, message.data());
  std::string bytes;
  if (rc == 0) bytes.assign(reinterpret_cast<const char*>(out), size);
  std::free(out);  // jpeg_mem_dest's buffer is malloc'ed
  if (rc != 0) return fail(fmt::format("failed to encode a JPEG: {}", message.data()));
  return bytes;
}

cv::Mat srgb_to_linear(const cv::Mat& rgb8) {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) {
      const double v = i / 255.0;
      t[static_cast<std::size_t>(i)] =
          static_cast<float>(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));
    }
    return t;
  }();
  cv::Mat out(rgb8.size(), CV_32FC3);
  for (int y = 0; y < rgb8.rows; ++y) {
    const auto* in = rgb8.ptr<cv::Vec3b>(y);
    auto* o = out.ptr<cv::Vec3f>(y);
    for (int x = 0; x < rgb8.cols; ++x) o[x] = {table[in[x][0]], table[in[x][1]], table[in[x][2]]};
  }
  return out;
}

}  // namespace ae::calibration
