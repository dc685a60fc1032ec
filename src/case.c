/* case.c - reading, checking and writing case files.
 *
 * inih does the INI syntax, fed through ini_parse_stream by a reader of our
 * own: Debian's inih gives the handler no line numbers and silently splits
 * lines longer than 199 characters, so the reader counts lines itself and
 * refuses long ones.  Values go through the schema table and units.c. */
#include <config.h>

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <ini.h>

#include "case.h"
#include "control.h"
#include "error.h"
#include "file-read.h"
#include "fit.h"
#include "geometry.h"
#include "material.h"
#include "survey.h"
#include "units.h"

#define CASE_LINE_MAX 199	/* inih's INI_MAX_LINE less the NUL */

_Static_assert(sizeof(((struct mrlg_case *)0)->line) / sizeof(int) >= 92,
    "struct mrlg_case.line must have a slot per schema key");

struct case_reader {
	struct mrlg_case *c;
	const char *file;
	const char *text, *end, *pos;	/* the input, and where the reader is */
	int lineno;
	int err_line;			/* line of the first error, 0 if none */
	char *cause;			/* its message, "key: reason" */
	int seen_section;
};

static void *
key_slot(struct mrlg_case *c, const struct mrlg_key *k)
{
	return (char *)c + k->offset;
}

static size_t
key_index(const struct mrlg_key *k)
{
	size_t n;

	return (size_t)(k - mrlg_case_keys(&n));
}

/* Check one converted value against the key's range. */
static int
check_range(const struct mrlg_key *k, double v, char **cause)
{
	char lo[64], hi[64];

	if ((k->min_open ? v > k->min : v >= k->min) && v <= k->max)
		return 0;
	snprintf(lo, sizeof lo, "%g", k->min);
	snprintf(hi, sizeof hi, "%g", k->max);
	if (k->max == 1.79769313486231570815e308)
		return mrlg_error(cause, "must be %s %s %s", k->min_open ? "greater than" :
		    "at least", lo, k->unit[0] == '1' ? "" : k->unit);
	return mrlg_error(cause, "must be %s %s and at most %s%s%s",
	    k->min_open ? "greater than" : "at least", lo, hi,
	    k->unit[0] == '1' ? "" : " ", k->unit[0] == '1' ? "" : k->unit);
}

/* The unit written after the last number of a list ("0, 6, 55 kPa"), or "". */
static const char *
list_unit(const char *text)
{
	const char *last = strrchr(text, ','), *p;

	p = last ? last + 1 : text;
	while (isspace((unsigned char)*p))
		p++;
	strtod(p, (char **)&p);
	while (isspace((unsigned char)*p))
		p++;
	return p;
}

static int
parse_list(const struct mrlg_key *k, const char *text, struct mrlg_list *out, char **cause)
{
	const char *unit = list_unit(text), *p = text, *comma;
	char item[128], *end;
	size_t len;
	double v;

	out->n = 0;
	for (;;) {
		comma = strchr(p, ',');
		len = comma ? (size_t)(comma - p) : strlen(p);
		if (out->n == MRLG_LIST_MAX)
			return mrlg_error(cause, "more than %d values", MRLG_LIST_MAX);
		if (len + strlen(unit) + 2 > sizeof item)
			return mrlg_error(cause, "list item too long");
		memcpy(item, p, len);
		item[len] = '\0';
		/* A bare number in a list takes the unit written at its end. */
		strtod(item, &end);
		while (isspace((unsigned char)*end))
			end++;
		if (*end == '\0' && end != item && *unit != '\0') {
			strcat(item, " ");
			strcat(item, unit);
		}
		if (mrlg_units_to_si(item, k->unit, &v, cause) != 0 || check_range(k, v, cause) != 0)
			return -1;
		out->v[out->n++] = v;
		if (comma == NULL)
			return 0;
		p = comma + 1;
	}
}

/* A value must fit the line "name = value" that mrlg_case_write gives it. */
static int
check_room(const struct mrlg_key *k, size_t len, char **cause)
{
	size_t room = CASE_LINE_MAX - strlen(k->name) - 3;

	if (len <= room)
		return 0;
	return mrlg_error(cause, "%zu characters long, more than the %zu a case-file line "
	    "holds for it", len, room);
}

/* Whether text is well-formed UTF-8 (no overlong forms, surrogates or
 * code points beyond U+10FFFF): names and paths reach Pango and terminals. */
static int
utf8_valid(const unsigned char *s)
{
	unsigned int cp;
	int n, i;

	while (*s != '\0') {
		if (*s < 0x80) {
			s++;
			continue;
		}
		if (*s >= 0xc2 && *s <= 0xdf)
			n = 1, cp = *s & 0x1f;
		else if (*s >= 0xe0 && *s <= 0xef)
			n = 2, cp = *s & 0x0f;
		else if (*s >= 0xf0 && *s <= 0xf4)
			n = 3, cp = *s & 0x07;
		else
			return 0;
		for (i = 1; i <= n; i++) {
			if ((s[i] & 0xc0) != 0x80)
				return 0;
			cp = cp << 6 | (s[i] & 0x3f);
		}
		if ((n == 2 && cp < 0x800) || (n == 3 && cp < 0x10000) || cp > 0x10ffff ||
		    (cp >= 0xd800 && cp <= 0xdfff))
			return 0;
		s += n + 1;
	}
	return 1;
}

/* What in text a case file could not carry back, or NULL: a line end, blanks
 * at either end (the reader strips them), a control character (a tab too) or
 * a '#' or ';' at the start or after a blank (the reader takes it for a
 * comment); or bytes that are not UTF-8. */
static const char *
text_unwritable(const char *text)
{
	const char *p;

	if (!utf8_valid((const unsigned char *)text))
		return "bytes that are not UTF-8";
	if (isspace((unsigned char)text[0]) || isspace((unsigned char)text[strlen(text) - 1]))
		return "blanks at the start or end";
	for (p = text; *p != '\0'; p++) {
		if (*p == '\n')
			return "a line end";
		/* C0, DEL and (in UTF-8, C2 80-9F) C1: a terminal would obey them,
		 * and XML 1.0 cannot hold most of them. */
		if ((unsigned char)*p < 0x20 || *p == 0x7f || ((unsigned char)p[0] == 0xc2 &&
		    (unsigned char)p[1] >= 0x80 && (unsigned char)p[1] <= 0x9f))
			return "a control character";
		if ((*p == '#' || *p == ';') && (p == text || isspace((unsigned char)p[-1])))
			return "a '#' or ';' that would start a comment";
	}
	return NULL;
}

