// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer verify DIR` on an unfold or papercraft folder (one with net.obj): the net is read back
// from its own files (paper.obj, net.obj, net-N.svg; read_net_files), checked by the independent
// net checker, and then report.json's claims are held against what was measured, together with
// net.pdf's page count and page size. A report that says 0 overlaps while the files overlap fails.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "firmware_iface/core/result.h"
#include "pipeline/papercraft/net_check.h"

namespace ae::app {

/// The file that makes a folder a net folder for verify.
inline constexpr std::string_view kNetObjFile = "net.obj";

struct NetVerifyOutcome {
  papercraft::NetCheck check;         ///< measured from the files
  std::vector<std::string> failures;  ///< the check's problems, then the files' and the report's disagreements
  std::string summary;                ///< one line per figure, for the terminal
  bool pass = false;
};

/// A PDF's pages as verify sees them: count and each page's MediaBox size in points. Not a PDF
/// reader: it knows the plain-text dictionaries our writer (libharu) gives; errors say what is missing.
struct PdfPages {
  int count = 0;
  std::vector<std::array<double, 2>> sizes_pt;  ///< per /MediaBox found, width and height
};
[[nodiscard]] Result<PdfPages> parse_pdf_pages(std::string_view pdf);

/// @return the outcome (failed checks are an outcome), or an error when DIR is not a net folder or
///         a file cannot be read or parsed (naming the file and line)
[[nodiscard]] Result<NetVerifyOutcome> verify_net_dir(const std::filesystem::path& dir);

}  // namespace ae::app
