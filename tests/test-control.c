/* test-control.c - the coil's forward chain (current -> field -> yield
 * stress) against the backward one of Table 2, its table, and the plateau
 * law's pieces against closed forms worked out here. */
#include <config.h>

#include <stdlib.h>
#include <string.h>

#include "case-model.h"
#include "check.h"
#include "coil.h"
#include "control.h"
#include "control-study.h"
#include "magnet.h"
#include "orifice.h"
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

/* The level closes its energy books, worked by hand: at stroke s with
 * energy K, (F - W)(se - s) = K + (W + mw g) zw - Ft zw / (r + 1), zw =
 * (Ft / c)^(1/r), Ft = F + mw g, se = 122.74 mm (1 - (1315.75 / F)^(1/1.1)).
 * On a plateau (the tyre already at F) K = ½ mp v² - (W + mw g) zw + Et:
 * the level then absorbs ½ mp v² + W (se - s).  The law inverts Buckingham
 * exactly: with the yield stress it asks for, the valve (valve.c) drops
 * what the level needs. */
static void
test_law(void)
{
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_valve v = mrlg_geometry_valve(&d.geo, c.mu);
	struct mrlg_control ctl;
	struct mrlg_coil_map m;
	double s = 0.03, sdot = 2.0, K = 900.0, F, I, tau, P1, dp, se, Ft, zw, W, K2;

	mrlg_case_strut(&c, &v, &st);
	mrlg_case_impact(&c, MRLG_WORST, c.tau_y_max, &ip);
	mrlg_coil_map_init(&m, &d.geo, &mat, c.tau_y_max, c.resistivity, 1.25 * c.I_short, NULL);
	mrlg_control_setup(&ctl, &st, &ip, 0.97);
	ctl.map = &m;
	ctl.I_max = c.I_short;
	W = 473 * 9.81 - 3120;
	F = mrlg_control_level(&ctl, s, K);
	Ft = F + 4.7 * 9.81;
	zw = pow(Ft / 8e6, 1.0 / 2.26);
	se = fmin(ctl.s_target, 0.17e-3 / 13.85e-4 * (1.0 - pow(9.5e5 * 13.85e-4 / F, 1.0 / 1.1)));
	check_rel((F - W) * (se - s), K + (W + 4.7 * 9.81) * zw - Ft * zw / 3.26, 1e-9,
	    "the level closes its energy books, J");
	/* A plateau at 13 kN: the drop mass at the speed whose ½ mp v² the
	 * plateau absorbs, the tyre at the plateau's force. */
	F = 13e3;
	se = 0.17e-3 / 13.85e-4 * (1.0 - pow(9.5e5 * 13.85e-4 / F, 1.0 / 1.1));
	sdot = sqrt(2.0 * (F - W) * (se - s) / 473);
	K2 = mrlg_control_energy(&ctl, sdot, F);
	check_rel(mrlg_control_level(&ctl, s, K2), F, 1e-9,
	    "on a plateau the level is the force that absorbs the kinetic energy by se, N");
	I = mrlg_control_law(&ctl, s, sdot, F);
	tau = mrlg_coil_map_tau(&m, I, NULL);
	P1 = 9.5e5 * pow(0.17e-3 / (0.17e-3 - 13.85e-4 * s), 1.1);
	dp = mrlg_valve_dp(&v, 10.18e-4 * sdot, tau);
	check_rel(P1 * 13.85e-4 + dp * 10.18e-4, F, 1e-9,
	    "the law's yield stress makes the valve drop the level's force, N");
	check_abs(mrlg_control_law(&ctl, s, -MRLG_CONTROL_V_FADE, F), 0.0, 0.0, "no field in rebound");
}

