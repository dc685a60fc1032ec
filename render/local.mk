# render/local.mk - mrlg-report: the headless design review.
bin_PROGRAMS += render/mrlg-report
render_mrlg_report_SOURCES = render/mrlg-report.c render/text-out.c render/text-out.h
render_mrlg_report_LDADD = $(MRLG_LIBS)


# libmrlgplot: charts, tables and PDF/PNG pages on cairo + pangocairo; no physics.
noinst_LIBRARIES += render/libmrlgplot.a
render_libmrlgplot_a_CFLAGS = $(AM_CFLAGS) $(CAIRO_CFLAGS)
render_libmrlgplot_a_SOURCES = \
	render/text.c render/text.h \
	render/plot.c render/plot.h \
	render/page.c render/page.h

# What a program drawing with libmrlgplot links, before $(MRLG_LIBS)
# (which supplies mrlg_error).
MRLG_PLOT_LIBS = render/libmrlgplot.a $(CAIRO_LIBS)
