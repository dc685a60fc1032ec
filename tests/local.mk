# tests/local.mk - the test suite; every test speaks TAP.
check_PROGRAMS += tests/test-valve
tests_test_valve_SOURCES = tests/test-valve.c tests/check.h
tests_test_valve_LDADD = $(MRLG_LIBS)
TESTS += tests/test-valve

check_PROGRAMS += tests/test-quantity
tests_test_quantity_SOURCES = tests/test-quantity.c tests/check.h
tests_test_quantity_LDADD = $(MRLG_LIBS)
TESTS += tests/test-quantity

check_PROGRAMS += tests/test-sizing tests/test-case
tests_test_sizing_SOURCES = tests/test-sizing.c tests/check.h
tests_test_sizing_LDADD = $(MRLG_LIBS)
tests_test_case_SOURCES = tests/test-case.c tests/check.h
tests_test_case_CFLAGS = $(AM_CFLAGS) $(PTHREAD_CFLAGS)
tests_test_case_LDADD = $(MRLG_LIBS)
TESTS += tests/test-sizing tests/test-case tests/test-case-errors.sh
EXTRA_DIST += tests/tap.sh tests/test-case-errors.sh

check_PROGRAMS += tests/test-units
tests_test_units_SOURCES = tests/test-units.c tests/check.h
tests_test_units_CFLAGS = $(AM_CFLAGS) $(UDUNITS_CFLAGS)
tests_test_units_LDADD = $(MRLG_LIBS)
TESTS += tests/test-units

check_PROGRAMS += tests/test-canvas
tests_test_canvas_SOURCES = tests/test-canvas.c tests/check.h
tests_test_canvas_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/ui
tests_test_canvas_LDADD = ui/libmrlgcanvas.a $(MRLG_LIBS)
TESTS += tests/test-canvas

# The plotting library: unit tests in C, and a sample program whose PDF and
# PNG output a script reads back with poppler-utils (with the report only).
if MRLG_REPORT
check_PROGRAMS += tests/test-plot tests/test-plot-sample
tests_test_plot_SOURCES = tests/test-plot.c tests/check.h
tests_test_plot_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/render
tests_test_plot_CFLAGS = $(AM_CFLAGS) $(CAIRO_CFLAGS)
tests_test_plot_LDADD = $(MRLG_PLOT_LIBS) $(MRLG_LIBS)
tests_test_plot_sample_SOURCES = tests/plot-sample.c
tests_test_plot_sample_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/render
tests_test_plot_sample_CFLAGS = $(AM_CFLAGS) $(CAIRO_CFLAGS)
tests_test_plot_sample_LDADD = $(MRLG_PLOT_LIBS) $(MRLG_LIBS)
TESTS += tests/test-plot

# The report's figures rendered and checked by geometry: legends off the data.
check_PROGRAMS += tests/test-figures
tests_test_figures_SOURCES = tests/test-figures.c tests/check.h
tests_test_figures_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/render
tests_test_figures_CFLAGS = $(AM_CFLAGS) $(CAIRO_CFLAGS)
tests_test_figures_LDADD = $(MRLG_REPORT_LIBS) $(MRLG_LIBS)
TESTS += tests/test-figures
endif
TESTS += tests/test-plot-output.sh
EXTRA_DIST += tests/test-plot-output.sh

# mrlg-report's outputs read back (poppler-utils, Debian's python3-openpyxl).
TESTS += tests/test-report.sh
EXTRA_DIST += tests/test-report.sh tests/report-read.py
TESTS += tests/test-envelope.sh
EXTRA_DIST += tests/test-envelope.sh

# The faults of hostile testing (issue 14), run as they were found.
TESTS += tests/test-reliability.sh
EXTRA_DIST += tests/test-reliability.sh

check_PROGRAMS += tests/test-impact
tests_test_impact_SOURCES = tests/test-impact.c tests/check.h
tests_test_impact_LDADD = $(MRLG_LIBS)
TESTS += tests/test-impact

check_PROGRAMS += tests/test-impact-control
tests_test_impact_control_SOURCES = tests/test-impact-control.c tests/check.h
tests_test_impact_control_LDADD = $(MRLG_LIBS)
TESTS += tests/test-impact-control

check_PROGRAMS += tests/test-impact-step
tests_test_impact_step_SOURCES = tests/test-impact-step.c tests/check.h
tests_test_impact_step_LDADD = $(MRLG_LIBS)
TESTS += tests/test-impact-step

check_PROGRAMS += tests/test-impact-tyre
tests_test_impact_tyre_SOURCES = tests/test-impact-tyre.c tests/check.h
tests_test_impact_tyre_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS)
tests_test_impact_tyre_LDADD = $(MRLG_LIBS)
TESTS += tests/test-impact-tyre