/* One worst-case run of the case's valve under ctl (NULL: constant tau_y,max). */
static int
run(struct mrlg_control *ctl, struct mrlg_impact_result *res, int series, char **cause)
{
	static struct mrlg_impact_ws *ws;
	struct mrlg_impact_opts o;
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_valve v = mrlg_geometry_valve(&d.geo, c.mu);

	if (ws == NULL)
		ws = mrlg_impact_ws_new();
	mrlg_case_strut(&c, &v, &st);
	mrlg_case_impact(&c, MRLG_WORST, ctl ? 0.0 : c.tau_y_max, &ip);
	mrlg_case_impact_opts(&c, series, &o);
	if (ctl != NULL)
		mrlg_control_setup(ctl, &st, &ip, 0.97);
	ip.control = ctl;
	return mrlg_impact_run(ws, &st, &ip, &o, res, cause);
}

static struct mrlg_coil_map map;

static void
control_default(struct mrlg_control *ctl)
{
	*ctl = (struct mrlg_control){
		.strategy = MRLG_CONTROL_PLATEAU, .driver = MRLG_DRIVER_CURRENT,
		.V_supply = 28.0, .I_max = c.I_short, .R = map.R, .L = map.L,
		.w_loop = 2 * M_PI * 500, .delay = 0.0, .t_fluid = 1e-3, .map = &map,
		.v_contact = c.Vsink,
	};
}

static void
test_plateau(void)
{
	struct mrlg_control ctl;
	struct mrlg_impact_result res;
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_valve v = mrlg_geometry_valve(&d.geo, c.mu);
	char *cause = NULL;
	double bound, F28;
	int rc;

	mrlg_coil_map_init(&map, &d.geo, &mat, c.tau_y_max, c.resistivity, 1.25 * c.I_short, NULL);
	mrlg_case_strut(&c, &v, &st);
	mrlg_case_impact(&c, MRLG_WORST, 0.0, &ip);
	bound = mrlg_control_bound(&st, &ip, 1.0, NULL);
	mrlg_impact_result_init(&res);
	control_default(&ctl);
	rc = run(&ctl, &res, 0, &cause);
	printf("# plateau, 28 V current driver: peak %.1f N (bound %.1f N), eta %.4f, stroke %.2f mm, "
	    "%.3f A, %.1f W, %lu RHS\n", res.Fs_max, bound, res.eta, res.s_max * 1e3, res.I_max,
	    res.P_coil_max, res.nrhs);
	check_true(rc == 0 && !res.bottomed, "plateau, 28 V current driver: the worst case runs");
	check_abs(res.E_residual / res.E_impact, 0.0, 1e-6,
	    "plateau, 28 V: energy balance, residual / impact energy");
	check_true(res.I_max <= c.I_short * (1.0 + 1e-3), "plateau: the current stays within limits.I_short");
	F28 = res.Fs_max;
	control_default(&ctl);
	ctl.driver = MRLG_DRIVER_VOLTAGE;
	ctl.V_supply = 6.3;
	rc = run(&ctl, &res, 0, &cause);
	printf("# plateau, 6.3 V voltage drive: peak %.1f N, eta %.4f, stroke %.2f mm, %.3f A, %.1f W\n",
	    res.Fs_max, res.eta, res.s_max * 1e3, res.I_max, res.P_coil_max);
	check_true(rc == 0 && !res.bottomed, "plateau, 6.3 V voltage drive: the worst case runs");
	check_abs(res.E_residual / res.E_impact, 0.0, 1e-6,
	    "plateau, 6.3 V: energy balance, residual / impact energy");
	check_true(res.Fs_max > 1.02 * F28,
	    "the 18.7 ms coil at 6.3 V is measurably worse than the 28 V current driver (> 2 %)");
	mrlg_impact_result_free(&res);
}

/* Issue 10's tests of the plateau law at the worst case.  With a coil and
 * a fluid of no response (L = 0, response time 0) and an unlimited supply it
 * reaches an efficiency of at least 0.95 with a peak force within 5 % of
 * the ideal bound (mrlg_control_bound, its energy books checked by hand in
 * test_bound).  Under the seed's 6.3 V voltage drive Table 2's coil
 * (18.7 ms) is measurably worse (> 5 % more peak force), and the peak force
 * rises strictly with the coil's time constant over the coil-speed study's
 * factors on L (0 to 8: 0 to 149 ms). */
