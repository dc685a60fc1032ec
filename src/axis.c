/* axis.c - tick steps, ticks, tick labels and segment clipping for the
 * charts of the report and the plots of the TUI (see axis.h). */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "axis.h"
#include "error.h"

/* Fraction of a step allowed as rounding error at tick boundaries. */
#define AXIS_EPS	1e-9
/* Most ticks an axis may have. */
#define AXIS_MAX_TICKS	1000
/* Widest plain label: beyond this the label is "%.3g". */
#define AXIS_PLAIN_MAX	1e15
/* A common power of 1000 for labels of axes reaching beyond these. */
#define AXIS_EXP_BELOW	1e-2
#define AXIS_EXP_FROM	1e5
/* Most whole steps an axis end may waste before MRLG_AXIS_SNUG rounds it
 * to a fifth of a step instead, as a fraction of the axis. */
#define AXIS_SNUG_WASTE	0.25

double
mrlg_axis_nice(double raw, int at_least)
{
	static const double mult[] = { 1.0, 2.0, 5.0, 10.0 };
	double mag, f;
	size_t i;

	if (!isfinite(raw) || !(raw > 0))
		return 0;
	mag = pow(10, floor(log10(raw)));
	if (at_least) {
		for (i = 0; i < sizeof mult / sizeof mult[0]; i++) {
			if (mult[i] * mag >= raw * (1 - AXIS_EPS))
				return mult[i] * mag;
		}
		return 10 * mag;
	}
	/* Nearest on a log scale: the cuts are the geometric means. */
	f = raw / mag;
	if (f < 1.4142)
		return mag;
	if (f < 3.1623)
		return 2 * mag;
	if (f < 7.0711)
		return 5 * mag;
	return 10 * mag;
}

/* The next smaller 1-2-5 step below a 1-2-5 step. */
static double
axis_finer(double step)
{
	double mag = pow(10, floor(log10(step) + AXIS_EPS)), f = step / mag;

	if (f > 4.5)
		return 2 * mag;
	if (f > 1.5)
		return mag;
	return 0.5 * mag;
}

/* Round the free ends of [*lo, *hi] out to multiples of unit. */
static void
axis_round(double *lo, double *hi, double unit, int flags)
{
	if (!(flags & MRLG_AXIS_FIX_LO))
		*lo = fmin(*lo, floor(*lo / unit + AXIS_EPS) * unit);
	if (!(flags & MRLG_AXIS_FIX_HI))
		*hi = fmax(*hi, ceil(*hi / unit - AXIS_EPS) * unit);
}

/* Ticks, exponent and decimals of the axis [lo, hi] at step into t. */
static void
axis_place(double lo, double hi, double step, int flags, struct mrlg_axis *t)
{
	double amax, scaled;
	int e;

	t->lo = lo;
	t->hi = hi;
	t->step = step;
	t->first = ceil(lo / step - AXIS_EPS) * step;
	t->count = (int)floor((hi - t->first) / step + AXIS_EPS) + 1;
	if (t->count < 0)
		t->count = 0;
	t->exponent = 0;
	amax = fmax(fabs(lo), fabs(hi));
	if (!(flags & MRLG_AXIS_NO_EXPONENT) && amax > 0 &&
	    (amax < AXIS_EXP_BELOW || amax >= AXIS_EXP_FROM)) {
		e = (int)floor(log10(amax));
		t->exponent = (e >= 0 ? e / 3 : -((-e + 2) / 3)) * 3;
	}
	scaled = step / pow(10, t->exponent);
	e = (int)floor(log10(scaled) + AXIS_EPS);
	t->decimals = e < 0 ? -e : 0;
	if (t->decimals > 15)
		t->decimals = 15;
}

int
mrlg_axis_fit(double lo, double hi, int target, int flags, double step,
    struct mrlg_axis *t, char **cause)
{
	double d, tmp, rlo, rhi, minor, mant;
	int forced, tries;

	if (!isfinite(lo) || !isfinite(hi))
		return mrlg_error(cause, "axis range [%g, %g] is not finite", lo, hi);
	if (lo > hi) {
		tmp = lo, lo = hi, hi = tmp;
		flags = (flags & ~(MRLG_AXIS_FIX_LO | MRLG_AXIS_FIX_HI)) |
		    ((flags & MRLG_AXIS_FIX_LO) ? MRLG_AXIS_FIX_HI : 0) |
		    ((flags & MRLG_AXIS_FIX_HI) ? MRLG_AXIS_FIX_LO : 0);
	}
	if (target < 2)
		target = 2;

	/* A (near) zero-width range: widen it around its value. */
	if (hi - lo <= 1e-12 * fmax(fabs(lo), fabs(hi)) || hi == lo) {
		d = lo != 0 ? 0.1 * fabs(lo) : 1;
		if (!isfinite(lo - d) || !isfinite(hi + d))
			d = 1;
		if ((flags & MRLG_AXIS_FIX_LO) && !(flags & MRLG_AXIS_FIX_HI))
			hi = lo + 2 * d;
		else if ((flags & MRLG_AXIS_FIX_HI) && !(flags & MRLG_AXIS_FIX_LO))
			lo = hi - 2 * d;
		else {
			lo -= d;
			hi += d;
			flags &= ~(MRLG_AXIS_FIX_LO | MRLG_AXIS_FIX_HI);
		}
	}
	if (!isfinite(hi - lo))
		return mrlg_error(cause, "axis range [%g, %g] is too wide", lo, hi);

