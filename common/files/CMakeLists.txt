# SPDX-License-Identifier: GPL-2.0-or-later
# The one whole-file reader (read_file: what a path is, size limit, one message form).
ae_add_module(common_files SOURCES read_file.cpp DEPS fmt::fmt ae::firmware_iface)