static void
test_ideal(void)
{
	static const double factors[MRLG_STUDY_N_L] = MRLG_STUDY_L_FACTORS;
	struct mrlg_control ctl;
	struct mrlg_impact_result res;
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_valve v = mrlg_geometry_valve(&d.geo, c.mu);
	double bound, F_ideal, prev = 0.0;
	char what[160];
	int rc, i, rising = 1, ok = 1;

	mrlg_case_strut(&c, &v, &st);
	mrlg_case_impact(&c, MRLG_WORST, 0.0, &ip);
	bound = mrlg_control_bound(&st, &ip, 1.0, NULL);
	mrlg_impact_result_init(&res);
	control_default(&ctl);
	ctl.L = 0.0;
	ctl.t_fluid = 0.0;
	ctl.V_supply = HUGE_VAL;
	rc = run(&ctl, &res, 0, NULL);
	printf("# plateau, ideal coil and fluid, unlimited supply: peak %.1f N (bound %.1f N, "
	    "%+.2f %%), eta %.4f, stroke %.2f mm\n", res.Fs_max, bound,
	    100.0 * (res.Fs_max / bound - 1.0), res.eta, res.s_max * 1e3);
	check_true(rc == 0 && !res.bottomed, "plateau, ideal coil and fluid: the worst case runs");
	check_true(res.eta >= 0.95, "plateau, ideal coil and fluid: efficiency at least 0.95");
	check_true(res.Fs_max >= bound && res.Fs_max <= 1.05 * bound,
	    "plateau, ideal coil and fluid: peak force from the ideal bound to 5 % above it");
	F_ideal = res.Fs_max;
	for (i = 0; i < MRLG_STUDY_N_L; i++) {
		control_default(&ctl);
		ctl.driver = MRLG_DRIVER_VOLTAGE;
		ctl.V_supply = 6.3;
		ctl.L = map.L * factors[i];
		rc = run(&ctl, &res, 0, NULL);
		printf("# plateau, 6.3 V voltage drive, L x %g (%.1f ms): peak %.1f N, eta %.4f\n",
		    factors[i], 1e3 * ctl.L / ctl.R, res.Fs_max, res.eta);
		ok &= rc == 0 && !res.bottomed;
		rising &= i == 0 || res.Fs_max > prev;
		prev = res.Fs_max;
		if (factors[i] == 1.0) {
			snprintf(what, sizeof what, "6.3 V voltage drive, Table 2's %.1f ms coil: peak "
			    "force more than 5 %% above the ideal coil's", 1e3 * ctl.L / ctl.R);
			check_true(res.Fs_max > 1.05 * F_ideal, what);
		}
	}
	check_true(ok, "6.3 V voltage drive: every coil of the study runs without bottoming");
	check_true(rising, "6.3 V voltage drive: the peak force rises strictly with the coil's "
	    "time constant (L x 0 ... 8)");
	mrlg_impact_result_free(&res);
}

/* The closed loop is well-posed: inputs one bit apart (the sink speed and
 * the valve gap, as 590 um and 0.59 mm differ) give results that agree to
 * 1e-9, under each drive.  The old law chattered between its switches and
 * saturations and its results hinged on that bit (1e-6 apart). */
