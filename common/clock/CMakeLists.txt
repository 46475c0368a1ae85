# SPDX-License-Identifier: GPL-2.0-or-later
# The shared clock interface, the real steady clock and the fake clock for tests.
ae_add_module(common_clock HEADER_ONLY)
