/* certification.h - the drop cases of an airworthiness basis ([certification]).
 *
 * far23 (14 CFR 23 before amendment 23-64, CS-23 before its rewrite):
 *   limit drop (23.725(a)): h = 3.6 (W/S)^½ in, W/S in lb/ft², not less than
 *   9.2 in and not more than 18.7 in; Vsink = (2 g h)^½; lift L W g with L
 *   the case's lift ratio (at most 0.667); 23.473(d)'s V = 4.4 (W/S)^¼ ft/s
 *   (7-10 ft/s) reported beside it.
 *   reserve energy drop (23.727): 1.44 h, lift = weight; the gear must not
 *   bottom.
 * far25: limit 10 ft/s at the landing mass and 6 ft/s at the take-off mass
 *   (25.473), reserve 12 ft/s at the landing mass (25.723(b)); lift = weight
 *   unless the case gives a smaller ratio for the limit cases.
 * Every case is an impact of the case's strut and valve at τy,max with the
 * unit mass as mp; and again at zero field (fail-safe).  For each:
 *   We = W [h + (1 - L) d] / (h + d)   (23.725(b)), the drop-rig mass,
 *   n_gr = max Ft / (W g), n = n_gr + L  (23.725(f)),
 * with d the drop mass's largest travel from first contact (tyre deflection
 * plus axle travel) and, for a case given by its speed, h = Vsink² / (2 g).
 * SI units throughout. */
#ifndef MRLG_CERTIFICATION_H
#define MRLG_CERTIFICATION_H

#include <stddef.h>

#include "case.h"
#include "impact.h"
#include "strut.h"

struct mrlg_quantity;

enum mrlg_cert_basis { MRLG_CERT_NONE, MRLG_CERT_FAR23, MRLG_CERT_FAR25 };

enum mrlg_cert_kind { MRLG_CERT_LIMIT, MRLG_CERT_RESERVE, MRLG_CERT_TAKEOFF };

/* One drop case of the basis, powered or at zero field. */
struct mrlg_cert_case {
	enum mrlg_cert_kind kind;
	int failsafe;		/* 1: at zero field */
	const char *name;	/* "limit drop", "reserve energy drop", "take-off drop" */
	const char *rule;	/* the section of the rule, e.g. "23.725(a)" */
	double h;		/* free drop height (or V² / 2g), m */
	double vsink;		/* sink speed at contact, m/s */
	double L;		/* lift ratio, lift / weight */
	double W;		/* mass on the unit as dropped, kg */
	struct mrlg_impact_params ip;	/* the impact as run */
	struct mrlg_impact_result res;	/* its metrics and time series */
	int bottoms;		/* 1: the strut bottoms (see why) */
	char why[256];
	double d;		/* tyre deflection plus axle travel at the lowest point, m */
	double We;		/* effective drop-rig mass, kg */
	double n_gr;		/* ground-reaction factor max Ft / (W g) */
	double n;		/* inertia load factor n_gr + L */
	double stroke;		/* usable stroke of the strut, m */
	double margin;		/* (stroke - s_max) / stroke; 0 when it bottoms */
};

#define MRLG_CERT_CASES_MAX 6

struct mrlg_cert {
	enum mrlg_cert_basis basis;
	double wing_loading;	/* W g / S, Pa */
	double v_design;	/* far23: 23.473(d)'s design sink speed, m/s; else 0 */
	double F_limit;		/* the ground force (n_limit - L) W g at which the powered
				 * limit drop reaches n_limit, N; 0 without a limit drop */
	double s_margin;	/* the stroke that leaves certification.stroke_margin of
				 * the limit drop's usable stroke, m */
	size_t n;		/* the powered cases first, then the same at zero field */
	struct mrlg_cert_case cases[MRLG_CERT_CASES_MAX];
};

/* The figures of one landing a review shows beside its plot. */
struct mrlg_landing {
	double Fs_max;		/* peak strut force, N */
	double t_Fs_max;	/* its time, s */
	double n_gr;		/* ground-reaction factor max Ft / (mp g) */
	double n;		/* inertia load factor n_gr + lift / (mp g) */
	double s_max;		/* maximum stroke, m */
	double stroke;		/* usable stroke, m */
	double margin;		/* (stroke - s_max) / stroke; 0 when the strut bottoms */
	double eta;		/* efficiency over the compression stroke */
	double E_absorbed;	/* ∫Fs ds over the compression stroke, J */
	double E_dissipated;	/* valve dissipation over the run, J */
};

/* The landing figures of impact ip's result res on strut st; bottoms: the
 * run ended with the strut bottomed. */
void mrlg_landing_metrics(const struct mrlg_strut *st, const struct mrlg_impact_params *ip,
    const struct mrlg_impact_result *res, int bottoms, struct mrlg_landing *m);

/* The basis named by text ("none", "far23", "far25"); MRLG_CERT_NONE otherwise. */
enum mrlg_cert_basis mrlg_cert_basis_of(const char *text);

/* The far23 limit drop height of 23.725(a) for aircraft mass (kg) and wing
 * area (m²), clamped to 9.2-18.7 in, m. */
double mrlg_cert_far23_height(double mass, double wing_area);

/* 23.473(d)'s design sink speed 4.4 (W/S)^¼ ft/s, clamped to 7-10 ft/s, m/s. */
double mrlg_cert_far23_sink_speed(double mass, double wing_area);

/* The effective drop-rig mass of 23.725(b), kg: unit mass W, drop height h,
 * travel d (m), lift ratio L. */
double mrlg_cert_effective_mass(double W, double h, double d, double L);

/* Zero ct so that mrlg_cert_free may be called on it. */
void mrlg_cert_init(struct mrlg_cert *ct);

/* Run the drop cases of case c's basis on strut st (its valve at
 * c->tau_y_max, and at zero field) with workspace ws and options opts (the
 * time series are always kept: d is read from them).  A case that bottoms
 * is a finding, not a failure.  Returns 0 (nothing run when the basis is
 * none), or -1 with *cause naming the case.  Free with mrlg_cert_free. */
int mrlg_cert_run(struct mrlg_cert *ct, const struct mrlg_case *c, const struct mrlg_strut *st,
    struct mrlg_impact_ws *ws, const struct mrlg_impact_opts *opts, char **cause);

/* The case of kind, powered or at zero field, or NULL when the basis has none. */
const struct mrlg_cert_case *mrlg_cert_find(const struct mrlg_cert *ct, enum mrlg_cert_kind kind,
    int failsafe);

/* Fill out[] (NULL: count only) with at most max summary results of the
 * drop cases of ct (none when its basis is none); returns how many there are. */
size_t mrlg_cert_quantities(const struct mrlg_cert *ct, struct mrlg_quantity *out, size_t max);

/* Free the time series ct holds and zero it. */
void mrlg_cert_free(struct mrlg_cert *ct);

#endif