/* Convert text for key k and store it in c. */
static int
store_value(struct mrlg_case *c, const struct mrlg_key *k, const char *text, char **cause)
{
	struct mrlg_list list, old;
	const char *why;
	char buf[512];
	double v;
	char *end;
	long n;

	switch (k->kind) {
	case MRLG_KEY_TEXT:
		if (strlen(text) >= MRLG_TEXT_MAX)
			return mrlg_error(cause, "longer than %d bytes", MRLG_TEXT_MAX - 1);
		if (*text == '\0')
			return mrlg_error(cause, "missing value");
		if (check_room(k, strlen(text), cause) != 0)
			return -1;
		if ((why = text_unwritable(text)) != NULL)
			return mrlg_error(cause, "holds %s, which a case file cannot carry", why);
		strcpy(key_slot(c, k), text);
		return 0;
	case MRLG_KEY_INT:
		errno = 0;
		n = strtol(text, &end, 10);
		while (isspace((unsigned char)*end))
			end++;
		if (end == text || *end != '\0' || errno != 0)
			return mrlg_error(cause, "'%s' is not a whole number", text);
		if (check_range(k, (double)n, cause) != 0)
			return -1;
		*(int *)key_slot(c, k) = (int)n;
		return 0;
	case MRLG_KEY_LIST:
		if (parse_list(k, text, &list, cause) != 0)
			return -1;
		old = *(struct mrlg_list *)key_slot(c, k);
		*(struct mrlg_list *)key_slot(c, k) = list;
		/* Written back, the list must still fit a line. */
		mrlg_case_format(c, k, buf, sizeof buf);
		if (check_room(k, strlen(buf), cause) != 0) {
			*(struct mrlg_list *)key_slot(c, k) = old;
			return -1;
		}
		return 0;
	case MRLG_KEY_REAL:
		if (mrlg_units_to_si(text, k->unit, &v, cause) != 0 || check_range(k, v, cause) != 0)
			return -1;
		*(double *)key_slot(c, k) = v;
		return 0;
	}
	return mrlg_error(cause, "unknown kind of key");
}

/* The entry of c->vary that holds key, or c->n_vary: where it is stored. */
static int
vary_index(const struct mrlg_case *c, const char *key)
{
	int i;

	for (i = 0; i < c->n_vary; i++)
		if (strcasecmp(c->vary[i].key, key) == 0)
			break;
	return i;
}

/* Store "key = dist" of the [survey] section (line: its line, -1 by hand):
 * a new key is added, a key given by hand replaces the file's. */
static int
vary_store(struct mrlg_case *c, const char *key, const char *dist, int line, char **cause)
{
	struct mrlg_survey_var v;
	const char *why;
	int i;

	if (mrlg_survey_var_parse(&v, key, dist, cause) != 0)
		return -1;
	if (strlen(dist) >= MRLG_TEXT_MAX || strlen(key) + 3 + strlen(dist) > CASE_LINE_MAX)
		return mrlg_error(cause, "longer than a case-file line holds");
	if ((why = text_unwritable(dist)) != NULL)
		return mrlg_error(cause, "holds %s, which a case file cannot carry", why);
	i = vary_index(c, key);
	if (i < c->n_vary && line > 0 && c->vary[i].line > 0)
		return mrlg_error(cause, "given twice (first on line %d)", c->vary[i].line);
	if (i == MRLG_VARY_MAX)
		return mrlg_error(cause, "more than %d keys vary", MRLG_VARY_MAX);
	snprintf(c->vary[i].key, sizeof c->vary[i].key, "%s.%s", v.key->section, v.key->name);
	snprintf(c->vary[i].dist, sizeof c->vary[i].dist, "%s", dist);
	c->vary[i].line = line;
	if (i == c->n_vary)
		c->n_vary++;
	return 0;
}

/* Whether section.name is a varied key of the [survey] section. */
static int
vary_key(const char *section, const char *name)
{
	return strcasecmp(section, "survey") == 0 && strchr(name, '.') != NULL;
}

/* Record the first error at the current line, as "section.key: reason". */
static int
reader_fail(struct case_reader *r, const char *section, const char *name, char *reason)
{
	if (r->err_line == 0) {
		r->err_line = r->lineno;
		if (asprintf(&r->cause, "%s%s%s%s%s", section, *section ? "." : "", name,
		    *name ? ": " : "", reason ? reason : "invalid") < 0)
			r->cause = NULL;
	}
	free(reason);
	return 0;
}

static int
section_known(const char *section)
{
	const struct mrlg_key *keys;
	size_t n, i;

	keys = mrlg_case_keys(&n);
	for (i = 0; i < n; i++)
		if (strcasecmp(keys[i].section, section) == 0)
			return 1;
	return 0;
}

static int
ascii_only(const char *s)
{
	for (; *s != '\0'; s++)
		if ((unsigned char)*s >= 0x80)
			return 0;
	return 1;
}

static int
case_handler(void *arg, const char *section, const char *name, const char *value)
{
	struct case_reader *r = arg;
	const struct mrlg_key *k;
	char dotted[256], *why = NULL;
	size_t idx;

	snprintf(dotted, sizeof dotted, "%s.%s", section, name);
	if (*section == '\0')
		return reader_fail(r, "", name, strdup("key before any [section]"));
	if (vary_key(section, name)) {
		if (vary_store(r->c, name, value, r->lineno, &why) != 0)
			return reader_fail(r, "survey", name, why);
		return 1;
	}
	if ((k = mrlg_case_key_find(dotted)) == NULL) {
		/* The section is known (header_check); a stray byte-order mark or a
		 * look-alike letter is invisible. */
		mrlg_error(&why, "unknown key%s", ascii_only(dotted) ? "" : " (it holds bytes "
		    "that are not ASCII, such as a byte-order mark)");
		return reader_fail(r, section, name, why);
	}
	idx = key_index(k);
	if (r->c->line[idx] > 0) {
		mrlg_error(&why, "given twice (first on line %d)", r->c->line[idx]);
		return reader_fail(r, k->section, k->name, why);
	}
	if (store_value(r->c, k, value, &why) != 0)
		return reader_fail(r, k->section, k->name, why);
	r->c->line[idx] = r->lineno;
	return 1;
}

