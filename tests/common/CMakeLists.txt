# SPDX-License-Identifier: GPL-2.0-or-later
# Tests of the common/ modules, one folder each.
ae_add_present_subdirectories(config files parallel clock)