	forced = step > 0 && isfinite(step);
	if (!forced)
		step = mrlg_axis_nice((hi - lo) / ((flags & MRLG_AXIS_AT_MOST) ?
		    target - 1 : target), flags & MRLG_AXIS_AT_MOST);
	if (!(step > 0) || (hi - lo) / step > AXIS_MAX_TICKS)
		return mrlg_error(cause, "tick step %g too small for range [%g, %g]",
		    step, lo, hi);

	/* Round out (an ulp of rounding error must not cut into the data);
	 * a step that leaves fewer than two ticks on the axis is too coarse
	 * to read it by. */
	for (tries = 0;; tries++) {
		rlo = lo, rhi = hi;
		axis_round(&rlo, &rhi, step, flags);
		if ((flags & MRLG_AXIS_SNUG) &&
		    (lo - rlo) + (rhi - hi) > AXIS_SNUG_WASTE * (rhi - rlo)) {
			mant = step / pow(10, floor(log10(step) + AXIS_EPS));
			minor = step / (fabs(mant - 2) < 0.5 ? 4 : 5);
			rlo = lo, rhi = hi;
			axis_round(&rlo, &rhi, minor, flags);
		}
		axis_place(rlo, rhi, step, flags, t);
		if (forced || t->count >= 2 || tries >= 3 ||
		    (hi - lo) / axis_finer(step) > AXIS_MAX_TICKS)
			break;
		step = axis_finer(step);
	}
	return 0;
}

double
mrlg_axis_value(const struct mrlg_axis *t, int i)
{
	double v;

	v = (round(t->first / t->step) + i) * t->step;
	if (fabs(v) < 1e-9 * t->step)
		v = 0;
	return v;
}

int
mrlg_axis_format(double v, double step, int exponent, int flags, char *buf,
    size_t len)
{
	char tmp[64], *p;
	const char *digits;
	double e;
	int negative, dec;

	v /= pow(10, exponent);
	step /= pow(10, exponent);
	e = step > 0 ? floor(log10(step) + AXIS_EPS) : 0;
	dec = isfinite(e) && e < 0 ? (int)-e : 0;
	if (!isfinite(v) || fabs(v) >= AXIS_PLAIN_MAX || dec > 15)
		snprintf(tmp, sizeof tmp, "%.3g", v);
	else
		snprintf(tmp, sizeof tmp, "%.*f", dec, v);
	/* Whatever LC_NUMERIC says, the point is a point. */
	for (p = tmp; *p != '\0'; p++) {
		if (*p == ',')
			*p = '.';
	}
	negative = tmp[0] == '-';
	digits = negative ? tmp + 1 : tmp;
	if (negative && strspn(digits, "0.") == strlen(digits))
		negative = 0;	/* "-0.0" */
	return snprintf(buf, len, "%s%s", !negative ? "" :
	    (flags & MRLG_AXIS_ASCII) ? "-" : "\xe2\x88\x92", digits);
}

int
mrlg_axis_label(const struct mrlg_axis *t, int i, int flags, char *buf,
    size_t len)
{
	return mrlg_axis_format(mrlg_axis_value(t, i), t->step, t->exponent,
	    flags, buf, len);
}

/* Region bits of a point against the box, for Cohen-Sutherland. */
#define OUT_LEFT	1
#define OUT_RIGHT	2
#define OUT_TOP		4
#define OUT_BOTTOM	8

static int
axis_outcode(double x, double y, double xl, double yt, double xr, double yb)
{
	return (x < xl ? OUT_LEFT : x > xr ? OUT_RIGHT : 0) |
	    (y < yt ? OUT_TOP : y > yb ? OUT_BOTTOM : 0);
}

int
mrlg_axis_clip(double *x0, double *y0, double *x1, double *y1, double xl,
    double yt, double xr, double yb)
{
	double x, y, *px, *py, ox, oy;
	int c0, c1, out, k;

	if (!isfinite(*x0) || !isfinite(*y0) || !isfinite(*x1) || !isfinite(*y1))
		return 0;
	c0 = axis_outcode(*x0, *y0, xl, yt, xr, yb);
	c1 = axis_outcode(*x1, *y1, xl, yt, xr, yb);
	/* Each pass moves one end onto an edge: four edges, two ends. */
	for (k = 0; k < 8; k++) {
		if ((c0 | c1) == 0)
			return 1;
		if ((c0 & c1) != 0)
			return 0;
		if (c0 != 0) {
			out = c0, px = x0, py = y0, ox = *x1, oy = *y1;
		} else {
			out = c1, px = x1, py = y1, ox = *x0, oy = *y0;
		}
		if (out & (OUT_TOP | OUT_BOTTOM)) {
			y = out & OUT_TOP ? yt : yb;
			x = ox + (*px - ox) * ((y - oy) / (*py - oy));
		} else {
			x = out & OUT_LEFT ? xl : xr;
			y = oy + (*py - oy) * ((x - ox) / (*px - ox));
		}
		if (!isfinite(x) || !isfinite(y))
			return 0;
		*px = x;
		*py = y;
		if (px == x0)
			c0 = axis_outcode(x, y, xl, yt, xr, yb);
		else
			c1 = axis_outcode(x, y, xl, yt, xr, yb);
	}
	return (c0 | c1) == 0;
}
