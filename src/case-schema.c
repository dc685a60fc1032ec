/* case-schema.c - the one table of case-file keys.
 *
 * Section, key, kind, SI unit, the unit people read it in, legal range,
 * default (NULL: required), symbol and help.  The reader, the writer, the TUI
 * editor, mrlg-case(5) and the report's Table 1 all read this table; add a
 * key here and everything else follows. */
#include <config.h>

#include <float.h>
#include <pthread.h>
#include <stddef.h>
#include <stdint.h>
#include <strings.h>
#include <string.h>

#include "case.h"
#include "impact.h"

#define AT(field) offsetof(struct mrlg_case, field), NULL
/* A key whose unit udunits cannot spell, with its unit in words. */
#define ATU(field, words) offsetof(struct mrlg_case, field), (words)
#define BIG DBL_MAX

static const struct mrlg_key case_keys[] = {
	{ "case", "name", MRLG_KEY_TEXT, "1", "", 0, 0, 0, NULL, "", "name of the design, shown on the report", AT(name) },

	{ "strut", "Pa0", MRLG_KEY_REAL, "Pa", "bar", 0, BIG, 1, NULL, "<i>P</i><sub>a0</sub>", "initial gas pressure (Table 1)", AT(Pa0) },
	{ "strut", "va0", MRLG_KEY_REAL, "m3", "cm3", 0, BIG, 1, NULL, "<i>v</i><sub>a0</sub>", "initial gas volume (Table 1)", AT(va0) },
	{ "strut", "v10", MRLG_KEY_REAL, "m3", "cm3", 0, BIG, 0, NULL, "<i>v</i><sub>10</sub>", "initial fluid volume of chamber 1, above the valve (Table 1)", AT(v10) },
	{ "strut", "v20", MRLG_KEY_REAL, "m3", "cm3", 0, BIG, 1, NULL, "<i>v</i><sub>20</sub>", "initial fluid volume of chamber 2, below the valve (Table 1)", AT(v20) },
	{ "strut", "a2i", MRLG_KEY_REAL, "m2", "cm2", 0, BIG, 1, NULL, "<i>a</i><sub>2i</sub>", "inner area of the inner cylinder (piston area, Table 1)", AT(a2i) },
	{ "strut", "a2o", MRLG_KEY_REAL, "m2", "cm2", 0, BIG, 1, NULL, "<i>a</i><sub>2o</sub>", "outer area of the inner cylinder (Table 1)", AT(a2o) },
	{ "strut", "m", MRLG_KEY_REAL, "1", "", 1, 2, 0, NULL, "<i>m</i>", "polytropic gas exponent (Table 1)", AT(m) },
	{ "strut", "stroke", MRLG_KEY_REAL, "m", "mm", 0, BIG, 0, "0", "<i>s</i><sub>max</sub>", "mechanical stroke limit; 0 leaves only the gas and chamber-2 volumes", AT(stroke) },
	{ "strut", "friction", MRLG_KEY_REAL, "N", "N", 0, BIG, 0, "0 N", "<i>F</i><sub>f</sub>", "seal friction, a Coulomb force smoothed through zero stroke rate (not in the paper; 0: none)", AT(friction) },

	{ "impact", "mp", MRLG_KEY_REAL, "kg", "kg", 0, BIG, 1, NULL, "<i>m</i><sub>p</sub>", "drop mass (Table 1)", AT(mp) },
	{ "impact", "mw", MRLG_KEY_REAL, "kg", "kg", 0, BIG, 1, NULL, "<i>m</i><sub>w</sub>", "wheel and tyre mass (Table 1)", AT(mw) },
	{ "impact", "L", MRLG_KEY_REAL, "N", "N", 0, BIG, 0, NULL, "<i>L</i>", "lift force (Table 1)", AT(L) },
	{ "impact", "Vsink", MRLG_KEY_REAL, "m/s", "m/s", 0, BIG, 1, NULL, "<i>V</i><sub>sink</sub>", "sink velocity (Table 1)", AT(Vsink) },
	{ "impact", "c", MRLG_KEY_REAL, "1", "", 0, BIG, 1, NULL, "<i>c</i>", "tyre constant of Ft = c zw^r, SI (N per m^r) (Table 1)", ATU(c, "N/m^r") },
	{ "impact", "r", MRLG_KEY_REAL, "1", "", 1, 5, 0, NULL, "<i>r</i>", "tyre exponent (Table 1)", AT(r) },
	{ "impact", "g", MRLG_KEY_REAL, "m/s2", "m/s2", 0, BIG, 1, "9.81 m/s2", "<i>g</i>", "acceleration due to gravity (notation table)", AT(g) },

	{ "fluid", "tau_y_max", MRLG_KEY_REAL, "Pa", "kPa", 0, BIG, 1, NULL, "τ<sub>y,max</sub>", "maximum yield stress (Table 1)", AT(tau_y_max) },
	{ "fluid", "Bf", MRLG_KEY_REAL, "T", "T", 0, BIG, 1, NULL, "<i>B</i><sub>f</sub>", "flux density in the fluid at the maximum yield stress (Table 1)", AT(Bf) },
	{ "fluid", "Hf", MRLG_KEY_REAL, "A/m", "kA/m", 0, BIG, 1, NULL, "<i>H</i><sub>f</sub>", "field strength in the fluid at the maximum yield stress (Table 1)", AT(Hf) },
	/* β at most 20 GPa: past any MR fluid's carrier liquid (hydraulic oils
	 * 1.4-2 GPa, water 2.2, glycols under 3); a stiffer "fluid" makes the
	 * chamber's pressure relax in nanoseconds, and every impact runs to its
	 * step limit (0.9 s for a --summary at 50 GPa, 0.07 s at 10). */
	{ "fluid", "beta", MRLG_KEY_REAL, "Pa", "GPa", 0, 20e9, 1, NULL, "β", "bulk modulus (Table 1)", AT(beta) },
	{ "fluid", "mu", MRLG_KEY_REAL, "Pa s", "Pa s", 0, BIG, 1, NULL, "μ", "plastic viscosity (Table 1)", AT(mu) },
	{ "fluid", "rho", MRLG_KEY_REAL, "kg/m3", "kg/m3", 0, BIG, 1, "3290 kg/m3", "ρ", "density, for the Reynolds number (Eq. 8)", AT(rho) },
	{ "fluid", "curve", MRLG_KEY_TEXT, "1", "", 0, 0, 0, "mr-fluid.bht", "", "H, B, yield-stress data file of the fluid", AT(fluid_curve) },

	{ "valve", "l", MRLG_KEY_REAL, "m", "mm", 0, BIG, 1, NULL, "<i>l</i>", "constrained total valve length, all stages (§4.2)", AT(l) },
	{ "valve", "D", MRLG_KEY_REAL, "m", "mm", 0, BIG, 1, NULL, "<i>D</i>", "constrained valve diameter (§4.2, Table 2)", AT(D) },
	{ "valve", "stages", MRLG_KEY_INT, "1", "", 1, 20, 0, NULL, "<i>n</i>", "stage number of the valve evaluated (Table 2)", AT(stages) },
	{ "valve", "wraps", MRLG_KEY_INT, "1", "", 1, 200, 0, NULL, "", "coil wraps of the valve evaluated (Table 2)", AT(wraps) },
	{ "valve", "h", MRLG_KEY_REAL, "m", "mm", 0, BIG, 1, NULL, "<i>h</i>", "valve gap of the valve evaluated (Table 2)", AT(h) },
	{ "valve", "wire_d", MRLG_KEY_REAL, "m", "mm", 0, BIG, 1, "0.516 mm", "", "coil wire diameter (24 AWG, §3.3)", AT(wire_d) },
	{ "valve", "resistivity", MRLG_KEY_REAL, "ohm m", "ohm m", 0, BIG, 1, "1.7241e-8 ohm m", "ρ<sub>Cu</sub>", "wire resistivity (annealed copper, 20 °C)", AT(resistivity) },
	{ "valve", "steel", MRLG_KEY_TEXT, "1", "", 0, 0, 0, "1018-steel.bh", "", "H, B data file of the valve steel", AT(steel_curve) },

	{ "preliminary", "d", MRLG_KEY_REAL, "m", "mm", 0, BIG, 1, NULL, "<i>d</i>", "preliminary mean valve diameter (§4.2; see the template)", AT(d_pre) },
	{ "preliminary", "alpha", MRLG_KEY_REAL, "1", "", 0, 1, 1, NULL, "α", "preliminary dimensionless valve length la / l (§4.2)", AT(alpha_pre) },
	{ "preliminary", "h_min", MRLG_KEY_REAL, "m", "mm", 0, BIG, 1, "0.3 mm", "", "smallest gap of the preliminary gap search", AT(h_min) },
	{ "preliminary", "h_max", MRLG_KEY_REAL, "m", "mm", 0, BIG, 1, "1.0 mm", "", "largest gap of the preliminary gap search", AT(h_max) },

	{ "limits", "Bs_max", MRLG_KEY_REAL, "T", "T", 0, BIG, 1, "1.3 T", "<i>B</i><sub>s,max</sub>", "saturation limit of the steel (§4.3)", AT(Bs_max) },
	{ "limits", "I_rating", MRLG_KEY_REAL, "A", "A", 0, BIG, 1, "2.5 A", "<i>I</i><sub>max</sub>", "continuous current rating of the wire (§3.3)", AT(I_rating) },
	{ "limits", "I_short", MRLG_KEY_REAL, "A", "A", 0, BIG, 1, "2.65 A", "", "current allowed for short periods (§4.3 accepts 2.6 A)", AT(I_short) },
	{ "limits", "Re_max", MRLG_KEY_REAL, "1", "", 0, BIG, 1, "1000", "<i>Re</i><sub>c</sub>", "critical Reynolds number (§3.3)", AT(Re_max) },

	{ "sizing", "wraps_min", MRLG_KEY_INT, "1", "", 1, 200, 0, "4", "", "fewest wraps of the Figure 8 sweep", AT(wraps_min) },
	{ "sizing", "wraps_max", MRLG_KEY_INT, "1", "", 1, 200, 0, "16", "", "most wraps of the Figure 8 sweep", AT(wraps_max) },
	{ "sizing", "stages_min", MRLG_KEY_INT, "1", "", 1, 20, 0, "1", "", "fewest stages of the Figure 8 sweep", AT(stages_min) },
	{ "sizing", "stages_max", MRLG_KEY_INT, "1", "", 1, 20, 0, "4", "", "most stages of the Figure 8 sweep", AT(stages_max) },
	{ "sizing", "gaps", MRLG_KEY_LIST, "m", "mm", 0, BIG, 1, "0.57 mm, 0.59 mm", "", "gaps of the Figure 8 sweep (§4.3)", AT(gaps) },
	{ "sizing", "Q_max", MRLG_KEY_REAL, "m3/s", "m3/s", 0, BIG, 0, "0", "<i>Q</i><sub>max</sub>", "design flow of the sizing; 0 takes it from the preliminary impact", AT(Q_max) },
	{ "sizing", "dP_target", MRLG_KEY_REAL, "Pa", "MPa", 0, BIG, 0, "0", "Δ<i>P</i><sub>max</sub>", "design drop at Q_max; 0 takes it from the preliminary impact", AT(dP_target) },

	{ "soft", "mp", MRLG_KEY_REAL, "kg", "kg", 0, BIG, 1, "473 kg", "", "drop mass of the soft impact (§4.4)", AT(soft.mp) },
	{ "soft", "Vsink", MRLG_KEY_REAL, "m/s", "m/s", 0, BIG, 1, "1 m/s", "", "sink velocity of the soft impact (§4.4)", AT(soft.Vsink) },
	{ "soft", "L", MRLG_KEY_REAL, "N", "N", -1, BIG, 0, "-1", "", "lift of the soft impact; -1 keeps the worst case's", AT(soft.L) },
	{ "vsoft", "mp", MRLG_KEY_REAL, "kg", "kg", 0, BIG, 1, "284 kg", "", "drop mass of the very soft impact (§4.4)", AT(vsoft.mp) },
	{ "vsoft", "Vsink", MRLG_KEY_REAL, "m/s", "m/s", 0, BIG, 1, "1 m/s", "", "sink velocity of the very soft impact (§4.4)", AT(vsoft.Vsink) },
	{ "vsoft", "L", MRLG_KEY_REAL, "N", "N", -1, BIG, 0, "-1", "", "lift of the very soft impact; -1 keeps the worst case's", AT(vsoft.L) },
	{ "control", "tau_levels", MRLG_KEY_LIST, "Pa", "kPa", 0, BIG, 0, "0, 6, 55 kPa", "", "constant yield stresses of the less severe impacts (Figure 11)", AT(tau_levels) },

	{ "measurement", "file", MRLG_KEY_TEXT, "1", "", 0, 0, 0, "none", "", "measured drop tests, CSV files separated by commas; none: no measurement", AT(meas_file) },
	{ "measurement", "mp", MRLG_KEY_LIST, "kg", "kg", -1, BIG, 0, "-1 kg", "", "drop mass of each test (one value for all); -1: impact.mp", AT(meas_mp) },
	{ "measurement", "Vsink", MRLG_KEY_LIST, "m/s", "m/s", -1, BIG, 0, "-1 m/s", "", "sink velocity of each test (one value for all); -1: impact.Vsink", AT(meas_Vsink) },
	{ "measurement", "L", MRLG_KEY_LIST, "N", "N", -1, BIG, 0, "-1 N", "", "lift of each test (one value for all); -1: impact.L", AT(meas_L) },
	{ "measurement", "tau_y", MRLG_KEY_LIST, "Pa", "Pa", -1, BIG, 0, "-1 Pa", "", "yield stress of each test (one value for all); -1: from measurement.current", AT(meas_tau_y) },
	{ "measurement", "current", MRLG_KEY_LIST, "A", "A", -1, BIG, 0, "-1 A", "", "coil current of each test, through the case's valve (one value for all); -1: not given", AT(meas_current) },
	{ "measurement", "time_offset", MRLG_KEY_TEXT, "1", "", 0, 0, 0, "auto", "", "time of touchdown in each test's record (\"0.05 s, 0.1 s\"); auto: found from the data", AT(meas_offset) },
	{ "measurement", "tau_scale", MRLG_KEY_REAL, "1", "", 0, BIG, 1, "1", "", "scale of the yield stress in the simulated tests (a calibration factor)", AT(tau_scale) },
	{ "measurement", "fit", MRLG_KEY_TEXT, "1", "", 0, 0, 0, "none", "", "case keys to identify from the tests, separated by commas (as --fit); none: no fit", AT(meas_fit) },
	{ "control", "strategy", MRLG_KEY_TEXT, "1", "", 0, 0, 0, "plateau", "", "strategy of the controlled worst case: constant, plateau or passive", AT(strategy) },
	{ "control", "driver", MRLG_KEY_TEXT, "1", "", 0, 0, 0, "current", "", "coil driver: current (a PI loop on the current) or voltage (plain voltage drive)", AT(driver) },
	{ "control", "supply_voltage", MRLG_KEY_REAL, "V", "V", 0, 1e6, 1, "28 V", "<i>V</i><sub>supply</sub>", "drive voltage limit (28 V: the aircraft DC bus; the seed's series supply is 6.3 V)", AT(supply_voltage) },
	{ "control", "delay", MRLG_KEY_REAL, "s", "ms", 0, 0.5, 0, "0 s", "", "sensor delay of the stroke and stroke-rate measurement", AT(delay) },
	{ "control", "bandwidth", MRLG_KEY_REAL, "Hz", "Hz", 0, 1e4, 1, "500 Hz", "", "bandwidth of the current driver's PI loop", AT(bandwidth) },
	{ "control", "L_scale", MRLG_KEY_REAL, "1", "", 0, 1e3, 0, "1", "", "factor on the coil's inductance (Table 2); 0: an ideal coil that follows its command", AT(L_scale) },
	{ "control", "stroke_use", MRLG_KEY_REAL, "1", "", 0, 1, 1, "0.97", "", "fraction of the usable stroke the plateau law aims to stop in", AT(stroke_use) },
	{ "fluid", "response_time", MRLG_KEY_REAL, "s", "ms", 0, 1, 0, "1 ms", "", "first-order response time of the yield stress to the field; 0: instant", AT(response_time) },
	{ "valve", "K_minor", MRLG_KEY_REAL, "1", "", 0, 100, 0, "0", "<i>K</i><sub>in</sub>+<i>K</i><sub>out</sub>", "minor (entrance and exit) loss coefficient of the gap; 0: none, as the seed", AT(K_minor) },
	{ "passive", "Cd", MRLG_KEY_REAL, "1", "", 0, 1, 1, "0.7", "<i>C</i><sub>d</sub>", "discharge coefficient of the passive strut's orifice", AT(Cd) },
	{ "envelope", "vsink_min", MRLG_KEY_REAL, "m/s", "m/s", 0, 3, 1, "0.5 m/s", "", "lowest sink speed of the landing envelope", AT(env_v_min) },
	{ "envelope", "vsink_max", MRLG_KEY_REAL, "m/s", "m/s", 0.5, 100, 0, "3 m/s", "", "highest sink speed of the landing envelope", AT(env_v_max) },
	{ "envelope", "n_vsink", MRLG_KEY_INT, "1", "", 1, 1000, 0, "11", "", "sink speeds of the envelope grid", AT(env_n_v) },
	{ "envelope", "mass_min", MRLG_KEY_REAL, "1", "", 0, 1.1, 1, "0.5", "", "lowest drop mass of the envelope, fraction of impact.mp", AT(env_m_min) },
	{ "envelope", "mass_max", MRLG_KEY_REAL, "1", "", 0.5, 100, 0, "1.1", "", "highest drop mass of the envelope, fraction of impact.mp", AT(env_m_max) },
	{ "envelope", "n_mass", MRLG_KEY_INT, "1", "", 1, 900, 0, "7", "", "drop masses of the envelope grid", AT(env_n_m) },

	{ "solver", "rtol", MRLG_KEY_REAL, "1", "", 1e-12, MRLG_IMPACT_RTOL_MAX, 0, "1e-6", "", "relative tolerance of the impact integration", AT(rtol) },
	{ "solver", "t_end", MRLG_KEY_REAL, "s", "s", 0, 10, 1, "1 s", "", "longest simulated impact time", AT(t_end) },

	{ "certification", "basis", MRLG_KEY_TEXT, "1", "", 0, 0, 0, "none", "", "airworthiness basis of the drop cases: none, far23 (14 CFR 23 before 23-64, CS-23 before its rewrite) or far25", AT(cert.basis) },
	{ "certification", "mass", MRLG_KEY_REAL, "kg", "kg", 0, BIG, 0, "0 kg", "<i>W</i>", "design landing mass of the aircraft; required with a basis", AT(cert.mass) },
	{ "certification", "wing_area", MRLG_KEY_REAL, "m2", "m2", 0, BIG, 0, "0 m2", "<i>S</i>", "wing area, for the wing loading W/S; required with a basis", AT(cert.wing_area) },
	{ "certification", "unit_mass", MRLG_KEY_REAL, "kg", "kg", 0, BIG, 0, "0 kg", "<i>W</i><sub>N</sub>", "static mass on this gear unit (nose unit: 1.0 g down, 0.33 g forward at the CG, 23.725(b)); required with a basis", AT(cert.unit_mass) },
	{ "certification", "lift_ratio", MRLG_KEY_REAL, "1", "", -1, 1, 0, "-1", "<i>L</i>", "wing lift / weight in the limit drop; -1: the rule's (far23 0.667, far25 1.0)", AT(cert.lift_ratio) },
	{ "certification", "n_limit", MRLG_KEY_REAL, "1", "", 0, BIG, 0, "0", "<i>n</i>", "design limit inertia load factor of the airframe (far23: at least 2.67, 23.473(g)); required with a basis", AT(cert.n_limit) },
	{ "certification", "takeoff_mass", MRLG_KEY_REAL, "kg", "kg", 0, BIG, 0, "0 kg", "", "far25 only: take-off mass of the 6 ft/s case (25.473); required with far25", AT(cert.takeoff_mass) },
	{ "certification", "stroke_margin", MRLG_KEY_REAL, "1", "%", 0, 1, 0, "10 %", "", "usable stroke that must remain at the limit drop", AT(cert.stroke_margin) },
	{ "certification", "efficiency_min", MRLG_KEY_REAL, "1", "", 0, 1, 0, "0.80", "η<sub>min</sub>", "shock-absorber efficiency the design must reach at the limit drop", AT(cert.efficiency_min) },

	{ "survey", "samples", MRLG_KEY_INT, "1", "", 1, 1e9, 0, "1000", "", "Monte Carlo samples of mrlg-survey, per grid point; other keys of [survey] are distributions (mrlg-survey(1))", AT(survey_samples) },
	{ "survey", "seed", MRLG_KEY_INT, "1", "", 0, 2147483647, 0, "1", "", "seed of mrlg-survey's counter-based generator", AT(survey_seed) },
};

