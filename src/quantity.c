/* quantity.c - the tables of every reported quantity (see quantity.h), and
 * how a value of one is shown and judged. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "quantity.h"

/* A getter of the SI value of a field or expression of one object kind. */
#define GET(kind, type, name, expr)					\
	static double							\
	kind##_##name(const void *obj)					\
	{								\
		const type *x = obj;					\
		return (expr);						\
	}
#define D(name, expr) GET(design, struct mrlg_design, name, expr)
#define I(name, expr) GET(impact, struct mrlg_impact_result, name, expr)
#define S(name, expr) GET(sample, struct mrlg_impact_sample, name, expr)

D(stage_l, x->geo.stage_l)
D(stages, x->geo.stages)
D(wraps, x->geo.wraps)
D(h, x->geo.h)
D(l, x->geo.l)
D(ta, x->geo.ta)
D(tb, x->geo.tb)
D(wc, x->geo.wc)
D(hc, x->geo.hc)
D(d, x->geo.d)
D(D, x->geo.D)
D(turns, x->geo.turns)
D(alpha, x->geo.alpha)
D(Bs, x->mag.Bs)
D(Hs, x->mag.Hs)
D(current, x->mag.current)
D(power, x->mag.power)
D(resistance, x->mag.R_stage * x->geo.stages)
D(v_series, x->mag.v_series)
D(v_parallel, x->mag.v_parallel)
D(inductance, x->mag.L_stage * x->geo.stages)
D(Q, x->Q)
D(dp_max, x->dp_max)
D(dp0, x->dp0)
D(lambda, x->control_ratio)
D(reynolds, x->reynolds)
D(tau, x->mag.tau)

#define T2 MRLG_QTY_TABLE2
#define INT MRLG_QTY_INT

/* Table 2's rows in the order of the seed's Table 2, with the other design
 * results of --summary between them. */
