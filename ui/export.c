/* export.c - e: the review PDF of the case as edited, written by
 * mrlg-report (mrlg-tui draws no PDF itself).  The case is written to a
 * hidden file beside the case (so that its data files resolve the same way),
 * mrlg-report runs in the background with its messages in a log file, and
 * the loop polls for its end while the session goes on. */
#include <config.h>

#include <errno.h>
#include <fcntl.h>
#include <libgen.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tui.h"

/* The PDF's name: the case file's with .pdf, or mrlg-review.pdf. */
static void
output_name(const struct tui *t, char *out, size_t size)
{
	const char *dot;
	size_t len;

	if (t->path[0] == '\0') {
		snprintf(out, size, "mrlg-review.pdf");
		return;
	}
	dot = strrchr(t->path, '.');
	len = dot != NULL && strchr(dot, '/') == NULL ? (size_t)(dot - t->path) : strlen(t->path);
	snprintf(out, size, "%.*s.pdf", (int)len, t->path);
}

int
export_start(struct tui *t)
{
	const char *dir = t->c.dir[0] ? t->c.dir : ".";
	char *cause = NULL;
	int fd, log_fd;
	pid_t pid;

	if (t->export_pid != 0) {
		tui_message(t, 0, "an export is running already");
		return TUI_REDRAW;
	}
	output_name(t, t->export_out, sizeof t->export_out);
	snprintf(t->export_case, sizeof t->export_case, "%s/.mrlg-tui-export-%ld.ini", dir,
	    (long)getpid());
	/* A fresh file of our own (mkstemp: O_EXCL, mode 0600): a name planted
	 * in a shared directory, such as a symbolic link, is never opened. */
	snprintf(t->export_log, sizeof t->export_log, "%s/mrlg-tui-export-XXXXXX",
	    getenv("TMPDIR") && getenv("TMPDIR")[0] == '/' ? getenv("TMPDIR") : "/tmp");
	if ((log_fd = mkstemp(t->export_log)) < 0) {
		tui_message(t, 1, "export: cannot create a log file: %s", strerror(errno));
		return TUI_REDRAW;
	}
	if (tui_case_save(&t->c, t->export_case, NULL, &cause) != 0) {
		tui_message(t, 1, "export: %s", cause ? cause : "cannot write the case");
		free(cause);
		close(log_fd);
		unlink(t->export_log);
		return TUI_REDRAW;
	}
	if ((pid = fork()) < 0) {
		tui_message(t, 1, "export: %s", strerror(errno));
		unlink(t->export_case);
		close(log_fd);
		unlink(t->export_log);
		return TUI_REDRAW;
	}
	if (pid == 0) {
		/* The child: no terminal, messages to the log. */
		if ((fd = open("/dev/null", O_RDONLY)) >= 0)
			dup2(fd, STDIN_FILENO);
		dup2(log_fd, STDOUT_FILENO);
		dup2(log_fd, STDERR_FILENO);
		execlp(t->report_prog, t->report_prog, "--quiet", "-o", t->export_out,
		    t->export_case, (char *)NULL);
		fprintf(stderr, "%s: %s\n", t->report_prog, strerror(errno));
		_exit(127);
	}
	close(log_fd);
	t->export_pid = (int)pid;
	tui_message(t, 0, "exporting %s ...", t->export_out);
	return TUI_REDRAW;
}

/* The last line of the log, for the status line. */
static void
last_line(const char *path, char *out, size_t size)
{
	char line[TUI_LINE_MAX];
	int fd = open(path, O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
	FILE *fp = fd >= 0 ? fdopen(fd, "r") : NULL;

	out[0] = '\0';
	if (fp == NULL) {
		if (fd >= 0)
			close(fd);
		return;
	}
	while (fgets(line, sizeof line, fp) != NULL)
		if (line[0] != '\n')
			snprintf(out, size, "%s", line);
	fclose(fp);
	out[strcspn(out, "\n")] = '\0';
}

int
export_poll(struct tui *t)
{
	char why[TUI_LINE_MAX];
	int status;
	pid_t got = waitpid((pid_t)t->export_pid, &status, WNOHANG);

	if (got == 0 || (got < 0 && errno == EINTR))
		return 0;
	t->export_pid = 0;
	unlink(t->export_case);
	if (got > 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0) {
		tui_message(t, 0, "exported %s", t->export_out);
	} else {
		last_line(t->export_log, why, sizeof why);
		tui_message(t, 1, "export failed: %s", why[0] ? why : "mrlg-report did not finish");
	}
	unlink(t->export_log);
	return TUI_REDRAW;
}
