# SPDX-License-Identifier: GPL-2.0-or-later
# The unfold benchmark needs the unfolder, the packer and the paper mesh (branches unfold, netout,
# papermesh); until they are all in the tree it is not built.
if(TARGET ae::papercraft_unfold AND TARGET ae::papercraft_output AND TARGET ae::papercraft_mesh)
  ae_add_bench(bench_unfold SOURCES bench_unfold.cpp
    DEPS ae::papercraft_unfold ae::papercraft_output ae::papercraft_mesh ae::papercraft_check ae::mesh fmt::fmt)
else()
  message(STATUS "bench_unfold: not built (needs papercraft_unfold, papercraft_output and papercraft_mesh)")
endif()
ae_add_bench(bench_unfold_core SOURCES bench_unfold_core.cpp DEPS ae::papercraft_unfold fmt::fmt)
ae_add_bench(bench_paper_mesh SOURCES bench_paper_mesh.cpp DEPS ae::papercraft_mesh)
