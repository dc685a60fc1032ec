/* xlsx-envelope.h - the landing envelope's sheets of the review workbook:
 * every point under every strategy, and the coil-speed study. */
#ifndef MRLG_XLSX_ENVELOPE_H
#define MRLG_XLSX_ENVELOPE_H

#include "run.h"
#include "xlsx-book.h"

/* The sheets "Envelope" and "Coil speed" of r, when its flow ran the
 * envelope (nothing otherwise): the same rows and columns as
 * --data envelope and --data coil_speed. */
void xlsx_sheets_envelope(struct book *b, const struct report_run *r);

#endif
