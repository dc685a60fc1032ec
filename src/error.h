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

/* The longest text mrlg_error_value writes, with the NUL. */
#define MRLG_ERROR_VALUE 48

/* A value for a message, in buf (MRLG_ERROR_VALUE bytes): "%g unit" of
 * scale times the SI value si, or "%g si_unit" where that would overflow,
 * or "more than" the largest double where si itself is not finite (a
 * product of two huge values); no unit where it is "".  Returns buf. */
const char *mrlg_error_value(char *buf, double si, double scale, const char *unit,
    const char *si_unit);

#endif
