/* views.h - the right-hand pane of mrlg-tui: the live views of the case,
 * each drawn into a rectangle of the screen after every change.
 *
 * The plots are drawn on a canvas (canvas.h, textplot.h: no curses) and
 * copied to the screen by views_blit, so what a test dumps from a canvas is
 * what the terminal shows. */
#ifndef MRLG_VIEWS_H
#define MRLG_VIEWS_H

#include "canvas.h"
#include "tui.h"

/* The indicators of Figure 8, (a)-(f). */
#define VIEWS_FIG8_COUNT 6
/* The impact groups of the impact view: worst, soft, very soft; each drop
 * case of [certification] is one more. */
#define VIEWS_IMPACT_GROUPS 3

/* The tab titles, and a view's name for the key bar. */
const char *views_title(enum tui_view v);

/* Draw view t->view into the rectangle at (y, x) of h rows by w columns. */
void views_draw(struct tui *t, int y, int x, int h, int w);

/* How many impact groups the impact view cycles through for t's current run. */
int views_impact_groups(const struct tui *t);

/* Keys while the view pane has the focus; TUI_* bits. */
int views_key(struct tui *t, int key);

/* Free the canvas the views draw on. */
void views_free(void);

/* The canvas of the views, sized w x h and blanked, in the mode of t. */
struct canvas *views_canvas(const struct tui *t, int w, int h);

/* Copy canvas cells to the screen at (y, x), styles as curses attributes. */
void views_blit(const struct canvas *cv, int y, int x);

/* The individual views, in view-*.c. */
void view_fig8_draw(struct tui *t, struct canvas *cv, const struct canvas_rect *r);
void view_fig9_draw(struct tui *t, struct canvas *cv, const struct canvas_rect *r);
void view_impact_draw(struct tui *t, struct canvas *cv, const struct canvas_rect *r);
/* Table 2 is text: it draws on the screen directly. */
void view_table2_draw(struct tui *t, int y, int x, int h, int w);
/* The requirements are text too. */
void view_reqs_draw(struct tui *t, int y, int x, int h, int w);

/* The envelope is a canvas view; its run is asked for (envjob.h) by
 * view_envelope_sync whenever it is shown and the case has changed since
 * its last request.  view_envelope_maps: how many maps Up/Down go through. */
void view_envelope_draw(struct tui *t, struct canvas *cv, const struct canvas_rect *r);
void view_envelope_sync(struct tui *t);
int view_envelope_maps(void);

/* Text into canvas row y of r, clipped to r. */
void views_text(struct canvas *cv, const struct canvas_rect *r, int y, const char *s,
    int style);

#endif
