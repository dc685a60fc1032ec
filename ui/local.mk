# ui/local.mk - mrlg-tui: the ncurses workbench.

# The text plots: cells, dots and plot layout, with no curses in them, so
# that tests and headless snapshots can draw exactly what the TUI shows.
noinst_LIBRARIES += ui/libmrlgcanvas.a
ui_libmrlgcanvas_a_SOURCES = \
	ui/canvas.c ui/canvas.h \
	ui/textplot.c ui/textplot.h