/* A section header must be "[name]" of a known section, with nothing but a
 * comment after it: inih alone would take "[valve] junk" for [valve], and
 * never report a section that holds no keys. */
static int
header_check(struct case_reader *r, const char *line)
{
	const char *close = strchr(line, ']'), *p, *name = line + 1;
	char section[CASE_LINE_MAX + 1], *why = NULL;

	if (close != NULL)
		for (p = close + 1; *p != '\0' && *p != ';' && *p != '#'; p++)
			if (!isspace((unsigned char)*p))
				close = NULL;
	if (close == NULL) {
		reader_fail(r, "", "", strdup("expected '[section]' or 'key = value'"));
		return -1;
	}
	snprintf(section, sizeof section, "%.*s", (int)(close - name), name);
	if (section[0] == '\0') {
		reader_fail(r, "", "", strdup("[]: a section header needs a name"));
		return -1;
	}
	if (!section_known(section)) {
		mrlg_error(&why, "[%s]: unknown section%s", section, ascii_only(section) ? "" :
		    " (it holds bytes that are not ASCII, such as a byte-order mark)");
		reader_fail(r, "", "", why);
		return -1;
	}
	return 0;
}

/* inih's line reader: hands over one line at a time, counting lines,
 * refusing long lines and stripping leading blanks (so an indented line is
 * never taken as a continuation) and comments after a blank. */
static char *
case_read_line(char *buf, int size, void *arg)
{
	struct case_reader *r = arg;
	const char *nl, *p;
	size_t len;
	char *q;

	if (r->pos >= r->end || r->err_line != 0)
		return NULL;
	r->lineno++;
	nl = memchr(r->pos, '\n', (size_t)(r->end - r->pos));
	len = nl ? (size_t)(nl - r->pos) : (size_t)(r->end - r->pos);
	p = r->pos;
	r->pos += len + (nl != NULL);
	if (len > 0 && p[len - 1] == '\r')
		len--;
	if (memchr(p, '\0', len) != NULL) {
		reader_fail(r, "", "", strdup("contains a NUL byte"));
		return NULL;
	}
	if (len > CASE_LINE_MAX || len + 1 > (size_t)size) {
		char *why = NULL;

		mrlg_error(&why, "line is %zu characters long, more than %d", len, CASE_LINE_MAX);
		reader_fail(r, "", "", why);
		return NULL;
	}
	while (len > 0 && isspace((unsigned char)*p)) {
		p++;
		len--;
	}
	memcpy(buf, p, len);
	buf[len] = '\0';
	for (q = buf; *q != '\0'; q++) {
		if (q > buf && *q == '#' && isspace((unsigned char)q[-1])) {
			*q = '\0';
			break;
		}
	}
	if (buf[0] == '[' && header_check(r, buf) != 0)
		return NULL;
	return buf;
}

/* The schema's defaults, stored once a process (defaults_make). */
static struct mrlg_case case_defaults;
static pthread_once_t case_defaults_once = PTHREAD_ONCE_INIT;

static void
defaults_make(void)
{
	const struct mrlg_key *keys;
	size_t n, i;

	memset(&case_defaults, 0, sizeof case_defaults);
	keys = mrlg_case_keys(&n);
	for (i = 0; i < n; i++)
		if (keys[i].def != NULL)
			store_value(&case_defaults, &keys[i], keys[i].def, NULL);
}

static void
set_defaults(struct mrlg_case *c)
{
	pthread_once(&case_defaults_once, defaults_make);
	*c = case_defaults;
}

int
mrlg_case_read_text(struct mrlg_case *out, const char *text, size_t len, const char *file,
    const char *dir, char **cause)
{
	struct case_reader r = { 0 };
	const struct mrlg_key *keys;
	struct mrlg_case *c;
	size_t n, i;
	int rc;

	/* A truncated directory would send data files to the built-in copies. */
	if (strlen(dir) >= sizeof c->dir)
		return mrlg_error(cause, "%s: the directory name is longer than %zu bytes", file,
		    sizeof c->dir - 1);
	if ((c = malloc(sizeof *c)) == NULL)
		return mrlg_error(cause, "%s: out of memory", file);
	set_defaults(c);
	snprintf(c->file, sizeof c->file, "%s", file);
	snprintf(c->dir, sizeof c->dir, "%s", dir);
	r.c = c;
	r.file = file;
	r.text = r.pos = text;
	r.end = text + len;
	rc = ini_parse_stream(case_read_line, &r, case_handler, &r);
	if (r.err_line != 0) {
		mrlg_error(cause, "%s:%d: %s", file, r.err_line, r.cause ? r.cause : "invalid");
		goto fail;
	}
	if (rc > 0) {
		mrlg_error(cause, "%s:%d: expected '[section]' or 'key = value'", file, rc);
		goto fail;
	}
	if (rc < 0) {
		mrlg_error(cause, "%s: cannot parse (out of memory)", file);
		goto fail;
	}
	keys = mrlg_case_keys(&n);
	for (i = 0; i < n; i++) {
		if (keys[i].def == NULL && c->line[i] == 0) {
			mrlg_error(cause, "%s: %s.%s: missing (required: %s)", file, keys[i].section,
			    keys[i].name, keys[i].help);
			goto fail;
		}
	}
	if (mrlg_case_check(c, cause) != 0)
		goto fail;
	*out = *c;
	free(r.cause);
	free(c);
	return 0;
fail:
	free(r.cause);
	free(c);
	return -1;
}

