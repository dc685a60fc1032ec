# bench/local.mk - make bench: timing and accuracy figures of the impact engine.
# Built with the tests (so it stays warning-free), run only by `make bench`.
check_PROGRAMS += bench/mrlg-bench
bench_mrlg_bench_SOURCES = bench/bench.c
bench_mrlg_bench_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/tests
bench_mrlg_bench_LDADD = $(MRLG_LIBS)

bench: bench/mrlg-bench$(EXEEXT)
	./bench/mrlg-bench$(EXEEXT)
.PHONY: bench
