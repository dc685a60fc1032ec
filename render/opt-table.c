/* opt-table.c - long options and --help lines from a program's option
 * table (see opt-table.h). */
#include <config.h>

#include <string.h>

#include "opt-table.h"

void
opt_table_longopts(const struct opt_def *t, size_t n, struct option *out)
{
	size_t i;

	memset(out, 0, (n + 1) * sizeof *out);
	for (i = 0; i < n; i++) {
		out[i].name = t[i].name;
		out[i].has_arg = t[i].has_arg;
		out[i].val = t[i].id;
	}
}

void
opt_table_usage(FILE *fp, const struct opt_def *t, size_t n, int width)
{
	char left[64], choices[128];
	size_t i;

	for (i = 0; i < n; i++) {
		/* "-o, --output PATH" or "    --set KEY=VALUE" */
		if (t[i].id < 256)
			snprintf(left, sizeof left, "-%c, --%s%s%s", t[i].id, t[i].name,
			    t[i].arg ? " " : "", t[i].arg ? t[i].arg : "");
		else
			snprintf(left, sizeof left, "    --%s%s%s", t[i].name,
			    t[i].arg ? " " : "", t[i].arg ? t[i].arg : "");
		choices[0] = '\0';
		if (t[i].choices != NULL)
			t[i].choices(choices, sizeof choices);
		fprintf(fp, "  %-*s %s%s%s\n", width, left, t[i].help, choices[0] ? " " : "",
		    choices);
	}
}

void
opt_join_names(char *buf, size_t size, const char *(*name)(size_t i))
{
	size_t i, used = 0;

	buf[0] = '\0';
	for (i = 0; name(i) != NULL && used < size; i++)
		used += (size_t)snprintf(buf + used, size - used, "%s%s",
		    i == 0 ? "" : name(i + 1) == NULL ? " or " : ", ", name(i));
}