/* Fail with "file:line: section.key: reason" for the key named dotted. */
static int __attribute__((format(printf, 4, 5)))
case_fail(char **cause, const struct mrlg_case *c, const char *dotted, const char *fmt, ...)
{
	const struct mrlg_key *k = mrlg_case_key_find(dotted);
	int line = k ? c->line[key_index(k)] : 0;
	char *why = NULL;
	va_list ap;

	va_start(ap, fmt);
	if (vasprintf(&why, fmt, ap) < 0)
		why = NULL;
	va_end(ap);
	if (line > 0)
		mrlg_error(cause, "%s:%d: %s: %s", c->file, line, dotted, why ? why : "invalid");
	else
		mrlg_error(cause, "%s: %s: %s", c->file, dotted, why ? why : "invalid");
	free(why);
	return -1;
}

/* The valve of c must have a geometry (Eq. 6a root, room for a coil).  The
 * fault is put on the first key of the geometry set by hand (--set or an
 * edit in the TUI), which is what the user just changed; otherwise on the
 * wraps of the file. */
static int
check_valve(const struct mrlg_case *c, char **cause)
{
	static const char *const keys[] = {
		"valve.h", "valve.wraps", "valve.stages", "valve.D", "valve.l", "valve.wire_d",
	};
	struct mrlg_geometry g = {
		.D = c->D, .l = c->l, .h = c->h, .wire_d = c->wire_d,
		.stages = c->stages, .wraps = c->wraps,
	};
	const struct mrlg_key *k;
	const char *blame = "valve.wraps";
	char *why = NULL;
	size_t i;
	int rc = 0;

	for (i = sizeof keys / sizeof keys[0]; i-- > 0;)
		if ((k = mrlg_case_key_find(keys[i])) != NULL && c->line[key_index(k)] < 0)
			blame = keys[i];
	if (mrlg_geometry_solve(&g, &why) != 0)
		rc = case_fail(cause, c, blame, "%d wraps, %d stages: %s", c->wraps,
		    c->stages, why);
	/* The zero-field slot resistance 12 mu l / (pi d h^3) must be a number:
	 * a gap of 1e-100 mm would make every pressure drop infinite, and the
	 * views of the TUI NaN.  (The reader, --set and the editor all check
	 * here.) */
	else if (!isfinite(12 * c->mu * c->l / (M_PI * g.d * c->h * c->h * c->h)))
		rc = case_fail(cause, c, "valve.h", "%g mm is too small: the gap's viscous "
		    "resistance 12 mu l / (pi d h^3) overflows", c->h * 1e3);
	free(why);
	return rc;
}

/* [control] and [envelope]: names that exist, a delay inside the run, a
 * grid of at most MRLG_ENVELOPE_MAX points in increasing ranges. */
static int
check_control(const struct mrlg_case *c, char **cause)
{
	if (mrlg_control_strategy_parse(c->strategy) < 0)
		return case_fail(cause, c, "control.strategy", "'%s' is not a strategy (constant, "
		    "plateau or passive)", c->strategy);
	if (mrlg_control_driver_parse(c->driver) < 0)
		return case_fail(cause, c, "control.driver", "'%s' is not a driver (current or "
		    "voltage)", c->driver);
	if (c->delay >= c->t_end)
		return case_fail(cause, c, "control.delay", "%g ms is longer than the impact "
		    "(solver.t_end = %g s)", c->delay * 1e3, c->t_end);
	if ((long)c->env_n_v * c->env_n_m > MRLG_ENVELOPE_MAX)
		return case_fail(cause, c, c->line[key_index(mrlg_case_key_find("envelope.n_mass"))] >
		    c->line[key_index(mrlg_case_key_find("envelope.n_vsink"))] ? "envelope.n_mass" :
		    "envelope.n_vsink", "a grid of %d x %d = %ld points is over %d",
		    c->env_n_v, c->env_n_m, (long)c->env_n_v * c->env_n_m, MRLG_ENVELOPE_MAX);
	if (c->env_v_max < c->env_v_min)
		return case_fail(cause, c, "envelope.vsink_max", "must be at least envelope.vsink_min");
	if (c->env_m_max < c->env_m_min)
		return case_fail(cause, c, "envelope.mass_max", "must be at least envelope.mass_min");
	return 0;
}

static int
check_lists(const struct mrlg_case *c, char **cause)
{
	int i;

	if (c->gaps.n < 1)
		return case_fail(cause, c, "sizing.gaps", "needs at least one gap");
	for (i = 0; i < c->tau_levels.n; i++)
		if (c->tau_levels.v[i] > c->tau_y_max)
			return case_fail(cause, c, "control.tau_levels", "%g kPa exceeds "
			    "fluid.tau_y_max = %g kPa", c->tau_levels.v[i] * 1e-3,
			    c->tau_y_max * 1e-3);
	return 0;
}

/* The far23 rules' limits: L at most 0.667 (23.725(b)), n at least 2.67
 * (23.473(g)). */
#define CERT_FAR23_LIFT_MAX 0.667
#define CERT_FAR23_N_MIN 2.67

/* A key the basis needs but the case does not give: named with the line of
 * the basis, which is what asks for it. */
static int
cert_missing(char **cause, const struct mrlg_case *c, const char *name)
{
	const struct mrlg_key *k = mrlg_case_key_find("certification.basis");
	int line = c->line[key_index(k)];

	if (line > 0)
		return mrlg_error(cause, "%s:%d: certification.%s: missing: certification.basis "
		    "= %s needs it", c->file, line, name, c->cert.basis);
	return mrlg_error(cause, "%s: certification.%s: missing: certification.basis = %s "
	    "needs it", c->file, name, c->cert.basis);
}

