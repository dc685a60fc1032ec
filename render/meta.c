/* meta.c - the identity of a review.  The input hash is SHA-256 (GLib's) over
 * the case as used, written back as a complete case file by the engine, and
 * the bytes of the steel and fluid data files it names: two runs with the same
 * hash had the same inputs, whichever file or --set they came from. */
#include <config.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <glib.h>

#include "error.h"
#include "material.h"
#include "meta.h"

/* The document time when SOURCE_DATE_EPOCH is not set: fixed, so the same
 * case gives byte-identical XLSX files (2007-01-01, the seed's year). */
#define META_FIXED_EPOCH 1167609600

/* Feed a data file into the hash: the bytes the engine reads for it. */
static int
hash_data(GChecksum *sum, const struct mrlg_case *c, const char *name, char **cause)
{
	char shown[2 * MRLG_TEXT_MAX + 16], *text = NULL;
	size_t len = 0;

	if (mrlg_data_file_read(c, name, &text, &len, shown, sizeof shown, cause) != 0)
		return -1;
	g_checksum_update(sum, (const guchar *)text, (gssize)len);
	free(text);
	return 0;
}

int
meta_fill(struct report_meta *m, const struct mrlg_case *c, const char *const *sets,
    int n_sets, char **cause)
{
	GChecksum *sum;
	const char *epoch = getenv("SOURCE_DATE_EPOCH"), *slash, *dot;
	char *text = NULL;
	size_t len = 0, used;
	FILE *fp;
	time_t now;
	struct tm tm;
	int i, rc = 0;

	memset(m, 0, sizeof *m);
	snprintf(m->file, sizeof m->file, "%s", c->file);
	slash = strrchr(c->file, '/');
	snprintf(m->stem, sizeof m->stem, "%s", slash ? slash + 1 : c->file);
	if ((dot = strrchr(m->stem, '.')) != NULL && dot != m->stem)
		m->stem[dot - m->stem] = '\0';
	if (strcmp(c->file, MRLG_CASE_BUILTIN_FILE) == 0)
		snprintf(m->stem, sizeof m->stem, "i23-nose");
	if (strcmp(c->file, META_STDIN_FILE) == 0)
		snprintf(m->stem, sizeof m->stem, "mrlg-review");
	snprintf(m->name, sizeof m->name, "%s", c->name[0] ? c->name : m->stem);
	snprintf(m->version, sizeof m->version, "%s", PACKAGE_VERSION);
	now = epoch && *epoch ? (time_t)strtoll(epoch, NULL, 10) : time(NULL);
	m->created = epoch && *epoch ? now : (time_t)META_FIXED_EPOCH;
	gmtime_r(&now, &tm);
	strftime(m->date, sizeof m->date, "%Y-%m-%d", &tm);
	for (i = 0, used = 0; i < n_sets && used + 1 < sizeof m->overrides; i++)
		used += (size_t)snprintf(m->overrides + used, sizeof m->overrides - used, "%s%s",
		    i ? ", " : "", sets[i]);
	if (used >= sizeof m->overrides)
		strcpy(m->overrides + sizeof m->overrides - 4, "...");

	if ((fp = open_memstream(&text, &len)) == NULL)
		return mrlg_error(cause, "out of memory");
	rc = mrlg_case_write(c, fp, cause);
	if (fclose(fp) != 0 && rc == 0)
		rc = mrlg_error(cause, "out of memory");
	sum = g_checksum_new(G_CHECKSUM_SHA256);
	if (rc == 0) {
		g_checksum_update(sum, (const guchar *)text, (gssize)len);
		rc = hash_data(sum, c, c->steel_curve, cause);
	}
	if (rc == 0)
		rc = hash_data(sum, c, c->fluid_curve, cause);
	if (rc == 0)
		snprintf(m->hash, sizeof m->hash, "%s", g_checksum_get_string(sum));
	g_checksum_free(sum);
	free(text);
	return rc;
}
