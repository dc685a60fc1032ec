# tests/local.mk - the test suite; every test speaks TAP.
check_PROGRAMS += tests/test-valve
tests_test_valve_SOURCES = tests/test-valve.c tests/check.h
tests_test_valve_LDADD = $(MRLG_LIBS)
TESTS += tests/test-valve

check_PROGRAMS += tests/test-impact
tests_test_impact_SOURCES = tests/test-impact.c tests/check.h
tests_test_impact_LDADD = $(MRLG_LIBS)
TESTS += tests/test-impact

check_PROGRAMS += tests/test-sweep
tests_test_sweep_SOURCES = tests/test-sweep.c tests/check.h
tests_test_sweep_LDADD = $(MRLG_LIBS)
TESTS += tests/test-sweep
