/* report-figures.c - Figures 8 and 9 of the seed from the engine's results: the
 * sizing sweep against wrap number and the valves' P-Q characteristics. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "error.h"
#include "figures.h"
#include "report-figures.h"

#define PQ_POINTS 101

/* One colour per stage count; the gap is told by the dash. */
static struct plot_style
stage_style(int stages, int gap_index)
{
	struct plot_style s = plot_style_auto((size_t)(stages - 1));
	static const enum plot_marker marks[] = {
		PLOT_MARK_CIRCLE, PLOT_MARK_SQUARE, PLOT_MARK_TRIANGLE, PLOT_MARK_DIAMOND,
		PLOT_MARK_CROSS, PLOT_MARK_PLUS, PLOT_MARK_STAR,
	};

	s.dash = gap_index == 0 ? PLOT_SOLID : gap_index == 1 ? PLOT_DASHED : PLOT_DOTTED;
	s.marker = marks[(stages - 1) % 7];
	s.marker_size = 4;
	s.marker_filled = gap_index == 0;
	return s;
}

/* The six indicators of Figure 8, from one design. */
enum fig8_panel { P_BS, P_LAMBDA, P_CURRENT, P_TAU, P_RE, P_DP, N_PANELS };

static double
indicator(const struct mrlg_design *d, enum fig8_panel p)
{
	if (!d->feasible)
		return NAN;
	switch (p) {
	case P_BS:
		return d->mag.Bs;
	case P_LAMBDA:
		return d->control_ratio;
	case P_CURRENT:
		return d->mag.current;
	case P_TAU:
		return d->mag.tau * 1e3;
	case P_RE:
		return d->reynolds;
	case P_DP:
		return d->dp_max * 1e-6;
	default:
		return NAN;
	}
}

