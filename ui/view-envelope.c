/* view-envelope.c - the landing envelope (issue 10 §3) as a text heat map:
 * sink speed across, drop mass up, one cell per point of the [envelope]
 * grid, its character (and colour) the bin of the value on the legend's
 * scale.  Up and Down choose the map: the better MR strategy's gain over
 * the passive strut, each MR strategy's gain, and each strategy's peak
 * force, load factor, efficiency, stroke, current, coil power, Reynolds
 * number and (constant) yield stress.  The point of least gain (the
 * envelope's worst, envelope.gain_worst) is shown in reverse video.
 *
 * Every value is the engine's (envelope.h), named, shown and formatted by
 * the envelope's quantity table (mrlg_qty_envelope); the view only bins
 * them for the characters.  The envelope is computed beside the loop (envjob.h):
 * until the run of the current case is in, the view says "computing" and
 * shows the last one faintly. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "envjob.h"
#include "term.h"
#include "views.h"

/* The scale: low to high, one character a bin, in every mode. */
static const char ramp[] = ".:-=+*#%@";
#define NLEV ((int)sizeof ramp - 1)
/* The series colour of each bin: blue, cyan, green, yellow, red. */
static const int ramp_colour[NLEV] = { 5, 5, 0, 0, 2, 1, 1, 4, 4 };

/* Rows that are not the map: title, state, mass label, speed ticks, speed
 * label, the scale's lines, the marks, two summary lines. */
#define LEGEND_LINES 3
#define ENV_TEXT_ROWS (8 + LEGEND_LINES)
#define CELL_W_MAX 4
#define CELL_H_MAX 2

/* The better MR strategy of each point, as a map's strategy. */
#define BEST_MR MRLG_CONTROL_NSTRATEGIES

/* A map: a quantity of the envelope's table (mrlg_qty_envelope) under a
 * strategy, or the gain of the better MR strategy. */
struct map {
	const char *qty;
	int k;
};

#define EACH(q) { q, MRLG_CONTROL_PLATEAU }, { q, MRLG_CONTROL_CONSTANT }, \
	{ q, MRLG_CONTROL_PASSIVE }
static const struct map maps[] = {
	{ "gain", BEST_MR }, { "gain", MRLG_CONTROL_PLATEAU }, { "gain", MRLG_CONTROL_CONSTANT },
	EACH("peak_force"), EACH("load_factor"), EACH("efficiency"), EACH("max_stroke"),
	/* The constant strategy's runs have no coil in them (its current is 0). */
	{ "peak_current", MRLG_CONTROL_PLATEAU }, { "coil_power", MRLG_CONTROL_PLATEAU },
	{ "reynolds_max", MRLG_CONTROL_PLATEAU }, { "reynolds_max", MRLG_CONTROL_CONSTANT },
	{ "yield_stress", MRLG_CONTROL_CONSTANT },
};
#undef EACH
#define NMAPS ((int)(sizeof maps / sizeof maps[0]))

/* What a point of a map holds. */
enum point { POINT_VALUE, POINT_BOTTOMED, POINT_FAILED, POINT_NO_GAIN };

int
view_envelope_maps(void)
{
	return NMAPS;
}

static const struct mrlg_qty *
qty(const char *key)
{
	const struct mrlg_qty *tab;
	size_t n;

	tab = mrlg_qty_envelope(&n);
	return mrlg_qty_find(tab, n, key);
}

static int
is_gain(const struct map *m)
{
	return strcmp(m->qty, "gain") == 0;
}

/* The value of map m at point (iv, im), SI, into *v. */
static enum point
map_value(const struct map *m, const struct mrlg_envelope *e, int iv, int im, double *v)
{
	const struct mrlg_envelope_run *r = &e->run[MRLG_ENVELOPE_AT(e, iv, im, 0)];
	struct mrlg_envelope_cell x = { .e = e, .iv = iv, .im = im, .k = m->k };

	/* No gain where a strategy of the point did not finish (NAN). */
	*v = m->k == BEST_MR ? e->gain_best[(size_t)im * e->n_v + iv] :
	    mrlg_qty_si(qty(m->qty), &x);
	if (isfinite(*v))
		return POINT_VALUE;
	if (is_gain(m))
		return POINT_NO_GAIN;
	return r[m->k].bottomed ? POINT_BOTTOMED : POINT_FAILED;
}

/* The map's title: strategy and quantity. */
static void
map_title(const struct map *m, char *buf, size_t size)
{
	snprintf(buf, size, "%s, %s", m->k == BEST_MR ? "best MR" :
	    mrlg_control_strategy_name(m->k), qty(m->qty)->label);
}

