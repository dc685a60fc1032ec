/* mrlg-tui - the interactive workbench: edit an MR landing-gear case and see
 * its design flow (Figure 8, Figure 9, Table 2) and impact change at once.
 * See mrlg-tui(1). */
#include <config.h>

#include <getopt.h>
#include <langinfo.h>
#include <limits.h>
#include <locale.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "term.h"
#include "tui.h"
#include "views.h"

static void
usage(FILE *fp)
{
	fprintf(fp, "usage: mrlg-tui [--ascii] [CASE]\n"
	    "Edits the MR landing-gear case CASE (default: the built-in I-23 case) and shows\n"
	    "its design flow live.  Press ? for the keys.  See mrlg-tui(1).\n\n"
	    "  --ascii     draw with 7-bit characters only (the default outside UTF-8)\n"
	    "  --help      print this help\n"
	    "  --version   print the version\n");
}

/* mrlg-report: $MRLG_REPORT, beside this program, in the build tree, or on PATH. */
static const char *
find_report(void)
{
	static char path[PATH_MAX + 32];
	static const char *const rel[] = { "mrlg-report", "../render/mrlg-report" };
	char self[PATH_MAX], *slash;
	ssize_t n;
	size_t i;

	if (getenv("MRLG_REPORT") != NULL && getenv("MRLG_REPORT")[0] != '\0')
		return getenv("MRLG_REPORT");
	if ((n = readlink("/proc/self/exe", self, sizeof self - 1)) > 0) {
		self[n] = '\0';
		if ((slash = strrchr(self, '/')) != NULL)
			*slash = '\0';
		for (i = 0; i < sizeof rel / sizeof rel[0]; i++) {
			snprintf(path, sizeof path, "%s/%s", self, rel[i]);
			if (access(path, X_OK) == 0)
				return path;
		}
	}
	return "mrlg-report";
}

/* Offer the recovery files previous sessions of this case left, if any. */
static void
offer_recovery(struct tui *t)
{
	t->n_recover = recovery_find(t, t->recover, TUI_RECOVERY_MAX);
	t->i_recover = 0;
	tui_recovery_offer(t);
}

int
main(int argc, char **argv)
{
	static const struct option longopts[] = {
		{ "ascii", no_argument, NULL, 'a' },
		{ "help", no_argument, NULL, 'h' },
		{ "version", no_argument, NULL, 'V' },
		{ NULL, 0, NULL, 0 },
	};
	static struct tui t;
	char *cause = NULL;
	int ch, rc, ascii = 0;

	setlocale(LC_ALL, "");
	while ((ch = getopt_long(argc, argv, "", longopts, NULL)) != -1) {
		switch (ch) {
		case 'a':
			ascii = 1;
			break;
		case 'h':
			usage(stdout);
			return 0;
		case 'V':
			printf("mrlg-tui %s\n", PACKAGE_VERSION);
			return 0;
		default:
			usage(stderr);
			return 1;
		}
	}
	if (argc - optind > 1) {
		fprintf(stderr, "mrlg-tui: one case at a time, got %d\n", argc - optind);
		return 1;
	}
	/* Unicode only where the locale says the terminal speaks UTF-8. */
	if (strcmp(nl_langinfo(CODESET), "UTF-8") != 0)
		ascii = 1;
	t.ascii = ascii;

	rc = optind < argc ? mrlg_case_read_file(&t.c, argv[optind], &cause) :
	    mrlg_case_builtin(&t.c, &cause);
	if (rc != 0) {
		fprintf(stderr, "mrlg-tui: %s\n", cause ? cause : "cannot read the case");
		free(cause);
		return 1;
	}
	if (optind < argc)
		snprintf(t.path, sizeof t.path, "%s", argv[optind]);
	if (history_init(&t.undo) != 0 || history_init(&t.redo) != 0 || editor_init(&t.ed) != 0) {
		fprintf(stderr, "mrlg-tui: out of memory\n");
		return 1;
	}
	if ((t.env = envjob_new(&cause)) == NULL) {
		fprintf(stderr, "mrlg-tui: %s\n", cause ? cause : "out of memory");
		free(cause);
		return 1;
	}
	t.report_prog = find_report();
	workbench_init(&t.wb);
	tui_message(&t, 0, "? shows the keys");
	offer_recovery(&t);

	if (term_start(ascii) != 0)
		return 1;
	t.colour = term_has_colour();
	rc = tui_loop(&t);
	term_restore();
	if (rc > 128) {
		/* Die of the signal, as the shell expects. */
		signal(rc - 128, SIG_DFL);
		raise(rc - 128);
	}

	envjob_free(t.env);
	workbench_free(&t.wb);
	views_free();
	editor_free(&t.ed);
	history_free(&t.undo);
	history_free(&t.redo);
	return rc;
}