static int
build_fig8(const struct report_run *r, struct plot_figure **out, char **cause)
{
	static const char *titles[N_PANELS] = {
		"(a) Magnetic flux density in the steel", "(b) Control ratio", "(c) Current",
		"(d) Time constant", "(e) Reynolds number", "(f) Maximum pressure drop",
	};
	static const char *ylabels[N_PANELS] = {
		"<i>B</i><sub>s</sub> / T", "λ", "<i>I</i> / A", "τ / ms", "<i>Re</i>",
		"Δ<i>P</i><sub>max</sub> / MPa",
	};
	const struct mrlg_flow *f = &r->f;
	const struct mrlg_sweep *s = &f->sweep;
	const struct mrlg_case *c = &r->c;
	const struct mrlg_design *d;
	struct plot_figure *fig;
	struct plot_panel *p;
	struct plot_style st;
	char label[128], caption[768];
	int nw = s->wraps_max - s->wraps_min + 1, gi, n, w, k;
	double *x = NULL, *y = NULL;

	if ((fig = plot_figure_new(3, 2, cause)) == NULL)
		return -1;
	if ((x = calloc((size_t)nw, sizeof *x)) == NULL ||
	    (y = calloc((size_t)nw, sizeof *y)) == NULL) {
		mrlg_error(cause, "out of memory");
		goto fail;
	}
	for (w = 0; w < nw; w++)
		x[w] = s->wraps_min + w;
	for (k = 0; k < N_PANELS; k++) {
		p = plot_figure_panel(fig, k / 2, k % 2);
		if (plot_panel_set_title(p, titles[k], cause) != 0 ||
		    plot_panel_set_xlabel(p, "Wrap number", cause) != 0 ||
		    plot_panel_set_ylabel(p, ylabels[k], cause) != 0)
			goto fail;
		plot_panel_set_xstep(p, nw > 10 ? 2 : 1);
		plot_panel_set_legend(p, k == P_LAMBDA ? PLOT_LEGEND_BEST : PLOT_LEGEND_NONE);
		for (n = s->stages_min; n <= s->stages_max; n++) {
			for (gi = 0; gi < s->n_gaps; gi++) {
				for (w = 0; w < nw; w++) {
					d = mrlg_sweep_at(s, gi, n, s->wraps_min + w);
					y[w] = indicator(d, (enum fig8_panel)k);
				}
				st = stage_style(n, gi);
				snprintf(label, sizeof label, "<i>n</i> = %d, <i>h</i> = %.3g mm",
				    n, c->gaps.v[gi] * 1e3);
				if (plot_panel_add_series(p, x, y, (size_t)nw, &st, label,
				    cause) != 0)
					goto fail;
			}
		}
		switch (k) {
		case P_BS:
			snprintf(label, sizeof label, "saturation limit %.3g T", c->Bs_max);
			if (plot_panel_add_hline(p, c->Bs_max, NULL, label, cause) != 0)
				goto fail;
			break;
		case P_CURRENT:
			snprintf(label, sizeof label, "rating %.3g A", c->I_rating);
			if (plot_panel_add_hline(p, c->I_rating, NULL, label, cause) != 0)
				goto fail;
			break;
		case P_RE:
			snprintf(label, sizeof label, "critical <i>Re</i> %.4g", c->Re_max);
			if (plot_panel_add_hline(p, c->Re_max, NULL, label, cause) != 0 ||
			    plot_panel_set_yrange(p, 0, NAN, cause) != 0)
				goto fail;
			break;
		case P_DP:
			snprintf(label, sizeof label, "desired %.3g MPa", f->dP_target * 1e-6);
			if (plot_panel_add_hline(p, f->dP_target * 1e-6, NULL, label, cause) != 0)
				goto fail;
			break;
		default:
			break;
		}
		/* The chosen design, at its tuned gap. */
		if (f->selected.feasible &&
		    plot_panel_add_point(p, f->sel_wraps, indicator(&f->selected,
		    (enum fig8_panel)k), NULL, k == P_DP ? "chosen" : NULL, cause) != 0)
			goto fail;
	}
	snprintf(caption, sizeof caption, "<b>Figure 8:</b> MR valve sizing results against "
	    "wrap number for %d to %d stages (colour, marker) and each swept gap (solid: "
	    "%.3g mm%s). <i>Q</i> = %.3g × 10<sup>−3</sup> m<sup>3</sup>/s, τ<sub>y</sub> = "
	    "%.3g kPa. Ring: the chosen design, %d stages and %d wraps with <i>h</i> tuned to "
	    "%.4g mm. Missing points: no geometry (Eq. 6).", s->stages_min, s->stages_max,
	    c->gaps.v[0] * 1e3, s->n_gaps > 1 ? ", dashed: the second gap" : "",
	    f->Q_max * 1e3, c->tau_y_max * 1e-3, f->sel_stages, f->sel_wraps, f->sel_h * 1e3);
	if (s->n_gaps == 2) {
		snprintf(caption, sizeof caption, "<b>Figure 8:</b> MR valve sizing results "
		    "against wrap number for %d to %d stages (colour, marker) at <i>h</i> = "
		    "%.3g mm (solid, filled) and %.3g mm (dashed, open). <i>Q</i> = %.3g × "
		    "10<sup>−3</sup> m<sup>3</sup>/s, τ<sub>y</sub> = %.3g kPa. Ring: the chosen "
		    "design, %d stages and %d wraps with <i>h</i> tuned to %.4g mm. Missing "
		    "points: no geometry (Eq. 6).", s->stages_min, s->stages_max,
		    c->gaps.v[0] * 1e3, c->gaps.v[1] * 1e3, f->Q_max * 1e3, c->tau_y_max * 1e-3,
		    f->sel_stages, f->sel_wraps, f->sel_h * 1e3);
	}
	if (plot_figure_set_caption(fig, caption, cause) != 0)
		goto fail;
	free(x);
	free(y);
	*out = fig;
	return 0;
fail:
	free(x);
	free(y);
	plot_figure_free(fig);
	return -1;
}