static const struct mrlg_qty design_table[] = {
	{ "stage_length", "length of one stage", "Length of 1 valve (stage)",
	  "<i>l</i>/<i>n</i>", "l/n", "stage length l/n", "m", "mm", 1e3, 4, T2, 0, design_stage_l },
	{ "l", "total valve length", "Total valve length", "<i>l</i>", "l", "length l",
	  "m", "mm", 1e3, 4, 0, 0, design_l },
	{ "stages", "stage number", "Stage number", "<i>n</i>", "n", "stages n",
	  "1", "1", 1, 0, T2 | INT, 0, design_stages },
	{ "wraps", "coil wraps", "Wrap number", "", "", "wraps",
	  "1", "1", 1, 0, T2 | INT, 0, design_wraps },
	{ "gap", "valve gap height", "Valve gap height", "<i>h</i>", "h", "gap h",
	  "m", "mm", 1e3, 4, T2, 0, design_h },
	{ "ta", "bobbin core radius", "Bobbin core radius", "<i>t</i><sub>a</sub>", "ta",
	  "core radius ta", "m", "mm", 1e3, 4, T2, 0, design_ta },
	{ "tb", "flange height", "Flange height", "<i>t</i><sub>b</sub>", "tb",
	  "flange height tb", "m", "mm", 1e3, 4, T2, 0, design_tb },
	{ "wc", "coil width", "Coil width", "<i>w</i><sub>c</sub>", "wc", "coil width wc",
	  "m", "mm", 1e3, 4, T2, 0, design_wc },
	{ "hc", "coil height", "Coil height", "<i>h</i><sub>c</sub>", "hc", "coil height hc",
	  "m", "mm", 1e3, 4, 0, 0, design_hc },
	{ "d", "mean valve diameter", "Mean valve diameter", "<i>d</i>", "d",
	  "mean diameter d", "m", "mm", 1e3, 4, T2, 0, design_d },
	{ "D", "valve diameter", "Valve diameter", "<i>D</i>", "D", "diameter D",
	  "m", "mm", 1e3, 4, T2, 0, design_D },
	{ "turns", "turns per stage", "Number of turns per stage", "<i>N</i>", "N",
	  "turns N", "1", "1", 1, 0, T2 | INT, 0, design_turns },
	{ "alpha", "dimensionless valve length", "Dimensionless valve length", "α", "alpha",
	  "alpha", "1", "1", 1, 4, T2, 0, design_alpha },
	{ "Bs", "flux density in the steel at tau_y_max", "Flux density in the steel",
	  "<i>B</i><sub>s</sub>", "Bs", "Bs", "T", "T", 1, 4, T2, MRLG_LIMIT_BS,
	  design_Bs },
	{ "Hs", "field strength in the steel", "Field strength in the steel",
	  "<i>H</i><sub>s</sub>", "Hs", "Hs", "A/m", "kA/m", 1e-3, 4, 0, 0, design_Hs },
	{ "current", "current to achieve tau_y_max", "Current to achieve τ<sub>y,max</sub>",
	  "<i>I</i>", "I", "current I", "A", "A", 1, 4, T2, MRLG_LIMIT_CURRENT,
	  design_current },
	{ "power", "power to achieve tau_y_max", "Power to achieve τ<sub>y,max</sub>",
	  "<i>P</i>", "P", "power P", "W", "W", 1, 4, T2, 0, design_power },
	{ "resistance", "coil resistance, stages in series", "Coil resistance, stages in series",
	  "<i>R</i>", "R", "resistance R", "ohm", "ohm", 1, 4, T2, 0, design_resistance },
	{ "voltage_series", "supply voltage, stages in series",
	  "Supply voltage, stages in series", "<i>V</i>", "V", "voltage V", "V", "V", 1, 4, T2,
	  0, design_v_series },
	{ "voltage_parallel", "supply voltage, stages in parallel",
	  "Supply voltage, stages in parallel", "<i>V</i><sub>par</sub>", "Vpar",
	  "voltage Vpar", "V", "V", 1, 4, T2, 0, design_v_parallel },
	{ "inductance", "inductance, stages in series", "Inductance, stages in series",
	  "<i>L</i>", "L", "inductance L", "H", "mH", 1e3, 4, 0, 0, design_inductance },
	{ "q_max", "flow of the indicators", "Flow of the indicators", "<i>Q</i>", "Q",
	  "flow Q", "m3/s", "m3/s", 1, 4, 0, 0, design_Q },
	{ "dp_max", "pressure drop at Q_max and tau_y_max",
	  "Maximum pressure drop at <i>Q</i><sub>max</sub>", "Δ<i>P</i><sub>max</sub>", "dPmax",
	  "dPmax", "Pa", "MPa", 1e-6, 4, T2, MRLG_LIMIT_DP, design_dp_max },
	{ "dp0", "pressure drop at Q_max and zero field",
	  "Zero-field pressure drop at <i>Q</i><sub>max</sub>", "Δ<i>P</i><sub>0</sub>", "dP0",
	  "dP0", "Pa", "MPa", 1e-6, 4, T2, 0, design_dp0 },
	{ "control_ratio", "control ratio (Eq. 7)", "Control ratio (Eq. 7)", "λ", "lambda",
	  "control ratio", "1", "1", 1, 4, T2, 0, design_lambda },
	{ "reynolds", "Reynolds number (Eq. 8)", "Reynolds number (Eq. 8)", "<i>Re</i>", "Re",
	  "Re", "1", "1", 1, 4, T2, MRLG_LIMIT_RE, design_reynolds },
	{ "time_constant", "time constant (constant voltage)", "Time constant", "τ", "tau",
	  "time constant", "s", "ms", 1e3, 4, T2, 0, design_tau },
};

/* Figure 8's panels, in the seed's order. */
static const struct {
	const char *key, *title;
} fig8_table[MRLG_FIG8_PANELS] = {
	{ "Bs", "Magnetic flux density in the steel" },
	{ "control_ratio", "Control ratio" },
	{ "current", "Current" },
	{ "time_constant", "Time constant" },
	{ "reynolds", "Reynolds number" },
	{ "dp_max", "Maximum pressure drop" },
};

/* The indicator columns of the Figure 8 grid (CSV, XLSX), in order. */
static const char *const grid_table[MRLG_GRID_COLUMNS] = {
	"Bs", "current", "time_constant", "reynolds", "dp_max", "dp0", "control_ratio",
};