/* [certification]: a known basis, the keys it needs, the rules' limits. */
static int
check_certification(const struct mrlg_case *c, char **cause)
{
	const struct mrlg_case_cert *x = &c->cert;
	int far23 = strcmp(x->basis, "far23") == 0;

	if (strcmp(x->basis, "none") == 0)
		return 0;
	if (!far23 && strcmp(x->basis, "far25") != 0)
		return case_fail(cause, c, "certification.basis", "'%s' is not a basis: "
		    "none, far23 or far25", x->basis);
	if (x->mass <= 0)
		return cert_missing(cause, c, "mass");
	if (x->wing_area <= 0)
		return cert_missing(cause, c, "wing_area");
	if (x->unit_mass <= 0)
		return cert_missing(cause, c, "unit_mass");
	if (x->n_limit <= 0)
		return cert_missing(cause, c, "n_limit");
	if (x->unit_mass > x->mass)
		return case_fail(cause, c, "certification.unit_mass", "%g kg exceeds the "
		    "aircraft's certification.mass = %g kg", x->unit_mass, x->mass);
	if (x->lift_ratio < 0 && x->lift_ratio != -1)
		return case_fail(cause, c, "certification.lift_ratio", "must be -1 (the "
		    "rule's) or from 0 to 1");
	if (far23 && x->lift_ratio > CERT_FAR23_LIFT_MAX)
		return case_fail(cause, c, "certification.lift_ratio", "%g exceeds the %g "
		    "that far23 allows (23.725(b))", x->lift_ratio, CERT_FAR23_LIFT_MAX);
	if (far23 && x->n_limit < CERT_FAR23_N_MIN)
		return case_fail(cause, c, "certification.n_limit", "%g is below the %g "
		    "that far23 asks for (23.473(g))", x->n_limit, CERT_FAR23_N_MIN);
	if (far23 && x->takeoff_mass > 0)
		return case_fail(cause, c, "certification.takeoff_mass", "is for far25 "
		    "only: far23 has no take-off drop case");
	if (!far23 && x->takeoff_mass <= 0)
		return cert_missing(cause, c, "takeoff_mass");
	if (!far23 && x->takeoff_mass < x->mass)
		return case_fail(cause, c, "certification.takeoff_mass", "%g kg is below "
		    "the landing mass certification.mass = %g kg", x->takeoff_mass, x->mass);
	return 0;
}

int
mrlg_case_item(const char *list, int i, char *buf, size_t size)
{
	const char *p = list, *comma, *end;
	int n = 0;

	if (strcmp(list, "none") == 0)
		return 0;
	for (;;) {
		comma = strchr(p, ',');
		end = comma ? comma : p + strlen(p);
		if (n == i && buf != NULL) {
			while (p < end && isspace((unsigned char)*p))
				p++;
			while (end > p && isspace((unsigned char)end[-1]))
				end--;
			snprintf(buf, size, "%.*s", (int)(end - p), p);
		}
		n++;
		if (comma == NULL)
			return n;
		p = comma + 1;
	}
}

double
mrlg_case_list_at(const struct mrlg_list *l, int i)
{
	return l->n == 1 ? l->v[0] : l->v[i];
}

/* Each value of a [measurement] list is -1 (not given) or at least (above) lo. */
static int
check_meas_list(const struct mrlg_list *l, double lo, int lo_open)
{
	int i;

	for (i = 0; i < l->n; i++)
		if (l->v[i] != -1 && (lo_open ? !(l->v[i] > lo) : !(l->v[i] >= lo)))
			return -1;
	return 0;
}

/* [measurement]: the tests, their conditions, offsets and the keys to fit. */
static int
check_measurement(const struct mrlg_case *c, char **cause)
{
	static const struct {
		const char *key;
		size_t offset;
		double lo;
		int lo_open;
	} lists[] = {
		{ "measurement.mp", offsetof(struct mrlg_case, meas_mp), 0, 1 },
		{ "measurement.Vsink", offsetof(struct mrlg_case, meas_Vsink), 0, 1 },
		{ "measurement.L", offsetof(struct mrlg_case, meas_L), 0, 0 },
		{ "measurement.tau_y", offsetof(struct mrlg_case, meas_tau_y), 0, 0 },
		{ "measurement.current", offsetof(struct mrlg_case, meas_current), 0, 0 },
	};
	int tests = mrlg_case_item(c->meas_file, 0, NULL, 0), n, i, j;
	char item[MRLG_TEXT_MAX], other[MRLG_TEXT_MAX];
	double tau, cur, v;

	if (tests == 0) {
		if (mrlg_case_item(c->meas_fit, 0, NULL, 0) > 0)
			return case_fail(cause, c, "measurement.fit", "needs measurement.file: "
			    "there is nothing to fit to");
		return 0;
	}
	if (tests > MRLG_TESTS_MAX)
		return case_fail(cause, c, "measurement.file", "%d tests, at most %d", tests,
		    MRLG_TESTS_MAX);
	for (i = 0; i < tests; i++) {
		mrlg_case_item(c->meas_file, i, item, sizeof item);
		if (item[0] == '\0')
			return case_fail(cause, c, "measurement.file", "test %d has no file name",
			    i + 1);
	}
	for (i = 0; i < (int)(sizeof lists / sizeof lists[0]); i++) {
		const struct mrlg_list *l = (const void *)((const char *)c + lists[i].offset);

		if (l->n != 1 && l->n != tests)
			return case_fail(cause, c, lists[i].key, "%d values for %d tests: give one "
			    "for all or one for each", l->n, tests);
		if (check_meas_list(l, lists[i].lo, lists[i].lo_open) != 0)
			return case_fail(cause, c, lists[i].key, "each value must be -1 (not "
			    "given) or %s 0", lists[i].lo_open ? "greater than" : "at least");
	}
	for (i = 0; i < tests; i++) {
		tau = mrlg_case_list_at(&c->meas_tau_y, i);
		cur = mrlg_case_list_at(&c->meas_current, i);
		if ((tau < 0) == (cur < 0))
			return case_fail(cause, c, "measurement.tau_y", "test %d: give its field as "
			    "measurement.tau_y or measurement.current, %s", i + 1,
			    tau < 0 ? "neither is given" : "not both");
		if (tau > c->tau_y_max)
			return case_fail(cause, c, "measurement.tau_y", "test %d: %g kPa exceeds "
			    "fluid.tau_y_max = %g kPa", i + 1, tau * 1e-3, c->tau_y_max * 1e-3);
	}
	n = mrlg_case_item(c->meas_offset, 0, NULL, 0);
	if (n != 1 && n != tests)
		return case_fail(cause, c, "measurement.time_offset", "%d values for %d tests: "
		    "give one for all or one for each", n, tests);
	for (i = 0; i < n; i++) {
		char *why = NULL;

		mrlg_case_item(c->meas_offset, i, item, sizeof item);
		if (strcmp(item, "auto") == 0)
			continue;
		if (mrlg_units_to_si(item, "s", &v, &why) != 0) {
			case_fail(cause, c, "measurement.time_offset", "'%s': %s (auto or a time)",
			    item, why);
			free(why);
			return -1;
		}
	}
	n = mrlg_case_item(c->meas_fit, 0, NULL, 0);
	for (i = 0; i < n; i++) {
		mrlg_case_item(c->meas_fit, i, item, sizeof item);
		if (mrlg_fit_key_find(item) == NULL)
			return case_fail(cause, c, "measurement.fit", "'%s' cannot be fitted (%s)",
			    item, mrlg_fit_keys_text());
		for (j = 0; j < i; j++) {
			mrlg_case_item(c->meas_fit, j, other, sizeof other);
			if (strcasecmp(item, other) == 0)
				return case_fail(cause, c, "measurement.fit", "'%s' is given twice",
				    item);
		}
	}
	return 0;
}

