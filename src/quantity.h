/* quantity.h - every quantity mrlg reports, said once: its key, its words,
 * its symbol, its SI unit and the unit it is shown in, the digits shown, how
 * it is read from the engine's results, and the limit it is judged against.
 *
 * Table 2, Figure 8, --summary, the XLSX, the CSV and the TUI loop over
 * these tables; none of them spells a label, a unit scaling or a verdict of
 * its own (the verdicts are requirements.h's).  Three tables, by what a quantity is read from: a valve design
 * (Table 2, the Figure 8 indicators), an impact result (the impact metrics)
 * and one sample of an impact's time series.  To add a quantity, add a row
 * to the table of what it is read from (quantity.c); the outputs that loop
 * over the table show it, and tests/test-quantity.c checks its shown unit
 * against udunits. */
#ifndef MRLG_QUANTITY_H
#define MRLG_QUANTITY_H

#include <stddef.h>

#include "control-study.h"
#include "impact.h"
#include "requirements.h"
#include "sizing.h"

/* The limits a quantity can be judged against. */
enum mrlg_limit_kind {
	MRLG_LIMIT_NONE,
	MRLG_LIMIT_BS,		/* below the steel's saturation limit */
	MRLG_LIMIT_CURRENT,	/* the wire's rating and short-time allowance */
	MRLG_LIMIT_DP,		/* the (ΔPmax, Qmax) target within MRLG_TARGET_TOLERANCE */
	MRLG_LIMIT_RE,		/* below the critical Reynolds number */
};

/* How close the valve's ΔPmax at Qmax must come to the target of steps F-I,
 * and the final valve's worst-case peak force to the preliminary one's. */
#define MRLG_TARGET_TOLERANCE MRLG_REVIEW_TOLERANCE

/* What the limits are for one case and flow, SI. */
struct mrlg_limits {
	double Bs_max;		/* T */
	double I_rating, I_short;	/* A */
	double Re_max;
	double dP_target;	/* Pa */
};

/* Flags of a quantity: where it is shown. */
#define MRLG_QTY_TABLE2	0x1	/* a row of Table 2 */
#define MRLG_QTY_INT	0x4	/* a whole number */

struct mrlg_qty {
	const char *key;	/* "current": the --summary key after "valve." etc. */
	const char *label;	/* in words, plain text: "current to achieve tau_y,max" */
	const char *title;	/* in words, Pango markup, as the seed's tables and figures */
	const char *symbol;	/* Pango markup, "" if none */
	const char *plain;	/* the symbol in plain text, "" if none */
	const char *column;	/* a column heading without the unit: "current I" */
	const char *unit;	/* SI, udunits spelling; "1" for a pure number */
	const char *shown;	/* the unit it is shown in ("mm", "MPa", "1") */
	double scale;		/* shown = SI x scale (checked against udunits by a test) */
	int digits;		/* significant digits shown */
	unsigned flags;		/* MRLG_QTY_* */
	enum mrlg_limit_kind limit;
	double (*get)(const void *obj);	/* the SI value from the object of the table */
};

/* The design quantities (of struct mrlg_design), in the order of Table 2. */
const struct mrlg_qty *mrlg_qty_design(size_t *n);

/* The indicators (a)-(f) of Figure 8, design quantities. */
#define MRLG_FIG8_PANELS 6

/* Indicator i < MRLG_FIG8_PANELS of Figure 8, and its panel title in words
 * (plain text, without the "(a)"). */
const struct mrlg_qty *mrlg_qty_fig8(size_t i, const char **title);

/* The indicator columns of the Figure 8 grid, after its gap, stages and
 * wraps: column i < MRLG_GRID_COLUMNS. */
#define MRLG_GRID_COLUMNS 7
const struct mrlg_qty *mrlg_qty_grid(size_t i);

/* A column heading: the quantity's column name and its shown unit,
 * "gap h (mm)", "Re (-)"; a count has none, "stages n". */
void mrlg_qty_heading(const struct mrlg_qty *q, char *buf, size_t size);

/* What a value outside the tables is (a caption's, a legend's, a status
 * line's, a side table's), for the unit it is shown in: the one place such
 * a scaling is written.  The scales are checked against udunits by
 * tests/test-quantity.c. */
enum mrlg_show {
	MRLG_SHOW_LENGTH,	/* gaps, diameters, strokes: m shown in mm */
	MRLG_SHOW_FORCE,	/* N in kN */
	MRLG_SHOW_STRESS,	/* yield stresses: Pa in kPa */
	MRLG_SHOW_PRESSURE,	/* pressures: Pa in MPa */
	MRLG_SHOW_FLOW,		/* flows: m3/s in 10^-3 m3/s (L/s), as Figure 9's axis */
	MRLG_SHOW_TIME,		/* short times (offsets, errors, latencies): s in ms */
	MRLG_SHOW_FRACTION,	/* fractions: 1 in % */
	MRLG_SHOW_KINDS
};

