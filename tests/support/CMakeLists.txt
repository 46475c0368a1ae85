# SPDX-License-Identifier: GPL-2.0-or-later
# The helpers every test uses, tested themselves (the peer check must be able to fail).
ae_add_test(support_test SOURCES support_test.cpp LABELS support TIMEOUT 60)
