# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_bench(bench_render SOURCES bench_render.cpp DEPS ae::render ae::mesh opencv::imgcodecs)
