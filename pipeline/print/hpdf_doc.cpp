// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/print/hpdf_doc.h"

#include <fmt/format.h>

namespace ae::print {

namespace {

const char* hpdf_error_name(HPDF_STATUS code) {
  switch (code) {
    case HPDF_FAILD_TO_ALLOC_MEM: return "out of memory";
    case HPDF_FILE_IO_ERROR: return "file i/o error";
    case HPDF_FILE_OPEN_ERROR: return "cannot open file";
    case HPDF_INVALID_COLOR_SPACE: return "invalid colour space";
    case HPDF_INVALID_IMAGE: return "invalid image";
    case HPDF_INVALID_PARAMETER: return "invalid parameter";
    case HPDF_PAGE_INVALID_SIZE: return "invalid page size";
    case HPDF_PAGE_INVALID_FONT_SIZE: return "invalid font size";
    case HPDF_PAGE_INVALID_GMODE: return "drawing call in the wrong graphics mode";
    case HPDF_REAL_OUT_OF_RANGE: return "number out of range";
    case HPDF_STRING_OUT_OF_RANGE: return "string too long";
    case HPDF_INVALID_FONT_NAME: return "unknown font";
    case HPDF_INVALID_ENCODING_NAME: return "unknown encoding";
    default: return "libharu error";
  }
}

}  // namespace

HpdfDoc::HpdfDoc() : doc_{HPDF_New(&HpdfDoc::on_error, &error_)} {}

HpdfDoc::~HpdfDoc() {
  if (doc_ != nullptr) HPDF_Free(doc_);
}

void HpdfDoc::on_error(HPDF_STATUS code, HPDF_STATUS detail, void* user) noexcept {
  auto* record = static_cast<Record*>(user);
  if (record->code == HPDF_OK) {
    record->code = code;
    record->detail = detail;
  }
}

Status HpdfDoc::check(std::string_view what) const {
  if (doc_ == nullptr) return fail(fmt::format("failed to {}: libharu could not create a document", what));
  if (error_.code == HPDF_OK) return ok();
  return fail(fmt::format("failed to {}: {} (libharu 0x{:04X}, detail {})", what, hpdf_error_name(error_.code),
                          static_cast<unsigned>(error_.code), static_cast<unsigned>(error_.detail)));
}

}  // namespace ae::print
