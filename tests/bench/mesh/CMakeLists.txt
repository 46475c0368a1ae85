# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_bench(bench_mesh SOURCES bench_mesh.cpp DEPS ae::mesh fmt::fmt)
