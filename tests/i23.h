/* i23.h - the built-in I-23 case as the engine's model structs, for tests
 * and benchmarks that drive the strut and impact modules directly. */
#ifndef MRLG_TESTS_I23_H
#define MRLG_TESTS_I23_H

#include <stdio.h>
#include <stdlib.h>

#include "case-model.h"

/* The worst-case impact at tau_y_max with the preliminary valve at gap h (m),
 * and, if spec is not NULL, the preliminary gap search. */
static inline void
i23_load(struct mrlg_strut *st, struct mrlg_impact_params *ip, double h,
    struct mrlg_gaptune_spec *spec)
{
	struct mrlg_case c;
	struct mrlg_valve v;
	char *cause = NULL;

	if (mrlg_case_builtin(&c, &cause) != 0) {
		printf("Bail out! %s\n", cause);
		exit(1);
	}
	mrlg_strut_valve_set(&v, c.l, c.d_pre, c.alpha_pre, h, c.mu);
	mrlg_case_strut(&c, &v, st);
	mrlg_case_impact(&c, MRLG_WORST, c.tau_y_max, ip);
	if (spec != NULL)
		mrlg_case_gaptune_spec(&c, spec);
}

#endif
