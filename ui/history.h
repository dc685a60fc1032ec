/* history.h - the undo and redo stacks of mrlg-tui: whole cases, with the
 * identity of each state so that undoing back to the saved state counts as
 * unmodified. */
#ifndef MRLG_HISTORY_H
#define MRLG_HISTORY_H

#include "case.h"

#define TUI_HISTORY_MAX 200	/* states kept; the oldest is dropped */

struct tui_history_entry {
	struct mrlg_case c;
	unsigned long gen;
};

struct tui_history {
	struct tui_history_entry *e;	/* a ring of TUI_HISTORY_MAX, owned */
	int first, n;
};

/* An empty history; 0, or -1 when out of memory. */
int history_init(struct tui_history *h);

void history_free(struct tui_history *h);

/* Push state (c, gen), dropping the oldest when full. */
void history_push(struct tui_history *h, const struct mrlg_case *c, unsigned long gen);

/* Pop the newest state into (c, gen); 0, or -1 if the history is empty. */
int history_pop(struct tui_history *h, struct mrlg_case *c, unsigned long *gen);

/* Forget every state. */
void history_clear(struct tui_history *h);

#endif
