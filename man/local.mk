# man/local.mk - manual pages, version and date filled in at build time.
man_MANS += man/mrlg-model.7
EXTRA_DIST += man/mrlg-model.7.in
CLEANFILES += man/mrlg-model.7
man/mrlg-model.7: man/mrlg-model.7.in Makefile
	$(AM_V_GEN)$(MKDIR_P) man && sed -e 's|@VERSION[@]|$(VERSION)|g' \
	    -e 's|@MRLG_DATE[@]|$(MRLG_DATE)|g' $(srcdir)/man/mrlg-model.7.in > $@
