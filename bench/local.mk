# bench/local.mk - make bench: timing and accuracy figures of the impact engine.
# Built with the tests (so it stays warning-free), run only by `make bench`.
check_PROGRAMS += bench/mrlg-bench
bench_mrlg_bench_SOURCES = bench/bench.c bench/bench-util.c bench/bench-util.h
bench_mrlg_bench_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/tests
bench_mrlg_bench_LDADD = $(MRLG_LIBS)

# The full design review of the I-23 case (PDF + XLSX, every impact), with
# the report only.
EXTRA_DIST += bench/bench-report.sh
BENCH_MORE = bench-fit
if MRLG_REPORT
BENCH_MORE += bench-report
endif
# mrlg-survey: start, first sample, 10^6 landings, cost, bytes on 1 and 2 threads.
EXTRA_DIST += bench/bench-survey.sh
BENCH_MORE += bench-survey
bench-survey: render/mrlg-survey$(EXEEXT)
	$(SHELL) $(srcdir)/bench/bench-survey.sh render/mrlg-survey$(EXEEXT)
.PHONY: bench-survey
bench: bench/mrlg-bench$(EXEEXT) $(BENCH_MORE)
	./bench/mrlg-bench$(EXEEXT) $(srcdir)/templates/far23-example.ini
bench-report: render/mrlg-report$(EXEEXT)
	$(SHELL) $(srcdir)/bench/bench-report.sh render/mrlg-report$(EXEEXT)
.PHONY: bench bench-report

# --fit: a three-parameter fit to one synthetic drop (target 1 s) and to three (3 s).
check_PROGRAMS += bench/mrlg-bench-fit
bench_mrlg_bench_fit_SOURCES = bench/bench-fit.c bench/bench-util.c bench/bench-util.h \
	tests/synth.h
bench_mrlg_bench_fit_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/tests
bench_mrlg_bench_fit_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS)
bench_mrlg_bench_fit_LDADD = $(MRLG_LIBS)
bench-fit: bench/mrlg-bench-fit$(EXEEXT)
	./bench/mrlg-bench-fit$(EXEEXT)
.PHONY: bench-fit
