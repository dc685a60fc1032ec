/* atomic.c - temporary file, then rename (or copy to a device) at commit. */
#include <config.h>

#include <errno.h>
#include <fcntl.h>
#include <libgen.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "atomic.h"
#include "error.h"

#define ATOMIC_MAX 256		/* temporary files open at once */

/* The open temporary files, for mrlg_atomic_abort_all_unsafe. */
static char *volatile open_tmp[ATOMIC_MAX];

/* Add or remove tmp; -1 when the table is full (the file could not be
 * removed on a signal, so it is not made). */
static int
track(char *tmp, int add)
{
	int i;

	for (i = 0; i < ATOMIC_MAX; i++) {
		if (add && open_tmp[i] == NULL) {
			open_tmp[i] = tmp;
			return 0;
		}
		if (!add && open_tmp[i] == tmp) {
			open_tmp[i] = NULL;
			return 0;
		}
	}
	return -1;
}

/* Whether to follow the symbolic link path (lst its lstat) as the kernel's
 * fs.protected_symlinks would: ours, or not in a sticky world-writable
 * directory, or the directory's owner's.  realpath reads the link itself
 * and would pass by that rule: a link planted in /tmp by another user
 * would have the file it names (ours, or with root anything) replaced. */
static int
link_trusted(const char *path, const struct stat *lst)
{
	char *copy;
	struct stat dst;
	int ok;

	if (lst->st_uid == geteuid())
		return 1;
	if ((copy = strdup(path)) == NULL)
		return 0;
	ok = stat(dirname(copy), &dst) == 0 &&
	    (!((dst.st_mode & S_ISVTX) && (dst.st_mode & S_IWOTH)) || lst->st_uid == dst.st_uid);
	free(copy);
	return ok;
}

int
mrlg_atomic_link_trusted(const char *path)
{
	struct stat lst;

	return lstat(path, &lst) != 0 || !S_ISLNK(lst.st_mode) || link_trusted(path, &lst);
}

