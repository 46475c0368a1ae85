# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_bench(bench_paper_mesh SOURCES bench_paper_mesh.cpp DEPS ae::papercraft_mesh)
