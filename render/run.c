/* run.c - a case through the engine, in the order of Figure 3. */
#include <config.h>

#include <string.h>

#include "run.h"

/* The engine's fraction done, as a progress line. */
static void
flow_progress(void *arg, double fraction)
{
	struct report_run *r = arg;

	if (r->progress)
		r->progress(r->progress_arg, "design flow", (int)(fraction * 100), 100);
}

int
run_case(struct report_run *r, const struct mrlg_case *c, const char *const *sets,
    int n_sets, int what, run_progress_fn progress, void *arg, char **cause)
{
	int impacts = (what & RUN_IMPACTS) != 0;
	struct mrlg_flow_opts o = { .series = impacts, .progress = flow_progress, .arg = r,
	    .fit = 1, .envelope = (what & RUN_ENVELOPE) != 0 };

	memset(r, 0, sizeof *r);
	r->c = *c;
	r->progress = progress;
	r->progress_arg = arg;
	if (meta_fill(&r->meta, c, sets, n_sets, cause) != 0)
		return -1;
	if (mrlg_flow_run(&r->f, c, &o, cause) != 0)
		return -1;
	if (impacts) {
		if (progress)
			progress(arg, "Figure 7 gaps", 0, 1);
		if (mrlg_review_run(&r->rv, &r->f, 1, cause) != 0)
			return -1;
		r->impacts = 1;
	}
	return 0;
}

void
run_free(struct report_run *r)
{
	mrlg_review_free(&r->rv);
	mrlg_flow_free(&r->f);
	memset(r, 0, sizeof *r);
}