I(Fs_max, x->Fs_max)
I(t_Fs_max, x->t_Fs_max)
I(Ft_max, x->Ft_max)
I(s_max, x->s_max)
I(decel_max, x->decel_max)
I(Q_max, x->Q_max)
I(dP_Qmax, x->dP_Qmax)
I(td, x->td)
I(P2_min, x->P2_min)
I(eta, x->eta)
I(E_impact, x->E_impact)
I(E_absorbed, x->E_absorbed)
I(E_dissipated, x->E_dissipated)
I(t_end, x->t_end)

/* The metrics of one landing impact. */
static const struct mrlg_qty impact_table[] = {
	{ "peak_force", "peak strut force", "Peak strut force", "<i>F</i><sub>s,max</sub>",
	  "Fs,max", "Fs max", "N", "kN", 1e-3, 4, 0, 0, impact_Fs_max },
	{ "peak_force_time", "time of the peak force", "Time of the peak strut force",
	  "<i>t</i>(<i>F</i><sub>s,max</sub>)", "t(Fs,max)", "t at Fs max", "s", "s", 1, 4, 0, 0,
	  impact_t_Fs_max },
	{ "peak_tyre_force", "peak tyre force", "Peak tyre force", "<i>F</i><sub>t,max</sub>",
	  "Ft,max", "Ft max", "N", "kN", 1e-3, 4, 0, 0, impact_Ft_max },
	{ "max_stroke", "maximum stroke", "Maximum stroke", "<i>s</i><sub>max</sub>", "smax",
	  "stroke max", "m", "mm", 1e3, 4, 0, 0, impact_s_max },
	{ "peak_decel", "peak deceleration, g", "Peak deceleration", "", "", "decel max",
	  "1", "g", 1, 4, 0, 0, impact_decel_max },
	{ "q_max", "peak valve flow", "Peak valve flow", "<i>Q</i><sub>max</sub>", "Qmax",
	  "Q max", "m3/s", "m3/s", 1, 4, 0, 0, impact_Q_max },
	{ "dp_at_q_max", "drop at peak flow", "Valve pressure drop at peak flow",
	  "Δ<i>P</i>(<i>Q</i><sub>max</sub>)", "dP(Qmax)", "dP at Q max", "Pa", "MPa", 1e-6, 4,
	  0, 0, impact_dP_Qmax },
	{ "breakout_time", "break-out time td", "Break-out time", "<i>t</i><sub>d</sub>", "td",
	  "breakout td", "s", "s", 1, 4, 0, 0, impact_td },
	{ "p2_min", "lowest chamber-2 pressure", "Lowest chamber-2 pressure",
	  "<i>P</i><sub>2,min</sub>", "P2,min", "P2 min", "Pa", "MPa", 1e-6, 4, 0, 0,
	  impact_P2_min },
	{ "efficiency", "shock-strut efficiency", "Shock-strut efficiency", "η", "eta",
	  "efficiency", "1", "1", 1, 4, 0, 0, impact_eta },
	{ "energy_impact", "kinetic energy at first contact", "Energy of the impact",
	  "<i>E</i><sub>impact</sub>", "E impact", "E impact", "J", "J", 1, 4, 0, 0,
	  impact_E_impact },
	{ "energy_absorbed", "work of Fs, compression", "Energy absorbed in compression",
	  "<i>E</i><sub>absorbed</sub>", "E absorbed", "E absorbed", "J", "J", 1, 4, 0, 0,
	  impact_E_absorbed },
	{ "energy_dissipated", "valve dissipation", "Energy dissipated by the valve",
	  "<i>E</i><sub>dissipated</sub>", "E dissipated", "E dissipated", "J", "J", 1, 4, 0, 0,
	  impact_E_dissipated },
	{ "end", "end of the run", "End of the run", "<i>t</i><sub>end</sub>", "t end", "end",
	  "s", "s", 1, 4, 0, 0, impact_t_end },
};

S(t, x->t)
S(zp, x->zp)
S(zw, x->zw)
S(s, x->s)
S(sdot, x->sdot)
S(Fs, x->Fs)
S(Ft, x->Ft)
S(P1, x->P1)
S(P2, x->P2)
S(dP, x->dP)
S(Q, x->Q)
S(acc, x->acc)

