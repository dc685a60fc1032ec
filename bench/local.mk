# bench/local.mk - make bench: timing and accuracy figures of the impact engine.
# Built with the tests (so it stays warning-free), run only by `make bench`.
check_PROGRAMS += bench/mrlg-bench
bench_mrlg_bench_SOURCES = bench/bench.c
bench_mrlg_bench_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/tests
bench_mrlg_bench_LDADD = $(MRLG_LIBS)

bench: bench/mrlg-bench$(EXEEXT)
	./bench/mrlg-bench$(EXEEXT)
.PHONY: bench

# The full design review of the I-23 case (PDF + XLSX, every impact) against 1 s.
EXTRA_DIST += bench/bench-report.sh
if MRLG_REPORT
bench-report: render/mrlg-report$(EXEEXT)
	$(SHELL) $(srcdir)/bench/bench-report.sh render/mrlg-report$(EXEEXT)
bench: bench-report
.PHONY: bench-report
endif
