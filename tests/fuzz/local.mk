# tests/fuzz/local.mk - the fuzz harness of the case reader, --set and the
# design flow: a replay of its corpus that make check runs, and `make fuzz`.
check_PROGRAMS += tests/fuzz/fuzz-replay
tests_fuzz_fuzz_replay_SOURCES = tests/fuzz/replay.c tests/fuzz/harness.c tests/fuzz/harness.h \
	tests/check.h
tests_fuzz_fuzz_replay_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/tests
tests_fuzz_fuzz_replay_LDADD = $(MRLG_LIBS)
TESTS += tests/fuzz/fuzz-replay
EXTRA_DIST += tests/fuzz/fuzz-case.c tests/fuzz/case.dict tests/fuzz/README.md \
	tests/fuzz/corpus tests/fuzz/crashes

# make fuzz [FUZZ_SECONDS=n] [FUZZ_CC=clang-14] [FUZZ_EXTRA=flags]: build
# the libFuzzer target with the engine compiled in (with ASan and UBSan;
# inih and udunits2 are linked as they are) and run it on a copy of the
# corpus.  New findings land in tests/fuzz/artifacts/; copy each to
# tests/fuzz/crashes/ once it is fixed.  See tests/fuzz/README.md.
FUZZ_CC = clang
FUZZ_SECONDS = 60
FUZZ_FLAGS = -timeout=10 -rss_limit_mb=2048 -max_len=16384
FUZZ_EXTRA =
FUZZ_CFLAGS = -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
	-fno-omit-frame-pointer
FUZZ_SRCS = $(filter %.c,$(src_libmrlg_a_SOURCES)) tests/fuzz/harness.c \
	tests/fuzz/fuzz-case.c
FUZZ_CORPUS = tests/fuzz/run-corpus

tests/fuzz/fuzz-case: $(FUZZ_SRCS:%=$(srcdir)/%) $(srcdir)/tests/fuzz/harness.h \
    src/builtin-data.c config.h
	$(AM_V_CCLD)$(MKDIR_P) tests/fuzz && $(FUZZ_CC) $(FUZZ_CFLAGS) $(DEFS) \
	    -I$(top_builddir) $(AM_CPPFLAGS) $(GSL_CFLAGS) $(INIH_CFLAGS) $(UDUNITS_CFLAGS) \
	    -o $@ $(FUZZ_SRCS:%=$(srcdir)/%) src/builtin-data.c \
	    $(GSL_LIBS) $(INIH_LIBS) $(UDUNITS_LIBS) $(LIBS)

fuzz: tests/fuzz/fuzz-case
	$(MKDIR_P) $(FUZZ_CORPUS) tests/fuzz/artifacts
	cp $(srcdir)/tests/fuzz/corpus/* $(FUZZ_CORPUS)/
	-cp $(srcdir)/tests/fuzz/crashes/* $(FUZZ_CORPUS)/ 2>/dev/null
	tests/fuzz/fuzz-case $(FUZZ_FLAGS) $(FUZZ_EXTRA) -max_total_time=$(FUZZ_SECONDS) \
	    -dict=$(srcdir)/tests/fuzz/case.dict -artifact_prefix=tests/fuzz/artifacts/ \
	    $(FUZZ_CORPUS)
.PHONY: fuzz

CLEANFILES += tests/fuzz/fuzz-case
clean-local: clean-fuzz
clean-fuzz:
	rm -rf $(FUZZ_CORPUS)
.PHONY: clean-fuzz
