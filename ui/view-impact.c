/* view-impact.c - the landing impact: strut force against time and against
 * stroke, with the previous run faintly behind, and its metrics.  The
 * impact engine (src/impact.h) is not part of this build yet, so the view
 * says so instead of drawing anything. */
#include <config.h>

#include "views.h"

void
view_impact_draw(struct tui *t, struct canvas *cv, const struct canvas_rect *r)
{
	(void)t;
	views_text(cv, r, 0, "Impact", CANVAS_STYLE_TITLE);
	views_text(cv, r, 2, "The impact simulation is not in this build yet:", CANVAS_STYLE_LABEL);
	views_text(cv, r, 3, "see Fig 8, Fig 9 and Table 2 (keys 2-4).", CANVAS_STYLE_LABEL);
}
