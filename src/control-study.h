/* control-study.h - what semi-active control buys on one case (issue 10):
 * the worst case under each strategy, the ideal bound, the plateau law's
 * current/τy/force under the seed's 6.3 V voltage drive and a 28 V current
 * driver, the coil-speed study, and (optionally) the landing envelope. */
#ifndef MRLG_CONTROL_STUDY_H
#define MRLG_CONTROL_STUDY_H

#include <stdatomic.h>

#include "case.h"
#include "coil.h"
#include "control.h"
#include "envelope.h"
#include "geometry.h"
#include "impact.h"
#include "material.h"
#include "orifice.h"

/* Factors on the coil's inductance of the coil-speed study. */
#define MRLG_STUDY_L_FACTORS { 0.0, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0 }
#define MRLG_STUDY_N_L 7

struct mrlg_control_study {
	struct mrlg_coil_map map;		/* τy(I) of the case's valve */
	struct mrlg_control plateau;		/* the law as the case sets it (worst case) */
	struct mrlg_control passive;		/* the tuned orifice */
	struct mrlg_orifice_result orifice;	/* its area */
	double bound, bound_stroke;		/* the ideal bound (N) and its stroke (m) */
	int strategy;				/* control.strategy */
	struct mrlg_impact_result plateau_run;	/* worst case, the case's law */
	struct mrlg_impact_result volt_run;	/* worst case, 6.3 V voltage drive */
	struct mrlg_impact_result curr_run;	/* worst case, 28 V current driver */
	struct mrlg_impact_result passive_run;	/* worst case, the tuned orifice */
	double re_per_q;			/* ρ / (μ b), s/m³ */
	double re_worst;			/* peak Reynolds number of the worst case (τy,max) */
	/* coil-speed study: the plateau law at the worst case under the 6.3 V
	 * voltage drive, L times each factor */
	double L_factor[MRLG_STUDY_N_L];
	double L_tau[MRLG_STUDY_N_L];		/* the coil's time constant L / R, s */
	double L_peak[MRLG_STUDY_N_L];		/* peak strut force, N */
	double L_eta[MRLG_STUDY_N_L];		/* efficiency */
	int L_ok[MRLG_STUDY_N_L];		/* 0: the run bottomed or failed */
	int n_failed;				/* runs above that failed (see why) */
	char why[256];				/* why the first of them failed */
	int have_envelope;			/* the coil-speed study and the envelope ran */
	struct mrlg_envelope env;
};

/* The case's plateau law on geometry g (its map filled into map): driver,
 * supply, delay, bandwidth, coil L times L_scale, fluid response time. */
void mrlg_control_study_law(const struct mrlg_case *c, const struct mrlg_coil_map *map,
    struct mrlg_control *law);

/* The control of case c's strategy (control.strategy) for impacts of strut
 * st like ip: the plateau law with the case's driver, supply, current
 * limit, delay, bandwidth, coil (L times control.L_scale) and fluid lag,
 * its model of the gear set from st and ip (mrlg_control_setup); the
 * passive orifice of area A (m²); 0 returned for constant (no control: the
 * impact at τy,max), else 1 with *ctl filled.  map is the valve's coil
 * table, which *ctl then points to. */
int mrlg_case_control(const struct mrlg_case *c, const struct mrlg_coil_map *map, double A,
    const struct mrlg_strut *st, const struct mrlg_impact_params *ip, struct mrlg_control *ctl);

/* The passive strut of case c with valve geometry g: its orifice tuned at
 * the worst case (from worst's peak flow: worst is the worst case at
 * τy,max), into cs->orifice and cs->passive, as mrlg_control_study_run
 * tunes it, bit for bit.  ws is the caller's.  0, or -1 with *cause. */
int mrlg_control_study_orifice(struct mrlg_control_study *cs, struct mrlg_impact_ws *ws,
    const struct mrlg_case *c, const struct mrlg_geometry *g,
    const struct mrlg_impact_result *worst, char **cause);

/* Run the study of case c with valve geometry g and materials mat; worst is
 * the worst case at τy,max (for the Reynolds number).  study non-zero
 * runs the coil-speed study and the envelope too (the heavy part: some
 * hundred runs; a design flow without it lands the worst case under each
 * strategy only).  series keeps the time series of the runs; cancel (may
 * be NULL) is the envelope's (envelope.h).  0, or -1 with *cause.  Free
 * with mrlg_control_study_free, also after a failure. */
int mrlg_control_study_run(struct mrlg_control_study *cs, const struct mrlg_case *c,
    const struct mrlg_geometry *g, const struct mrlg_materials *mat,
    const struct mrlg_impact_result *worst, int series, int study, const atomic_int *cancel,
    char **cause);

void mrlg_control_study_free(struct mrlg_control_study *cs);

#endif