/* An SI value of map m as text in the unit shown. */
static void
map_format(const struct map *m, double si, char *buf, size_t size)
{
	mrlg_qty_format(qty(m->qty), si, buf, size);
}

/* The range of the map's values; 0 when it has none. */
static int
map_range(const struct map *m, const struct mrlg_envelope *e, double *lo, double *hi)
{
	int iv, im, have = 0;
	double v;

	for (im = 0; im < e->n_m; im++)
		for (iv = 0; iv < e->n_v; iv++) {
			if (map_value(m, e, iv, im, &v) != POINT_VALUE)
				continue;
			if (!have || v < *lo)
				*lo = v;
			if (!have || v > *hi)
				*hi = v;
			have = 1;
		}
	return have;
}

static int
level_of(double v, double lo, double hi)
{
	int l;

	if (!(hi > lo))
		return 0;
	l = (int)floor((v - lo) / (hi - lo) * NLEV);
	return l < 0 ? 0 : l >= NLEV ? NLEV - 1 : l;
}

/* The geometry of the map in the pane. */
struct layout {
	int lw;			/* the mass labels' column */
	int cw, ch;		/* a point's cell */
	int top;		/* the first map row */
};

static void
mass_label(const struct mrlg_envelope *e, int im, char *buf, size_t size)
{
	mrlg_qty_format(qty("drop_mass"), e->mp[im], buf, size);
}

static void
speed_label(const struct mrlg_envelope *e, int iv, char *buf, size_t size)
{
	mrlg_qty_format(qty("sink_speed"), e->vsink[iv], buf, size);
}

/* "drop mass, kg": an axis's quantity and unit. */
static void
axis_label(const char *key, char *buf, size_t size)
{
	const struct mrlg_qty *q = qty(key);

	snprintf(buf, size, "%s, %s", q->label, mrlg_qty_unit_text(q));
}

/* 0 if the map fits r, else -1 with the pane size it needs in *need_w, *need_h. */
static int
layout_make(const struct mrlg_envelope *e, const struct canvas_rect *r, struct layout *l,
    int *need_w, int *need_h)
{
	char lab[32];
	int im, len;

	l->lw = 0;
	for (im = 0; im < e->n_m; im++) {
		mass_label(e, im, lab, sizeof lab);
		len = (int)strlen(lab) + 1;
		if (len > l->lw)
			l->lw = len;
	}
	l->cw = (r->w - l->lw) / e->n_v;
	l->ch = (r->h - ENV_TEXT_ROWS) / e->n_m;
	if (l->cw > CELL_W_MAX)
		l->cw = CELL_W_MAX;
	if (l->ch > CELL_H_MAX)
		l->ch = CELL_H_MAX;
	l->top = 3;
	*need_w = l->lw + e->n_v;
	*need_h = ENV_TEXT_ROWS + e->n_m;
	return l->cw >= 1 && l->ch >= 1 ? 0 : -1;
}

/* The cells of the map, highest mass on top. */
static void
draw_cells(const struct tui *t, struct canvas *cv, const struct canvas_rect *r,
    const struct layout *l, const struct map *m, const struct mrlg_envelope *e, int faint)
{
	double v, lo = 0, hi = 0;
	int iv, im, row, x, y, dy, dx, style, have;
	char lab[32], ascii;
	enum point p;

	have = map_range(m, e, &lo, &hi);
	for (im = e->n_m - 1, row = 0; im >= 0; im--, row++) {
		y = r->y + l->top + row * l->ch;
		mass_label(e, im, lab, sizeof lab);
		canvas_text(cv, r, r->x + l->lw - 1 - (int)strlen(lab), y + (l->ch - 1) / 2, lab,
		    CANVAS_STYLE_LABEL);
		for (iv = 0; iv < e->n_v; iv++) {
			p = map_value(m, e, iv, im, &v);
			style = CANVAS_STYLE_LIMIT;
			if (p == POINT_VALUE && have) {
				ascii = ramp[level_of(v, lo, hi)];
				style = t->colour ? CANVAS_STYLE_SERIES +
				    ramp_colour[level_of(v, lo, hi)] : CANVAS_STYLE_NORMAL;
			} else {
				ascii = p == POINT_BOTTOMED ? '!' : p == POINT_FAILED ? '?' : 'x';
			}
			if (faint)
				style = CANVAS_STYLE_FAINT;
			else if (e->n_gain > 0 && iv == e->worst_v && im == e->worst_m)
				style = CANVAS_STYLE_MARK;
			x = r->x + l->lw + iv * l->cw;
			for (dy = 0; dy < l->ch; dy++)
				for (dx = 0; dx < l->cw; dx++)
					canvas_glyph(cv, x + dx, y + dy, NULL, ascii, style);
		}
	}
}

