/* view-reqs.c - the review's verdicts, live: each requirement of the design
 * and each check of the computation as the engine judged the current case
 * (requirements.h), with its value against its limit.  Up and Down scroll. */
#include <config.h>

#include <curses.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "term.h"
#include "views.h"

#define LINES_MAX (2 * MRLG_REQUIREMENTS_MAX + 8)

struct line {
	char text[192];
	enum term_role role;
};

/* A value in the unit people read it in: MPa, mm, % for margins. */
static void
shown(double v, const char *unit, char *buf, size_t size)
{
	if (strcmp(unit, "Pa") == 0)
		snprintf(buf, size, "%.4g MPa", mrlg_show(MRLG_SHOW_PRESSURE, v));
	else if (strcmp(unit, "m") == 0)
		snprintf(buf, size, "%.4g mm", mrlg_show(MRLG_SHOW_LENGTH, v));
	else if (strcmp(unit, "1") == 0)
		snprintf(buf, size, "%.4g", v);
	else
		snprintf(buf, size, "%.4g %s", v, unit);
}

/* The sense in 7-bit characters when the terminal has no others. */
static const char *
sense(const char *s, int ascii)
{
	if (!ascii)
		return s;
	if (strcmp(s, "≤") == 0)
		return "<=";
	if (strcmp(s, "≥") == 0)
		return ">=";
	if (strncmp(s, "= ±", 4) == 0)
		return "= +-5% of";
	return s;
}

static enum term_role
role_of(enum mrlg_verdict v)
{
	switch (v) {
	case MRLG_MET:
		return TERM_OK;
	case MRLG_CONDITIONAL:
		return TERM_WARN;
	case MRLG_NOT_MET:
		return TERM_ERROR;
	case MRLG_ADVISORY:
		break;
	}
	return TERM_NORMAL;
}

/* The lines of the view for run: a summary, then each verdict. */
static int
build(const struct tui *t, const struct workbench_run *run, struct line *out)
{
	const struct mrlg_flow *f = &run->f;
	const struct mrlg_requirement *q;
	char value[48], limit[48], *sum;
	size_t i;
	int n = 0, kind;

	sum = mrlg_requirements_summary(f->req, f->n_req);
	snprintf(out[n].text, sizeof out[n].text, "%s", sum ? sum : "out of memory");
	out[n++].role = TERM_HEADING;
	free(sum);
	for (kind = MRLG_REQ_DESIGN; kind <= MRLG_REQ_CHECK; kind++) {
		snprintf(out[n].text, sizeof out[n].text, "%s", kind == MRLG_REQ_DESIGN ?
		    "Requirements of the design" : "Checks of the computation (not counted)");
		out[n++].role = TERM_HEADING;
		for (i = 0; i < f->n_req && n + 2 <= LINES_MAX; i++) {
			q = &f->req[i];
			if ((int)q->kind != kind)
				continue;
			if (q->has_value) {
				shown(q->value, q->unit, value, sizeof value);
				shown(q->limit, q->unit, limit, sizeof limit);
				snprintf(out[n].text, sizeof out[n].text, "%-11s %s: %s %s %s",
				    mrlg_verdict_name(q->verdict), q->id, value,
				    sense(q->sense, t->ascii), limit);
			} else {
				snprintf(out[n].text, sizeof out[n].text, "%-11s %s",
				    mrlg_verdict_name(q->verdict), q->id);
			}
			out[n++].role = role_of(q->verdict);
			snprintf(out[n].text, sizeof out[n].text, "            %s", q->statement);
			out[n++].role = TERM_FAINT;
		}
	}
	return n;
}

void
view_reqs_draw(struct tui *t, int y, int x, int h, int w)
{
	const struct workbench_run *run = workbench_cur(&t->wb);
	static struct line lines[LINES_MAX];
	int i, row, n;

	if (run == NULL || run->rc != 0) {
		snprintf(lines[0].text, sizeof lines[0].text, "Requirements: %.160s",
		    run ? run->cause : "not computed");
		lines[0].role = TERM_ERROR;
		n = 1;
	} else {
		n = build(t, run, lines);
	}
	if (t->req_top > n - h)
		t->req_top = n - h > 0 ? n - h : 0;
	for (row = 0; row < h; row++) {
		attrset(A_NORMAL);
		mvhline(y + row, x, ' ', w);
		i = t->req_top + row;
		if (i >= n)
			continue;
		attrset(term_attr(lines[i].role));
		mvaddnstr(y + row, x, lines[i].text, w);
	}
	attrset(A_NORMAL);
}