/* The SI unit, the shown unit (udunits spelling) and the scale of kind
 * (shown = SI x scale). */
struct mrlg_show_unit {
	const char *unit, *shown;
	double scale;
};
const struct mrlg_show_unit *mrlg_show_unit(enum mrlg_show kind);

/* An SI value of kind in the unit it is shown in. */
double mrlg_show(enum mrlg_show kind, double si);

/* The impact metrics (of struct mrlg_impact_result). */
const struct mrlg_qty *mrlg_qty_impact(size_t *n);

/* The columns of a time series (of struct mrlg_impact_sample). */
const struct mrlg_qty *mrlg_qty_sample(size_t *n);

/* One landing of the envelope: point (iv, im) of e under strategy k. */
struct mrlg_envelope_cell {
	const struct mrlg_envelope *e;
	int iv, im, k;
};

/* The results of one landing of the envelope (of struct mrlg_envelope_cell):
 * its sink speed and drop mass, whether it finished, its peak force, load
 * factor, stroke, efficiency, current, coil power, Reynolds number, the
 * constant strategy's yield stress (NAN for the others) and its gain over
 * the passive strut (NAN where a strategy of the point did not finish). */
const struct mrlg_qty *mrlg_qty_envelope(size_t *n);

/* One run of the coil-speed study: run i < MRLG_STUDY_N_L of cs. */
struct mrlg_coil_speed_row {
	const struct mrlg_control_study *cs;
	int i;
};

/* The results of one run of the coil-speed study (of struct
 * mrlg_coil_speed_row): the factor on L, the time constant, whether it
 * finished, the peak force and the efficiency (NAN when it did not). */
const struct mrlg_qty *mrlg_qty_coil_speed(size_t *n);

/* The quantity of table (t, n) with key, or NULL. */
const struct mrlg_qty *mrlg_qty_find(const struct mrlg_qty *t, size_t n, const char *key);

/* The value of q read from obj, SI. */
double mrlg_qty_si(const struct mrlg_qty *q, const void *obj);

/* A value of q, SI, in q's shown unit. */
double mrlg_qty_shown(const struct mrlg_qty *q, double si);

/* An SI value of q as text in the shown unit to q's digits, without the
 * unit: "2.593", "12"; "-0" is written "0", a value that is not finite "". */
void mrlg_qty_format(const struct mrlg_qty *q, double si, char *buf, size_t size);

/* A relative change frac as a percentage to one decimal with its sign:
 * "+4.9 %", "−0.3 %" (a true minus, as the captions write it), "0.0 %"
 * when it rounds to zero (never "-0.0 %"). */
void mrlg_format_change(double frac, char *buf, size_t size);

/* The shown unit as text, "-" for a pure number. */
const char *mrlg_qty_unit_text(const struct mrlg_qty *q);

/* A Figure 8 indicator of design d, or NAN when d is NULL or has no geometry. */
double mrlg_qty_indicator(const struct mrlg_qty *q, const struct mrlg_design *d);

/* Judge design quantity q of d against lim, a quantity with a limit
 * (q->limit != MRLG_LIMIT_NONE): the verdicts and their words are those of
 * the requirements (requirements.h, mrlg_verdict_name); a current within
 * the short-time allowance only is MRLG_CONDITIONAL. */
enum mrlg_verdict mrlg_qty_judge(const struct mrlg_qty *q, const struct mrlg_design *d,
    const struct mrlg_limits *lim);

/* The limit of q in words, plain UTF-8 ("< 1.3 T", "≤ 2.5 A (short-time
 * 2.65 A)"), "" when none applies. */
void mrlg_qty_limit_text(const struct mrlg_qty *q, const struct mrlg_limits *lim, char *buf,
    size_t size);

/* A line a figure draws for a limit of q. */
struct mrlg_limit_line {
	double si;		/* where, SI */
	const char *tag;	/* a short name: "rated", "Re,c" */
	char label[64];		/* in words with the value, plain: "rating 2.5 A" */
};

/* The limit lines of q (at most 2) into out; returns how many. */
size_t mrlg_qty_limit_lines(const struct mrlg_qty *q, const struct mrlg_limits *lim,
    struct mrlg_limit_line *out);

/* Where a figure cuts q's axis, SI (values beyond leave the frame, as the
 * seed's Figure 8(c) does), or NAN to scale to the data. */
double mrlg_qty_axis_max(const struct mrlg_qty *q, const struct mrlg_limits *lim);

#endif