check_PROGRAMS += tests/test-sweep
tests_test_sweep_SOURCES = tests/test-sweep.c tests/check.h
tests_test_sweep_LDADD = $(MRLG_LIBS)
TESTS += tests/test-sweep

check_PROGRAMS += tests/test-flow
tests_test_flow_SOURCES = tests/test-flow.c tests/check.h
tests_test_flow_LDADD = $(MRLG_LIBS)
TESTS += tests/test-flow
EXTRA_DIST += tests/i23.h

# mrlg-tui driven in a private tmux server.
TESTS += tests/test-tui.sh tests/test-tui-envelope.sh
EXTRA_DIST += tests/test-tui.sh tests/test-tui-envelope.sh tests/tui.sh

# The TUI's envelope worker (no curses in it) against the flow run directly.
check_PROGRAMS += tests/test-envjob
tests_test_envjob_SOURCES = tests/test-envjob.c tests/check.h ui/envjob.c ui/envjob.h
tests_test_envjob_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/ui
tests_test_envjob_CFLAGS = $(AM_CFLAGS) $(PTHREAD_CFLAGS)
tests_test_envjob_LDADD = $(MRLG_LIBS)
TESTS += tests/test-envjob

check_PROGRAMS += tests/test-property
tests_test_property_SOURCES = tests/test-property.c tests/check.h
tests_test_property_LDADD = $(MRLG_LIBS)
TESTS += tests/test-property

check_PROGRAMS += tests/test-energy
tests_test_energy_SOURCES = tests/test-energy.c tests/check.h
tests_test_energy_LDADD = $(MRLG_LIBS)
TESTS += tests/test-energy
TESTS += tests/test-adversarial.sh
EXTRA_DIST += tests/test-adversarial.sh

# The README's worked example stays true.
TESTS += tests/test-readme.sh
EXTRA_DIST += tests/test-readme.sh

# Measured drop tests: the reader and the metrics; the fit on synthetic rig data.
check_PROGRAMS += tests/test-measure tests/test-fit
tests_test_measure_SOURCES = tests/test-measure.c tests/check.h
tests_test_measure_LDADD = $(MRLG_LIBS)
tests_test_fit_SOURCES = tests/test-fit.c tests/check.h tests/synth.h
tests_test_fit_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS)
tests_test_fit_LDADD = $(MRLG_LIBS)
TESTS += tests/test-measure tests/test-fit
check_PROGRAMS += tests/test-control
tests_test_control_SOURCES = tests/test-control.c tests/check.h
tests_test_control_LDADD = $(MRLG_LIBS)
TESTS += tests/test-control
# The kink search the orifice tuning and the gap search share.
check_PROGRAMS += tests/test-kink
tests_test_kink_SOURCES = tests/test-kink.c tests/check.h
tests_test_kink_LDADD = $(MRLG_LIBS)
TESTS += tests/test-kink
# The passive orifice's first guess and tuning.
check_PROGRAMS += tests/test-orifice
tests_test_orifice_SOURCES = tests/test-orifice.c tests/check.h
tests_test_orifice_LDADD = $(MRLG_LIBS)
TESTS += tests/test-orifice
check_PROGRAMS += tests/test-control-study
tests_test_control_study_SOURCES = tests/test-control-study.c tests/check.h
tests_test_control_study_LDADD = $(MRLG_LIBS)
TESTS += tests/test-control-study

# The survey's generator, distributions, statistics and plan.
check_PROGRAMS += tests/test-survey
tests_test_survey_SOURCES = tests/test-survey.c tests/check.h
tests_test_survey_LDADD = $(MRLG_LIBS)
TESTS += tests/test-survey tests/test-survey.sh
EXTRA_DIST += tests/test-survey.sh
TESTS += tests/test-survey-plot.sh
EXTRA_DIST += tests/test-survey-plot.sh
# The same survey as a Slurm job array on a private one-node cluster, and
# through GNU parallel.
TESTS += tests/test-survey-slurm.sh tests/test-survey-parallel.sh
EXTRA_DIST += tests/test-survey-slurm.sh tests/test-survey-parallel.sh

# The drop cases of [certification] and the verdicts of requirements.c.
check_PROGRAMS += tests/test-cert
tests_test_cert_SOURCES = tests/test-cert.c tests/check.h
tests_test_cert_LDADD = $(MRLG_LIBS)
TESTS += tests/test-cert
TESTS += tests/test-cert.sh
EXTRA_DIST += tests/test-cert.sh

# The exponential Cash-Karp stepper against Cash-Karp at a tight tolerance.
check_PROGRAMS += tests/test-impact-expo
tests_test_impact_expo_SOURCES = tests/test-impact-expo.c tests/check.h
tests_test_impact_expo_LDADD = $(MRLG_LIBS)
TESTS += tests/test-impact-expo
