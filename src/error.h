/* error.h - how the engine reports failure.
 *
 * Every fallible engine function returns 0 on success or -1 on failure and,
 * when its `cause` argument is not NULL, stores there a heap-allocated message
 * that the caller frees.  The engine never prints. */
#ifndef MRLG_ERROR_H
#define MRLG_ERROR_H

/* Store a printf-formatted message in *cause (if cause is not NULL) and return -1;
 * control characters in it are written as \xNN, so that it is safe to print. */
int mrlg_error(char **cause, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

#endif
