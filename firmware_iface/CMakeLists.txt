# SPDX-License-Identifier: GPL-2.0-or-later
# Pure wire protocols and the abstract links: the standard library only, no I/O.
ae_add_module(firmware_iface HEADER_ONLY)
