# ui/local.mk - mrlg-tui: the ncurses workbench (not built with --without-tui).

# The text plots: cells, dots and plot layout, with no curses in them, so
# that tests and headless snapshots can draw exactly what the TUI shows.
# Programs linking it also need $(MRLG_LIBS) (for mrlg_error).
noinst_LIBRARIES += ui/libmrlgcanvas.a
ui_libmrlgcanvas_a_SOURCES = \
	ui/canvas.c ui/canvas.h \
	ui/textplot.c ui/textplot.h

if MRLG_TUI
bin_PROGRAMS += ui/mrlg-tui
ui_mrlg_tui_CFLAGS = $(AM_CFLAGS) $(NCURSES_CFLAGS) $(PTHREAD_CFLAGS)
ui_mrlg_tui_SOURCES = \
	ui/main.c ui/tui.h \
	ui/tui-loop.c ui/tui.c \
	ui/term.c ui/term.h \
	ui/screen.c \
	ui/editor.c ui/field.c ui/format.c \
	ui/history.c ui/history.h \
	ui/workbench.c ui/workbench.h \
	ui/views.c ui/views.h \
	ui/view-fig8.c ui/view-fig9.c ui/view-table2.c ui/view-impact.c ui/view-reqs.c \
	ui/view-envelope.c ui/envjob.c ui/envjob.h \
	ui/casefile.c ui/recovery.c ui/export.c
ui_mrlg_tui_LDADD = ui/libmrlgcanvas.a $(MRLG_LIBS) $(NCURSES_LIBS)
endif
