# tests/fuzz/local.mk - the fuzz harness of the case reader, --set and the
# design flow: a replay of its corpus that make check runs, and `make fuzz`.
check_PROGRAMS += tests/fuzz/fuzz-replay
tests_fuzz_fuzz_replay_SOURCES = tests/fuzz/replay.c tests/fuzz/harness.c tests/fuzz/harness.h \
	tests/check.h
tests_fuzz_fuzz_replay_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/tests
tests_fuzz_fuzz_replay_LDADD = $(MRLG_LIBS)
TESTS += tests/fuzz/fuzz-replay
EXTRA_DIST += tests/fuzz/fuzz-case.c tests/fuzz/case.dict tests/fuzz/measure.dict tests/fuzz/README.md \
	tests/fuzz/corpus tests/fuzz/corpus-curves tests/fuzz/corpus-dist tests/fuzz/corpus-measure \
	tests/fuzz/crashes

# make fuzz [FUZZ_SECONDS=n] [FUZZ_TARGETS="read curves dist measure flow"] [FUZZ_CC=clang-14]
# [FUZZ_EXTRA=flags]: build the libFuzzer targets with the engine compiled in
# (with ASan and UBSan; inih and udunits2 are linked as they are) and run each
# in turn for FUZZ_SECONDS on a copy of its corpus:
#   read    the case reader, --set and the round trip (no design flow)
#   curves  the steel and fluid curve readers alone (corpus-curves/)
#   dist    a survey's distribution parser alone, "KEY=DIST" (corpus-dist/)
#   measure the measured-data (rig CSV) reader alone, with its noise and
#           touchdown (corpus-measure/)
#   flow    all of it and the whole design flow, about 60 impacts an input
# New findings land in tests/fuzz/artifacts/<target>/; copy each to
# tests/fuzz/crashes/ (curves, dist, measure: their corpus-*/) once it is
# fixed.  See
# tests/fuzz/README.md.
FUZZ_CC = clang
FUZZ_SECONDS = 60
FUZZ_TARGETS = read curves dist measure flow
FUZZ_FLAGS = -timeout=10 -rss_limit_mb=2048 -max_len=16384
FUZZ_EXTRA =
FUZZ_CFLAGS = -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
	-fno-omit-frame-pointer
FUZZ_SRCS = $(filter %.c,$(src_libmrlg_a_SOURCES)) tests/fuzz/harness.c \
	tests/fuzz/fuzz-case.c
FUZZ_DEPS = $(FUZZ_SRCS:%=$(srcdir)/%) $(srcdir)/tests/fuzz/harness.h src/builtin-data.c config.h
FUZZ_BUILD = $(MKDIR_P) tests/fuzz && $(FUZZ_CC) $(FUZZ_CFLAGS) $(DEFS) \
	-I$(top_builddir) $(AM_CPPFLAGS) $(GSL_CFLAGS) $(INIH_CFLAGS) $(UDUNITS_CFLAGS) \
	-o $@ $(FUZZ_SRCS:%=$(srcdir)/%) src/builtin-data.c \
	$(GSL_LIBS) $(INIH_LIBS) $(UDUNITS_LIBS) $(LIBS)

# One binary per target: the same harness with another entry.
tests/fuzz/fuzz-flow: $(FUZZ_DEPS)
	$(AM_V_CCLD)$(FUZZ_BUILD) -DFUZZ_ENTRY=fuzz_one
tests/fuzz/fuzz-read: $(FUZZ_DEPS)
	$(AM_V_CCLD)$(FUZZ_BUILD) -DFUZZ_ENTRY=fuzz_case_only
tests/fuzz/fuzz-curves: $(FUZZ_DEPS)
	$(AM_V_CCLD)$(FUZZ_BUILD) -DFUZZ_ENTRY=fuzz_curves
tests/fuzz/fuzz-dist: $(FUZZ_DEPS)
	$(AM_V_CCLD)$(FUZZ_BUILD) -DFUZZ_ENTRY=fuzz_dist
tests/fuzz/fuzz-measure: $(FUZZ_DEPS)
	$(AM_V_CCLD)$(FUZZ_BUILD) -DFUZZ_ENTRY=fuzz_measure

# Each target's seed corpus (the case files and crashes, or the curves) is
# copied to $(FUZZ_CORPUS)/<target>, which the run grows.
FUZZ_CORPUS = tests/fuzz/run-corpus
fuzz: $(FUZZ_TARGETS:%=tests/fuzz/fuzz-%)
	@for t in $(FUZZ_TARGETS); do \
	    dict=case.dict; \
	    case $$t in read|flow) seed="corpus crashes";; curves) seed=corpus-curves;; dist) seed=corpus-dist;; \
	    measure) seed=corpus-measure dict=measure.dict;; \
	    *) echo "make fuzz: no target $$t" >&2; exit 1;; esac; \
	    corpus=$(FUZZ_CORPUS)/$$t; $(MKDIR_P) $$corpus tests/fuzz/artifacts/$$t; \
	    for d in $$seed; do cp $(srcdir)/tests/fuzz/$$d/* $$corpus/ 2>/dev/null; done; \
	    echo "== fuzz $$t for $(FUZZ_SECONDS) s"; \
	    tests/fuzz/fuzz-$$t $(FUZZ_FLAGS) $(FUZZ_EXTRA) -max_total_time=$(FUZZ_SECONDS) \
	        -dict=$(srcdir)/tests/fuzz/$$dict -artifact_prefix=tests/fuzz/artifacts/$$t/ \
	        $$corpus || exit 1; \
	done
.PHONY: fuzz

CLEANFILES += tests/fuzz/fuzz-flow tests/fuzz/fuzz-read tests/fuzz/fuzz-curves tests/fuzz/fuzz-dist \
	tests/fuzz/fuzz-measure
clean-local: clean-fuzz
clean-fuzz:
	rm -rf $(FUZZ_CORPUS)
.PHONY: clean-fuzz