/* The axes: the mass label above, the speed ticks and label below. */
static void
draw_axes(struct canvas *cv, const struct canvas_rect *r, const struct layout *l,
    const struct mrlg_envelope *e)
{
	int iv, x, len = 0, stride, y = r->y + l->top + e->n_m * l->ch, mapw = e->n_v * l->cw;
	char lab[64];

	axis_label("drop_mass", lab, sizeof lab);
	canvas_text(cv, r, r->x, r->y + 2, lab, CANVAS_STYLE_LABEL);
	/* A speed under every stride-th column, the first and the last among
	 * them, the stride the least at which the labels keep a space apart. */
	for (iv = 0; iv < e->n_v; iv++) {
		speed_label(e, iv, lab, sizeof lab);
		if ((int)strlen(lab) + 1 > len)
			len = (int)strlen(lab) + 1;
	}
	stride = (len + l->cw - 1) / l->cw;
	while (e->n_v > 1 && stride < e->n_v - 1 && (e->n_v - 1) % stride != 0)
		stride++;
	for (iv = 0; iv < e->n_v; iv += stride) {
		speed_label(e, iv, lab, sizeof lab);
		x = r->x + l->lw + iv * l->cw + (l->cw - (int)strlen(lab)) / 2;
		if (x < r->x + l->lw)
			x = r->x + l->lw;
		canvas_text(cv, r, x, y, lab, CANVAS_STYLE_LABEL);
	}
	axis_label("sink_speed", lab, sizeof lab);
	len = (int)strlen(lab);
	x = r->x + l->lw + (mapw - len) / 2;
	canvas_text(cv, r, x > r->x ? x : r->x, y + 1, lab, CANVAS_STYLE_LABEL);
}

/* Add item to the legend's lines of width w, a new line when it does not fit. */
static void
legend_add(char line[][256], int *li, int w, const char *item)
{
	int used = (int)strlen(line[*li]);

	if (used > 0 && used + 1 + (int)strlen(item) > w && *li < LEGEND_LINES - 1)
		used = (int)strlen(line[++*li]);
	snprintf(line[*li] + used, sizeof line[*li] - (size_t)used, "%s%s", used ? " " : "", item);
}

/* The legend: each character from the bound given to the next; the marks. */
static int
draw_legend(struct canvas *cv, const struct canvas_rect *r, int row, const struct map *m,
    const struct mrlg_envelope *e)
{
	char item[64], line[LEGEND_LINES][256] = { "" };
	double lo = 0, hi = 0;
	int i, li = 0;

	if (!map_range(m, e, &lo, &hi)) {
		legend_add(line, &li, r->w, "scale: no value on this map");
	} else if (!(hi > lo)) {
		snprintf(item, sizeof item, "scale (%s): every point . ",
		    mrlg_qty_unit_text(qty(m->qty)));
		map_format(m, lo, item + strlen(item), sizeof item - strlen(item));
		legend_add(line, &li, r->w, item);
	} else {
		snprintf(item, sizeof item, "scale (%s):", mrlg_qty_unit_text(qty(m->qty)));
		legend_add(line, &li, r->w, item);
		/* The last step and the top bound are one item: a line break
		 * between them would leave the top off the legend's last line. */
		for (i = 0; i < NLEV; i++) {
			item[0] = ramp[i];
			item[1] = ' ';
			map_format(m, lo + (hi - lo) * i / NLEV, item + 2, sizeof item - 2);
			if (i == NLEV - 1) {
				strncat(item, " to ", sizeof item - strlen(item) - 1);
				map_format(m, hi, item + strlen(item), sizeof item - strlen(item));
			}
			legend_add(line, &li, r->w, item);
		}
	}
	for (i = 0; i < LEGEND_LINES; i++)
		views_text(cv, r, row + i, line[i], CANVAS_STYLE_NORMAL);
	views_text(cv, r, row + LEGEND_LINES, !is_gain(m) ? "!: bottomed, ?: failed, "
	    "reverse: least gain" : "x: a strategy failed, reverse: least gain",
	    CANVAS_STYLE_NORMAL);
	return row + LEGEND_LINES + 1;
}

