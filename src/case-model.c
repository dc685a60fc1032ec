/* case-model.c - from the case file's values to the engine's model structs. */
#include <config.h>

#include "case-model.h"

void
mrlg_case_strut(const struct mrlg_case *c, const struct mrlg_valve *v, struct mrlg_strut *st)
{
	*st = (struct mrlg_strut){
		.Pa0 = c->Pa0, .va0 = c->va0, .v10 = c->v10, .v20 = c->v20,
		.a2i = c->a2i, .a2o = c->a2o, .m = c->m, .beta = c->beta,
		.stroke = c->stroke, .friction = c->friction, .valve = *v,
	};
	st->valve.K = c->K_minor;
	st->valve.rho = c->rho;
}

void
mrlg_case_impact(const struct mrlg_case *c, enum mrlg_case_impact_kind kind, double tau_y,
    struct mrlg_impact_params *ip)
{
	const struct mrlg_case_impact *less = kind == MRLG_SOFT ? &c->soft :
	    kind == MRLG_VSOFT ? &c->vsoft : NULL;

	*ip = (struct mrlg_impact_params){
		.mp = c->mp, .mw = c->mw, .lift = c->L, .vsink = c->Vsink,
		.c = c->c, .r = c->r, .g = c->g, .tau_y = tau_y,
	};
	if (less != NULL) {
		ip->mp = less->mp;
		ip->vsink = less->Vsink;
		if (less->L >= 0)
			ip->lift = less->L;
	}
}

void
mrlg_case_impact_opts(const struct mrlg_case *c, int series, struct mrlg_impact_opts *o)
{
	mrlg_impact_opts_default(o);
	o->rtol = c->rtol;
	o->t_max = c->t_end;
	o->series = series;
}

void
mrlg_case_gaptune_spec(const struct mrlg_case *c, struct mrlg_gaptune_spec *spec)
{
	spec->l = c->l;
	spec->d = c->d_pre;
	spec->alpha = c->alpha_pre;
	spec->h_lo = c->h_min;
	spec->h_hi = c->h_max;
	spec->h_tol = 1e-7;	/* 0.1 µm: far below any machining tolerance */
}