int
mrlg_case_check(const struct mrlg_case *c, char **cause)
{
	char a[MRLG_ERROR_VALUE], b[MRLG_ERROR_VALUE], d[MRLG_ERROR_VALUE];
	struct mrlg_materials mat;

	if (c->a2o <= c->a2i)
		return case_fail(cause, c, "strut.a2o", "must exceed strut.a2i (%s)",
		    mrlg_error_value(a, c->a2i, 1e4, "cm2", "m2"));
	if (c->stroke > 0 && c->stroke * c->a2i >= c->v20)
		return case_fail(cause, c, "strut.stroke", "%s would empty chamber 2 "
		    "(v20 / a2i = %s)", mrlg_error_value(a, c->stroke, 1e3, "mm", "m"),
		    mrlg_error_value(b, c->v20 / c->a2i, 1e3, "mm", "m"));
	if (c->stroke > 0 && c->stroke * c->a2o >= c->va0)
		return case_fail(cause, c, "strut.va0", "%s of gas is exhausted by the "
		    "%s stroke at zero load (a2o stroke = %s)",
		    mrlg_error_value(a, c->va0, 1e6, "cm3", "m3"), mrlg_error_value(b, c->stroke, 1e3, "mm", "m"),
		    mrlg_error_value(d, c->stroke * c->a2o, 1e6, "cm3", "m3"));
	if (c->d_pre >= c->D)
		return case_fail(cause, c, "preliminary.d", "must be less than valve.D (%s)",
		    mrlg_error_value(a, c->D, 1e3, "mm", "m"));
	if (c->h_min >= c->h_max)
		return case_fail(cause, c, "preliminary.h_max", "must exceed preliminary.h_min");
	if (c->I_short < c->I_rating)
		return case_fail(cause, c, "limits.I_short", "must be at least limits.I_rating");
	if (c->wraps_min > c->wraps_max)
		return case_fail(cause, c, "sizing.wraps_max", "must be at least sizing.wraps_min");
	if (c->stages_min > c->stages_max)
		return case_fail(cause, c, "sizing.stages_max", "must be at least sizing.stages_min");
	if ((c->Q_max > 0) != (c->dP_target > 0))
		return case_fail(cause, c, c->Q_max > 0 ? "sizing.dP_target" : "sizing.Q_max",
		    "sizing.Q_max and sizing.dP_target are given together or not at all");
	if (check_control(c, cause) != 0)
		return -1;
	if (check_valve(c, cause) != 0 || check_lists(c, cause) != 0 ||
	    check_measurement(c, cause) != 0 || check_certification(c, cause) != 0)
		return -1;
	if (mrlg_materials_load(&mat, c, cause) != 0)
		return -1;
	mrlg_materials_free(&mat);
	return 0;
}

/* The built-in case is read once a process (a refused --set and every
 * program start want it) and copied out after that. */
int
mrlg_case_builtin(struct mrlg_case *c, char **cause)
{
	static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
	static struct mrlg_case builtin;
	static int have;
	size_t len;
	const char *text = mrlg_builtin_file("i23-nose.ini", &len);
	int rc = 0;

	if (text == NULL)
		return mrlg_error(cause, "the built-in case is missing");
	pthread_mutex_lock(&lock);
	if (!have)
		have = (rc = mrlg_case_read_text(&builtin, text, len, MRLG_CASE_BUILTIN_FILE, "",
		    cause)) == 0;
	if (have)
		*c = builtin;
	pthread_mutex_unlock(&lock);
	return rc;
}

int
mrlg_case_read_file(struct mrlg_case *c, const char *path, char **cause)
{
	char *text;
	size_t len;
	int rc;

	if (mrlg_file_read(path, MRLG_CASE_MAX_BYTES, "a case file", &text, &len, cause) != 0)
		return -1;
	rc = mrlg_case_read_named(c, text, len, path, cause);
	free(text);
	return rc;
}

int
mrlg_case_read_named(struct mrlg_case *c, const char *text, size_t len, const char *name,
    char **cause)
{
	char *dir, *slash;
	int rc;

	if (strcmp(name, MRLG_CASE_BUILTIN_FILE) == 0)
		return mrlg_case_read_text(c, text, len, name, "", cause);
	if ((dir = strdup(name)) == NULL)
		return mrlg_error(cause, "%s: out of memory", name);
	if ((slash = strrchr(dir, '/')) != NULL)
		slash[slash == dir] = '\0';
	else
		strcpy(dir, ".");
	rc = mrlg_case_read_text(c, text, len, name, dir, cause);
	free(dir);
	return rc;
}

int
mrlg_case_set(struct mrlg_case *c, const char *dotted, const char *value, char **cause)
{
	char *assignment = NULL;
	int rc;

	if (asprintf(&assignment, "%s=%s", dotted, value) < 0)
		return mrlg_error(cause, "out of memory");
	rc = mrlg_case_set_all(c, (const char *const *)&assignment, 1, cause);
	free(assignment);
	return rc;
}

