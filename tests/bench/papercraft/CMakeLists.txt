# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_bench(bench_unfold_core SOURCES bench_unfold_core.cpp DEPS ae::papercraft_unfold fmt::fmt)
