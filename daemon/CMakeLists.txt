# SPDX-License-Identifier: GPL-2.0-or-later
# The light-show daemon edutainerd: show/ (the pure engine), api/, service/ and the thin main.
ae_add_present_subdirectories(show api service cli)