/* What one assignment overwrites in a case: its slot (a key's value or a
 * [survey] entry) and the count or the line that goes with it, so that it
 * can be put back. */
struct case_undo {
	void *slot;
	size_t size;
	int *count;		/* c->line[] of the key, or c->n_vary */
	int count_was;
	union {
		char text[MRLG_TEXT_MAX];
		int n;
		double v;
		struct mrlg_list list;
		struct mrlg_case_vary vary;
	} was;
};

/* Keep in *u what the assignment to slot (size bytes) and *count overwrites. */
static void
case_undo_keep(struct case_undo *u, void *slot, size_t size, int *count)
{
	u->slot = slot;
	u->size = size;
	u->count = count;
	u->count_was = *count;
	memcpy(&u->was, slot, size);
}

static void
case_undo(const struct case_undo *u)
{
	memcpy(u->slot, &u->was, u->size);
	*u->count = u->count_was;
}

/* The bytes of key k's slot. */
static size_t
key_size(const struct mrlg_key *k)
{
	switch (k->kind) {
	case MRLG_KEY_TEXT:
		return MRLG_TEXT_MAX;
	case MRLG_KEY_INT:
		return sizeof(int);
	case MRLG_KEY_LIST:
		return sizeof(struct mrlg_list);
	default:
		return sizeof(double);
	}
}

/* Store one "section.key=value" into c without the checks between keys,
 * what it overwrites kept in *u; on failure c is as it was. */
static int
case_assign(struct mrlg_case *c, const char *assignment, struct case_undo *u, char **cause)
{
	const char *eq = strchr(assignment, '=');
	const struct mrlg_key *k;
	char dotted[128], *why = NULL;
	size_t len;
	int i;

	len = eq ? (size_t)(eq - assignment) : 0;
	if (eq == NULL || len == 0 || len >= sizeof dotted)
		return mrlg_error(cause, "%s: expected section.key=value", assignment);
	memcpy(dotted, assignment, len);
	dotted[len] = '\0';
	if (strncasecmp(dotted, "survey.", 7) == 0 && vary_key("survey", dotted + 7)) {
		if ((i = vary_index(c, dotted + 7)) < MRLG_VARY_MAX)
			case_undo_keep(u, &c->vary[i], sizeof c->vary[i], &c->n_vary);
		if (vary_store(c, dotted + 7, eq + 1, -1, &why) != 0) {
			mrlg_error(cause, "%s: %s", dotted, why ? why : "invalid");
			free(why);
			return -1;
		}
		return 0;
	}
	if ((k = mrlg_case_key_find(dotted)) == NULL)
		return mrlg_error(cause, "%s: unknown key", dotted);
	case_undo_keep(u, key_slot(c, k), key_size(k), &c->line[key_index(k)]);
	if (store_value(c, k, eq + 1, &why) != 0) {
		mrlg_error(cause, "%s.%s: %s", k->section, k->name, why ? why : "invalid");
		free(why);
		return -1;
	}
	c->line[key_index(k)] = -1;	/* set by hand, not from the file */
	return 0;
}

/* Assign a[0..n-1] in order, then check the whole case; on failure each
 * assignment is undone, the last first, from the record its own call
 * keeps: what an assignment overwrote is copied, not the whole case
 * (9.6 kB, once for each --sweep point and editor change before). */
int
mrlg_case_set_all(struct mrlg_case *c, const char *const *a, size_t n, char **cause)
{
	struct case_undo u;

	if (n == 0)
		return mrlg_case_check(c, cause);
	if (case_assign(c, a[0], &u, cause) != 0)
		return -1;
	if (mrlg_case_set_all(c, a + 1, n - 1, cause) == 0)
		return 0;
	case_undo(&u);
	return -1;
}

/* A number in the unit people read it in, to 15 significant digits. */
static void
format_real(double si, const struct mrlg_key *k, char *buf, size_t size)
{
	double v;

	if (k->shown[0] == '\0' || mrlg_units_from_si(si, k->unit, k->shown, &v, NULL) != 0)
		snprintf(buf, size, "%.15g", si);
	else if (!isnormal(v) && si != 0)	/* overflows or underflows in that unit */
		snprintf(buf, size, "%.15g %s", si, k->unit);
	else
		snprintf(buf, size, "%.15g %s", v, k->shown);
}

void
mrlg_case_format(const struct mrlg_case *c, const struct mrlg_key *k, char *buf, size_t size)
{
	const void *slot = (const char *)c + k->offset;
	const struct mrlg_list *list;
	size_t used;
	int i;

	switch (k->kind) {
	case MRLG_KEY_TEXT:
		snprintf(buf, size, "%s", (const char *)slot);
		return;
	case MRLG_KEY_INT:
		snprintf(buf, size, "%d", *(const int *)slot);
		return;
	case MRLG_KEY_REAL:
		format_real(*(const double *)slot, k, buf, size);
		return;
	case MRLG_KEY_LIST:
		list = slot;
		buf[0] = '\0';
		for (i = 0, used = 0; i < list->n && used < size; i++) {
			if (i > 0)
				used += (size_t)snprintf(buf + used, size - used, ", ");
			if (used < size)
				format_real(list->v[i], k, buf + used, size - used);
			used = strlen(buf);
		}
		return;
	}
}

int
mrlg_case_write(const struct mrlg_case *c, FILE *fp, char **cause)
{
	const struct mrlg_key *keys;
	const char *section = "";
	char value[512];
	size_t n, i;
	int j;

	keys = mrlg_case_keys(&n);
	fprintf(fp, "# mrlg case file; see mrlg-case(5).\n");
	for (i = 0; i < n; i++) {
		if (strcmp(section, keys[i].section) != 0) {
			section = keys[i].section;
			fprintf(fp, "%s[%s]\n", i ? "\n" : "", section);
		}
		mrlg_case_format(c, &keys[i], value, sizeof value);
		fprintf(fp, "%s = %s\n", keys[i].name, value);
		if (strcmp(section, "survey") == 0 &&
		    (i + 1 == n || strcmp(keys[i + 1].section, section) != 0))
			for (j = 0; j < c->n_vary; j++)
				fprintf(fp, "%s = %s\n", c->vary[j].key, c->vary[j].dist);
	}
	if (ferror(fp))
		return mrlg_error(cause, "write error");
	return 0;
}

