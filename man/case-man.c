/* case-man.c - writes mrlg-case(5) from the schema table, so the manual
 * lists exactly the keys the reader accepts: section, key, unit, default,
 * range and help.  Usage: case-man VERSION DATE > mrlg-case.5 */
#include <config.h>

#include <float.h>
#include <stdio.h>
#include <string.h>

#include "case.h"

/* Text for mdoc: a leading dot or quote would be read as a request. */
static void
put(const char *s)
{
	if (*s == '.' || *s == '\'')
		fputs("\\&", stdout);
	for (; *s; s++) {
		if (*s == '\\')
			fputs("\\e", stdout);
		else
			putchar(*s);
	}
}

/* Markup-free symbol ("<i>P</i><sub>a0</sub>" -> "Pa0"). */
static void
plain(const char *in, char *out, size_t size)
{
	size_t o = 0;
	int tag = 0;

	for (; *in && o + 1 < size; in++) {
		if (*in == '<')
			tag = 1;
		else if (*in == '>')
			tag = 0;
		else if (!tag)
			out[o++] = *in;
	}
	out[o] = '\0';
}

int
main(int argc, char **argv)
{
	const struct mrlg_key *k;
	const char *section = "";
	static const char *kinds[] = { "number", "whole number", "text", "list of numbers" };
	char sym[64];
	size_t n, i;

	if (argc != 3) {
		fprintf(stderr, "usage: case-man VERSION DATE\n");
		return 1;
	}
	k = mrlg_case_keys(&n);
	printf(".\\\" mrlg-case(5) - generated from the schema table by man/case-man.c.\n"
	    ".Dd %s\n.Dt MRLG-CASE 5\n.Os mrlg %s\n.Sh NAME\n.Nm mrlg-case\n"
	    ".Nd case files of the mrlg MR landing-gear workbench\n.Sh DESCRIPTION\n"
	    "A case file is an INI file: sections in brackets, one\n.Ql key = value\n"
	    "a line,\n.Ql #\nor\n.Ql \\&;\nfor comments.\n"
	    "A number may carry a unit that udunits2 knows, as in\n.Ql 9.5 bar\nor\n.Ql 170 cm3 ;\n"
	    "a bare number is in the key's SI unit.\n"
	    "A list takes one unit at its end for every bare number\n.Pq Ql 0, 6, 55 kPa .\n"
	    "A key without a default must be given.\n"
	    "Data files are looked up beside the case file, then among the files built "
	    "into mrlg.\n"
	    "The template\n.Pa i23-nose.ini\nis the case of Batterbee et al. (2007).\n"
	    ".Sh KEYS\n", argv[2], argv[1]);
	for (i = 0; i < n; i++) {
		if (strcmp(section, k[i].section) != 0) {
			section = k[i].section;
			printf(".Ss [%s]\n.Bl -tag -width Ds\n", section);
		}
		printf(".It Cm \\&%s\n", k[i].name);
		plain(k[i].symbol, sym, sizeof sym);
		put(k[i].help);
		printf(".\n.br\n");
		if (sym[0])
			printf("Symbol %s; ", sym);
		printf("%s", kinds[k[i].kind]);
		if ((k[i].kind == MRLG_KEY_REAL || k[i].kind == MRLG_KEY_LIST) &&
		    strcmp(k[i].unit, "1") != 0)
			printf(" in %s%s%s%s", k[i].unit,
			    k[i].shown[0] && strcmp(k[i].shown, k[i].unit) != 0 ? " (written in " : "",
			    k[i].shown[0] && strcmp(k[i].shown, k[i].unit) != 0 ? k[i].shown : "",
			    k[i].shown[0] && strcmp(k[i].shown, k[i].unit) != 0 ? ")" : "");
		if (k[i].kind != MRLG_KEY_TEXT) {
			printf("; %s %g", k[i].min_open ? "greater than" : "at least", k[i].min);
			if (k[i].max < DBL_MAX)
				printf(", at most %g", k[i].max);
		}
		printf(";\n");
		if (k[i].def)
			printf("default\n.Ql %s .\n", k[i].def[0] ? k[i].def : "\"\"");
		else
			printf("required.\n");
		if (i + 1 == n || strcmp(k[i + 1].section, section) != 0)
			printf(".El\n");
	}
	printf(".Sh FILES\n.Bl -tag -width Ds\n.It Pa i23-nose.ini , 1018-steel.bh , mr-fluid.bht\n"
	    "The built-in case and its data, installed in the package data directory.\n.El\n"
	    ".Sh SEE ALSO\n.Xr mrlg-report 1\n");
	return ferror(stdout) ? 1 : 0;
}
