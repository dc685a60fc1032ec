/* case.h - an mrlg case: every input of the seed's Tables 1 and 2 and the
 * settings of the design method, in SI units, read from an INI case file.
 *
 * The keys, their units, ranges and defaults live in one table (case-schema.c)
 * that the reader, the writer, the TUI editor, mrlg-case(5) and the report's
 * Table 1 all use. */
#ifndef MRLG_CASE_H
#define MRLG_CASE_H

#include <stddef.h>
#include <stdio.h>

#define MRLG_LIST_MAX 8		/* most values a list key holds */
#define MRLG_TEXT_MAX 256	/* longest text value, bytes with the NUL */
#define MRLG_TESTS_MAX 8	/* most measured drop tests of a case ([measurement]) */
#define MRLG_ENVELOPE_MAX 10000	/* most points of an [envelope] grid */

struct mrlg_list {
	int n;
	double v[MRLG_LIST_MAX];
};

#define MRLG_VARY_MAX 16		/* most keys a [survey] varies */

/* A key varied by a survey: "impact.Vsink = normal(2 m/s, 0.4 m/s)". */
struct mrlg_case_vary {
	char key[64];			/* section.name as written */
	char dist[MRLG_TEXT_MAX];	/* the distribution, as written (see dist.h) */
	int line;			/* its line in the file; -1: set by hand */
};

/* A less severe impact of §4.4 (soft, very soft). */
struct mrlg_case_impact {
	double mp;		/* drop mass, kg */
	double Vsink;		/* sink velocity, m/s */
	double L;		/* lift, N; negative: the worst case's lift */
};

/* [certification]: the drop cases of an airworthiness basis (certification.h). */
struct mrlg_case_cert {
	char basis[MRLG_TEXT_MAX];	/* "none", "far23" or "far25" */
	double mass;		/* design landing mass of the aircraft W, kg; 0: not given */
	double wing_area;	/* wing area S, m²; 0: not given */
	double unit_mass;	/* static mass on this gear unit, kg; 0: not given */
	double lift_ratio;	/* L = lift / weight in the limit drop; negative: the rule's */
	double n_limit;		/* design limit inertia load factor; 0: not given */
	double takeoff_mass;	/* far25 take-off mass, kg; 0: not given */
	double stroke_margin;	/* stroke that must remain at the limit drop, fraction */
	double efficiency_min;	/* least shock-absorber efficiency at the limit drop */
};

