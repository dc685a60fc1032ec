/* report-figures.h - the report's figures as plot_figure objects, from a run.  One
 * table entry per figure: its id, its name (--figure, file names), the height it wants on an A4
 * page and the function that builds it. */
#ifndef MRLG_FIGURES_RENDER_H
#define MRLG_FIGURES_RENDER_H

#include <stddef.h>

#include "options.h"
#include "page.h"
#include "plot.h"
#include "run.h"

/* One landing a figure draws, for the metrics table under it. */
struct figure_landing {
	char name[96];		/* plain text */
	int ok;			/* 0: the run failed (bottomed) */
	struct mrlg_landing m;	/* the engine's figures of it */
};

#define FIGURE_LANDINGS_MAX 24

struct figure_def {
	enum figure_id id;
	const char *name;	/* as --figure and file names spell it: "7", "failsafe" */
	const char *heading;	/* page heading, markup */
	double height;		/* pt on an A4 page; the PNG is the text column wide */
	/* Builds the figure into *out; on failure frees what it built, *out NULL. */
	int (*build)(const struct report_run *r, struct plot_figure **out, char **cause);
	/* The landings drawn, into out (FIGURE_LANDINGS_MAX); NULL: none. */
	size_t (*landings)(const struct report_run *r, struct figure_landing *out);
	/* 1 if r has the figure; NULL: every run has it. */
	int (*applies)(const struct report_run *r);
	/* A table of the PDF page under the figure (and its landings); NULL: none. */
	int (*table)(struct page_doc *d, const struct report_run *r, char **cause);
};

/* 1 if run r has figure def (the certification figure needs a basis). */
int figures_applies(const struct figure_def *def, const struct report_run *r);

/* The landing figures of review run x of r, named name. */
void figures_landing(const struct report_run *r, const struct mrlg_review_run *x,
    const char *name, struct figure_landing *out);

/* Impact res's strut force (kN) against time (s), or against stroke (mm)
 * when stroke is set, as a series of p in style st named label; nothing
 * when res has no series.  Returns 0, or -1 with *cause. */
int figures_add_impact(struct plot_panel *p, const struct mrlg_impact_result *res, int stroke,
    const struct plot_style *st, const char *label, char **cause);

/* The rows of impact res as a series of p in style st named label: xf and
 * yf give each row's x and y as drawn.  Returns 0, or -1 with *cause. */
int figures_add_samples(struct plot_panel *p, const struct mrlg_impact_result *res,
    double (*xf)(const struct mrlg_impact_sample *), double (*yf)(const struct mrlg_impact_sample *),
    const struct plot_style *st, const char *label, char **cause);

/* A row's time (s) and strut force (kN), for figures_add_samples. */
double figures_sample_time(const struct mrlg_impact_sample *o);
double figures_sample_force(const struct mrlg_impact_sample *o);

/* The figures in report order, and their count. */
const struct figure_def *figures_table(size_t *n);

/* The entry of id, or NULL. */
const struct figure_def *figures_find(enum figure_id id);

/* The entry named name (any case), or NULL. */
const struct figure_def *figures_find_name(const char *name);

#endif
