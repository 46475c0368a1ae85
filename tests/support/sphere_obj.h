// SPDX-License-Identifier: GPL-2.0-or-later
// A closed UV sphere written as an OBJ file: the meshes of the command-line tests' small prints,
// and the three-sphere print those tests (and the daemon's light-log chain) judge under a lamp.
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/paths.h"
#include "tests/support/process.h"

namespace ae::test {

// A closed UV sphere as OBJ (outward, counter-clockwise faces).
inline void write_sphere_obj(const std::filesystem::path& file, double cx, double cy, double cz, double r) {
  std::ofstream out(file);
  const int rings = 24, segments = 48;
  out << "v " << cx << " " << cy << " " << cz + r << "\n";
  for (int i = 1; i < rings; ++i) {
    const double theta = M_PI * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * M_PI * j / segments;
      out << "v " << cx + r * std::sin(theta) * std::cos(phi) << " " << cy + r * std::sin(theta) * std::sin(phi) << " "
          << cz + r * std::cos(theta) << "\n";
    }
  }
  out << "v " << cx << " " << cy << " " << cz - r << "\n";
  const int south = 1 + (rings - 1) * segments + 1;
  auto ring = [&](int i, int j) { return 2 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) out << "f 1 " << ring(1, j) << " " << ring(1, j + 1) << "\n";
  for (int i = 1; i < rings - 1; ++i)
    for (int j = 0; j < segments; ++j) {
      out << "f " << ring(i, j) << " " << ring(i + 1, j) << " " << ring(i + 1, j + 1) << "\n";
      out << "f " << ring(i, j) << " " << ring(i + 1, j + 1) << " " << ring(i, j + 1) << "\n";
    }
  for (int j = 0; j < segments; ++j)
    out << "f " << ring(rings - 1, j) << " " << south << " " << ring(rings - 1, j + 1) << "\n";
}

/// A small print made by `edutainer print2d` at 72 dpi, compensated (the default) for `lights`:
/// skin (magenta, a big sphere), bones (cyan, inside it) and vessels (yellow, to the side); the
/// meshes are written into `dir`, the print folder is `out`.
inline CommandResult make_three_sphere_print(const std::filesystem::path& dir, const std::filesystem::path& out,
                                             const std::string& lights = "wirenboard-mrgb") {
  write_sphere_obj(dir / "outer.obj", 0, 0, 0, 60);
  write_sphere_obj(dir / "inner.obj", -20, 0, 10, 25);
  write_sphere_obj(dir / "side.obj", 25, 0, -25, 20);
  return run_command(quote(executable("edutainer").string()) + " print2d -q --lights " + quote(lights) +
                     " --dpi 72 --layer skin:magenta:" + quote((dir / "outer.obj").string()) +
                     " --layer bones:cyan:" + quote((dir / "inner.obj").string()) +
                     " --layer vessels:yellow:" + quote((dir / "side.obj").string()) + " --out " + quote(out.string()));
}

}  // namespace ae::test