/* The columns of a time series. */
static const struct mrlg_qty sample_table[] = {
	{ "t", "time from first contact", "Time", "<i>t</i>", "t", "t", "s", "s", 1, 9, 0, 0,
	  sample_t },
	{ "zp", "drop-mass displacement", "Drop-mass displacement", "<i>z</i><sub>p</sub>", "zp",
	  "zp", "m", "mm", 1e3, 6, 0, 0, sample_zp },
	{ "zw", "wheel displacement", "Wheel displacement", "<i>z</i><sub>w</sub>", "zw", "zw",
	  "m", "mm", 1e3, 6, 0, 0, sample_zw },
	{ "stroke", "strut stroke", "Stroke", "<i>s</i>", "s", "stroke", "m", "mm", 1e3, 6, 0, 0,
	  sample_s },
	{ "stroke_rate", "stroke rate", "Stroke rate", "d<i>s</i>/d<i>t</i>", "ds/dt",
	  "stroke rate", "m/s", "m/s", 1, 6, 0, 0, sample_sdot },
	{ "Fs", "strut force", "Strut force", "<i>F</i><sub>s</sub>", "Fs", "Fs", "N", "kN", 1e-3,
	  6, 0, 0, sample_Fs },
	{ "Ft", "tyre force", "Tyre force", "<i>F</i><sub>t</sub>", "Ft", "Ft", "N", "kN", 1e-3,
	  6, 0, 0, sample_Ft },
	{ "P1", "chamber-1 pressure", "Chamber-1 pressure", "<i>P</i><sub>1</sub>", "P1", "P1",
	  "Pa", "MPa", 1e-6, 6, 0, 0, sample_P1 },
	{ "P2", "chamber-2 pressure", "Chamber-2 pressure", "<i>P</i><sub>2</sub>", "P2", "P2",
	  "Pa", "MPa", 1e-6, 6, 0, 0, sample_P2 },
	{ "dP", "valve pressure drop P2 - P1", "Valve pressure drop", "Δ<i>P</i>", "dP", "dP",
	  "Pa", "MPa", 1e-6, 6, 0, 0, sample_dP },
	{ "Q", "valve flow", "Valve flow", "<i>Q</i>", "Q", "Q", "m3/s", "m3/s", 1, 6, 0, 0,
	  sample_Q },
	{ "acceleration", "drop-mass acceleration (negative decelerating)",
	  "Drop-mass acceleration", "d<sup>2</sup><i>z</i><sub>p</sub>/d<i>t</i><sup>2</sup>",
	  "d2zp/dt2", "acceleration", "m/s2", "m/s2", 1, 6, 0, 0, sample_acc },
};

#define E(name, expr) GET(envelope, struct mrlg_envelope_cell, name, expr)
#define ERUN(x) (&(x)->e->run[MRLG_ENVELOPE_AT((x)->e, (x)->iv, (x)->im, (x)->k)])
#define EOK(x, v) (ERUN(x)->ok ? (v) : NAN)

E(vsink, x->e->vsink[x->iv])
E(mp, x->e->mp[x->im])
E(ok, ERUN(x)->ok)
E(bottomed, ERUN(x)->bottomed)
E(Fs_max, EOK(x, ERUN(x)->Fs_max))
E(load_factor, EOK(x, ERUN(x)->load_factor))
E(s_max, EOK(x, ERUN(x)->s_max))
E(eta, EOK(x, ERUN(x)->eta))
E(I_max, EOK(x, ERUN(x)->I_max))
E(P_coil, EOK(x, ERUN(x)->P_coil))
E(Re_max, EOK(x, ERUN(x)->Re_max))
E(tau_y, x->k == MRLG_CONTROL_CONSTANT ? ERUN(x)->tau_y : NAN)
E(gain, x->e->gain[MRLG_ENVELOPE_AT(x->e, x->iv, x->im, x->k)])

/* One landing of the envelope.  A run that did not finish (it bottomed, or
 * chattered past the step limit) has no peak, stroke or efficiency to show:
 * those are NAN, never the numbers of a run cut short. */
