/* text.c - Pango layouts in one font at absolute point sizes, for the plot
 * module and the page module. */
#include <config.h>

#include <stdlib.h>
#include <string.h>

#include <fontconfig/fontconfig.h>

#include "error.h"
#include "text.h"

/* Parse markup into its attributes and text (each may be NULL: not
 * wanted).  0, or -1 with *cause saying what was wrong with it. */
static int
markup_parse(const char *markup, const char *what, PangoAttrList **attrs, char **text,
    char **cause)
{
	GError *gerr = NULL;
	int status;

	if (markup == NULL)
		return mrlg_error(cause, "%s: no text", what);
	if (pango_parse_markup(markup, -1, 0, attrs, text, NULL, &gerr))
		return 0;
	status = mrlg_error(cause, "%s: bad markup \"%s\": %s", what, markup,
	    gerr != NULL ? gerr->message : "unknown error");
	if (gerr != NULL)
		g_error_free(gerr);
	return status;
}

int
text_markup_check(const char *markup, const char *what, char **cause)
{
	return markup_parse(markup, what, NULL, NULL, cause);
}

int
text_markup_replace(char **slot, const char *markup, const char *what,
    char **cause)
{
	char *copy = NULL;

	if (markup != NULL) {
		if (text_markup_check(markup, what, cause) != 0)
			return -1;
		if ((copy = strdup(markup)) == NULL)
			return mrlg_error(cause, "%s: out of memory", what);
	}
	free(*slot);
	*slot = copy;
	return 0;
}

/* Hinting off and unrounded positions: the same layout at every dpi. */
/* 1 once the font map has been asked for: text_cleanup has something to do. */
static int text_used;

/* Pango's default font map, created at the first call. */
static PangoFontMap *
text_font_map(void)
{
	text_used = 1;
	return pango_cairo_font_map_get_default();
}

static void
text_setup_context(PangoContext *ctx)
{
	cairo_font_options_t *fo;

	fo = cairo_font_options_create();
	cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
	cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
	cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
	pango_cairo_context_set_font_options(ctx, fo);
	cairo_font_options_destroy(fo);
	pango_context_set_round_glyph_positions(ctx, FALSE);
	pango_cairo_context_set_resolution(ctx, 72.0);
}

/* The one context every layout is made in (its settings never change),
 * made on first use and dropped by text_cleanup: a context per layout cost
 * the review a fifth of its drawing time in font lookups. */
static PangoContext *text_context;

/* The layouts made so far, by what they were made of (layout_key): the
 * review asks 3,100 times for 1,300 different ones (tick labels, table
 * cells measured and then drawn, headers repeated on each page), and a
 * layout is most of its cost the first time it is measured.  A layout is
 * never changed once made, so every caller may share it; at most
 * LAYOUT_CACHE_MAX are kept (then the cache starts again). */
#define LAYOUT_CACHE_MAX 4096
static GHashTable *layout_cache;

/* What a layout is made of, as a string: heap. */
static char *
layout_key(const char *markup, double size, int bold, double width, enum text_align align)
{
	return g_strdup_printf("%a %d %a %d %s", size, bold, width, (int)align, markup);
}

PangoLayout *
text_layout(cairo_t *cr, const char *markup, double size, int bold,
    double width, enum text_align align, char **cause)
{
	PangoFontDescription *fd;
	PangoLayout *layout;
	PangoAttrList *attrs;
	char *text, *key;

	(void)cr;
	if (markup != NULL && layout_cache != NULL) {
		key = layout_key(markup, size, bold, width, align);
		layout = g_hash_table_lookup(layout_cache, key);
		g_free(key);
		if (layout != NULL)
			return g_object_ref(layout);
	}
	/* Checked and parsed at once: pango_layout_set_markup would parse it
	 * a second time. */
	if (markup_parse(markup, "text", &attrs, &text, cause) != 0)
		return NULL;
	/*
	 * Lay out in points with an identity matrix and let cairo's CTM scale
	 * and rotate the glyphs when they are shown.  Besides keeping the
	 * layout independent of the surface, this avoids Pango 1.50 sizing
	 * <sub> and <sup> wrongly under a scaled matrix (PNG at 144 dpi drew
	 * "Fs" with a full-size "s").
	 */
	if (text_context == NULL) {
		text_context = pango_font_map_create_context(text_font_map());
		text_setup_context(text_context);
	}
	layout = pango_layout_new(text_context);

	fd = pango_font_description_new();
	pango_font_description_set_family(fd, TEXT_FAMILY);
	pango_font_description_set_absolute_size(fd, size * PANGO_SCALE);
	pango_font_description_set_weight(fd,
	    bold ? PANGO_WEIGHT_BOLD : PANGO_WEIGHT_NORMAL);
	pango_layout_set_font_description(layout, fd);
	pango_font_description_free(fd);

	if (width > 0) {
		pango_layout_set_width(layout, (int)(width * PANGO_SCALE));
		pango_layout_set_wrap(layout, PANGO_WRAP_WORD_CHAR);
	}
	switch (align) {
	case TEXT_CENTRE:
		pango_layout_set_alignment(layout, PANGO_ALIGN_CENTER);
		break;
	case TEXT_RIGHT:
		pango_layout_set_alignment(layout, PANGO_ALIGN_RIGHT);
		break;
	case TEXT_JUSTIFY:
		pango_layout_set_justify(layout, TRUE);
		/* FALLTHROUGH */
	case TEXT_LEFT:
		pango_layout_set_alignment(layout, PANGO_ALIGN_LEFT);
		break;
	}
	pango_layout_set_text(layout, text, -1);
	pango_layout_set_attributes(layout, attrs);
	pango_attr_list_unref(attrs);
	g_free(text);
	if (layout_cache == NULL)
		layout_cache = g_hash_table_new_full(g_str_hash, g_str_equal, g_free,
		    g_object_unref);
	if (g_hash_table_size(layout_cache) >= LAYOUT_CACHE_MAX)
		g_hash_table_remove_all(layout_cache);
	g_hash_table_insert(layout_cache, layout_key(markup, size, bold, width, align),
	    g_object_ref(layout));
	return layout;
}

