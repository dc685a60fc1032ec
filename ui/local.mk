# ui/local.mk - mrlg-tui: the ncurses workbench.
