# man/local.mk - manual pages, version and date filled in at build time.
man_MANS += man/mrlg-case.5
EXTRA_DIST += man/mrlg-case.5.in man/keys.awk
CLEANFILES += man/mrlg-case.5

MAN_SUBST = sed -e 's|@VERSION@|$(PACKAGE_VERSION)|g' -e 's|@DATE@|$(MRLG_DATE)|g' \
	-e 's|@PKGDATADIR@|$(pkgdatadir)|g'

# The key reference comes from the schema table itself, through man/keys (the
# text of mrlg-report --keys, built without the report's libraries).
noinst_PROGRAMS += man/keys
man_keys_SOURCES = man/keys.c render/key-list.c render/key-list.h
man_keys_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/render
man_keys_LDADD = $(MRLG_LIBS)
man/mrlg-case.5: $(srcdir)/man/mrlg-case.5.in $(srcdir)/man/keys.awk man/keys$(EXEEXT)
	$(AM_V_GEN)$(MKDIR_P) man && man/keys | $(AWK) -f $(srcdir)/man/keys.awk > $@-keys && \
	$(MAN_SUBST) $(srcdir)/man/mrlg-case.5.in | sed -e '/@KEYS@/{r $@-keys' -e 'd;}' > $@-t && \
	rm -f $@-keys && mv $@-t $@

if MRLG_REPORT
man_MANS += man/mrlg-report.1
endif
EXTRA_DIST += man/mrlg-report.1.in
CLEANFILES += man/mrlg-report.1
man/mrlg-report.1: $(srcdir)/man/mrlg-report.1.in Makefile
	$(AM_V_GEN)$(MKDIR_P) man && $(MAN_SUBST) $(srcdir)/man/mrlg-report.1.in > $@-t && mv $@-t $@

man_MANS += man/mrlg-model.7
EXTRA_DIST += man/mrlg-model.7.in
CLEANFILES += man/mrlg-model.7
man/mrlg-model.7: $(srcdir)/man/mrlg-model.7.in Makefile
	$(AM_V_GEN)$(MKDIR_P) man && $(MAN_SUBST) $(srcdir)/man/mrlg-model.7.in > $@-t && mv $@-t $@

if MRLG_TUI
man_MANS += man/mrlg-tui.1
endif
EXTRA_DIST += man/mrlg-tui.1.in
CLEANFILES += man/mrlg-tui.1
man/mrlg-tui.1: $(srcdir)/man/mrlg-tui.1.in Makefile
	$(AM_V_GEN)$(MKDIR_P) man && $(MAN_SUBST) $(srcdir)/man/mrlg-tui.1.in > $@-t && mv $@-t $@

man_MANS += man/mrlg-survey.1
EXTRA_DIST += man/mrlg-survey.1.in
CLEANFILES += man/mrlg-survey.1
man/mrlg-survey.1: $(srcdir)/man/mrlg-survey.1.in Makefile
	$(AM_V_GEN)$(MKDIR_P) man && $(MAN_SUBST) $(srcdir)/man/mrlg-survey.1.in > $@-t && mv $@-t $@

if MRLG_REPORT
man_MANS += man/mrlg-survey-plot.1
endif
EXTRA_DIST += man/mrlg-survey-plot.1.in
CLEANFILES += man/mrlg-survey-plot.1
man/mrlg-survey-plot.1: $(srcdir)/man/mrlg-survey-plot.1.in Makefile
	$(AM_V_GEN)$(MKDIR_P) man && $(MAN_SUBST) $(srcdir)/man/mrlg-survey-plot.1.in > $@-t && mv $@-t $@
