// SPDX-License-Identifier: GPL-2.0-or-later
// The one place the unfold run meets the unfolder (contract section B: papercraft::unfold and
// papercraft::check_unfoldable in library papercraft_unfold).
#include "pipeline/app/unfold.h"

namespace ae::app {

Unfolder native_unfolder() {
  // SEAM: until branch `unfold` is merged this build has no unfolder; wire papercraft::unfold here.
  const auto missing = [] {
    return fail("this build has no unfolder (pipeline/papercraft/unfold.h, library papercraft_unfold, is not linked)");
  };
  return {[missing](const mesh::TriMesh&) -> Status { return missing(); },
          [missing](const mesh::TriMesh&, const UnfoldRun&) -> Result<papercraft::Net> { return missing(); }};
}

}  // namespace ae::app
