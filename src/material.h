/* material.h - B-H and yield-stress curves of the valve steel and the MR
 * fluid, read from data files and interpolated monotonically (Steffen). */
#ifndef MRLG_MATERIAL_H
#define MRLG_MATERIAL_H

#include <stddef.h>

struct mrlg_case;
struct mrlg_curve;

struct mrlg_materials {
	struct mrlg_curve *steel_H_of_B;	/* H (A/m) of the steel at B (T) */
	struct mrlg_curve *fluid_B_of_H;	/* B (T) of the fluid at H (A/m) */
	struct mrlg_curve *fluid_tau_of_H;	/* tau_y (Pa) of the fluid at H (A/m) */
	struct mrlg_curve *fluid_H_of_tau;	/* its inverse */
};

/* Load the steel and fluid curves that case c names, from c's directory or,
 * for a bare name not found there, from the data built into mrlg; check that
 * the fluid curve agrees with c's Bf, Hf and tau_y_max to 2 %.  Returns 0, or
 * -1 with "file:line: reason".  Free with mrlg_materials_free. */
int mrlg_materials_load(struct mrlg_materials *m, const struct mrlg_case *c, char **cause);

void mrlg_materials_free(struct mrlg_materials *m);

/* Value of curve at x.  Outside the data the end segments are extended
 * linearly; *inside (if not NULL) says whether x lay within the data. */
double mrlg_curve_eval(const struct mrlg_curve *curve, double x, int *inside);

/* The largest x of the curve's data. */
double mrlg_curve_x_max(const struct mrlg_curve *curve);

/* Read the data file that case c names: a path relative to c's directory,
 * or, for a bare name not there (always, for a case with no directory such
 * as the built-in one), the copy built into mrlg.  Only a regular file of at
 * most 1 MiB is read.  *text is heap and NUL-terminated; shown (shown_size
 * bytes) receives the name to use in messages.  Returns 0, or -1 with *cause. */
int mrlg_data_file_read(const struct mrlg_case *c, const char *name, char **text, size_t *len,
    char *shown, size_t shown_size, char **cause);

/* The text of a data file built into mrlg by its name, or NULL. */
const char *mrlg_builtin_file(const char *name, size_t *len);

#endif