const struct mrlg_key *
mrlg_case_keys(size_t *n)
{
	*n = sizeof case_keys / sizeof case_keys[0];
	return case_keys;
}

/* The keys by their "section.name", folded to lower case: an open-addressed
 * hash of indices + 1 into case_keys, made once (a case file looks up every
 * key it sets, and its check after each --set looks up more). */
#define KEY_INDEX_SLOTS 512
static unsigned short key_index_slot[KEY_INDEX_SLOTS];
static pthread_once_t key_index_once = PTHREAD_ONCE_INIT;

/* FNV-1a over the ASCII-folded bytes of the n bytes at s, from h on. */
static uint32_t
key_hash(uint32_t h, const char *s, size_t n)
{
	size_t i;
	unsigned char ch;

	for (i = 0; i < n; i++) {
		ch = (unsigned char)s[i];
		if (ch >= 'A' && ch <= 'Z')
			ch = (unsigned char)(ch - 'A' + 'a');
		h = (h ^ ch) * 16777619u;
	}
	return h;
}

static uint32_t
key_hash_of(const char *section, size_t slen, const char *name)
{
	return key_hash(key_hash(key_hash(2166136261u, section, slen), ".", 1), name,
	    strlen(name));
}

static void
key_index_make(void)
{
	size_t i, j;

	_Static_assert(sizeof case_keys / sizeof case_keys[0] < KEY_INDEX_SLOTS / 2,
	    "KEY_INDEX_SLOTS: at most half full");
	for (i = 0; i < sizeof case_keys / sizeof case_keys[0]; i++) {
		j = key_hash_of(case_keys[i].section, strlen(case_keys[i].section),
		    case_keys[i].name) % KEY_INDEX_SLOTS;
		while (key_index_slot[j] != 0)
			j = (j + 1) % KEY_INDEX_SLOTS;
		key_index_slot[j] = (unsigned short)(i + 1);
	}
}

const struct mrlg_key *
mrlg_case_key_find(const char *dotted)
{
	const char *dot = strchr(dotted, '.');
	const struct mrlg_key *k;
	size_t j, slen;

	if (dot == NULL)
		return NULL;
	pthread_once(&key_index_once, key_index_make);
	slen = (size_t)(dot - dotted);
	j = key_hash_of(dotted, slen, dot + 1) % KEY_INDEX_SLOTS;
	for (; key_index_slot[j] != 0; j = (j + 1) % KEY_INDEX_SLOTS) {
		k = &case_keys[key_index_slot[j] - 1];
		if (strlen(k->section) == slen && strncasecmp(k->section, dotted, slen) == 0 &&
		    strcasecmp(k->name, dot + 1) == 0)
			return k;
	}
	return NULL;
}