struct mrlg_case {
	char name[MRLG_TEXT_MAX];
	/* [strut] shock strut, Table 1 */
	double Pa0;		/* initial gas pressure, Pa */
	double va0;		/* initial gas volume, m³ */
	double v10;		/* initial fluid volume of chamber 1, m³ */
	double v20;		/* initial fluid volume of chamber 2, m³ */
	double a2i;		/* inner area of the inner cylinder, m² */
	double a2o;		/* outer area of the inner cylinder, m² */
	double m;		/* polytropic gas exponent */
	double stroke;		/* mechanical stroke limit, m; 0: volumes only */
	double friction;	/* seal friction force, N; 0: none */
	/* [impact] the worst-case drop test, Table 1 */
	double mp;		/* drop mass, kg */
	double mw;		/* wheel and tyre mass, kg */
	double L;		/* lift, N */
	double Vsink;		/* sink velocity, m/s */
	double c;		/* tyre constant, N/m^r */
	double r;		/* tyre exponent */
	double g;		/* gravity, m/s² */
	/* [fluid] MR fluid, Table 1 */
	double tau_y_max;	/* maximum yield stress, Pa */
	double Bf;		/* flux density in the fluid at tau_y_max, T */
	double Hf;		/* field strength in the fluid at tau_y_max, A/m */
	double beta;		/* bulk modulus, Pa */
	double mu;		/* plastic viscosity, Pa s */
	double rho;		/* density, kg/m³ */
	char fluid_curve[MRLG_TEXT_MAX];	/* H, B, tau_y data file */
	/* [valve] the constraints and the design evaluated, Table 2 */
	double l;		/* constrained total valve length, m */
	double D;		/* constrained valve diameter, m */
	int stages;		/* stage number n */
	int wraps;		/* coil wraps */
	double h;		/* valve gap, m */
	double wire_d;		/* coil wire diameter, m */
	double resistivity;	/* wire resistivity, ohm m */
	char steel_curve[MRLG_TEXT_MAX];	/* H, B data file */
	/* [preliminary] steps A-E of Figure 3 */
	double d_pre;		/* preliminary mean valve diameter, m */
	double alpha_pre;	/* preliminary dimensionless active length */
	double h_min, h_max;	/* gap search bracket, m */
	/* [limits] */
	double Bs_max;		/* steel saturation limit, T */
	double I_rating;	/* continuous current rating of the wire, A */
	double I_short;		/* short-time current allowance, A */
	double Re_max;		/* critical Reynolds number */
	/* [sizing] the Figure 8 sweep, steps F-I */
	int wraps_min, wraps_max, stages_min, stages_max;
	struct mrlg_list gaps;	/* gaps of the sweep, m */
	double Q_max;		/* design flow; 0: from the preliminary impact, m³/s */
	double dP_target;	/* design drop at Q_max; 0: from the preliminary impact, Pa */
	/* [soft], [vsoft] and [control]: §4.4 */
	struct mrlg_case_impact soft, vsoft;
	struct mrlg_list tau_levels;	/* constant yield stresses tried, Pa */
	/* [measurement] measured drop tests, validate.h */
	char meas_file[MRLG_TEXT_MAX];	/* CSV files, comma-separated, or "none" */
	struct mrlg_list meas_mp;	/* drop mass per test (-1: impact.mp), kg */
	struct mrlg_list meas_Vsink;	/* sink velocity per test (-1: impact.Vsink), m/s */
	struct mrlg_list meas_L;	/* lift per test (-1: impact.L), N */
	struct mrlg_list meas_tau_y;	/* yield stress per test (-1: from current), Pa */
	struct mrlg_list meas_current;	/* coil current per test (-1: none), A */
	char meas_offset[MRLG_TEXT_MAX];	/* "auto" or the touchdown times */
	double tau_scale;		/* yield-stress scale of the tests */
	char meas_fit[MRLG_TEXT_MAX];	/* keys to fit, comma-separated, or "none" */
	/* [control] semi-active control (issue 10, control.h) */
	char strategy[MRLG_TEXT_MAX];	/* constant, plateau or passive */
	char driver[MRLG_TEXT_MAX];	/* current or voltage */
	double supply_voltage;	/* drive voltage limit, V */
	double delay;		/* sensor delay, s */
	double bandwidth;	/* current-loop bandwidth, Hz */
	double L_scale;		/* factor on the coil's inductance; 0: an ideal coil */
	double stroke_use;	/* fraction of the usable stroke the plateau law aims at */
	double response_time;	/* [fluid] response time of the yield stress, s */
	double K_minor;		/* [valve] minor loss coefficient Kin + Kout */
	double Cd;		/* [passive] discharge coefficient of the orifice */
	/* [envelope] the landing envelope: sink speed x drop mass */
	double env_v_min, env_v_max;	/* sink speeds, m/s */
	int env_n_v;
	double env_m_min, env_m_max;	/* drop masses, fractions of impact.mp */
	int env_n_m;
	/* [solver] */
	double rtol;		/* relative tolerance of the impact integration */
	double t_end;		/* longest simulated time, s */
	struct mrlg_case_cert cert;	/* [certification] */

	/* [survey] mrlg-survey's landing survey (survey.h) */
	int survey_samples;	/* Monte Carlo samples per grid point */
	int survey_seed;	/* seed of the counter-based generator */
	int n_vary;
	struct mrlg_case_vary vary[MRLG_VARY_MAX];	/* the varied keys, in order */

	/* Where each key's value came from: its line in the file, or 0 for the
	 * schema default; indexed like the schema table. */
	int line[128];
	char file[MRLG_TEXT_MAX];	/* the case file, or MRLG_CASE_BUILTIN_FILE */
	char dir[MRLG_TEXT_MAX];	/* directory that relative data files are read from */
};

