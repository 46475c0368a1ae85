# SPDX-License-Identifier: GPL-2.0-or-later
# Real transports, the device model, and the bring-up CLI; later the show engine and daemon.
ae_add_present_subdirectories(transport devices show daemon cli)
