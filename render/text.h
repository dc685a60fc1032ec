/* text.h - Pango text for the report: one font ("DejaVu Sans"), sizes in
 * points, markup validated before it is drawn.
 *
 * Every layout is made with hinting off and unrounded glyph positions, so a
 * page lays out the same on a PDF surface and on a PNG surface at any dpi.
 * Sizes are absolute in cairo user units, which the surfaces of page.h set to
 * points (1/72 inch). */
#ifndef MRLG_TEXT_H
#define MRLG_TEXT_H

#include <cairo.h>
#include <pango/pangocairo.h>

#define TEXT_FAMILY "DejaVu Sans"

/* Font sizes, pt.  Nothing the report prints is smaller than TEXT_SMALL. */
#define TEXT_SMALL	8.0	/* tick labels, legends, footers */
#define TEXT_LABEL	9.0	/* axis labels, table cells, captions */
#define TEXT_BODY	10.0	/* paragraphs */
#define TEXT_HEAD2	12.0	/* section headings */
#define TEXT_HEAD1	16.0	/* page titles */

/* Horizontal alignment of a wrapped block of text. */
enum text_align {
	TEXT_LEFT,
	TEXT_CENTRE,
	TEXT_RIGHT,
	TEXT_JUSTIFY		/* from the left, each line but the last filled */
};

/* 0 if markup is well-formed Pango markup, else -1 with *cause naming what
 * (a copy of the markup and Pango's complaint).  what prefixes the message. */
int text_markup_check(const char *markup, const char *what, char **cause);

/* Replace *slot (freed) with a checked copy of markup; NULL clears it.
 * -1 with *cause, and *slot untouched, on bad markup or no memory. */
int text_markup_replace(char **slot, const char *markup, const char *what,
    char **cause);

/* A layout of markup in TEXT_FAMILY at size pt, bold if bold, wrapped at
 * width pt (width <= 0: one unwrapped line per paragraph), measured in
 * points whatever cr's matrix (cr is only the target it will be drawn on).
 * The same layout for the same arguments: it is shared, so the caller must
 * not change it, and unrefs it with g_object_unref.  NULL with *cause on
 * bad markup. */
PangoLayout *text_layout(cairo_t *cr, const char *markup, double size,
    int bold, double width, enum text_align align, char **cause);

/* Logical size of a layout's text, pt (narrower than its wrap width when
 * the lines are short). */
void text_size(PangoLayout *layout, double *w, double *h);

/* Baseline of the first line below the layout's top, pt. */
double text_baseline(PangoLayout *layout);

/* Draw layout with the point (ax, ay) of its box (fractions: 0 left/top,
 * 0.5 centre, 1 right/bottom) at (x, y), rotated by angle radians about
 * that point, in the current source colour.  The box of a layout made with
 * a width is that width, with the text aligned inside it. */
void text_draw(cairo_t *cr, PangoLayout *layout, double x, double y,
    double ax, double ay, double angle);

/* 0 if TEXT_FAMILY is the font fontconfig actually uses, else -1 with
 * *cause naming the substitute (output would then differ between machines). */
int text_font_check(char **cause);

/* Release the font map, cairo's caches and fontconfig.  Call once at exit,
 * after every cairo context, surface and layout is gone; no text may be
 * drawn afterwards.  Makes leak checkers quiet. */
void text_cleanup(void);

#endif
