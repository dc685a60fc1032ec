#!/bin/sh
# test-survey-plot.sh - mrlg-survey-plot: the histograms of mrlg-survey
# --stats --histogram as a PNG read back (its size in pixels from the panels
# and the resolution, ink on it) and as a PDF read back with pdftotext (the
# columns, their units, the count axis); bad input refused with file:line
# and nothing written.
. "${top_srcdir:-$(dirname "$0")/..}/tests/tap.sh"

survey="$top_builddir/render/mrlg-survey"
plot="$top_builddir/render/mrlg-survey-plot"
py=/usr/bin/python3
png_info() { $py "$top_srcdir/tests/report-read.py" png-info "$1"; }

"$survey" -q --vary 'impact.Vsink=truncnormal(2.0 m/s, 0.4 m/s, 1 m/s, 3.2 m/s)' \
    --vary 'impact.mp=uniform(430, 520 kg)' --samples 200 -o "$work/s.csv"
"$survey" --stats --histogram "$work/h.csv" --bins 20 "$work/s.csv" > /dev/null
check "the histogram CSV has 8 columns of 20 bins" test "$(wc -l < "$work/h.csv")" = 161

# The PNG: 2 panels a row, 4 rows for 8 columns; 483 pt wide and 190 pt a
# row at 150 dpi: 483 * 150 / 72 = 1006.25, 760 * 150 / 72 = 1583.3 pixels.
"$plot" -o "$work/h.png" "$work/h.csv"
set -- $(png_info "$work/h.png")
check "8 panels at 150 dpi: 1006 x 1583 pixels" test "$1 $2" = "1006 1583"
check "the PNG has ink on it ($3 pixels)" test "$3" -gt 20000
"$plot" -o "$work/n.png" --column load_factor --dpi 72 "$work/h.csv"
set -- $(png_info "$work/n.png")
check "--column load_factor --dpi 72: one panel, 483 x 190 pixels" test "$1 $2" = "483 190"
ink1=$3
"$plot" -o "$work/n2.png" --column load_factor --column peak_Fs --dpi 72 "$work/h.csv"
set -- $(png_info "$work/n2.png")
check "two columns side by side: 483 x 190 pixels, more ink than one" \
    test "$1 $2" = "483 190" -a "$3" -gt "$ink1"

# The PDF, read back as text: titles, axis labels with units, counts.
"$plot" -o "$work/h.pdf" --column load_factor --column impact.Vsink "$work/h.csv"
pdftotext "$work/h.pdf" "$work/h.txt"
check "PDF: the load-factor panel with its unit" grep -q 'load_factor / 1' "$work/h.txt"
check "PDF: the sink-speed panel in the unit typed" grep -q 'impact.Vsink / m/s' "$work/h.txt"
check "PDF: the count axis" grep -q 'landings' "$work/h.txt"
# The tallest bin's count sets the count axis: its top tick is at or above
# it, and below twice it (1-2-5 ticks).
"$plot" -o "$work/n.pdf" --column load_factor "$work/h.csv"
pdftotext "$work/n.pdf" "$work/n.txt"
top=$(awk -F, '$1 == "load_factor" && $6 > m { m = $6 } END { print m }' "$work/h.csv")
ticks=$(grep -E '^[0-9]+$' "$work/n.txt" | sort -n | tail -n 1)
check "PDF: the count axis reaches the tallest bin ($top landings; top tick $ticks)" \
    test "$ticks" -ge "$top" -a "$ticks" -lt $((2 * top))

# Bad input: nothing written, exit 1, the file and line named.
printf 'a,b,c\n' > "$work/bad1.csv"
"$plot" -o "$work/bad1.png" "$work/bad1.csv" 2> "$work/err1"
check "a file that is no histogram: exit 1" test $? = 1
check "... named at line 1, nothing written" sh -c "grep -q 'bad1.csv:1:' '$work/err1' && ! test -e '$work/bad1.png'"
{ head -n 3 "$work/h.csv"; echo 'impact.Vsink,m/s,3,1.0,x,2'; } > "$work/bad2.csv"
"$plot" -o "$work/bad2.png" "$work/bad2.csv" 2> "$work/err2"
check "a bad number at line 4: exit 1, named, nothing written" \
    sh -c "test $? = 1 && grep -q 'bad2.csv:4:' '$work/err2' && ! test -e '$work/bad2.png'"
{ head -n 2 "$work/h.csv"; sed -n 4p "$work/h.csv"; } > "$work/bad3.csv"
"$plot" -o "$work/bad3.png" "$work/bad3.csv" 2> "$work/err3"
check "a missing bin: refused at its line" grep -q 'bad3.csv:3:.*out of order' "$work/err3"
"$plot" -o "$work/x.png" --column nosuch "$work/h.csv" 2> "$work/err4"
check "an unknown --column: exit 1, nothing written" \
    sh -c "test $? = 1 && grep -q 'nosuch' '$work/err4' && ! test -e '$work/x.png'"
"$plot" -o "$work/nodir/h.png" "$work/h.csv" 2> "$work/err5"
check "an unwritable output: exit 1 with a message" sh -c "test $? = 1 && test -s '$work/err5'"
"$plot" -o "$work/d.png" --dpi 20 "$work/h.csv" 2> /dev/null
check "--dpi 20 (below 36): usage error 2, nothing written" sh -c "test $? = 2 && ! test -e '$work/d.png'"
if command -v ldd > /dev/null; then
	check "mrlg-survey still links no cairo" sh -c "! ldd '$survey' | grep -q cairo"
fi
done_testing
