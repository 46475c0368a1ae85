# SPDX-License-Identifier: GPL-2.0-or-later
# edutainerd: the show engine (show), its HTTP API (api), the service around them (service).
ae_add_present_subdirectories(show api service)
