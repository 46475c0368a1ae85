// SPDX-License-Identifier: GPL-2.0-or-later
// Internal to ae::print: one libharu document whose errors are recorded instead of thrown or
// longjmp'ed, so every stage can turn them into a Status with context.
#pragma once

#include <hpdf.h>

#include <string_view>

#include "firmware_iface/core/result.h"

namespace ae::print {

/// Owns an HPDF_Doc created with an error handler that keeps the first libharu error. libharu
/// returns an error code from the failing call after the handler returns; later calls are
/// checked against the record with check(). Not movable: libharu holds the record's address.
class HpdfDoc {
 public:
  HpdfDoc();
  HpdfDoc(const HpdfDoc&) = delete;
  HpdfDoc& operator=(const HpdfDoc&) = delete;
  ~HpdfDoc();

  [[nodiscard]] HPDF_Doc get() const { return doc_; }

  /// ok() if libharu reported nothing so far, else
  /// "failed to <what>: invalid page size (libharu 0x1054, detail 0)".
  [[nodiscard]] Status check(std::string_view what) const;

 private:
  struct Record {
    HPDF_STATUS code = HPDF_OK;
    HPDF_STATUS detail = 0;
  };
  static void on_error(HPDF_STATUS code, HPDF_STATUS detail, void* user) noexcept;

  Record error_;  // before doc_: HPDF_New may report into it
  HPDF_Doc doc_;
};

}  // namespace ae::print