static int
build_fig9(const struct report_run *r, struct plot_figure **out, char **cause)
{
	const struct mrlg_flow *f = &r->f;
	const struct mrlg_case *c = &r->c;
	const struct mrlg_valve *valves[2] = { &r->pre, &r->fin };
	const double taus[2] = { 0, c->tau_y_max };
	double q[PQ_POINTS], dp[PQ_POINTS];
	struct plot_figure *fig;
	struct plot_panel *p;
	struct plot_style st;
	char label[160], caption[768];
	int vi, ti, i;

	if ((fig = plot_figure_new(1, 1, cause)) == NULL)
		return -1;
	p = plot_figure_panel(fig, 0, 0);
	if (plot_panel_set_xlabel(p, "<i>Q</i> / (10<sup>−3</sup> m<sup>3</sup>/s)", cause) != 0 ||
	    plot_panel_set_ylabel(p, "Δ<i>P</i> / MPa", cause) != 0 ||
	    plot_panel_set_xrange(p, 0, NAN, cause) != 0 ||
	    plot_panel_set_yrange(p, 0, NAN, cause) != 0)
		goto fail;
	plot_panel_set_legend(p, PLOT_LEGEND_TOP_LEFT);
	for (vi = 0; vi < 2; vi++) {
		for (ti = 1; ti >= 0; ti--) {
			mrlg_pq_curve(valves[vi], taus[ti], 1.25 * f->Q_max, PQ_POINTS, q, dp);
			for (i = 0; i < PQ_POINTS; i++) {
				q[i] *= 1e3;
				dp[i] *= 1e-6;
			}
			st = plot_style_auto((size_t)vi);
			st.dash = ti ? PLOT_SOLID : PLOT_DASHED;
			snprintf(label, sizeof label, "%s, τ<sub>y</sub> = %.3g kPa",
			    vi ? "final" : "preliminary", taus[ti] * 1e-3);
			if (plot_panel_add_series(p, q, dp, PQ_POINTS, &st, label, cause) != 0)
				goto fail;
		}
	}
	if (plot_panel_add_point(p, f->Q_max * 1e3, f->dP_target * 1e-6, NULL,
	    "desired (Δ<i>P</i><sub>max</sub>, <i>Q</i><sub>max</sub>)", cause) != 0)
		goto fail;
	snprintf(caption, sizeof caption, "<b>Figure 9:</b> Pressure/flow-rate characteristics "
	    "of the preliminary valve (1 stage, <i>d</i> = %.3g mm, α = %.3g, <i>h</i> = %.3g mm) "
	    "and the final valve (%d stages, %d wraps, <i>h</i> = %.3g mm, α = %.3g) at "
	    "τ<sub>y</sub> = 0 (dashed) and τ<sub>y,max</sub> = %.3g kPa (solid).",
	    c->d_pre * 1e3, c->alpha_pre, r->h_pre * 1e3,
	    f->valve.feasible ? f->valve.geo.stages : f->selected.geo.stages,
	    f->valve.feasible ? f->valve.geo.wraps : f->selected.geo.wraps,
	    r->fin.h * 1e3, (f->valve.feasible ? f->valve.geo.alpha : f->selected.geo.alpha),
	    c->tau_y_max * 1e-3);
	if (plot_figure_set_caption(fig, caption, cause) != 0)
		goto fail;
	*out = fig;
	return 0;
fail:
	plot_figure_free(fig);
	return -1;
}

static const struct figure_def figure_table[] = {
	{ .id = FIG_8, .heading = "Figure 8: valve sizing", .height = 640, .build = build_fig8 },
	{ .id = FIG_9, .heading = "Figure 9: pressure/flow characteristics", .height = 420,
	  .build = build_fig9 },
};

const struct figure_def *
figures_table(size_t *n)
{
	*n = sizeof figure_table / sizeof figure_table[0];
	return figure_table;
}

const struct figure_def *
figures_find(enum figure_id id)
{
	size_t i;

	for (i = 0; i < sizeof figure_table / sizeof figure_table[0]; i++)
		if (figure_table[i].id == id)
			return &figure_table[i];
	return NULL;
}
