// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/calibration/photo.h"

#include <fmt/format.h>

// jpeglib.h needs size_t and FILE declared before it, and jerror.h follows it.
#include <cstddef>
#include <cstdio>

#include <jpeglib.h>

#include <jerror.h>

#include <array>
#include <cmath>
#include <csetjmp>
#include <cstdlib>
#include <cstring>
#include <exception>

#include "common/files/read_file.h"
#include "pipeline/print/read_png.h"

namespace ae::calibration {
namespace {

// libjpeg reports errors through error_exit, which must not return: it jumps back to the caller
// of libjpeg (no C++ object with a destructor lives in the frames the jump leaves).
struct JpegError {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
  bool truncated;
};

void on_jpeg_error(j_common_ptr info) {
  auto* error = reinterpret_cast<JpegError*>(info->err);
  (*info->err->format_message)(info, error->message);
  std::longjmp(error->jump, 1);
}

// Warnings (extraneous bytes, ...) are not errors, except the end of the data before the image's:
// libjpeg fills the rest with grey, and a truncated photo must not be read as a real one.
void on_jpeg_message(j_common_ptr info, int level) {
  if (level < 0 && info->err->msg_code == JWRN_JPEG_EOF) reinterpret_cast<JpegError*>(info->err)->truncated = true;
}

// The error manager of one libjpeg object: errors jump back to the caller's setjmp.
jpeg_error_mgr* error_manager(JpegError& error) {
  jpeg_error_mgr* mgr = jpeg_std_error(&error.mgr);
  mgr->error_exit = on_jpeg_error;
  mgr->emit_message = on_jpeg_message;
  return mgr;
}

// Where the decoder puts the pixels once it knows the size: width * height * 3 bytes, or null
// to refuse (message filled). Called outside any libjpeg call, so it may allocate.
using PixelSink = unsigned char* (*)(void* context, int width, int height, char* message);

// Returns 0 on success, else fills `message`.
int jpeg_decode(const unsigned char* data, std::size_t size, PixelSink sink, void* context, char* message) {
  jpeg_decompress_struct info{};
  JpegError error{};
  info.err = error_manager(error);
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
  const int width = static_cast<int>(info.output_width), height = static_cast<int>(info.output_height);
  unsigned char* pixels = info.output_components == 3 ? sink(context, width, height, message) : nullptr;
  if (pixels == nullptr) {
    if (info.output_components != 3) std::snprintf(message, JMSG_LENGTH_MAX, "not an RGB image");
    jpeg_destroy_decompress(&info);
    return 1;
  }
  while (info.output_scanline < info.output_height) {
    JSAMPROW row = pixels + static_cast<std::size_t>(info.output_scanline) * static_cast<std::size_t>(width) * 3;
    jpeg_read_scanlines(&info, &row, 1);
  }
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  if (error.truncated) {
    std::snprintf(message, JMSG_LENGTH_MAX, "the file ends before the image does (truncated)");
    return 1;
  }
  return 0;
}

int jpeg_encode(const unsigned char* pixels, int width, int height, int quality, unsigned char** out,
                unsigned long* out_size, char* message) {
  jpeg_compress_struct info{};
  JpegError error{};
  info.err = error_manager(error);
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
  cv::Mat rgb;
  const PixelSink sink = [](void* context, int width, int height, char* message) -> unsigned char* {
    if (width <= 0 || height <= 0 || static_cast<long long>(width) * height > kMaxPhotoPixels) {
      std::snprintf(message, JMSG_LENGTH_MAX, "%d x %d pixels (at most %lld megapixels)", width, height,
                    kMaxPhotoPixels / 1'000'000);
      return nullptr;
    }
    auto* image = static_cast<cv::Mat*>(context);
    try {
      image->create(height, width, CV_8UC3);
    } catch (const std::exception&) {  // no exception may cross libjpeg's frames
      std::snprintf(message, JMSG_LENGTH_MAX, "out of memory for %d x %d pixels", width, height);
      return nullptr;
    }
    return image->data;
  };
  std::array<char, JMSG_LENGTH_MAX> message{};
  if (jpeg_decode(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), sink, &rgb, message.data()) != 0)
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
