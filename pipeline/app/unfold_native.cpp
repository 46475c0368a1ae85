// SPDX-License-Identifier: GPL-2.0-or-later
// The one place the unfold run meets the unfolder (contract section B: papercraft::unfold and
// papercraft::check_unfoldable in library papercraft_unfold).
#include "pipeline/app/unfold.h"
#include "pipeline/papercraft/unfold.h"

namespace ae::app {

Unfolder native_unfolder() {
  return {[](const mesh::TriMesh& paper) { return papercraft::check_unfoldable(paper); },
          [](const mesh::TriMesh& paper, const UnfoldRun& run) {
            papercraft::UnfoldOptions options;
            options.sheet = run.sheet;
            options.tab_mm = run.tab_mm;
            options.single_piece = run.single_piece;
            options.time_budget_s = run.time_budget_s;
            return papercraft::unfold(paper, options);
          }};
}

}  // namespace ae::app