static const struct mrlg_qty envelope_table[] = {
	{ "sink_speed", "sink speed", "Sink speed", "<i>V</i><sub>sink</sub>", "Vsink",
	  "Vsink", "m/s", "m/s", 1, 4, 0, 0, envelope_vsink },
	{ "drop_mass", "drop mass", "Drop mass", "<i>m</i><sub>p</sub>", "mp", "mp", "kg", "kg",
	  1, 5, 0, 0, envelope_mp },
	{ "finished", "1: ran to the end of the stroke", "Finished", "", "", "finished", "1",
	  "1", 1, 0, INT, 0, envelope_ok },
	{ "bottomed", "1: the strut bottomed", "Bottomed", "", "", "bottomed", "1", "1", 1, 0,
	  INT, 0, envelope_bottomed },
	{ "peak_force", "peak strut force", "Peak strut force", "<i>F</i><sub>s,max</sub>",
	  "Fs,max", "Fs max", "N", "kN", 1e-3, 4, 0, 0, envelope_Fs_max },
	{ "load_factor", "load factor Fs,max / (mp g)", "Load factor", "<i>n</i>", "n",
	  "load factor", "1", "1", 1, 4, 0, 0, envelope_load_factor },
	{ "max_stroke", "maximum stroke", "Maximum stroke", "<i>s</i><sub>max</sub>", "smax",
	  "stroke max", "m", "mm", 1e3, 4, 0, 0, envelope_s_max },
	{ "efficiency", "shock-strut efficiency", "Shock-strut efficiency", "η", "eta",
	  "efficiency", "1", "1", 1, 4, 0, 0, envelope_eta },
	{ "peak_current", "peak coil current", "Peak coil current", "<i>I</i><sub>max</sub>",
	  "Imax", "I max", "A", "A", 1, 4, 0, 0, envelope_I_max },
	{ "coil_power", "peak coil power", "Peak coil power", "<i>P</i><sub>coil</sub>",
	  "Pcoil", "P coil", "W", "W", 1, 4, 0, 0, envelope_P_coil },
	{ "reynolds_max", "peak Reynolds number of the gap flow", "Peak Reynolds number", "Re",
	  "Re", "Re max", "1", "1", 1, 4, 0, 0, envelope_Re_max },
	{ "yield_stress", "best constant yield stress (constant strategy)",
	  "Best constant yield stress", "τ<sub>y</sub>", "tau_y", "tau_y", "Pa", "kPa", 1e-3, 4,
	  0, 0, envelope_tau_y },
	{ "gain", "peak force saved over the passive strut", "Gain over the passive strut",
	  "", "", "gain", "%", "%", 1, 4, 0, 0, envelope_gain },
};

#define L(name, expr) GET(coil, struct mrlg_coil_speed_row, name, expr)
#define LOK(x, v) ((x)->cs->L_ok[(x)->i] ? (v) : NAN)

L(factor, x->cs->L_factor[x->i])
L(tau, x->cs->L_tau[x->i])
L(ok, x->cs->L_ok[x->i])
L(peak, LOK(x, x->cs->L_peak[x->i]))
L(eta, LOK(x, x->cs->L_eta[x->i]))

/* One run of the coil-speed study. */
static const struct mrlg_qty coil_speed_table[] = {
	{ "inductance_factor", "factor on the coil's inductance", "Factor on L", "", "",
	  "L factor", "1", "1", 1, 4, 0, 0, coil_factor },
	{ "time_constant", "coil time constant L / R", "Coil time constant",
	  "<i>L</i>/<i>R</i>", "L/R", "L/R", "s", "ms", 1e3, 4, 0, 0, coil_tau },
	{ "finished", "1: ran to the end of the stroke", "Finished", "", "", "finished", "1",
	  "1", 1, 0, INT, 0, coil_ok },
	{ "peak_force", "peak strut force", "Peak strut force", "<i>F</i><sub>s,max</sub>",
	  "Fs,max", "Fs max", "N", "kN", 1e-3, 4, 0, 0, coil_peak },
	{ "efficiency", "shock-strut efficiency", "Shock-strut efficiency", "η", "eta",
	  "efficiency", "1", "1", 1, 4, 0, 0, coil_eta },
};

