/* plot-contour.c - contour lines of a field sampled on a grid, by marching
 * squares: each level becomes one series of the panel, its segments
 * separated by NAN (a non-finite point ends a line, plot.h), so the legend,
 * styles, clipping and traces of ordinary series apply to them. */
#include <config.h>

#include <math.h>
#include <stdlib.h>

#include "error.h"
#include "plot.h"

/* The points of one level's segments: (x, y) pairs, NAN after each. */
struct path {
	double *x, *y;
	size_t n, cap;
};

static int
path_add(struct path *p, double x, double y)
{
	double *nx, *ny;
	size_t cap;

	if (p->n == p->cap) {
		cap = p->cap ? 2 * p->cap : 64;
		if ((nx = realloc(p->x, cap * sizeof *nx)) == NULL)
			return -1;
		p->x = nx;
		if ((ny = realloc(p->y, cap * sizeof *ny)) == NULL)
			return -1;
		p->y = ny;
		p->cap = cap;
	}
	p->x[p->n] = x;
	p->y[p->n++] = y;
	return 0;
}

/* Where level c crosses the edge from (xa, ya, za) to (xb, yb, zb). */
static void
cross(double xa, double ya, double za, double xb, double yb, double zb, double c,
    double *x, double *y)
{
	double u = (c - za) / (zb - za);

	*x = xa + u * (xb - xa);
	*y = ya + u * (yb - ya);
}

/* The segment between edge crossings a and b of a cell. */
static int
segment(struct path *p, const double *ex, const double *ey, int a, int b)
{
	return path_add(p, ex[a], ey[a]) != 0 || path_add(p, ex[b], ey[b]) != 0 ||
	    path_add(p, NAN, NAN) != 0 ? -1 : 0;
}

/* Level c through the cell of corners (i, j) to (i + 1, j + 1).  Edges: 0
 * bottom, 1 right, 2 top, 3 left; a saddle is told apart by the mean of
 * the corners. */
static int
cell(struct path *p, const double *x, const double *y, double z00, double z10, double z01,
    double z11, size_t i, size_t j, double c)
{
	double ex[4], ey[4];
	int on[4], n = 0, k, a = -1, hi00 = z00 >= c, hi10 = z10 >= c, hi01 = z01 >= c,
	    hi11 = z11 >= c, mid = (z00 + z10 + z01 + z11) / 4 >= c;

	if ((on[0] = hi00 != hi10))
		cross(x[i], y[j], z00, x[i + 1], y[j], z10, c, &ex[0], &ey[0]);
	if ((on[1] = hi10 != hi11))
		cross(x[i + 1], y[j], z10, x[i + 1], y[j + 1], z11, c, &ex[1], &ey[1]);
	if ((on[2] = hi01 != hi11))
		cross(x[i], y[j + 1], z01, x[i + 1], y[j + 1], z11, c, &ex[2], &ey[2]);
	if ((on[3] = hi00 != hi01))
		cross(x[i], y[j], z00, x[i], y[j + 1], z01, c, &ex[3], &ey[3]);
	for (k = 0; k < 4; k++)
		n += on[k];
	if (n == 2) {
		for (k = 0; k < 4; k++) {
			if (!on[k])
				continue;
			if (a < 0)
				a = k;
			else
				return segment(p, ex, ey, a, k);
		}
	}
	if (n != 4)
		return 0;
	/* A saddle: cut off the two corners that stand apart from the middle. */
	if (hi00 == mid)
		return segment(p, ex, ey, 0, 1) != 0 || segment(p, ex, ey, 2, 3) != 0 ? -1 : 0;
	return segment(p, ex, ey, 3, 0) != 0 || segment(p, ex, ey, 1, 2) != 0 ? -1 : 0;
}

int
plot_panel_add_contour(struct plot_panel *pn, const double *x, size_t nx, const double *y,
    size_t ny, const double *z, const double *levels, size_t nlevels,
    const char *const *labels, char **cause)
{
	struct path p = { 0 };
	struct plot_style st;
	const double *r0, *r1;
	size_t i, j, l;
	int rc = 0;

	for (l = 0; l < nlevels && rc == 0; l++) {
		p.n = 0;
		for (j = 0; j + 1 < ny && rc == 0; j++) {
			r0 = z + j * nx;
			r1 = z + (j + 1) * nx;
			for (i = 0; i + 1 < nx && rc == 0; i++) {
				if (!isfinite(r0[i]) || !isfinite(r0[i + 1]) || !isfinite(r1[i]) ||
				    !isfinite(r1[i + 1]))
					continue;
				if (cell(&p, x, y, r0[i], r0[i + 1], r1[i], r1[i + 1], i, j,
				    levels[l]) != 0)
					rc = mrlg_error(cause, "out of memory");
			}
		}
		st = plot_style_auto(l);
		/* A level that crosses no cell is still named: the legend
		 * reads as the scale of the figure. */
		if (rc == 0)
			rc = plot_panel_add_series(pn, p.x, p.y, p.n, &st, labels ? labels[l] : NULL,
			    cause);
	}
	free(p.x);
	free(p.y);
	return rc;
}
