/* case-model.h - the engine's models filled from a case: the strut with a
 * given valve, and the impacts of the case (worst, soft, very soft). */
#ifndef MRLG_CASE_MODEL_H
#define MRLG_CASE_MODEL_H

#include "case.h"
#include "gaptune.h"
#include "impact.h"
#include "strut.h"

enum mrlg_case_impact_kind { MRLG_WORST, MRLG_SOFT, MRLG_VSOFT };

/* The strut of case c carrying valve v. */
void mrlg_case_strut(const struct mrlg_case *c, const struct mrlg_valve *v, struct mrlg_strut *st);

/* The impact `kind` of case c at yield stress tau_y (Pa).  A less severe case
 * whose lift is negative keeps the worst case's lift (see i23-nose.ini). */
void mrlg_case_impact(const struct mrlg_case *c, enum mrlg_case_impact_kind kind, double tau_y,
    struct mrlg_impact_params *ip);

/* The integration options of case c ([solver]); series as given. */
void mrlg_case_impact_opts(const struct mrlg_case *c, int series, struct mrlg_impact_opts *o);

/* The preliminary valve search of case c ([preliminary], valve.l). */
void mrlg_case_gaptune_spec(const struct mrlg_case *c, struct mrlg_gaptune_spec *spec);

#endif
