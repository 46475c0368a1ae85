// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/mesh/load_meshes.h"

#include <fmt/format.h>

#include "common/parallel/parallel_for.h"
#include "pipeline/mesh/read_mesh.h"
#include "pipeline/mesh/remove_degenerate.h"
#include "pipeline/mesh/weld.h"

namespace ae::mesh {

Result<std::vector<TriMesh>> load_meshes(const std::vector<std::filesystem::path>& files, const LoadOptions& options) {
  std::vector<TriMesh> out(files.size());
  Status st = parallel::parallel_for_status(files.size(), [&](std::size_t i) -> Status {
    auto mesh = read_mesh(files[i]);
    if (!mesh) return mesh.error();
    TriMesh m = std::move(mesh).value();
    if (options.weld) m = weld(m, options.weld_tolerance_mm);
    if (options.remove_degenerate) {
      m = remove_degenerate(m);
      if (m.triangles.empty())
        return fail(fmt::format("failed to load \"{}\": no triangles left after removing degenerate ones",
                                files[i].string()));
    }
    out[i] = std::move(m);
    return ok();
  }, options.threads);
  if (!st) return st.error();
  return out;
}

}  // namespace ae::mesh
