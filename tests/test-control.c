/* test-control.c - the coil's forward chain (current -> field -> yield
 * stress) against the backward one of Table 2, its table, and the plateau
 * law's pieces against closed forms worked out here. */
#include <config.h>

#include <stdlib.h>

#include "case-model.h"
#include "check.h"
#include "coil.h"
#include "control.h"
#include "magnet.h"
#include "sizing.h"

static struct mrlg_case c;
static struct mrlg_materials mat;
static struct mrlg_design d;

static void
load(void)
{
	char *cause = NULL;

	if (mrlg_case_builtin(&c, &cause) != 0 || mrlg_materials_load(&mat, &c, &cause) != 0) {
		printf("Bail out! %s\n", cause);
		exit(1);
	}
	mrlg_design_eval(&d, &c, &mat, c.stages, c.wraps, c.h, 2e-3);
}

static void
test_forward(void)
{
	struct mrlg_coil_point pt, prev = { 0 };
	double worst = 0.0, tau, I;
	int k, monotone = 1;
	char *cause = NULL;

	/* Table 2 backwards: the current that Table 2 says gives τy,max. */
	if (mrlg_coil_forward(&d.geo, &mat, d.mag.current, &pt, &cause) != 0) {
		printf("Bail out! %s\n", cause);
		exit(1);
	}
	check_rel(pt.tau_y, c.tau_y_max, 1e-9, "tau_y(I of Table 2) = tau_y,max, Pa");
	check_rel(pt.Hf, c.Hf, 1e-9, "Hf at that current is Table 1's, A/m");
	check_rel(pt.Bs, d.mag.Bs, 1e-9, "Bs at that current is Table 2's, T");
	for (k = 1; k <= 400; k++) {
		tau = 200.0 * k;	/* 0.2 .. 80 kPa */
		I = mrlg_magnet_current_for(&d.geo, &mat, tau);
		mrlg_coil_forward(&d.geo, &mat, I, &pt, NULL);
		worst = fmax(worst, fabs(pt.tau_y - tau) / tau);
	}
	check_abs(worst, 0.0, 1e-9, "round trip tau -> I -> tau, worst relative error over 0.2-80 kPa");
	for (k = 0; k <= 300; k++) {
		mrlg_coil_forward(&d.geo, &mat, 0.01 * k, &pt, NULL);
		monotone &= k == 0 || (pt.tau_y > prev.tau_y && pt.Hf > prev.Hf && pt.Bs > prev.Bs);
		prev = pt;
	}
	check_true(monotone, "tau_y, Hf and Bs increase strictly with the current over 0-3 A");
	mrlg_coil_forward(&d.geo, &mat, 0.0, &pt, NULL);
	check_abs(pt.tau_y, 0.0, 0.0, "no current, no yield stress");
	check_true(mrlg_coil_forward(&d.geo, &mat, -1.0, &pt, NULL) != 0,
	    "a negative current is refused");
}

static void
test_map(void)
{
	struct mrlg_coil_map m;
	struct mrlg_coil_point pt;
	double worst = 0.0, worst_inv = 0.0, I, t, prev = -1.0;
	int k, monotone = 1;
	char *cause = NULL;

	if (mrlg_coil_map_init(&m, &d.geo, &mat, c.tau_y_max, c.resistivity, 1.25 * c.I_short,
	    &cause) != 0) {
		printf("Bail out! %s\n", cause);
		exit(1);
	}
	check_rel(m.R, d.mag.R_stage * d.geo.stages, 1e-15, "the table's R is Table 2's, ohm");
	check_rel(m.L / m.R, d.mag.tau, 1e-12, "its L / R is Table 2's time constant, s");
	for (k = 1; k < 1000; k++) {
		I = m.I_top * k / 1000.0;
		mrlg_coil_forward(&d.geo, &mat, I, &pt, NULL);
		t = mrlg_coil_map_tau(&m, I, NULL);
		worst = fmax(worst, fabs(t - pt.tau_y) / c.tau_y_max);
		monotone &= t >= prev;
		prev = t;
		worst_inv = fmax(worst_inv, fabs(mrlg_coil_map_tau(&m,
		    mrlg_coil_map_current(&m, t), NULL) - t) / c.tau_y_max);
	}
	printf("# table against the exact chain: %.2e of tau_y,max\n", worst);
	check_abs(worst, 0.0, 1e-4, "table within 1e-4 tau_y,max of the exact chain (1000 currents)");
	check_true(monotone, "the table is monotone");
	check_abs(worst_inv, 0.0, 1e-12, "the table's inverse gives its tau_y back");
}

