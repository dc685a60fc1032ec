/* history.c - undo and redo: a ring of whole cases. */
#include <config.h>

#include <stdlib.h>

#include "history.h"

int
history_init(struct tui_history *h)
{
	h->first = h->n = 0;
	h->e = calloc(TUI_HISTORY_MAX, sizeof *h->e);
	return h->e != NULL ? 0 : -1;
}

void
history_free(struct tui_history *h)
{
	free(h->e);
	h->e = NULL;
	h->first = h->n = 0;
}

void
history_push(struct tui_history *h, const struct mrlg_case *c, unsigned long gen)
{
	int slot;

	if (h->n == TUI_HISTORY_MAX) {
		h->first = (h->first + 1) % TUI_HISTORY_MAX;
		h->n--;
	}
	slot = (h->first + h->n) % TUI_HISTORY_MAX;
	h->e[slot].c = *c;
	h->e[slot].gen = gen;
	h->n++;
}

int
history_pop(struct tui_history *h, struct mrlg_case *c, unsigned long *gen)
{
	int slot;

	if (h->n == 0)
		return -1;
	h->n--;
	slot = (h->first + h->n) % TUI_HISTORY_MAX;
	*c = h->e[slot].c;
	*gen = h->e[slot].gen;
	return 0;
}

void
history_clear(struct tui_history *h)
{
	h->first = h->n = 0;
}
