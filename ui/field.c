/* field.c - a one-line text field: the value being typed, or a file name.
 * Keys as in a shell: arrows, Home/End and ^A/^E, Backspace and ^H, Delete
 * and ^D, ^U clears to the start, ^K to the end. */
#include <config.h>

#include <curses.h>
#include <string.h>

#include "tui.h"

#define CTRL(c) ((c) & 0x1f)

void
field_set(struct tui_field *f, const char *text)
{
	snprintf(f->buf, sizeof f->buf, "%s", text);
	f->len = f->pos = strlen(f->buf);
}

/* UTF-8 continuation bytes are skipped so that pos stays on a character. */
static int
cont(unsigned char ch)
{
	return (ch & 0xc0) == 0x80;
}

static size_t
prev_char(const struct tui_field *f, size_t pos)
{
	while (pos > 0 && cont((unsigned char)f->buf[--pos]))
		;
	return pos;
}

static size_t
next_char(const struct tui_field *f, size_t pos)
{
	if (pos < f->len)
		while (++pos < f->len && cont((unsigned char)f->buf[pos]))
			;
	return pos;
}

static void
cut(struct tui_field *f, size_t from, size_t to)
{
	memmove(f->buf + from, f->buf + to, f->len - to + 1);
	f->len -= to - from;
	f->pos = from;
}

int
field_key(struct tui_field *f, int key)
{
	switch (key) {
	case KEY_LEFT:
		f->pos = prev_char(f, f->pos);
		return 1;
	case KEY_RIGHT:
		f->pos = next_char(f, f->pos);
		return 1;
	case KEY_HOME:
	case CTRL('a'):
		f->pos = 0;
		return 1;
	case KEY_END:
	case CTRL('e'):
		f->pos = f->len;
		return 1;
	case KEY_BACKSPACE:
	case CTRL('h'):
	case 127:
		if (f->pos > 0)
			cut(f, prev_char(f, f->pos), f->pos);
		return 1;
	case KEY_DC:
	case CTRL('d'):
		if (f->pos < f->len)
			cut(f, f->pos, next_char(f, f->pos));
		return 1;
	case CTRL('u'):
		cut(f, 0, f->pos);
		return 1;
	case CTRL('k'):
		f->buf[f->pos] = '\0';
		f->len = f->pos;
		return 1;
	}
	/* Printable bytes, including those of UTF-8 characters, go in as typed. */
	if (key >= 0x20 && key <= 0xff && key != 127) {
		if (f->len + 1 >= sizeof f->buf)
			return 1;
		memmove(f->buf + f->pos + 1, f->buf + f->pos, f->len - f->pos + 1);
		f->buf[f->pos++] = (char)key;
		f->len++;
		return 1;
	}
	return 0;
}