/* The units of values shown outside the tables, by kind. */
static const struct mrlg_show_unit show_table[MRLG_SHOW_KINDS] = {
	[MRLG_SHOW_LENGTH] = { "m", "mm", 1e3 },
	[MRLG_SHOW_FORCE] = { "N", "kN", 1e-3 },
	[MRLG_SHOW_STRESS] = { "Pa", "kPa", 1e-3 },
	[MRLG_SHOW_PRESSURE] = { "Pa", "MPa", 1e-6 },
	[MRLG_SHOW_FLOW] = { "m3/s", "L/s", 1e3 },
	[MRLG_SHOW_TIME] = { "s", "ms", 1e3 },
	[MRLG_SHOW_FRACTION] = { "1", "%", 100 },
};

const struct mrlg_show_unit *
mrlg_show_unit(enum mrlg_show kind)
{
	return &show_table[kind];
}

double
mrlg_show(enum mrlg_show kind, double si)
{
	return si * show_table[kind].scale;
}

const struct mrlg_qty *
mrlg_qty_design(size_t *n)
{
	*n = sizeof design_table / sizeof design_table[0];
	return design_table;
}

const struct mrlg_qty *
mrlg_qty_fig8(size_t i, const char **title)
{
	if (title != NULL)
		*title = fig8_table[i].title;
	return mrlg_qty_find(design_table, sizeof design_table / sizeof design_table[0],
	    fig8_table[i].key);
}

const struct mrlg_qty *
mrlg_qty_grid(size_t i)
{
	return mrlg_qty_find(design_table, sizeof design_table / sizeof design_table[0],
	    grid_table[i]);
}

const struct mrlg_qty *
mrlg_qty_impact(size_t *n)
{
	*n = sizeof impact_table / sizeof impact_table[0];
	return impact_table;
}

const struct mrlg_qty *
mrlg_qty_sample(size_t *n)
{
	*n = sizeof sample_table / sizeof sample_table[0];
	return sample_table;
}

const struct mrlg_qty *
mrlg_qty_envelope(size_t *n)
{
	*n = sizeof envelope_table / sizeof envelope_table[0];
	return envelope_table;
}

const struct mrlg_qty *
mrlg_qty_coil_speed(size_t *n)
{
	*n = sizeof coil_speed_table / sizeof coil_speed_table[0];
	return coil_speed_table;
}

const struct mrlg_qty *
mrlg_qty_find(const struct mrlg_qty *t, size_t n, const char *key)
{
	size_t i;

	for (i = 0; i < n; i++)
		if (strcmp(t[i].key, key) == 0)
			return &t[i];
	return NULL;
}

double
mrlg_qty_si(const struct mrlg_qty *q, const void *obj)
{
	return q->get(obj);
}

double
mrlg_qty_shown(const struct mrlg_qty *q, double si)
{
	return si * q->scale;
}

void
mrlg_qty_format(const struct mrlg_qty *q, double si, char *buf, size_t size)
{
	double v = mrlg_qty_shown(q, si);

	if (!isfinite(v)) {
		snprintf(buf, size, "%s", "");
		return;
	}
	if (q->flags & MRLG_QTY_INT)
		snprintf(buf, size, "%.0f", v);
	else
		snprintf(buf, size, "%.*g", q->digits, v);
	/* A value that rounds to zero is zero, whatever its sign. */
	if (buf[0] == '-' && strspn(buf + 1, "0.") == strlen(buf + 1))
		memmove(buf, buf + 1, strlen(buf));
}

void
mrlg_format_change(double frac, char *buf, size_t size)
{
	double pct = round(frac * 1000) / 10;

	if (pct == 0 || !isfinite(pct))
		snprintf(buf, size, isfinite(pct) ? "0.0 %%" : "");
	else
		snprintf(buf, size, "%s%.1f %%", pct < 0 ? "−" : "+", fabs(pct));
}

const char *
mrlg_qty_unit_text(const struct mrlg_qty *q)
{
	return strcmp(q->shown, "1") == 0 ? "-" : q->shown;
}

void
mrlg_qty_heading(const struct mrlg_qty *q, char *buf, size_t size)
{
	if ((q->flags & MRLG_QTY_INT) && strcmp(q->unit, "1") == 0)
		snprintf(buf, size, "%s", q->column);	/* a count */
	else
		snprintf(buf, size, "%s (%s)", q->column, mrlg_qty_unit_text(q));
}

