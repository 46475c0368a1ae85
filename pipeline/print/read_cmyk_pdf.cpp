// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/print/read_cmyk_pdf.h"
#include "common/files/read_file.h"

#include <charconv>
#include <cstdint>
#include <string>
#include <system_error>

#include <fmt/format.h>
#include <zlib.h>

namespace ae::print {

namespace {

Error bad(const std::string& what) { return fail(ErrorKind::invalid_input, "failed to read the pdf image: " + what); }

bool is_space(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t' || c == '\f' || c == '\0'; }
bool is_delimiter(char c) {
  return is_space(c) || c == '/' || c == '[' || c == ']' || c == '<' || c == '>' || c == '(' || c == ')';
}

// The position just after `key` as a whole name in `dict` ("/Width" but not "/WidthX"), or npos.
std::size_t find_key(std::string_view dict, std::string_view key) {
  for (std::size_t at = dict.find(key); at != std::string_view::npos; at = dict.find(key, at + 1)) {
    const std::size_t end = at + key.size();
    if (end == dict.size() || is_delimiter(dict[end])) return end;
  }
  return std::string_view::npos;
}

std::string_view skip_space(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size() && is_space(s[i])) ++i;
  return s.substr(i);
}

Result<int> int_value(std::string_view dict, std::string_view key) {
  const std::size_t at = find_key(dict, key);
  if (at == std::string_view::npos) return bad(fmt::format("the image has no {}", key));
  const std::string_view rest = skip_space(dict.substr(at));
  long long v = 0;
  const auto [end, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), v);
  if (ec != std::errc() || end == rest.data()) return bad(fmt::format("the image's {} is not a number", key));
  if (v < 1 || v > kMaxPdfImageSide) return bad(fmt::format("the image's {} {} is outside 1..{}", key, v, kMaxPdfImageSide));
  return static_cast<int>(v);
}

// The name after `key`, or inside the array after it ("[ /FlateDecode ]"): "/DeviceCMYK".
std::string_view name_value(std::string_view dict, std::string_view key) {
  const std::size_t at = find_key(dict, key);
  if (at == std::string_view::npos) return {};
  std::string_view rest = skip_space(dict.substr(at));
  if (!rest.empty() && rest.front() == '[') rest = skip_space(rest.substr(1));
  if (rest.empty() || rest.front() != '/') return {};
  std::size_t n = 1;
  while (n < rest.size() && !is_delimiter(rest[n])) ++n;
  return rest.substr(0, n);
}

// Inflate exactly `expected` bytes from `data` into `out` (never more), then require the end of
// the zlib stream.
Status inflate_exactly(std::string_view data, std::uint8_t* out, std::size_t expected) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) return bad("zlib could not start");
  std::size_t in_done = 0, out_done = 0;
  int rc = Z_OK;
  while (rc == Z_OK) {
    const std::size_t in_chunk = std::min<std::size_t>(data.size() - in_done, 1U << 30);
    const std::size_t out_chunk = std::min<std::size_t>(expected - out_done, 1U << 30);
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data() + in_done));
    z.avail_in = static_cast<uInt>(in_chunk);
    std::uint8_t spare = 0;  // room for one byte too many: a stream longer than the image is wrong
    z.next_out = out_chunk > 0 ? out + out_done : &spare;
    z.avail_out = out_chunk > 0 ? static_cast<uInt>(out_chunk) : 1U;
    rc = inflate(&z, Z_NO_FLUSH);
    in_done += in_chunk - z.avail_in;
    if (out_chunk > 0) {
      out_done += out_chunk - z.avail_out;
    } else if (z.avail_out == 0) {
      inflateEnd(&z);
      return bad(fmt::format("the image stream holds more than the {} bytes of its size", expected));
    }
    if (rc == Z_BUF_ERROR && in_done == data.size()) break;  // input ran out
    if (rc == Z_BUF_ERROR) rc = Z_OK;                      // only the chunking stalled it
  }
  inflateEnd(&z);
  if (rc == Z_STREAM_END && out_done == expected) return ok();
  if (rc == Z_STREAM_END) return bad(fmt::format("the image stream holds {} of its {} bytes", out_done, expected));
  if (rc == Z_DATA_ERROR) return bad("the image stream is corrupt");
  return bad(fmt::format("the image stream is truncated after {} of its {} bytes", out_done, expected));
}

}  // namespace

Result<cv::Mat> parse_cmyk_pdf_image(std::string_view pdf) {
  if (pdf.substr(0, 5) != "%PDF-") return bad("not a pdf file (no %PDF- header)");
  constexpr std::string_view kImage = "/Subtype /Image";
  const std::size_t at = pdf.find(kImage);
  if (at == std::string_view::npos) return bad("the pdf has no image");
  if (pdf.find(kImage, at + kImage.size()) != std::string_view::npos) return bad("the pdf has more than one image");
  const std::size_t open = pdf.rfind("<<", at);
  const std::size_t kw = pdf.find("stream", at);
  if (open == std::string_view::npos || kw == std::string_view::npos) return bad("the image has no stream");
  const std::string_view dict = pdf.substr(open, kw - open);
  if (dict.find(">>") == std::string_view::npos) return bad("the image dictionary is not closed");

  auto width = int_value(dict, "/Width");
  if (!width) return width.error();
  auto height = int_value(dict, "/Height");
  if (!height) return height.error();
  auto bits = int_value(dict, "/BitsPerComponent");
  if (!bits) return bits.error();
  if (*bits != 8) return bad(fmt::format("the image has {} bits per component, not 8", *bits));
  if (const auto space = name_value(dict, "/ColorSpace"); space != "/DeviceCMYK")
    return bad(fmt::format("the image is not /DeviceCMYK (it is \"{}\")", space));
  if (const auto filter = name_value(dict, "/Filter"); filter != "/FlateDecode")
    return bad(fmt::format("the image is not Flate compressed (filter \"{}\")", filter));

  std::size_t body = kw + 6;
  if (pdf.substr(body, 2) == "\r\n") {
    body += 2;
  } else if (pdf.substr(body, 1) == "\n") {
    body += 1;
  } else {
    return bad("the image stream has no line end after \"stream\"");
  }
  const std::size_t bytes = static_cast<std::size_t>(*width) * static_cast<std::size_t>(*height) * 4;
  // Deflate expands at most 1032:1, so a size the stream cannot hold is refused before the
  // image is allocated (a hostile header claiming 32768 x 32768 px would ask for 4 GiB).
  constexpr std::size_t kMaxDeflateRatio = 1032;
  if (bytes / kMaxDeflateRatio > pdf.size() - body)
    return bad(fmt::format("the image claims {} x {} px, more than its {} stream bytes can hold", *width, *height,
                           pdf.size() - body));
  cv::Mat image(*height, *width, CV_8UC4);
  AE_TRY(inflate_exactly(pdf.substr(body), image.data, bytes),
         fmt::format("failed to read the pdf's {} x {} cmyk image", *width, *height));
  return image;
}

Result<cv::Mat> read_cmyk_pdf_image(const std::filesystem::path& file) {
  // read_file names a FIFO or a folder without opening it (opening a FIFO would wait for a writer).
  auto read = files::read_file(file, kMaxPdfBytes);
  if (!read) return read.error();
  const std::string& bytes = *read;
  auto image = parse_cmyk_pdf_image(bytes);
  if (!image) return image.error().context(fmt::format("failed to read \"{}\"", file.string()));
  return image;
}

}  // namespace ae::print
