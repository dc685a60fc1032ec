/* keys.c - print the case-file key reference (render/key-list.c) for the
 * generation of mrlg-case(5); a build tool, not installed. */
#include <config.h>

#include <stdio.h>

#include "key-list.h"

int
main(void)
{
	key_list(stdout);
	return fflush(stdout) == 0 && !ferror(stdout) ? 0 : 1;
}