enum mrlg_key_kind { MRLG_KEY_REAL, MRLG_KEY_INT, MRLG_KEY_TEXT, MRLG_KEY_LIST };

/* One case-file key: the schema table is an array of these. */
struct mrlg_key {
	const char *section, *name;
	enum mrlg_key_kind kind;
	const char *unit;	/* SI unit of the stored value (udunits2), "1" if none */
	const char *shown;	/* unit people read it in, e.g. "bar" */
	double min, max;	/* legal range in SI */
	int min_open;		/* 1: the value must exceed min */
	const char *def;	/* default as case-file text; NULL: required */
	const char *symbol;	/* Pango markup symbol, e.g. "P<sub>a0</sub>" */
	const char *help;	/* one line: what it is and where it comes from */
	size_t offset;		/* where it lives in struct mrlg_case */
	const char *unit_text;	/* the unit in words where udunits has none ("N/m^r"), or NULL */
};

/* The schema table and its length. */
const struct mrlg_key *mrlg_case_keys(size_t *n);

/* The key named "section.name" (case-insensitive), or NULL. */
const struct mrlg_key *mrlg_case_key_find(const char *dotted);

/* Read a case file.  Returns 0, or -1 with *cause = "file:line: key: reason". */
int mrlg_case_read_file(struct mrlg_case *c, const char *path, char **cause);

/* Read a case from the text of a file, naming it `file` in messages and
 * reading relative data files from `dir`. */
int mrlg_case_read_text(struct mrlg_case *c, const char *text, size_t len,
    const char *file, const char *dir, char **cause);

/* The largest case file read, bytes. */
#define MRLG_CASE_MAX_BYTES (1 << 20)

/* Read a case from text as the file name would be read: messages name it
 * and relative data files are read from its directory (the built-in case's
 * name, MRLG_CASE_BUILTIN_FILE: built-in data files only). */
int mrlg_case_read_named(struct mrlg_case *c, const char *text, size_t len, const char *name,
    char **cause);

/* The built-in I-23 nose-gear case (the text of templates/i23-nose.ini),
 * named MRLG_CASE_BUILTIN_FILE, with no directory: it reads built-in data
 * files only. */
#define MRLG_CASE_BUILTIN_FILE "(built-in i23-nose.ini)"
int mrlg_case_builtin(struct mrlg_case *c, char **cause);

/* Set one value from text "value" for key "section.name", as the case file
 * would, then re-check the whole case; on failure the case is unchanged. */
int mrlg_case_set(struct mrlg_case *c, const char *dotted, const char *value, char **cause);

/* Apply "section.key=value" assignments in order, then check the case once
 * (so keys that must change together can); on failure c is unchanged. */
int mrlg_case_set_all(struct mrlg_case *c, const char *const *assignments, size_t n,
    char **cause);

/* The value of key k in case c as case-file text in its shown unit. */
void mrlg_case_format(const struct mrlg_case *c, const struct mrlg_key *k, char *buf,
    size_t size);

/* Write c as a complete case file that reads back to the same values. */
int mrlg_case_write(const struct mrlg_case *c, FILE *fp, char **cause);

/* Write c over text (len bytes), the case file it was read from: every
 * line is kept as it is, comments and layout included, except the values
 * that c changed, which are edited in place (a comment after a value keeps
 * its column where it can); keys c changed that text does not set are added
 * at the end of their section, or in a new section at the end.  When text
 * does not read as a case, c is written whole, as mrlg_case_write does.
 * Returns 0, or -1 with *cause on a write error. */
int mrlg_case_write_over(const struct mrlg_case *c, const char *text, size_t len, FILE *fp,
    char **cause);

/* Item i (from 0) of a comma-separated text value such as measurement.file,
 * trimmed, into buf; returns the number of items, or 0 for "none". */
int mrlg_case_item(const char *list, int i, char *buf, size_t size);

/* Value i of a list key that holds one value for all or one per item. */
double mrlg_case_list_at(const struct mrlg_list *l, int i);

/* Check ranges and the relations between keys. */
int mrlg_case_check(const struct mrlg_case *c, char **cause);

#endif