/* The engine's worst and mean gains and where the worst is. */
static void
draw_summary(struct canvas *cv, const struct canvas_rect *r, int row,
    const struct mrlg_envelope *e)
{
	const struct mrlg_qty *g = qty("gain");
	char line[256], v[32], mass[32], least[32], mean[32];

	mrlg_qty_format(g, e->gain_worst, least, sizeof least);
	mrlg_qty_format(g, e->gain_mean, mean, sizeof mean);
	if (e->n_gain == 0) {
		views_text(cv, r, row, "no point where every strategy landed: no gain",
		    CANVAS_STYLE_LIMIT);
	} else {
		speed_label(e, e->worst_v, v, sizeof v);
		mass_label(e, e->worst_m, mass, sizeof mass);
		snprintf(line, sizeof line, "least gain %s %s at %s %s, %s %s", least,
		    mrlg_qty_unit_text(g), v, mrlg_qty_unit_text(qty("sink_speed")), mass,
		    mrlg_qty_unit_text(qty("drop_mass")));
		views_text(cv, r, row, line, CANVAS_STYLE_NORMAL);
	}
	snprintf(line, sizeof line, "mean gain %s %s, %d/%d points, %d bottomed", mean,
	    mrlg_qty_unit_text(g), e->n_gain, e->n_v * e->n_m, e->n_bottomed);
	views_text(cv, r, row + 1, line, CANVAS_STYLE_NORMAL);
}

void
view_envelope_sync(struct tui *t)
{
	const struct workbench_run *cur = workbench_cur(&t->wb);
	unsigned long id = (unsigned long)t->wb.nruns;
	char *cause = NULL;

	if (t->view != TUI_VIEW_ENVELOPE || cur == NULL || cur->rc != 0 ||
	    !(cur->f.done & MRLG_FLOW_PRELIM) || envjob_asked(t->env) == id)
		return;
	if (envjob_request(t->env, &cur->f.c, &cur->f.prelim, id, t->t_key > 0 ? t->t_key :
	    tui_now(), &cause) != 0)
		tui_message(t, 1, "%s", cause ? cause : "envelope: cannot start");
	free(cause);
}

void
view_envelope_draw(struct tui *t, struct canvas *cv, const struct canvas_rect *r)
{
	const struct workbench_run *cur = workbench_cur(&t->wb);
	const struct envjob_result *res = envjob_result(t->env);
	const struct mrlg_envelope *e;
	const struct map *m;
	struct layout l;
	char title[320], line[256];
	int busy = envjob_busy(t->env), need_w, need_h, row;

	if (t->env_map < 0 || t->env_map >= NMAPS)
		t->env_map = 0;
	m = &maps[t->env_map];
	map_title(m, line, sizeof line);
	snprintf(title, sizeof title, "Envelope %d/%d: %s", t->env_map + 1, NMAPS, line);
	views_text(cv, r, 0, title, CANVAS_STYLE_TITLE);
	if (cur == NULL || cur->rc != 0) {
		views_text(cv, r, 1, cur ? cur->cause : "not computed", CANVAS_STYLE_LIMIT);
		return;
	}
	if (res == NULL) {
		snprintf(line, sizeof line, "computing%s the %d x %d envelope, every strategy",
		    term_glyphs()->ellipsis, cur->f.c.env_n_v, cur->f.c.env_n_m);
		views_text(cv, r, 1, line, CANVAS_STYLE_NORMAL);
		return;
	}
	if (res->rc != 0) {
		views_text(cv, r, 1, busy ? "computing; the last run failed:" : "envelope failed:",
		    CANVAS_STYLE_LIMIT);
		views_text(cv, r, 2, res->cause, CANVAS_STYLE_LIMIT);
		return;
	}
	e = &res->f.control.env;
	if (busy)
		snprintf(line, sizeof line, "computing%s (faint: before the last change)",
		    term_glyphs()->ellipsis);
	else
		snprintf(line, sizeof line, "ready %.0f ms after the key", res->ms);
	views_text(cv, r, 1, line, CANVAS_STYLE_NORMAL);
	if (layout_make(e, r, &l, &need_w, &need_h) != 0) {
		snprintf(line, sizeof line, "The %d x %d map needs a pane", e->n_v, e->n_m);
		views_text(cv, r, 3, line, CANVAS_STYLE_LIMIT);
		snprintf(line, sizeof line, "of %d x %d characters, this one", need_w, need_h);
		views_text(cv, r, 4, line, CANVAS_STYLE_LIMIT);
		snprintf(line, sizeof line, "is %d x %d: enlarge the terminal,", r->w, r->h);
		views_text(cv, r, 5, line, CANVAS_STYLE_LIMIT);
		views_text(cv, r, 6, "or make envelope.n_vsink or", CANVAS_STYLE_LIMIT);
		views_text(cv, r, 7, "envelope.n_mass smaller.", CANVAS_STYLE_LIMIT);
		return;
	}
	draw_cells(t, cv, r, &l, m, e, busy);
	draw_axes(cv, r, &l, e);
	row = draw_legend(cv, r, l.top + e->n_m * l.ch + 2, m, e);
	draw_summary(cv, r, row, e);
}
