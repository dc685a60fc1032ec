/* key-list.h - the case-file key reference as text (engine only). */
#ifndef MRLG_KEY_LIST_H
#define MRLG_KEY_LIST_H

#include <stdio.h>

/* Every case-file key, tab-separated: key, unit, default, minimum, maximum, help. */
void key_list(FILE *fp);

#endif
