/* zip-level.h - the deflate level of the workbook's zip and the PDF's streams.
 *
 * libxlsxwriter 1.1.4 has no option for it and deflates every part at zlib's
 * default level (6), a third of the XLSX lane's time on the review's 4 MB of
 * sheet XML; level 1 writes the same bytes of XML about twice as fast into a
 * zip some 18 % larger.  Cairo's PDF surface has none either: its page
 * streams at level 1 take the review's PDF from 263 to 294 KB and its drawing
 * lane from 119 to 100 ms of CPU.  zip_level_set() makes the deflate streams
 * opened after it (by libminizip through zlib's deflateInit2_, by cairo
 * through deflateInit_, which calls it) use a level of the caller's; zip-level.c defines deflateInit2_, which the dynamic linker finds
 * before zlib's and which hands every call on to zlib's own.  Where the
 * program is linked so that zlib's is found first, the level stays 6: the
 * workbook is the same, only slower to write. */
#ifndef MRLG_ZIP_LEVEL_H
#define MRLG_ZIP_LEVEL_H

/* From now on, deflate streams opened in this process use level (0 to 9;
 * -1: zlib's default, as before any call). */
void zip_level_set(int level);

#endif
