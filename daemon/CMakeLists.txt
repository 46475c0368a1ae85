# SPDX-License-Identifier: GPL-2.0-or-later
# edutainerd: the show (ae_show), its HTTP API (ae_daemon_api), the service and its thin main.
ae_add_present_subdirectories(show api service)
