// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer chart`, `calibrate` and `photocheck` as plain functions (flags in, text out, exit
// code back), like commands.h: 0 ok, 1 failure, 2 usage or input error, 3 check failed.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace ae::cli {

struct ChartFlags {
  std::string out;          // output folder
  std::string page = "A4";  // A4 | A3 | Letter
  int dpi = 300;
};

struct CalibrateFlags {
  std::vector<std::string> photos;  // the light of each is decided from the photo
  std::vector<std::string> lights;  // NAME=PHOTO: the light is given (red, green, blue or a light name)
  std::string out;                  // the ink file
};

struct PhotocheckFlags {
  std::string print_dir;
  std::string photo;
  std::string light;  // red | green | blue | a coloured light's name
  std::optional<double> min_iou, max_leak;
};

/// `edutainer chart`: chart.pdf (DeviceCMYK, K = 0), chart.png and chart.json in `out`.
[[nodiscard]] int run_chart_command(const ChartFlags& flags, std::ostream& out, std::ostream& err);

/// `edutainer calibrate`: the fitted lights to flags.out; a table of them on `out`.
[[nodiscard]] int run_calibrate_command(const CalibrateFlags& flags, std::ostream& out, std::ostream& err);

/// `edutainer photocheck`: figures on `out`; 3 when the photo shows the print failing.
[[nodiscard]] int run_photocheck_command(const PhotocheckFlags& flags, std::ostream& out, std::ostream& err);

}  // namespace ae::cli
