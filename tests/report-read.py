#!/usr/bin/python3
"""report-read.py - read back what mrlg-report wrote, for test-report.sh.

  report-read.py png-info FILE        "WIDTH HEIGHT INK": pixels that are not white
  report-read.py xlsx-sheets FILE     the sheet names, one a line
  report-read.py xlsx-header FILE SHEET   the header row, one cell a line
  report-read.py xlsx-summary FILE    "key<TAB>value<TAB>unit" of the Summary sheet, %.6g
  report-read.py xlsx-table2 FILE     "summary key<TAB>value" of the Table 2 sheet, %.4g
  report-read.py xlsx-rows FILE SHEET the number of rows below the header
  report-read.py xlsx-requirements FILE   kind and verdict of each Requirements row
  report-read.py xlsx-cell FILE SHEET CELL   "formula<TAB>cached value" of a cell
  report-read.py xlsx-digits FILE SHEET   the most significant digits of a number
      cell of the sheet, as its XML writes them
  report-read.py xlsx-read FILE DIR QUERY...  the workbook read once, each query's
      answer written to DIR/QUERY: "sheets", "header:SHEET", "rows:SHEET",
      "summary", "table2", "requirements", "cell:SHEET!CELL" (as the commands above)

Only the standard library for PNG (zlib); openpyxl (Debian python3-openpyxl)
for XLSX, as a spreadsheet user would read it."""
import struct
import sys
import zlib


def png_info(path):
    with open(path, 'rb') as f:
        data = f.read()
    assert data[:8] == b'\x89PNG\r\n\x1a\n', 'not a PNG'
    pos, idat, bpp = 8, b'', 4
    w = h = 0
    while pos < len(data):
        n, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b'IHDR':
            w, h, depth, ctype = struct.unpack('>IIBB', body[:10])
            bpp = {2: 3, 6: 4, 0: 1, 4: 2}[ctype] * depth // 8
        elif kind == b'IDAT':
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = w * bpp
    prev = bytearray(stride)
    ink = 0
    for y in range(h):
        ft = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if ft == 1:
                line[i] = (line[i] + a) & 255
            elif ft == 2:
                line[i] = (line[i] + b) & 255
            elif ft == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif ft == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pr = a if pa <= pb and pa <= pc else b if pb <= pc else c
                line[i] = (line[i] + pr) & 255
        for x in range(0, stride, bpp):
            if any(v < 250 for v in line[x:x + min(bpp, 3)]):
                ink += 1
        prev = line
    print(w, h, ink)


def book(path):
    import openpyxl
    return openpyxl.load_workbook(path)


def answer(wb, cached, cmd, args, out):
    """Write the answer to one query (a command and its arguments) to out."""
    if cmd == 'xlsx-sheets':
        out.write('\n'.join(wb.sheetnames) + '\n')
    elif cmd == 'xlsx-header':
        for c in wb[args[0]][1]:
            out.write('%s\n' % c.value)
    elif cmd == 'xlsx-rows':
        out.write('%d\n' % (wb[args[0]].max_row - 1))
    elif cmd == 'xlsx-summary':
        for row in wb['Summary'].iter_rows(min_row=2, values_only=True):
            out.write('%s\t%.6g\t%s\n' % (row[0], row[2], row[3] if row[3] != '-' else '1'))
    elif cmd == 'xlsx-table2':
        ws = wb['Table 2']
        for row in ws.iter_rows(min_row=2, values_only=True):
            v = row[2]
            if isinstance(v, str):      # a formula: openpyxl gives its text
                continue
            out.write('%s\t%.4g\n' % (row[6], v))
    elif cmd == 'xlsx-cell':
        out.write('%s\t%s\n' % (wb[args[0]][args[1]].value, cached()[args[0]][args[1]].value))
    elif cmd == 'xlsx-requirements':
        for row in wb['Requirements'].iter_rows(min_row=2, values_only=True):
            out.write('%s %s\n' % (row[1], row[8]))
    else:
        raise SystemExit('report-read.py: unknown query ' + cmd)


def cached_book(path):
    """The workbook with cached formula values, loaded on first use."""
    memo = []

    def get():
        if not memo:
            import openpyxl
            memo.append(openpyxl.load_workbook(path, data_only=True))
        return memo[0]
    return get


def read_queries(path, outdir):
    """xlsx-read: one load of the workbook for every query of the command line."""
    import os
    wb, cached = book(path), cached_book(path)
    for q in sys.argv[4:]:
        cmd, _, arg = q.partition(':')
        args = arg.rsplit('!', 1) if cmd == 'cell' else ([arg] if arg else [])
        with open(os.path.join(outdir, q.replace('/', '_')), 'w') as out:
            answer(wb, cached, 'xlsx-' + cmd, args, out)


def xlsx_digits(path, sheet):
    """The most significant digits of a number cell of sheet, as written."""
    import re
    import zipfile
    z = zipfile.ZipFile(path)
    rid = re.search(r'<sheet name="%s" sheetId="\d+" r:id="(\w+)"' % re.escape(sheet),
                    z.read('xl/workbook.xml').decode()).group(1)
    part = re.search(r'Id="%s" Type="[^"]*" Target="([^"]+)"' % rid,
                     z.read('xl/_rels/workbook.xml.rels').decode()).group(1)
    xml = z.read('xl/' + part).decode()
    most = 0
    for v in re.findall(r'<c r="[A-Z]+\d+"(?: s="\d+")?><v>([^<]*)</v>', xml):
        mantissa = re.sub(r'[eE].*', '', v).replace('-', '').replace('.', '')
        most = max(most, len(mantissa.strip('0')))
    print(most)


def main():
    cmd, path = sys.argv[1], sys.argv[2]
    if cmd == 'png-info':
        png_info(path)
    elif cmd == 'xlsx-digits':
        xlsx_digits(path, sys.argv[3])
    elif cmd == 'xlsx-read':
        read_queries(path, sys.argv[3])
    else:
        answer(book(path), cached_book(path), cmd, sys.argv[3:], sys.stdout)


main()