void
text_size(PangoLayout *layout, double *w, double *h)
{
	PangoRectangle logical;

	pango_layout_get_extents(layout, NULL, &logical);
	if (w != NULL)
		*w = (double)logical.width / PANGO_SCALE;
	if (h != NULL)
		*h = (double)logical.height / PANGO_SCALE;
}

double
text_baseline(PangoLayout *layout)
{
	return (double)pango_layout_get_baseline(layout) / PANGO_SCALE;
}

void
text_draw(cairo_t *cr, PangoLayout *layout, double x, double y, double ax,
    double ay, double angle)
{
	PangoRectangle logical;
	double w, h, dx;
	int width;

	pango_layout_get_extents(layout, NULL, &logical);
	h = (double)logical.height / PANGO_SCALE;
	/*
	 * A layout with a width is a box of that width, and Pango aligns the
	 * text inside it; without one, the box is the text itself (which may
	 * start a little off 0).
	 */
	if ((width = pango_layout_get_width(layout)) > 0) {
		w = (double)width / PANGO_SCALE;
		dx = 0;
	} else {
		w = (double)logical.width / PANGO_SCALE;
		dx = (double)logical.x / PANGO_SCALE;
	}
	cairo_save(cr);
	cairo_translate(cr, x, y);
	if (angle != 0)
		cairo_rotate(cr, angle);
	cairo_move_to(cr, -ax * w - dx, -ay * h);
	pango_cairo_show_layout(cr, layout);
	cairo_restore(cr);
}

int
text_font_check(char **cause)
{
	PangoFontMap *map;
	PangoContext *ctx;
	PangoFontDescription *fd, *got;
	PangoFont *font;
	const char *family;
	int status = 0;

	map = text_font_map();
	ctx = pango_font_map_create_context(map);
	fd = pango_font_description_from_string(TEXT_FAMILY " 10");
	font = pango_font_map_load_font(map, ctx, fd);
	if (font == NULL) {
		status = mrlg_error(cause, "no font at all for \"%s\"", TEXT_FAMILY);
	} else {
		got = pango_font_describe(font);
		family = pango_font_description_get_family(got);
		if (family == NULL || strcmp(family, TEXT_FAMILY) != 0)
			status = mrlg_error(cause, "font \"%s\" is not installed "
			    "(fontconfig substitutes \"%s\"; install fonts-dejavu-core)",
			    TEXT_FAMILY, family != NULL ? family : "?");
		pango_font_description_free(got);
		g_object_unref(font);
	}
	pango_font_description_free(fd);
	g_object_unref(ctx);
	return status;
}

void
text_cleanup(void)
{
	PangoFontMap *map;
	int ms;

	/*
	 * Pango 1.50 reads the fontconfig configuration in a worker thread
	 * that holds a reference to the font map for a while.  If that thread
	 * dropped the last reference, the map and the cairo fonts it caches
	 * would be finalized there, perhaps while cairo's static data is being
	 * reset here (which aborts if any font is alive).  So keep a reference
	 * of our own, wait (at most two seconds) until it is the only one, and
	 * finalize the map on this thread before tearing down.
	 */
	/*
	 * With no text drawn there is nothing to release, and asking for the
	 * map here would create one: Pango 1.50 then starts loading the
	 * fontconfig configuration in its worker thread, and FcFini below,
	 * racing it, aborted in FcCacheFini (seen under load after
	 * --summary runs).
	 */
	if (!text_used)
		return;
	if (layout_cache != NULL) {
		g_hash_table_destroy(layout_cache);
		layout_cache = NULL;
	}
	if (text_context != NULL) {
		g_object_unref(text_context);
		text_context = NULL;
	}
	map = g_object_ref(pango_cairo_font_map_get_default());
	pango_cairo_font_map_set_default(NULL);
	for (ms = 0; ms < 2000 &&
	    g_atomic_int_get(&G_OBJECT(map)->ref_count) > 1; ms++) {
		while (g_main_context_iteration(NULL, FALSE))
			;
		g_usleep(1000);
	}
	if (g_atomic_int_get(&G_OBJECT(map)->ref_count) > 1) {
		/* Still in use: leave the caches alone rather than crash. */
		g_object_unref(map);
		return;
	}
	g_object_unref(map);
	cairo_debug_reset_static_data();
	FcFini();
}
