// SPDX-License-Identifier: GPL-2.0-or-later
// Analytic test geometry for the renderer tests: icospheres (tests/support/icosphere.h).
#pragma once

#include "tests/support/icosphere.h"

namespace ae::render::test {

using ae::test::icosphere;

}  // namespace ae::render::test
