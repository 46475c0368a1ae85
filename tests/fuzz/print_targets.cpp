// SPDX-License-Identifier: GPL-2.0-or-later
// Fuzz targets of the print module's readers: what `edutainer verify` reads back from a print
// folder it did not necessarily write (print.pdf). None may crash, hang, trip a sanitizer or
// allocate beyond what the bytes can hold.
#include <opencv2/core.hpp>

#include "pipeline/print/read_cmyk_pdf.h"
#include "tests/fuzz/fuzz_input.h"

namespace ae::fuzz {

void print_cmyk_pdf(Input in) {
  auto image = print::parse_cmyk_pdf_image(as_text(in));
  if (!image.ok()) {
    require(image.error().kind() == ErrorKind::invalid_input && !image.error().message().empty());
    return;
  }
  // An accepted image is 8-bit CMYK and no larger than deflate's 1032:1 could make of the input.
  require(image->type() == CV_8UC4 && !image->empty());
  require(image->total() * 4 <= in.size() * 1032 + 4096);
}

}  // namespace ae::fuzz
