/* design.c - Figure 3: the valve evaluated, the Figure 8 sweep, the choice of
 * design and its gap tuned to the (ΔPmax, Qmax) target. */
#include <config.h>

#include <math.h>
#include <string.h>

#include "design.h"
#include "error.h"

/* Every result must be a finite number: values the schema allows can still
 * overflow together (a resistivity of 1e300 ohm m gives an infinite power). */
static int
flow_finite(const struct mrlg_flow *f, char **cause)
{
	struct mrlg_quantity q[64];
	size_t n = mrlg_flow_quantities(f, q, sizeof q / sizeof q[0]), i;

	for (i = 0; i < n && i < sizeof q / sizeof q[0]; i++)
		if (!isfinite(q[i].value))
			return mrlg_error(cause, "%s: %s (%s) is out of range: the case's values "
			    "are too extreme for it", f->c.file, q[i].key, q[i].label);
	return 0;
}

int
mrlg_flow_run(struct mrlg_flow *f, const struct mrlg_case *c, char **cause)
{
	memset(f, 0, sizeof *f);
	f->c = *c;
	if (mrlg_materials_load(&f->mat, c, cause) != 0)
		return -1;
	if (c->Q_max <= 0)
		return mrlg_error(cause, "%s: sizing.Q_max: the preliminary impact is not "
		    "available yet; give sizing.Q_max and sizing.dP_target", c->file);
	f->Q_max = c->Q_max;
	f->dP_target = c->dP_target;
	mrlg_design_eval(&f->valve, c, &f->mat, c->stages, c->wraps, c->h, f->Q_max);
	if (mrlg_sweep_run(&f->sweep, c, &f->mat, f->Q_max, cause) != 0)
		return -1;
	if (mrlg_sweep_select(&f->sweep, &f->sel_stages, &f->sel_wraps, cause) != 0)
		return -1;
	if (mrlg_sizing_tune_gap(c, f->sel_stages, f->sel_wraps, f->Q_max, f->dP_target,
	    &f->sel_h, cause) != 0)
		return -1;
	mrlg_design_eval(&f->selected, c, &f->mat, f->sel_stages, f->sel_wraps, f->sel_h,
	    f->Q_max);
	return flow_finite(f, cause);
}

void
mrlg_flow_free(struct mrlg_flow *f)
{
	mrlg_materials_free(&f->mat);
	mrlg_sweep_free(&f->sweep);
}


size_t
mrlg_flow_quantities(const struct mrlg_flow *f, struct mrlg_quantity *out, size_t max)
{
	const struct mrlg_design *v = &f->valve, *s = &f->selected;
	const struct mrlg_quantity all[] = {
		{ "valve.stages", v->geo.stages, "1", "stage number" },
		{ "valve.wraps", v->geo.wraps, "1", "coil wraps" },
		{ "valve.gap", v->geo.h, "m", "valve gap height" },
		{ "valve.l", v->geo.l, "m", "total valve length" },
		{ "valve.stage_length", v->geo.stage_l, "m", "length of one stage" },
		{ "valve.D", v->geo.D, "m", "valve diameter" },
		{ "valve.ta", v->geo.ta, "m", "bobbin core radius" },
		{ "valve.tb", v->geo.tb, "m", "flange height" },
		{ "valve.wc", v->geo.wc, "m", "coil width" },
		{ "valve.hc", v->geo.hc, "m", "coil height" },
		{ "valve.d", v->geo.d, "m", "mean valve diameter" },
		{ "valve.turns", v->geo.turns, "1", "turns per stage" },
		{ "valve.alpha", v->geo.alpha, "1", "dimensionless valve length" },
		{ "valve.Bs", v->mag.Bs, "T", "flux density in the steel at tau_y_max" },
		{ "valve.Hs", v->mag.Hs, "A/m", "field strength in the steel" },
		{ "valve.current", v->mag.current, "A", "current to achieve tau_y_max" },
		{ "valve.power", v->mag.power, "W", "power to achieve tau_y_max" },
		{ "valve.resistance", v->mag.R_stage * v->geo.stages, "ohm", "coil resistance, stages in series" },
		{ "valve.voltage_series", v->mag.v_series, "V", "supply voltage, stages in series" },
		{ "valve.voltage_parallel", v->mag.v_parallel, "V", "supply voltage, stages in parallel" },
		{ "valve.inductance", v->mag.L_stage * v->geo.stages, "H", "inductance, stages in series" },
		{ "valve.time_constant", v->mag.tau, "s", "time constant (constant voltage)" },
		{ "valve.q_max", v->Q, "m3/s", "flow of the indicators" },
		{ "valve.dp_max", v->dp_max, "Pa", "pressure drop at Q_max and tau_y_max" },
		{ "valve.dp0", v->dp0, "Pa", "pressure drop at Q_max and zero field" },
		{ "valve.control_ratio", v->control_ratio, "1", "control ratio (Eq. 7)" },
		{ "valve.reynolds", v->reynolds, "1", "Reynolds number (Eq. 8)" },
		{ "sizing.q_max", f->Q_max, "m3/s", "design flow Q_max" },
		{ "sizing.dp_target", f->dP_target, "Pa", "design pressure drop at Q_max" },
		{ "sizing.stages", s->geo.stages, "1", "chosen stage number" },
		{ "sizing.wraps", s->geo.wraps, "1", "chosen wraps" },
		{ "sizing.gap", s->geo.h, "m", "gap tuned to the target" },
		{ "sizing.current", s->mag.current, "A", "current of the chosen design" },
		{ "sizing.control_ratio", s->control_ratio, "1", "control ratio of the chosen design" },
		{ "sizing.dp_max", s->dp_max, "Pa", "pressure drop of the chosen design at Q_max" },
	};
	size_t i, n = sizeof all / sizeof all[0];

	for (i = 0; i < n && i < max; i++)
		out[i] = all[i];
	return n;
}