int
mrlg_atomic_is_stream(const char *path)
{
	struct stat st;

	if (strncmp(path, "/dev/", 5) == 0 || strncmp(path, "/proc/", 6) == 0)
		return 1;
	return stat(path, &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
}

int
mrlg_atomic_begin(struct mrlg_atomic_out *a, const char *path, char **cause)
{
	struct stat st, lst;
	char *copy = NULL, *copy2 = NULL, *real = NULL;
	const char *tmpdir;
	mode_t mask;
	int fd, exists;

	memset(a, 0, sizeof *a);
	if ((exists = stat(path, &st) == 0) && S_ISDIR(st.st_mode))
		return mrlg_error(cause, "%s: is a directory", path);
	a->copy = mrlg_atomic_is_stream(path);
	/* A symbolic link stays one: the file it names is what is replaced. */
	if (!a->copy && lstat(path, &lst) == 0 && S_ISLNK(lst.st_mode) && exists) {
		if (!link_trusted(path, &lst))
			return mrlg_error(cause, "%s: a symbolic link of another user (uid %ld) in "
			    "a shared directory: not followed", path, (long)lst.st_uid);
		if ((real = realpath(path, NULL)) == NULL)
			return mrlg_error(cause, "%s: %s", path, strerror(errno));
		path = real;
	}
	if ((a->path = strdup(path)) == NULL || (copy = strdup(path)) == NULL ||
	    (copy2 = strdup(path)) == NULL)
		goto nomem;
	free(real);
	real = NULL;
	if (a->copy) {
		if ((tmpdir = getenv("TMPDIR")) == NULL || *tmpdir == '\0')
			tmpdir = "/tmp";
		if (asprintf(&a->tmp, "%s/mrlg-report.XXXXXX", tmpdir) < 0)
			goto nomem;
	} else {
		if (asprintf(&a->tmp, "%s/.%s.XXXXXX", dirname(copy), basename(copy2)) < 0)
			goto nomem;
	}
	free(copy);
	free(copy2);
	copy = copy2 = NULL;
	if ((fd = mkstemp(a->tmp)) < 0) {
		int e = errno;
		char *slash = strrchr(a->tmp, '/');

		*slash = '\0';
		mrlg_error(cause, "%s: cannot create a file in %s: %s", path, a->tmp, strerror(e));
		free(a->tmp);
		free(a->path);
		memset(a, 0, sizeof *a);
		return -1;
	}
	/* A file replaced keeps its mode (a private 0600 stays private) and, as
	 * far as we may, its owner; a new one gets what a plain fopen gives. */
	if (exists && !a->copy) {
		(void)fchown(fd, st.st_uid, st.st_gid);
		(void)fchmod(fd, st.st_mode & 0777);
	} else {
		mask = umask(0);
		umask(mask);
		(void)fchmod(fd, 0666 & ~mask);
	}
	close(fd);
	if (track(a->tmp, 1) != 0) {
		unlink(a->tmp);
		free(a->tmp);
		free(a->path);
		memset(a, 0, sizeof *a);
		return mrlg_error(cause, "%s: more than %d files written at once", path, ATOMIC_MAX);
	}
	return 0;
nomem:
	free(real);
	free(copy);
	free(copy2);
	free(a->tmp);
	free(a->path);
	memset(a, 0, sizeof *a);
	return mrlg_error(cause, "out of memory");
}

int
mrlg_atomic_adopt(struct mrlg_atomic_out *a, const char *path, const char *tmp, int copy)
{
	memset(a, 0, sizeof *a);
	a->copy = copy;
	if ((a->path = strdup(path)) == NULL || (a->tmp = strdup(tmp)) == NULL ||
	    track(a->tmp, 1) != 0) {
		if (a->tmp != NULL)
			unlink(a->tmp);
		free(a->tmp);
		free(a->path);
		memset(a, 0, sizeof *a);
		unlink(tmp);
		return -1;
	}
	return 0;
}

void
mrlg_atomic_forget(struct mrlg_atomic_out *a)
{
	if (a->tmp != NULL)
		track(a->tmp, 0);
	free(a->tmp);
	free(a->path);
	memset(a, 0, sizeof *a);
}

/* Copy the bytes of from into the existing non-regular file to. */
static int
copy_into(const char *from, const char *to, char **cause)
{
	char buf[65536];
	ssize_t n, w, off;
	int in, out, rc = 0;

	if ((in = open(from, O_RDONLY)) < 0)
		return mrlg_error(cause, "%s: %s", from, strerror(errno));
	if ((out = open(to, O_WRONLY | O_APPEND)) < 0) {
		rc = mrlg_error(cause, "%s: %s", to, strerror(errno));
		close(in);
		return rc;
	}
	while (rc == 0 && (n = read(in, buf, sizeof buf)) != 0) {
		if (n < 0) {
			if (errno == EINTR)
				continue;
			rc = mrlg_error(cause, "%s: %s", from, strerror(errno));
			break;
		}
		for (off = 0; off < n; off += w) {
			if ((w = write(out, buf + off, (size_t)(n - off))) < 0) {
				if (errno == EINTR) {
					w = 0;
					continue;
				}
				rc = mrlg_error(cause, "%s: %s", to, strerror(errno));
				break;
			}
		}
	}
	close(in);
	if (close(out) != 0 && rc == 0)
		rc = mrlg_error(cause, "%s: %s", to, strerror(errno));
	return rc;
}

int
mrlg_atomic_commit(struct mrlg_atomic_out *a, char **cause)
{
	int rc = 0, fd;

	if (a->copy) {
		rc = copy_into(a->tmp, a->path, cause);
	} else {
		/* The data reach the disk before the name does. */
		if ((fd = open(a->tmp, O_RDONLY)) >= 0) {
			if (fsync(fd) != 0 && errno != EINVAL)
				rc = mrlg_error(cause, "%s: %s", a->path, strerror(errno));
			close(fd);
		}
		if (rc == 0 && rename(a->tmp, a->path) != 0)
			rc = mrlg_error(cause, "%s: cannot rename into place: %s", a->path,
			    strerror(errno));
	}
	if (a->copy || rc != 0)
		unlink(a->tmp);
	track(a->tmp, 0);
	free(a->tmp);
	free(a->path);
	memset(a, 0, sizeof *a);
	return rc;
}

void
mrlg_atomic_abort(struct mrlg_atomic_out *a)
{
	if (a->tmp != NULL) {
		unlink(a->tmp);
		track(a->tmp, 0);
	}
	free(a->tmp);
	free(a->path);
	memset(a, 0, sizeof *a);
}

void
mrlg_atomic_abort_all_unsafe(void)
{
	int i;

	for (i = 0; i < ATOMIC_MAX; i++)
		if (open_tmp[i] != NULL)
			unlink(open_tmp[i]);
}
