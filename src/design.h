/* design.h - the design flow of Figure 3 on one case, and its results as a
 * flat list of named quantities that every front end prints the same way. */
#ifndef MRLG_DESIGN_H
#define MRLG_DESIGN_H

#include <stddef.h>

#include "case.h"
#include "material.h"
#include "sizing.h"

struct mrlg_flow {
	struct mrlg_case c;		/* the case as used */
	struct mrlg_materials mat;
	double Q_max, dP_target;	/* the (ΔPmax, Qmax) target of steps F-I */
	struct mrlg_design valve;	/* the case's own valve, at Q_max */
	struct mrlg_sweep sweep;	/* Figure 8 */
	int sel_stages, sel_wraps;	/* the admissible design of best control ratio */
	double sel_h;			/* its gap tuned to the target */
	struct mrlg_design selected;	/* evaluated at sel_h */
};

/* Run the flow on case c.  Returns 0, or -1 with *cause.  Free with
 * mrlg_flow_free (also after a failure). */
int mrlg_flow_run(struct mrlg_flow *f, const struct mrlg_case *c, char **cause);

void mrlg_flow_free(struct mrlg_flow *f);

/* One named result: "valve.current", 2.61, "A". */
struct mrlg_quantity {
	const char *key;
	double value;
	const char *unit;	/* SI unit, "1" for a pure number */
	const char *label;	/* what it is, in words */
};

/* Fill out[] with at most max results of f; returns how many there are. */
size_t mrlg_flow_quantities(const struct mrlg_flow *f, struct mrlg_quantity *out, size_t max);

#endif