static void
test_last_bit(void)
{
	static const struct { int driver; double V, L; const char *what; } drive[] = {
		{ MRLG_DRIVER_CURRENT, 28.0, 1.0, "28 V current driver" },
		{ MRLG_DRIVER_VOLTAGE, 6.3, 1.0, "6.3 V voltage drive" },
		{ MRLG_DRIVER_CURRENT, 28.0, 0.0, "ideal coil" },
	};
	struct mrlg_impact_ws *ws = mrlg_impact_ws_new();
	struct mrlg_impact_result a, b;
	struct mrlg_impact_opts o;
	struct mrlg_strut st, st2;
	struct mrlg_impact_params ip, ip2;
	struct mrlg_valve v = mrlg_geometry_valve(&d.geo, c.mu), v2 = v;
	struct mrlg_control ctl, ctl2;
	double worst;
	char what[160];
	size_t k;

	v2.h = nextafter(v.h, 1.0);
	mrlg_case_strut(&c, &v, &st);
	mrlg_case_strut(&c, &v2, &st2);
	mrlg_case_impact(&c, MRLG_WORST, 0.0, &ip);
	mrlg_case_impact_opts(&c, 0, &o);
	mrlg_impact_result_init(&a);
	mrlg_impact_result_init(&b);
	for (k = 0; k < sizeof drive / sizeof drive[0]; k++) {
		control_default(&ctl);
		ctl.driver = drive[k].driver;
		ctl.V_supply = drive[k].V;
		ctl.L *= drive[k].L;
		ctl.t_fluid = drive[k].L > 0.0 ? ctl.t_fluid : 0.0;
		ctl2 = ctl;
		mrlg_control_setup(&ctl, &st, &ip, 0.97);
		ip.control = &ctl;
		mrlg_impact_run(ws, &st, &ip, &o, &a, NULL);
		ip2 = ip;
		ip2.vsink = nextafter(ip.vsink, 10.0);
		mrlg_control_setup(&ctl2, &st2, &ip2, 0.97);
		ip2.control = &ctl2;
		mrlg_impact_run(ws, &st2, &ip2, &o, &b, NULL);
		worst = fmax(fabs(a.Fs_max / b.Fs_max - 1.0), fabs(a.eta / b.eta - 1.0));
		worst = fmax(worst, fmax(fabs(a.I_max / b.I_max - 1.0),
		    fabs(a.P_coil_max / b.P_coil_max - 1.0)));
		snprintf(what, sizeof what, "%s: Vsink and h one bit apart, worst relative change "
		    "of peak force, efficiency, peak current and coil power", drive[k].what);
		check_abs(worst, 0.0, 1e-9, what);
	}
	mrlg_impact_result_free(&a);
	mrlg_impact_result_free(&b);
	mrlg_impact_ws_free(ws);
}

/* The energy books close for every strategy, to 1e-6 of the impact energy:
 * constant τy,max, the plateau law with an ideal coil and fluid, under the
 * 28 V current driver and the 6.3 V voltage drive, and the passive strut on
 * its tuned orifice. */
static void
test_energy_all(void)
{
	struct mrlg_impact_ws *ws = mrlg_impact_ws_new();
	struct mrlg_impact_result res;
	struct mrlg_orifice_result orf;
	struct mrlg_impact_opts o;
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_valve v = mrlg_geometry_valve(&d.geo, c.mu);
	struct mrlg_control ctl;
	char what[128];
	int k, rc;

	mrlg_case_strut(&c, &v, &st);
	mrlg_case_impact_opts(&c, 0, &o);
	mrlg_impact_result_init(&res);
	for (k = 0; k < 5; k++) {
		mrlg_case_impact(&c, MRLG_WORST, c.tau_y_max, &ip);
		control_default(&ctl);
		if (k == 1) {
			ctl.L = 0.0;
			ctl.t_fluid = 0.0;
		} else if (k == 3) {
			ctl.driver = MRLG_DRIVER_VOLTAGE;
			ctl.V_supply = 6.3;
		}
		mrlg_control_setup(&ctl, &st, &ip, 0.97);
		if (k == 4) {
			rc = mrlg_orifice_tune(ws, &st, &ip, c.rho, c.Cd, 0.0, &orf, NULL);
			mrlg_orifice_control(&ctl, c.rho, c.Cd, orf.A);
		}
		ip.control = k == 0 ? NULL : &ctl;
		rc = mrlg_impact_run(ws, &st, &ip, &o, &res, NULL);
		snprintf(what, sizeof what, "%s: the energy books close, residual / impact energy",
		    (const char *[]){ "constant tau_y,max", "plateau, ideal coil and fluid",
		    "plateau, 28 V current driver", "plateau, 6.3 V voltage drive",
		    "passive, tuned orifice" }[k]);
		check_abs(rc == 0 ? res.E_residual / res.E_impact : 1.0, 0.0, 1e-6, what);
	}
	mrlg_impact_result_free(&res);
	mrlg_impact_ws_free(ws);
}

