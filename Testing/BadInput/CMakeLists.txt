# SPDX-License-Identifier: GPL-3.0-or-later
# The bad-input corpus (corpus.py) through every stage and the chain, each case in a child
# process of its own; it also checks that docs/BAD_INPUT.md says what the stages say.
add_test(NAME BadInput.Corpus COMMAND ${AGS_PVPYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/test_bad_input.py")
set_tests_properties(BadInput.Corpus PROPERTIES
  ENVIRONMENT "PYTHONPATH=${AGS_PYTHON_DIR}"
  FAIL_REGULAR_EXPRESSION "ERROR: ;Traceback"
  TIMEOUT 600)
