/* recovery.c - the recovery file: where a session that ends on a signal
 * (a dropped SSH connection: SIGHUP) leaves its unsaved case, for the next
 * start to offer.
 *
 * The file is $XDG_STATE_HOME/mrlg/recovery.ini, or
 * ~/.local/state/mrlg/recovery.ini without XDG_STATE_HOME.  It is a case
 * file with comment lines in front naming the case it came from and the
 * directory its data files are read from. */
#include <config.h>

#include <errno.h>
#include <pwd.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "error.h"
#include "tui.h"

#define RECOVERY_NAME "recovery.ini"
#define TAG_FILE "# case: "
#define TAG_DIR "# data directory: "

/* The state directory of mrlg, or NULL. */
static char *
state_dir(void)
{
	const char *xdg = getenv("XDG_STATE_HOME"), *home = getenv("HOME");
	struct passwd *pw;
	char *dir;

	if (xdg != NULL && xdg[0] == '/')
		return asprintf(&dir, "%s/mrlg", xdg) < 0 ? NULL : dir;
	if ((home == NULL || home[0] != '/') && (pw = getpwuid(getuid())) != NULL)
		home = pw->pw_dir;
	if (home == NULL || home[0] != '/')
		return NULL;
	return asprintf(&dir, "%s/.local/state/mrlg", home) < 0 ? NULL : dir;
}

char *
recovery_path(void)
{
	char *dir = state_dir(), *path;

	if (dir == NULL)
		return NULL;
	if (asprintf(&path, "%s/" RECOVERY_NAME, dir) < 0)
		path = NULL;
	free(dir);
	return path;
}

/* mkdir -p, private to the user. */
static int
make_dirs(char *dir)
{
	char *p;

	for (p = dir + 1; *p != '\0'; p++) {
		if (*p != '/')
			continue;
		*p = '\0';
		if (mkdir(dir, 0700) != 0 && errno != EEXIST) {
			*p = '/';
			return -1;
		}
		*p = '/';
	}
	return mkdir(dir, 0700) != 0 && errno != EEXIST ? -1 : 0;
}

int
recovery_write(const struct tui *t, char **cause)
{
	char *dir = state_dir(), *path = NULL, *header = NULL, when[64];
	time_t now = time(NULL);
	int rc;

	if (dir == NULL)
		return mrlg_error(cause, "no state directory: set XDG_STATE_HOME or HOME");
	if (make_dirs(dir) != 0) {
		rc = mrlg_error(cause, "%s: %s", dir, strerror(errno));
		free(dir);
		return rc;
	}
	strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S", localtime(&now));
	if (asprintf(&path, "%s/" RECOVERY_NAME, dir) < 0 ||
	    asprintf(&header, "# mrlg-tui recovery file, written %s when the session ended\n"
	    "# with unsaved changes; mrlg-tui offers to load it at its next start.\n"
	    TAG_FILE "%s\n" TAG_DIR "%s\n", when, t->path, t->c.dir) < 0) {
		free(dir);
		free(path);
		return mrlg_error(cause, "out of memory");
	}
	rc = tui_case_save(&t->c, path, header, cause);
	free(header);
	free(path);
	free(dir);
	return rc;
}

/* The value after tag on a line of the header, into out. */
static void
header_value(const char *text, const char *tag, char *out, size_t size)
{
	const char *p = strstr(text, tag), *end;

	out[0] = '\0';
	if (p == NULL)
		return;
	p += strlen(tag);
	end = strchr(p, '\n');
	if (end == NULL)
		end = p + strlen(p);
	snprintf(out, size, "%.*s", (int)(end - p), p);
}

int
recovery_read(const char *path, struct mrlg_case *c, char *orig, size_t size, char **cause)
{
	char dir[MRLG_TEXT_MAX], *text = NULL;
	size_t len = 0;
	FILE *fp, *mem;
	int ch, rc;

	if ((fp = fopen(path, "r")) == NULL)
		return mrlg_error(cause, "%s: %s", path, strerror(errno));
	if ((mem = open_memstream(&text, &len)) == NULL) {
		fclose(fp);
		return mrlg_error(cause, "out of memory");
	}
	while ((ch = getc(fp)) != EOF && len < (1 << 20))
		putc(ch, mem);
	fclose(fp);
	if (fclose(mem) != 0 || text == NULL) {
		free(text);
		return mrlg_error(cause, "out of memory");
	}
	header_value(text, TAG_FILE, orig, size);
	header_value(text, TAG_DIR, dir, sizeof dir);
	rc = mrlg_case_read_text(c, text, len, path, dir, cause);
	if (rc == 0 && orig[0] != '\0')
		snprintf(c->file, sizeof c->file, "%s", orig);
	free(text);
	return rc;
}
