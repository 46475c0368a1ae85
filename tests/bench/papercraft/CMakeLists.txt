# SPDX-License-Identifier: GPL-2.0-or-later
# The unfold benchmark: unfold + pack + check on icospheres and the pelvis paper mesh.
ae_add_bench(bench_unfold SOURCES bench_unfold.cpp
  DEPS ae::papercraft_unfold ae::papercraft_output ae::papercraft_mesh ae::papercraft_check ae::mesh fmt::fmt)
ae_add_bench(bench_unfold_core SOURCES bench_unfold_core.cpp DEPS ae::papercraft_unfold fmt::fmt)
ae_add_bench(bench_paper_mesh SOURCES bench_paper_mesh.cpp DEPS ae::papercraft_mesh)
