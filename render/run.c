/* run.c - a case through the engine, in the order of Figure 3. */
#include <config.h>

#include <string.h>

#include "figures.h"
#include "geometry.h"
#include "run.h"

/* The engine's fraction done, as a progress line. */
static void
impact_progress(void *arg, double fraction)
{
	struct report_run *r = arg;

	if (r->progress)
		r->progress(r->progress_arg, "impacts", (int)(fraction * 100), 100);
}

int
run_case(struct report_run *r, const struct mrlg_case *c, const char *const *sets,
    int n_sets, int impacts, run_progress_fn progress, void *arg, char **cause)
{
	memset(r, 0, sizeof *r);
	r->c = *c;
	if (meta_fill(&r->meta, c, sets, n_sets, cause) != 0)
		return -1;
	if (progress)
		progress(arg, "design flow", 0, 2);
	if (mrlg_flow_run(&r->f, c, cause) != 0)
		return -1;
	if (progress)
		progress(arg, "preliminary valve", 1, 2);
	if (mrlg_preliminary_gap(c, r->f.Q_max, r->f.dP_target, &r->h_pre, cause) != 0)
		return -1;
	r->pre = mrlg_preliminary_valve(c, r->h_pre);
	/* The final valve is the case's own (Table 2), when it has a geometry. */
	r->fin = mrlg_geometry_valve(r->f.valve.feasible ? &r->f.valve.geo :
	    &r->f.selected.geo, c->mu);
	if (impacts) {
		r->progress = progress;
		r->progress_arg = arg;
		if (mrlg_review_run(&r->rv, c, &r->pre, &r->fin, impact_progress, r, cause) != 0)
			return -1;
		r->impacts = 1;
		/* From here on the preliminary valve is the one tuned by impact. */
		if (r->rv.tuned) {
			r->h_pre = r->rv.tune.h;
			r->pre.h = r->h_pre;
		}
	}
	return 0;
}

void
run_free(struct report_run *r)
{
	mrlg_flow_free(&r->f);
	mrlg_review_free(&r->rv);
}