/* The ideal bound of the worst case, worked by hand: I-23, Pa0 a2o = 1315.75 N,
 * va0 / a2o = 122.74 mm, m = 1.1, W = 473 * 9.81 - 3120 = 1520.13 N,
 * ½ M V² = ½ 477.7 2.43² = 1410.38 J, tyre c = 8e6, r = 2.26.  At the bound F
 * the gas takes over at se = 122.74 mm (1 - (1315.75 / F)^(1/1.1)) and the
 * energy books F se + Ft zw / 3.26 = 1410.38 + W (se + zw) + 46.1 zw close;
 * the check re-evaluates them at the returned F. */
static void
test_bound(void)
{
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_valve v = mrlg_geometry_valve(&d.geo, c.mu);
	double F, se, zw, Ft, lhs, rhs, se_hand;

	mrlg_case_strut(&c, &v, &st);
	mrlg_case_impact(&c, MRLG_WORST, c.tau_y_max, &ip);
	F = mrlg_control_bound(&st, &ip, 1.0, &se);
	se_hand = 0.17e-3 / 13.85e-4 * (1.0 - pow(9.5e5 * 13.85e-4 / F, 1.0 / 1.1));
	Ft = F + 4.7 * 9.81;
	zw = pow(Ft / 8e6, 1.0 / 2.26);
	lhs = F * se + Ft * zw / 3.26;
	rhs = 0.5 * 477.7 * 2.43 * 2.43 + (473 * 9.81 - 3120) * (se + zw) + 4.7 * 9.81 * zw;
	printf("# ideal bound %.1f N over %.2f mm of stroke\n", F, se * 1e3);
	check_rel(se, se_hand, 1e-9, "the bound's stroke is where the gas reaches it, m");
	check_rel(lhs, rhs, 1e-9, "the bound closes the energy books, J");
	check_true(F > 12e3 && F < 14.5e3, "the bound lies below the constant tau_y,max peak (14.5 kN)");
}

/* The law inverts Buckingham exactly: with the yield stress it asks for, the
 * valve (valve.c) drops what the level needs. */
static void
test_law(void)
{
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_valve v = mrlg_geometry_valve(&d.geo, c.mu);
	struct mrlg_control ctl;
	struct mrlg_coil_map m;
	double s = 0.03, sdot = 2.0, F, I, tau, P1, dp, ke, se;

	mrlg_case_strut(&c, &v, &st);
	mrlg_case_impact(&c, MRLG_WORST, c.tau_y_max, &ip);
	mrlg_coil_map_init(&m, &d.geo, &mat, c.tau_y_max, c.resistivity, 1.25 * c.I_short, NULL);
	mrlg_control_setup(&ctl, &st, &ip, 0.97);
	ctl.map = &m;
	F = mrlg_control_level(&ctl, s, sdot);
	ke = 0.5 * 473 * sdot * sdot;
	se = fmin(ctl.s_target, 0.17e-3 / 13.85e-4 * (1.0 - pow(9.5e5 * 13.85e-4 / F, 1.0 / 1.1)));
	check_rel((F - ctl.W) * (se - s), ke, 1e-9, "the level absorbs the kinetic energy by se, J");
	I = mrlg_control_law(&ctl, s, sdot);
	tau = mrlg_coil_map_tau(&m, I, NULL);
	P1 = 9.5e5 * pow(0.17e-3 / (0.17e-3 - 13.85e-4 * s), 1.1);
	dp = mrlg_valve_dp(&v, 10.18e-4 * sdot, tau);
	check_rel(P1 * 13.85e-4 + dp * 10.18e-4, F, 1e-9,
	    "the law's yield stress makes the valve drop the level's force, N");
	check_abs(mrlg_control_law(&ctl, s, -1.0), 0.0, 0.0, "no field in rebound");
}

int
main(void)
{
	load();
	test_forward();
	test_map();
	test_bound();
	test_law();
	mrlg_materials_free(&mat);
	return check_done();
}
