# tests/local.mk - the test suite; every test speaks TAP.
check_PROGRAMS += tests/test-valve
tests_test_valve_SOURCES = tests/test-valve.c tests/check.h
tests_test_valve_LDADD = $(MRLG_LIBS)
TESTS += tests/test-valve

check_PROGRAMS += tests/test-sizing tests/test-case
tests_test_sizing_SOURCES = tests/test-sizing.c tests/check.h
tests_test_sizing_LDADD = $(MRLG_LIBS)
tests_test_case_SOURCES = tests/test-case.c tests/check.h
tests_test_case_LDADD = $(MRLG_LIBS)
TESTS += tests/test-sizing tests/test-case tests/test-case-errors.sh
EXTRA_DIST += tests/tap.sh tests/test-case-errors.sh

TESTS += tests/test-adversarial.sh
EXTRA_DIST += tests/test-adversarial.sh
