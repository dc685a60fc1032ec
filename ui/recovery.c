/* recovery.c - the recovery files: where a session that ends on a signal
 * (a dropped SSH connection: SIGHUP) leaves its unsaved case, for the next
 * start of that case to offer.
 *
 * They live in $XDG_STATE_HOME/mrlg, or ~/.local/state/mrlg without
 * XDG_STATE_HOME, a directory of the user's own (0700; one that another user
 * owns or could write into is refused).  One file per case and per session:
 *	recovery-STEM-HASH-WHEN-PID.ini
 * STEM is the case file's name (for reading), HASH the FNV-1a hash of its
 * absolute path with links resolved (the case's identity: the same file
 * from any directory, two files of one name apart), WHEN and PID the
 * session's.  A file is never written over: it is written beside its name
 * and linked into place, which fails if the name is taken, and another
 * name is then tried.  Each is a case file with comment lines in front
 * naming the case it came from and the directory its data files are read
 * from. */
#include <config.h>

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <pwd.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "error.h"
#include "tui.h"

#define PREFIX "recovery-"
#define TAG_FILE "# case: "
#define TAG_DIR "# data directory: "
#define STEM_MAX 40		/* characters of the case's name kept in a file name */
#define TRIES 100		/* names tried before giving up */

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

/* The directory is ours alone: not a link, owned by us, writable by no one
 * else (else another user could plant or read recovery files there). */
static int
private_dir(const char *dir, char **cause)
{
	struct stat st;

	if (lstat(dir, &st) != 0)
		return mrlg_error(cause, "%s: %s", dir, strerror(errno));
	if (!S_ISDIR(st.st_mode) || st.st_uid != getuid() || (st.st_mode & 022) != 0)
		return mrlg_error(cause, "%s: not a private directory of this user "
		    "(a link, another owner, or writable by others)", dir);
	return 0;
}

/* FNV-1a 64 of s, on from h. */
static uint64_t
fnv1a(uint64_t h, const char *s)
{
	for (; *s != '\0'; s++)
		h = (h ^ (unsigned char)*s) * 1099511628211ULL;
	return h;
}

/* The case's identity in a file name, "STEM-HASH", into out: from the file
 * it is saved to or was read from (path, "" for the built-in case). */