/* 1 if text has a header [sec]. */
static int
section_in_text(const char *text, size_t len, const char *sec)
{
	const char *p = text, *end = text + len, *nl;
	size_t sl = strlen(sec);

	for (; p < end; p = nl + 1) {
		while (p < end && (*p == ' ' || *p == '\t'))
			p++;
		if (p + sl + 2 <= end && *p == '[' && strncmp(p + 1, sec, sl) == 0 &&
		    p[sl + 1] == ']')
			return 1;
		if ((nl = memchr(p, '\n', (size_t)(end - p))) == NULL)
			break;
	}
	return 0;
}

/* The start of the comment of a key line after its value, or NULL: a '#' or
 * ';' after a blank, as the reader takes it. */
static const char *
line_comment(const char *value, const char *end)
{
	const char *p;

	for (p = value; p < end; p++)
		if ((*p == '#' || *p == ';') && p > value && isspace((unsigned char)p[-1]))
			return p;
	return NULL;
}

/* Line [line, end) of a key, with value v in place of the one it had. */
static void
write_key_line(FILE *fp, const char *line, const char *end, const char *v)
{
	const char *eq = memchr(line, '=', (size_t)(end - line)), *vs, *ve, *com;
	int cr = end > line && end[-1] == '\r', pad;

	if (cr)
		end--;
	if (eq == NULL) {
		fwrite(line, 1, (size_t)(end - line), fp);
		fputs(cr ? "\r\n" : "\n", fp);
		return;
	}
	for (vs = eq + 1; vs < end && (*vs == ' ' || *vs == '\t'); vs++)
		;
	com = line_comment(vs, end);
	for (ve = com ? com : end; ve > vs && isspace((unsigned char)ve[-1]); ve--)
		;
	fwrite(line, 1, (size_t)(vs - line), fp);
	fputs(v, fp);
	if (com != NULL) {
		/* Keep the comment's column when the new value leaves room. */
		pad = (int)(com - vs) - (int)strlen(v);
		fprintf(fp, "%*s", pad > 1 ? pad : 1, "");
		fwrite(com, 1, (size_t)(end - com), fp);
	}
	fputs(cr ? "\r\n" : "\n", fp);
}

/* The keys of section sec that c changed and o (the text as read) does not
 * set on a line of its own, as "name = value" lines. */
static void
write_added_keys(FILE *fp, const struct mrlg_case *c, const struct mrlg_case *o,
    const char *sec, const char *changed)
{
	const struct mrlg_key *keys;
	char value[512];
	size_t n, i;

	keys = mrlg_case_keys(&n);
	for (i = 0; i < n; i++) {
		if (!changed[i] || o->line[i] > 0 || strcmp(keys[i].section, sec) != 0)
			continue;
		mrlg_case_format(c, &keys[i], value, sizeof value);
		fprintf(fp, "%s = %s\n", keys[i].name, value);
	}
}

int
mrlg_case_write_over(const struct mrlg_case *c, const char *text, size_t len, FILE *fp,
    char **cause)
{
	const struct mrlg_key *keys;
	const char *p = text, *end = text + len, *nl, *q;
	struct mrlg_case *o;
	char *changed = NULL, value[512], old[512], sec[64] = "", *why = NULL;
	size_t n, i, lineno = 0, k;
	int rc = 0, printed;

	keys = mrlg_case_keys(&n);
	if ((o = malloc(sizeof *o)) == NULL || (changed = calloc(n, 1)) == NULL) {
		free(o);
		return mrlg_error(cause, "out of memory");
	}
	if (mrlg_case_read_text(o, text, len, c->file, c->dir, &why) != 0) {
		free(why);
		free(o);
		free(changed);
		return mrlg_case_write(c, fp, cause);
	}
	for (i = 0; i < n; i++) {
		mrlg_case_format(c, &keys[i], value, sizeof value);
		mrlg_case_format(o, &keys[i], old, sizeof old);
		changed[i] = strcmp(value, old) != 0;
	}
	while (p < end) {
		nl = memchr(p, '\n', (size_t)(end - p));
		q = nl ? nl : end;
		lineno++;
		for (k = 0; k < n && !(changed[k] && o->line[k] == (int)lineno); k++)
			;
		for (nl = p; nl < q && isspace((unsigned char)*nl); nl++)
			;
		if (nl < q && *nl == '[') {
			/* A section ends: the keys it lacks go before the next one. */
			if (sec[0] != '\0')
				write_added_keys(fp, c, o, sec, changed);
			i = strcspn(nl + 1, "]\n");
			snprintf(sec, sizeof sec, "%.*s", (int)(i < sizeof sec ? i : sizeof sec - 1),
			    nl + 1);
		}
		if (k < n) {
			mrlg_case_format(c, &keys[k], value, sizeof value);
			write_key_line(fp, p, q, value);
		} else {
			fwrite(p, 1, (size_t)(q - p), fp);
			if (q < end)
				fputc('\n', fp);
		}
		p = q < end ? q + 1 : end;
	}
	if (sec[0] != '\0')
		write_added_keys(fp, c, o, sec, changed);
	/* Sections the text has no header for. */
	for (i = 0; i < n; i++) {
		if (!changed[i] || o->line[i] > 0 || (sec[0] && strcmp(keys[i].section, sec) == 0))
			continue;
		for (printed = 0, k = 0; k < i; k++)
			printed |= changed[k] && o->line[k] <= 0 &&
			    strcmp(keys[k].section, keys[i].section) == 0;
		if (!printed && !section_in_text(text, len, keys[i].section)) {
			fprintf(fp, "\n[%s]\n", keys[i].section);
			write_added_keys(fp, c, o, keys[i].section, changed);
		}
	}
	if (ferror(fp))
		rc = mrlg_error(cause, "write error");
	free(o);
	free(changed);
	return rc;
}
