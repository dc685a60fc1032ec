/* opt-table.h - a program's options as one table, in the manner of tmux's
 * cmd_entry: getopt_long's long options and the --help lines are made from
 * it, so that the two cannot drift apart.  No cairo: mrlg-survey uses it. */
#ifndef MRLG_OPT_TABLE_H
#define MRLG_OPT_TABLE_H

#include <getopt.h>
#include <stddef.h>
#include <stdio.h>

struct opt_def {
	const char *name;	/* the long name, without "--" */
	int has_arg;		/* no_argument, required_argument */
	int id;			/* getopt_long's value: the short option, or >= 256 */
	const char *arg;	/* metavariable, NULL if none */
	const char *help;
	void (*choices)(char *buf, size_t size);	/* what the argument may be, or NULL */
};

/* getopt_long's options of the n options of t into out[n + 1], the last
 * one zero. */
void opt_table_longopts(const struct opt_def *t, size_t n, struct option *out);

/* One --help line per option of t to fp: "  -o, --output PATH", padded to
 * width, then its help and its choices. */
void opt_table_usage(FILE *fp, const struct opt_def *t, size_t n, int width);

/* "a, b or c": name(i) for i = 0, 1, ... up to the first NULL, into buf. */
void opt_join_names(char *buf, size_t size, const char *(*name)(size_t i));

#endif
