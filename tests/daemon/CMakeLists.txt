# SPDX-License-Identifier: GPL-2.0-or-later
# Tests of the daemon/ modules, one folder each.
ae_add_present_subdirectories(show)
