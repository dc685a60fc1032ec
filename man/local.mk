# man/local.mk - manual pages, version and date filled in at build time.
man_MANS += man/mrlg-model.7
EXTRA_DIST += man/mrlg-model.7