double
mrlg_qty_indicator(const struct mrlg_qty *q, const struct mrlg_design *d)
{
	return d == NULL || !d->feasible ? NAN : q->get(d);
}

enum mrlg_verdict
mrlg_qty_judge(const struct mrlg_qty *q, const struct mrlg_design *d,
    const struct mrlg_limits *lim)
{
	/* The flags of Bs, I and Re are the design's own (sizing.c), which the
	 * sweep's choice of design is made on. */
	switch (q->limit) {
	case MRLG_LIMIT_BS:
		return d->Bs_ok ? MRLG_MET : MRLG_NOT_MET;
	case MRLG_LIMIT_CURRENT:
		return d->current == MRLG_CURRENT_RATED ? MRLG_MET :
		    d->current == MRLG_CURRENT_SHORT_TIME ? MRLG_CONDITIONAL :
		    MRLG_NOT_MET;
	case MRLG_LIMIT_DP:
		return fabs(d->dp_max - lim->dP_target) <= MRLG_TARGET_TOLERANCE * lim->dP_target ?
		    MRLG_MET : MRLG_NOT_MET;
	case MRLG_LIMIT_RE:
		return d->Re_ok ? MRLG_MET : MRLG_NOT_MET;
	default:
		return MRLG_ADVISORY;	/* no limit: nothing to judge */
	}
}

void
mrlg_qty_limit_text(const struct mrlg_qty *q, const struct mrlg_limits *lim, char *buf,
    size_t size)
{
	switch (q->limit) {
	case MRLG_LIMIT_BS:
		snprintf(buf, size, "< %.3g %s", lim->Bs_max * q->scale, q->shown);
		break;
	case MRLG_LIMIT_CURRENT:
		snprintf(buf, size, "≤ %.3g %s (short-time %.3g %s)", lim->I_rating * q->scale,
		    q->shown, lim->I_short * q->scale, q->shown);
		break;
	case MRLG_LIMIT_DP:
		snprintf(buf, size, "%.3g %s ± %g %%", lim->dP_target * q->scale, q->shown,
		    MRLG_TARGET_TOLERANCE * 100);
		break;
	case MRLG_LIMIT_RE:
		snprintf(buf, size, "< %.4g", lim->Re_max);
		break;
	default:
		snprintf(buf, size, "%s", "");
		break;
	}
}

/* Limit line l at si (SI) of q, tagged tag, labelled words and the value
 * in q's shown unit. */
static void
limit_line(struct mrlg_limit_line *l, const struct mrlg_qty *q, double si, const char *tag,
    const char *words)
{
	l->si = si;
	l->tag = tag;
	snprintf(l->label, sizeof l->label, "%s %.3g %s", words, si * q->scale, q->shown);
}

size_t
mrlg_qty_limit_lines(const struct mrlg_qty *q, const struct mrlg_limits *lim,
    struct mrlg_limit_line *out)
{
	switch (q->limit) {
	case MRLG_LIMIT_BS:
		limit_line(&out[0], q, lim->Bs_max, "Bs,max", "saturation limit");
		return 1;
	case MRLG_LIMIT_CURRENT:
		limit_line(&out[0], q, lim->I_rating, "rated", "rating");
		limit_line(&out[1], q, lim->I_short, "short", "short-time");
		return 2;
	case MRLG_LIMIT_DP:
		limit_line(&out[0], q, lim->dP_target, "target", "desired");
		return 1;
	case MRLG_LIMIT_RE:
		/* A pure number: no unit after it. */
		out[0].si = lim->Re_max;
		out[0].tag = "Re,c";
		snprintf(out[0].label, sizeof out[0].label, "critical Re %.4g", lim->Re_max);
		return 1;
	default:
		return 0;
	}
}

double
mrlg_qty_axis_max(const struct mrlg_qty *q, const struct mrlg_limits *lim)
{
	/* Currents far beyond the allowance (many stages, few wraps) and
	 * turbulent Reynolds numbers would squash the range that decides the
	 * design: cut at three times the allowance and twice the critical Re. */
	switch (q->limit) {
	case MRLG_LIMIT_CURRENT:
		return 3 * lim->I_short;
	case MRLG_LIMIT_RE:
		return 2 * lim->Re_max;
	default:
		return NAN;
	}
}
