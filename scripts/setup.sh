#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# Install the Debian 12 packages the project needs (idempotent; apt-get as root), then configure
# and build. Usage: scripts/setup.sh [BUILD_DIR] [extra cmake arguments...]
# Nothing is downloaded at build or run time beyond these Debian packages.
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${1:-"$here/build"}
shift || true

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config clang libclang-rt-14-dev
  # scripts/lint.sh: layout and static checks of changed files
  clang-format clang-tidy
  ccache  # scripts/test.sh: the option builds reuse the main build's objects
  # pipeline: meshes, offscreen GL, images, PDF, recipes, CLI
  libopenmesh-dev libosmesa6-dev libopencv-dev libhpdf-dev zlib1g-dev libpng-dev
  libtomlplusplus-dev nlohmann-json3-dev libcli11-dev libfmt-dev libeigen3-dev
  libjpeg-dev  # phone photos of the calibration chart and of prints (pipeline/calibration)
  libpugixml-dev  # the XML of .vtp meshes and of .inv3 property lists (pipeline/mesh, pipeline/volume)
  # papercraft: closest points on the structures (CGAL's AABB tree, header-only; brings GMP, MPFR,
  # Boost), exact polygon overlap on an integer grid (Clipper)
  libcgal-dev libpolyclipping-dev
  # lights: transports
  libhidapi-dev libusb-1.0-0-dev libmodbus-dev
  libola-dev ola  # DMX/sACN/Art-Net nodes through the Open Lighting Architecture (ola: address, olad in tests)
  # daemon: systemd notify and watchdog, the HTTP API and staff page
  libsystemd-dev libcpp-httplib-dev
  # tests and third-party peers for interoperability tests
  libgtest-dev libgmock-dev googletest python3-pymodbus mbpoll socat
  # pymodbus.client and pymodbus.server import serial_asyncio: only a Recommends of python3-pymodbus,
  # which --no-install-recommends leaves out
  python3-serial-asyncio
  # the staff page is tested in a real headless browser
  chromium chromium-driver python3-selenium
  # the built-in example: a head CT with bone and skin surfaces
  invesalius-examples
  # tools the tests and docs use to look at outputs
  poppler-utils
)
# The benchmarks' side-by-side comparison with the seed paper's VTK stack (not needed for tests).
if [[ ${AE_SETUP_BENCH:-0} == 1 ]]; then
  packages+=(python3-vtk9 python3-numpy xvfb xauth)  # numpy: the VTK script multiplies its renders
  packages+=(blender)  # the unfold benchmark runs Blender's Export Paper Model add-on side by side
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
  if [[ $(id -u) -ne 0 ]]; then
    echo "setup: run as root (or install these packages yourself): ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all Debian packages present"
fi

# The group that the generated udev rule (configs/udev/70-edutainer-lights.rules) gives the lights to.
if [[ $(id -u) -eq 0 ]] && ! getent group edutainer-lights > /dev/null; then
  groupadd --system edutainer-lights && echo "setup: created the system group edutainer-lights"
fi

jobs=$(nproc)
cmake -S "$here" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@"
cmake --build "$build_dir" -j "$jobs"
echo "setup: built in $build_dir"
