/* sizing.h - valve designs evaluated against the limits: the Figure 8 sweep
 * over stages, wraps and gaps, the choice of the best admissible design by
 * control ratio, and the tuning of its gap to the (ΔPmax, Qmax) target
 * (§4.3, Figure 3 steps F-I). */
#ifndef MRLG_SIZING_H
#define MRLG_SIZING_H

#include "geometry.h"
#include "magnet.h"

struct mrlg_case;

enum mrlg_current_rating {
	MRLG_CURRENT_OVER = 0,		/* beyond the short-time allowance */
	MRLG_CURRENT_SHORT_TIME = 1,	/* above the rating, within the allowance */
	MRLG_CURRENT_RATED = 2,		/* within the continuous rating */
};

/* One valve design and its indicators (a)-(f) of Figure 8. */
struct mrlg_design {
	struct mrlg_geometry geo;
	int feasible;			/* 0: no geometry (see why) */
	char why[160];
	struct mrlg_magnet mag;
	double Q;			/* flow the indicators are taken at, m³/s */
	double dp_max;			/* ΔP at (Q, tau_y_max), Pa */
	double dp0;			/* ΔP at (Q, 0), Pa */
	double control_ratio;		/* λ, Eq. 7 */
	double reynolds;		/* Eq. 8 */
	int Bs_ok;			/* Bs below the saturation limit */
	enum mrlg_current_rating current;
	int Re_ok;			/* Re below the critical value */
	int admissible;			/* feasible and every limit met */
};

/* Evaluate the design (stages, wraps, h) of case c at flow Q. */
void mrlg_design_eval(struct mrlg_design *d, const struct mrlg_case *c,
    const struct mrlg_materials *mat, int stages, int wraps, double h, double Q);

/* The Figure 8 grid: one design per gap x stages x wraps, in that nesting. */
struct mrlg_sweep {
	size_t n;
	struct mrlg_design *rows;
	int n_gaps, stages_min, stages_max, wraps_min, wraps_max;
};

/* Sweep case c's ranges at flow Q.  Returns 0, or -1 (out of memory).
 * Free with mrlg_sweep_free. */
int mrlg_sweep_run(struct mrlg_sweep *s, const struct mrlg_case *c,
    const struct mrlg_materials *mat, double Q, char **cause);

void mrlg_sweep_free(struct mrlg_sweep *s);

/* The row of (gap index, stages, wraps), or NULL outside the ranges. */
const struct mrlg_design *mrlg_sweep_at(const struct mrlg_sweep *s, int gap, int stages,
    int wraps);

/* Choose the (stages, wraps) admissible at every swept gap with the largest
 * control ratio at the first gap.  Returns 0, or -1 if none is admissible. */
int mrlg_sweep_select(const struct mrlg_sweep *s, int *stages, int *wraps, char **cause);

/* The gap at which design (stages, wraps) gives dp_target at flow Q and
 * tau_y_max, searched over case c's [h_min, h_max].  Returns 0 or -1. */
int mrlg_sizing_tune_gap(const struct mrlg_case *c, int stages, int wraps, double Q,
    double dp_target, double *h, char **cause);

#endif
