/* report-envelope.h - the landing envelope's figures of the review (issue
 * 10 §3): peak force per strategy and the MR strategies' gain over the
 * passive strut as contours over sink speed x drop mass, one impact under
 * the plateau law with the two coil drives, the coil-speed study, and the
 * table of the envelope's worst and mean gains.  The numbers are the
 * engine's (f->control, envelope.h); these only draw them. */
#ifndef MRLG_REPORT_ENVELOPE_H
#define MRLG_REPORT_ENVELOPE_H

#include "page.h"
#include "plot.h"
#include "run.h"

/* 1 if r's flow ran the envelope and the coil-speed study. */
int envelope_applies(const struct report_run *r);

/* The figures: peak strut force per strategy, the gains, the plateau law's
 * current, yield stress and force under the two drives, the coil-speed
 * study.  0, or -1 with *cause. */
int envelope_build_force(const struct report_run *r, struct plot_figure **out, char **cause);
int envelope_build_gain(const struct report_run *r, struct plot_figure **out, char **cause);
int envelope_build_drives(const struct report_run *r, struct plot_figure **out, char **cause);
int envelope_build_coil(const struct report_run *r, struct plot_figure **out, char **cause);

/* The table of the envelope's gains under the gain figure: per strategy the
 * least gain and where, the mean gain, the points compared and the largest
 * peak force (mrlg_envelope_stats, as the envelope.* summary keys). */
int envelope_gain_table(struct page_doc *d, const struct report_run *r, char **cause);

#endif
