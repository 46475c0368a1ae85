# SPDX-License-Identifier: GPL-2.0-or-later
# Cross-cutting helpers every area may use, each done once: exit codes, the config reader, the
# whole-file reader, the parallel-for, the clock. Depends on the standard library, fmt and
# toml++ only (and firmware_iface/core for ae::Result).
ae_add_module(common HEADER_ONLY DEPS ae::firmware_iface)
ae_add_present_subdirectories(config files parallel clock)
