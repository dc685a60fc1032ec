/* report-figures.h - the report's figures as plot_figure objects, from a run.  One
 * table entry per figure: its id, file name, the height it wants on an A4
 * page and the function that builds it. */
#ifndef MRLG_FIGURES_RENDER_H
#define MRLG_FIGURES_RENDER_H

#include <stddef.h>

#include "options.h"
#include "plot.h"
#include "run.h"

struct figure_def {
	enum figure_id id;
	const char *heading;	/* page heading, markup */
	double height;		/* pt on an A4 page; the PNG is the text column wide */
	int (*build)(const struct report_run *r, struct plot_figure **out, char **cause);
};

/* The figures in report order, and their count. */
const struct figure_def *figures_table(size_t *n);

/* The entry of id, or NULL. */
const struct figure_def *figures_find(enum figure_id id);

#endif