/* valve.K_minor: with K = 0 the law path (mrlg_strut_rates_y) is the seed's
 * path bit for bit, every row of the time series of the worst case, the
 * fail-safe case (no field) and the soft impact at Figure 11's 6 kPa; with
 * K > 0 the drop gains exactly km Q|Q|. */
static void
test_minor(void)
{
	static const struct { int kind; double tau; const char *what; } runs[] = {
		{ MRLG_WORST, -1.0, "worst case" },
		{ MRLG_WORST, 0.0, "fail-safe case" },
		{ MRLG_SOFT, 6e3, "soft impact at 6 kPa" },
	};
	struct mrlg_control ctl = { .strategy = MRLG_CONTROL_CONSTANT };
	struct mrlg_impact_result a, b;
	struct mrlg_impact_ws *ws = mrlg_impact_ws_new();
	struct mrlg_impact_opts o;
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_valve v = mrlg_geometry_valve(&d.geo, c.mu), vk;
	double q = 2e-3, km, worst = 0.0, dp;
	char what[160];
	size_t r;
	int k, same;

	mrlg_case_strut(&c, &v, &st);
	mrlg_case_impact_opts(&c, 1, &o);
	mrlg_impact_result_init(&a);
	mrlg_impact_result_init(&b);
	for (r = 0; r < sizeof runs / sizeof runs[0]; r++) {
		mrlg_case_impact(&c, runs[r].kind, runs[r].tau < 0.0 ? c.tau_y_max : runs[r].tau,
		    &ip);
		mrlg_impact_run(ws, &st, &ip, &o, &a, NULL);
		ip.control = &ctl;
		mrlg_impact_run(ws, &st, &ip, &o, &b, NULL);
		same = a.Fs_max == b.Fs_max && a.s_max == b.s_max && a.eta == b.eta &&
		    a.Q_max == b.Q_max && a.E_dissipated == b.E_dissipated && a.nrhs == b.nrhs &&
		    a.t_end == b.t_end && a.n == b.n && a.n > 0 &&
		    memcmp(a.series, b.series, a.n * sizeof a.series[0]) == 0;
		snprintf(what, sizeof what, "K_minor = 0 through the law's path: the %s bit for bit "
		    "(metrics and all %zu rows of its time series)", runs[r].what, a.n);
		check_true(same, what);
	}
	vk = v;
	vk.K = 1.5;
	vk.rho = c.rho;
	km = 0.5 * c.rho * 1.5 / pow(v.b * v.h, 2);
	check_rel(mrlg_valve_dp(&vk, q, c.tau_y_max) - mrlg_valve_dp(&v, q, c.tau_y_max),
	    km * q * q, 1e-12, "K = 1.5 adds 1/2 rho K (Q / (b h))^2 to the drop, Pa");
	for (k = 1; k <= 100; k++) {
		q = 3e-3 * k / 100.0;
		dp = mrlg_valve_dp(&vk, q, k % 2 ? c.tau_y_max : 0.0);
		worst = fmax(worst, fabs(mrlg_valve_q(&vk, dp, k % 2 ? c.tau_y_max : 0.0) - q) / q);
	}
	check_abs(worst, 0.0, 1e-10, "with minor losses Q(dP(Q)) round trip, worst relative error");
	mrlg_impact_result_free(&a);
	mrlg_impact_result_free(&b);
	mrlg_impact_ws_free(ws);
}

int
main(void)
{
	load();
	test_forward();
	test_map();
	test_bound();
	test_law();
	test_minor();
	test_plateau();
	test_ideal();
	test_last_bit();
	test_energy_all();
	mrlg_materials_free(&mat);
	return check_done();
}
