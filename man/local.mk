# man/local.mk - manual pages, version and date filled in at build time.
man_MANS += man/mrlg-report.1
EXTRA_DIST += man/mrlg-report.1.in
CLEANFILES += man/mrlg-report.1
man/mrlg-report.1: $(srcdir)/man/mrlg-report.1.in Makefile
	$(AM_V_GEN)$(MKDIR_P) man && sed -e 's|@PACKAGE_VERSION@|$(PACKAGE_VERSION)|g' \
	    -e 's|@MRLG_DATE@|$(MRLG_DATE)|g' -e 's|@PKGDATADIR@|$(pkgdatadir)|g' \
	    $(srcdir)/man/mrlg-report.1.in > $@-t && mv $@-t $@

# mrlg-case(5) is written from the schema table by a program of its own.
noinst_PROGRAMS += man/case-man
man_case_man_SOURCES = man/case-man.c
man_case_man_LDADD = $(MRLG_LIBS)
man_MANS += man/mrlg-case.5
CLEANFILES += man/mrlg-case.5
man/mrlg-case.5: man/case-man$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) man && man/case-man$(EXEEXT) '$(PACKAGE_VERSION)' '$(MRLG_DATE)' > $@-t \
	    && mv $@-t $@

man_MANS += man/mrlg-model.7
EXTRA_DIST += man/mrlg-model.7.in
CLEANFILES += man/mrlg-model.7
man/mrlg-model.7: man/mrlg-model.7.in Makefile
	$(AM_V_GEN)$(MKDIR_P) man && sed -e 's|@VERSION[@]|$(VERSION)|g' \
	    -e 's|@MRLG_DATE[@]|$(MRLG_DATE)|g' $(srcdir)/man/mrlg-model.7.in > $@