static void
case_key(const char *path, char *out, size_t size)
{
	char real[PATH_MAX], cwd[PATH_MAX], stem[STEM_MAX + 1];
	const char *name, *p;
	uint64_t h = 1469598103934665603ULL;
	size_t n = 0;

	if (path[0] == '\0') {
		snprintf(out, size, "i23-nose-built-in");
		return;
	}
	if (realpath(path, real) != NULL) {
		h = fnv1a(h, real);
		path = real;
	} else {
		/* Gone since: its absolute name as given. */
		if (path[0] != '/' && getcwd(cwd, sizeof cwd) != NULL)
			h = fnv1a(fnv1a(h, cwd), "/");
		h = fnv1a(h, path);
	}
	name = strrchr(path, '/') ? strrchr(path, '/') + 1 : path;
	for (p = name; *p != '\0' && *p != '.' && n < STEM_MAX; p++)
		stem[n++] = (*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') ||
		    (*p >= '0' && *p <= '9') || *p == '_' || *p == '-' ? *p : '_';
	stem[n] = '\0';
	snprintf(out, size, "%s-%016llx", n ? stem : "case", (unsigned long long)h);
}

/* The path a session's case is known by: where it saves, or was read from. */
static const char *
session_case(const struct tui *t)
{
	if (t->path[0] != '\0')
		return t->path;
	return strcmp(t->c.file, MRLG_CASE_BUILTIN_FILE) == 0 ? "" : t->c.file;
}

/* Write the case and its header into a new file tmp of dir; 0 or -1. */
static int
write_new(const struct tui *t, const char *tmp, const char *header)
{
	int fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
	FILE *fp = fd >= 0 ? fdopen(fd, "w") : NULL;
	int rc;

	if (fp == NULL) {
		if (fd >= 0)
			close(fd);
		return -1;
	}
	rc = tui_case_print(&t->c, fp, header);
	if (fsync(fileno(fp)) != 0)
		rc = -1;
	if (fclose(fp) != 0)
		rc = -1;
	return rc;
}

int
recovery_write(const struct tui *t, char *out, size_t size, char **cause)
{
	char *dir = state_dir(), *header = NULL, *tmp = NULL, *path = NULL, key[80], when[64];
	time_t now = time(NULL);
	int rc = -1, i;

	if (dir == NULL)
		return mrlg_error(cause, "no state directory: set XDG_STATE_HOME or HOME");
	if (make_dirs(dir) != 0) {
		mrlg_error(cause, "%s: %s", dir, strerror(errno));
		goto out;
	}
	if (private_dir(dir, cause) != 0)
		goto out;
	case_key(session_case(t), key, sizeof key);
	strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S", localtime(&now));
	if (asprintf(&header, "# mrlg-tui recovery file, written %s when the session ended\n"
	    "# with unsaved changes; mrlg-tui offers to load it at the next start of the case.\n"
	    TAG_FILE "%s\n" TAG_DIR "%s\n", when, t->path[0] ? t->path : t->c.file,
	    t->c.dir) < 0 || asprintf(&tmp, "%s/.%s%s-%ld.tmp", dir, PREFIX, key,
	    (long)getpid()) < 0) {
		mrlg_error(cause, "out of memory");
		goto out;
	}
	unlink(tmp);	/* our own, left by nothing but a crash of this pid */
	if (write_new(t, tmp, header) != 0) {
		mrlg_error(cause, "%s: %s", tmp, errno ? strerror(errno) : "write error");
		unlink(tmp);
		goto out;
	}
	strftime(when, sizeof when, "%Y%m%d-%H%M%S", localtime(&now));
	for (i = 0; i < TRIES; i++) {
		free(path);
		if ((i ? asprintf(&path, "%s/%s%s-%s-%ld-%d.ini", dir, PREFIX, key, when,
		    (long)getpid(), i) : asprintf(&path, "%s/%s%s-%s-%ld.ini", dir, PREFIX, key,
		    when, (long)getpid())) < 0) {
			path = NULL;
			mrlg_error(cause, "out of memory");
			break;
		}
		/* link fails if the name is taken: never over another's file. */
		if (link(tmp, path) == 0) {
			snprintf(out, size, "%s", path);
			rc = 0;
			break;
		}
		if (errno != EEXIST) {
			mrlg_error(cause, "%s: %s", path, strerror(errno));
			break;
		}
	}
	if (i == TRIES)
		mrlg_error(cause, "%s: no free name for the recovery file", dir);
	unlink(tmp);
out:
	free(path);
	free(tmp);
	free(header);
	free(dir);
	return rc;
}

/* Newest first. */
static int
by_time(const void *a, const void *b)
{
	const struct tui_recovery *x = a, *y = b;

	return x->mtime < y->mtime ? 1 : x->mtime > y->mtime ? -1 : strcmp(y->path, x->path);
}

int
recovery_find(const struct tui *t, struct tui_recovery *found, int max)
{
	char *dir = state_dir(), key[80], prefix[100], *path;
	size_t len;
	struct dirent *e;
	struct stat st;
	DIR *d;
	int n = 0;

	if (dir == NULL)
		return 0;
	if (private_dir(dir, NULL) != 0 || (d = opendir(dir)) == NULL) {
		free(dir);
		return 0;
	}
	case_key(session_case(t), key, sizeof key);
	snprintf(prefix, sizeof prefix, PREFIX "%s-", key);
	len = strlen(prefix);
	while (n < max && (e = readdir(d)) != NULL) {
		if (strncmp(e->d_name, prefix, len) != 0 || strlen(e->d_name) < 4 ||
		    strcmp(e->d_name + strlen(e->d_name) - 4, ".ini") != 0)
			continue;
		if (asprintf(&path, "%s/%s", dir, e->d_name) < 0)
			break;
		if (lstat(path, &st) == 0 && S_ISREG(st.st_mode) && st.st_uid == getuid() &&
		    strlen(path) < sizeof found[n].path) {
			snprintf(found[n].path, sizeof found[n].path, "%s", path);
			found[n].mtime = st.st_mtime;
			n++;
		}
		free(path);
	}
	closedir(d);
	free(dir);
	qsort(found, (size_t)n, sizeof *found, by_time);
	return n;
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
	size_t len = 0, n;
	struct stat st;
	FILE *fp, *mem;
	int ch, rc, fd;

	/* Our own regular file only: a link planted in its place is not followed. */
	if ((fd = open(path, O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC)) < 0)
		return mrlg_error(cause, "%s: %s", path, strerror(errno));
	if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || (fp = fdopen(fd, "r")) == NULL) {
		close(fd);
		return mrlg_error(cause, "%s: not a regular file", path);
	}
	if ((mem = open_memstream(&text, &len)) == NULL) {
		fclose(fp);
		return mrlg_error(cause, "out of memory");
	}
	for (n = 0; n < MRLG_CASE_MAX_BYTES && (ch = getc(fp)) != EOF; n++)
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
