# render/local.mk - mrlg-report: the headless design review (not built with
# --without-report: no cairo, pango or libxlsxwriter then).
if MRLG_REPORT

# libmrlgplot: charts, tables and PDF/PNG pages on cairo + pangocairo; no physics.
noinst_LIBRARIES += render/libmrlgplot.a
render_libmrlgplot_a_CFLAGS = $(AM_CFLAGS) $(CAIRO_CFLAGS)
render_libmrlgplot_a_SOURCES = \
	render/text.c render/text.h \
	render/plot.c render/plot.h render/plot-int.h \
	render/plot-ticks.c render/plot-draw.c render/plot-thin.c render/plot-place.c render/plot-contour.c \
	render/page-table.c render/page-table.h \
	render/page.c render/page.h

# What a program drawing with libmrlgplot links, before $(MRLG_LIBS)
# (which supplies mrlg_error).
MRLG_PLOT_LIBS = render/libmrlgplot.a $(CAIRO_LIBS)

# mrlg-report: the review program; its files each do one job (see each file's top).
bin_PROGRAMS += render/mrlg-report
# Everything of mrlg-report but its main, as a library, so that tests can
# build the report's figures and pages as the program does.
noinst_LIBRARIES += render/libmrlgreport.a
render_libmrlgreport_a_CFLAGS = $(AM_CFLAGS) $(CAIRO_CFLAGS) $(XLSX_CFLAGS)
render_libmrlgreport_a_SOURCES = \
	render/options.c render/options.h \
	render/opt-table.c render/opt-table.h \
	render/progress.c render/progress.h \
	render/stop-signals.c render/stop-signals.h \
	render/meta.c render/meta.h \
	render/run.c render/run.h \
	render/tables.c render/tables.h \
	render/report-figures.c render/report-figures.h \
	render/report-validation.c render/report-validation.h \
	render/report-cert.c render/report-cert.h \
	render/report-envelope.c render/report-envelope.h \
	render/report-pdf.c render/report-pdf.h \
	render/xlsx.c render/xlsx.h \
	render/xlsx-book.c render/xlsx-book.h \
	render/xlsx-envelope.c render/xlsx-envelope.h \
	render/csv.c render/csv.h \
	render/param-sweep.c render/param-sweep.h \
	render/text-out.c render/text-out.h \
	render/key-list.c render/key-list.h
# zip-level.c defines zlib's deflateInit2_ (see zip-level.h): it belongs to
# the program, where the dynamic linker finds it before zlib's.
# xlsx-cells.c defines two of libxlsxwriter's functions, for the same reason.
render_mrlg_report_SOURCES = render/mrlg-report.c render/zip-level.c render/zip-level.h \
	render/xlsx-cells.c
render_mrlg_report_CFLAGS = $(AM_CFLAGS) $(CAIRO_CFLAGS) $(XLSX_CFLAGS)
render_mrlg_report_LDADD = render/libmrlgreport.a $(MRLG_PLOT_LIBS) $(XLSX_LIBS) $(MRLG_LIBS)

# What a test building the report's parts links.
MRLG_REPORT_LIBS = render/libmrlgreport.a $(MRLG_PLOT_LIBS) $(XLSX_LIBS)

# mrlg-survey-plot: mrlg-survey's histograms as a PNG or PDF (the plot module
# stays out of mrlg-survey itself).
bin_PROGRAMS += render/mrlg-survey-plot
render_mrlg_survey_plot_SOURCES = render/mrlg-survey-plot.c \
	render/opt-table.c render/opt-table.h
render_mrlg_survey_plot_CFLAGS = $(AM_CFLAGS) $(CAIRO_CFLAGS)
render_mrlg_survey_plot_LDADD = $(MRLG_PLOT_LIBS) $(MRLG_LIBS)
endif

# mrlg-survey: the landing survey, engine only (no cairo, pango or
# libxlsxwriter: it starts in a few milliseconds on every node of a cluster).
bin_PROGRAMS += render/mrlg-survey
render_mrlg_survey_SOURCES = render/mrlg-survey.c \
	render/opt-table.c render/opt-table.h \
	render/stop-signals.c render/stop-signals.h \
	render/survey-out.c render/survey-out.h \
	render/survey-read.c render/survey-read.h \
	render/survey-stats.c render/survey-stats.h
render_mrlg_survey_LDADD = $(MRLG_LIBS)
