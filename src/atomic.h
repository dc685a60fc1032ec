/* atomic.h - output files that appear whole or not at all.
 *
 * An output is written to a temporary file and only put in place when it is
 * complete.  For a new or regular target the temporary file lives beside it
 * (".NAME.XXXXXX") and is renamed over it; for a target that exists but is not
 * a regular file (/dev/stdout, /dev/full, a FIFO), or that lies under /dev or
 * /proc (/dev/stdout redirected to a file), it lives in $TMPDIR and its bytes
 * are copied to the target at commit, so a device node is never replaced.  A
 * symbolic link stays in place: the file it names is replaced (unless it is
 * another user's link in a sticky world-writable directory such as /tmp,
 * which is refused, as the kernel's protected_symlinks would).  A file
 * replaced keeps its permissions.  A failure or an interrupted run removes the temporary file and
 * leaves the target as it was. */
#ifndef MRLG_ATOMIC_H
#define MRLG_ATOMIC_H

struct mrlg_atomic_out {
	char *path;		/* the target */
	char *tmp;		/* what the writer writes to */
	int copy;		/* 1: copy tmp into path at commit (not a regular file) */
};

/* 1 if path is written by copying into it (a device, a FIFO, anything under
 * /dev or /proc), 0 if it is a file that is replaced whole. */
int mrlg_atomic_is_stream(const char *path);

/* 0 if path is a symbolic link that must not be followed: another user's,
 * in a sticky world-writable directory not theirs (the kernel's
 * protected_symlinks rule, which realpath and a root process pass by); 1
 * otherwise (no link, or none at all). */
int mrlg_atomic_link_trusted(const char *path);

/* Create the temporary file for path.  The writer then writes to a->tmp by
 * name (it may replace the file).  Returns 0, or -1 with *cause naming the
 * directory and the reason. */
int mrlg_atomic_begin(struct mrlg_atomic_out *a, const char *path, char **cause);

/* Put a->tmp in place of a->path and free a.  Returns 0, or -1 with *cause;
 * either way the temporary file is gone. */
int mrlg_atomic_commit(struct mrlg_atomic_out *a, char **cause);

/* Free a without removing its temporary file, for another process to take
 * over with mrlg_atomic_adopt. */
void mrlg_atomic_forget(struct mrlg_atomic_out *a);

/* Take over the temporary file tmp of path (copy as in the struct) that
 * another process began.  Returns 0, or -1 (out of memory: tmp removed). */
int mrlg_atomic_adopt(struct mrlg_atomic_out *a, const char *path, const char *tmp, int copy);

/* Remove the temporary file and free a (a zeroed struct is fine). */
void mrlg_atomic_abort(struct mrlg_atomic_out *a);

/* Remove every temporary file still open; async-signal-safe, for a second
 * interrupt that cannot wait for the normal clean-up. */
void mrlg_atomic_abort_all_unsafe(void);

#endif
