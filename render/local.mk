# render/local.mk - mrlg-report: the headless design review.
bin_PROGRAMS += render/mrlg-report
render_mrlg_report_SOURCES = render/mrlg-report.c render/text-out.c render/text-out.h
render_mrlg_report_LDADD = $(MRLG_LIBS)
