# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_present_subdirectories(show api service)
