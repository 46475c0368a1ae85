# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(recipe_test SOURCES recipe_test.cpp DEPS ae::recipe)
