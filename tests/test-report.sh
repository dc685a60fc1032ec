#!/bin/sh
# test-report.sh - mrlg-report's outputs read back: the PDF with poppler
# (page count, Tables 1 and 2 against --summary and --table 1, no blank page),
# the XLSX with openpyxl (sheets, header units, values against --summary), PNG
# sizes against --dpi, CSV headers and row counts, a sweep against single
# runs, batch runs, reproducible XLSX, exit codes, and the failures that must
# leave no file behind.
. "${top_srcdir:-$(dirname "$0")/..}/tests/tap.sh"

py=/usr/bin/python3
read_back="$py $top_srcdir/tests/report-read.py"
W=$work
for tool in pdfinfo pdftotext pdftoppm; do
	command -v "$tool" >/dev/null 2>&1 || { echo "1..0 # SKIP $tool not installed (poppler-utils)"; exit 0; }
done
"$py" -c 'import openpyxl' 2>/dev/null || { echo "1..0 # SKIP $py has no openpyxl (python3-openpyxl)"; exit 0; }

# no_leftovers DIR: no temporary file of ours is left in DIR.
no_leftovers() { ! ls -a "$1" | grep -q '^\..*\.[A-Za-z0-9]\{6\}$'; }

# expect RC 'MESSAGE PART' ARGS...: mrlg-report exits RC and says MESSAGE PART.
expect() {
	local want_rc=$1 want=$2 got rc; shift 2
	got=$("$report" "$@" 2>&1 >/dev/null); rc=$?
	case $got in
	*"$want"*) [ "$rc" = "$want_rc" ] && { ok "exit $rc, '$want': $*"; return; } ;;
	esac
	not_ok "want exit $want_rc and '$want', got exit $rc and '$got': $*"
}

"$report" --summary > "$W/summary.txt"
"$report" --table 1 > "$W/table1.txt"
# Table 1 shows the values used where the case leaves them to the flow.
check "Table 1: soft.L as used, 3120 N from impact.L" grep -Eq '^soft\.L +3120 N +from impact\.L' "$W/table1.txt"
check "Table 1: sizing.Q_max as used, from the preliminary impact" \
    grep -Eq '^sizing\.Q_max +Qmax +0\.002006[0-9]* m3/s +from the preliminary impact' "$W/table1.txt"
check "Table 1: sizing.dP_target as used, 12.44 MPa" \
    grep -Eq '^sizing\.dP_target +ΔPmax +12\.44[0-9]* MPa +from the preliminary impact' "$W/table1.txt"
check "Table 1: strut.stroke as used, 122.7 mm from the volumes" \
    grep -Eq '^strut\.stroke +smax +122\.[67][0-9]* mm +from the gas and chamber-2 volumes' "$W/table1.txt"
check "Table 1: the tyre constant in N/m^r, 8e+06" grep -Eq '^impact\.c +c +8e\+06 N/m\^r' "$W/table1.txt"
# The option table: --help lists the names of the figure and CSV tables.
check "--help: the figures by name, from the figure table" sh -c \
    "'$report' --help | grep -q -- '--figure N .*one figure only: 7, 8, 9, 10, 11, envelope, gain, drives, coil, failsafe or cert'"
check "--help: the PNG resolution range, 36-1200" sh -c "'$report' --help | grep -q -- '--dpi N .*36-1200'"

# ---- the PDF ----
check "the review PDF is written" "$report" -q -o "$W/r.pdf"
pages=$(pdfinfo "$W/r.pdf" | awk '/^Pages:/ { print $2 }')
# cover, Table 1 (5 pages), Table 2, Figures 7-11, the envelope's 4, fail-safe, requirements
check "the PDF has 18 pages (got $pages)" [ "$pages" = 18 ]
check "the PDF is A4" sh -c "pdfinfo '$W/r.pdf' | grep -q 'Page size: *595.* x 842'"
pdftotext -layout "$W/r.pdf" "$W/r.txt"
for want in "Table 1:" "Table 2:" "Figure 7:" "Figure 8:" "Figure 9:" "Figure 10:" \
    "Figure 11:" "Fail-safe case:" "Requirements" "Checks of the computation" "Input hash (SHA-256)"; do
	check "the PDF shows '$want'" grep -q "$want" "$W/r.txt"
done

check "the PDF's Figure 7 names the round gaps 0.50, 0.57, 0.65 mm and the tuned one" sh -c \
    "grep -q 'h = 0.50 mm: peak' '$W/r.txt' && grep -q 'h = 0.65 mm: peak' '$W/r.txt' && grep -q ', tuned: peak' '$W/r.txt'"

# Table 2: the value on each row is --summary's, converted and to 4 digits.
t2() { # t2 'LABEL' KEY SCALE
	local label=$1 key=$2 scale=$3 want line
	want=$(awk -F'\t' -v k="$key" -v s="$scale" '$1 == k { printf "%.4g", $2 * s }' "$W/summary.txt")
	line=$(grep -m1 "^ *$label " "$W/r.txt")
	case " $line " in
	*" $want "*) ok "Table 2 '$label' shows $want ($key)" ;;
	*) not_ok "Table 2 '$label': want $want ($key), line is '$line'" ;;
	esac
}
t2 "Length of 1 valve (stage)" valve.stage_length 1000
t2 "Stage number" valve.stages 1
t2 "Wrap number" valve.wraps 1
t2 "Valve gap height" valve.gap 1000
t2 "Bobbin core radius" valve.ta 1000
t2 "Flange height" valve.tb 1000
t2 "Mean valve diameter" valve.d 1000
t2 "Number of turns per stage" valve.turns 1
t2 "Dimensionless valve length" valve.alpha 1
t2 "Flux density in the steel" valve.Bs 1
t2 "Current to achieve" valve.current 1
t2 "Power to achieve" valve.power 1
t2 "Control ratio" valve.control_ratio 1
t2 "Reynolds number" valve.reynolds 1
t2 "Time constant" valve.time_constant 1000
check "Table 2 says whether Bs meets its limit" sh -c "grep 'Flux density in the steel' '$W/r.txt' | grep -q ' met'"

# Table 1: each numeric input of --table 1 on its own line of the PDF, beside its help text.
t1() { # t1 KEY 'HELP START'
	local key=$1 help=$2 want line
	want=$(awk -v k="$key" '$1 == k { print $3 }' "$W/table1.txt")
	line=$(grep -m1 "$help" "$W/r.txt")
	case " $line " in
	*" $want "*) ok "Table 1 $key shows $want" ;;
	*) not_ok "Table 1 $key: want $want, line is '$line'" ;;
	esac
}
t1 strut.Pa0 "initial gas pressure"
t1 strut.va0 "initial gas volume"
t1 strut.a2i "inner area of the inner"
t1 impact.mp "drop mass (Table 1)"
t1 impact.Vsink "sink velocity (Table 1)"
t1 fluid.tau_y_max "maximum yield stress"
t1 valve.l "constrained total valve length"
t1 valve.D "constrained valve diameter"

# Every page renders to an image with ink on it.
pdftoppm -r 30 -png "$W/r.pdf" "$W/page"
blank=0
for p in "$W"/page-*.png; do
	set -- $($read_back png-info "$p")
	[ "${3:-0}" -gt 500 ] || { blank=$((blank + 1)); echo "# blank: $p ($*)"; }
done
check "all $pages pages render and none is blank" [ "$blank" = 0 -a "$(ls "$W"/page-*.png | wc -l)" = "$pages" ]

# ---- the XLSX ----
check "the workbook is written" "$report" -q -o "$W/r.xlsx"
# The workbook is read once; each answer is a file of $X.
X="$W/xlsx"; mkdir "$X"
$read_back xlsx-read "$W/r.xlsx" "$X" sheets "header:Figure 8" "header:Impact metrics" \
    "header:TS 6 Worst final" summary table2 "rows:Figure 8" "cell:Figure 8!N2" \
    "cell:Table 2!C2" requirements "cell:TS 6 Worst final!F100" \
    "cell:Impact metrics!G2" "cell:Impact metrics!G3" "cell:Impact metrics!G4" \
    "cell:Impact metrics!G5" "cell:Impact metrics!A3"
sheets=$(tr '\n' '|' < "$X/sheets")
for s in Review Summary "Table 1" "Table 2" "Figure 7" "Figure 8" "Impact metrics" Requirements \
    "TS 6 Worst final" "TS 13 Failsafe"; do
	case "|$sheets" in *"|$s|"*) ok "sheet '$s'" ;; *) not_ok "no sheet '$s' in $sheets" ;; esac
done
hdr=$(tr '\n' '|' < "$X/header:Figure 8")
for h in "gap h (mm)" "Bs (T)" "current I (A)" "time constant (ms)" "dPmax (MPa)"; do
	case "|$hdr" in *"|$h|"*) ok "Figure 8 header '$h'" ;; *) not_ok "Figure 8 header '$h' not in $hdr" ;; esac
done
hdr=$(tr '\n' '|' < "$X/header:Impact metrics")
case "$hdr" in *"Fs max (kN)"*"stroke max (mm)"*) ok "impact metrics headers carry units" ;; *) not_ok "impact metric headers: $hdr" ;; esac
hdr=$(tr '\n' '|' < "$X/header:TS 6 Worst final")
case "$hdr" in "t (s)|"*"Fs (kN)"*) ok "time-series headers carry units" ;; *) not_ok "time-series headers: $hdr" ;; esac
cp "$X/summary" "$W/xsummary.txt"
check "the Summary sheet equals --summary to its printed precision" cmp -s "$W/summary.txt" "$W/xsummary.txt" \
	|| diff "$W/summary.txt" "$W/xsummary.txt" | sed 's/^/# /' | head -5
cp "$X/table2" "$W/xt2.txt"
bad=$(awk -F'\t' 'NR == FNR { s[$1] = $2; next }
	{ k = $1; sc = 1; if ($1 ~ /gap|\.ta|\.tb|\.wc|\.d$|\.D$|stage_length/) sc = 1000;
	  if ($1 ~ /dp/) sc = 1e-6; if ($1 ~ /time_constant/) sc = 1000;
	  if (sprintf("%.4g", s[k] * sc) != $2) print k }' "$W/summary.txt" "$W/xt2.txt")
check "Table 2 sheet values equal --summary ($(wc -l < "$W/xt2.txt") rows${bad:+; differ: $bad})" [ -z "$bad" ]
fig8_rows=$(cat "$X/rows:Figure 8")
check "the Figure 8 sheet has gaps x stages x wraps = 2 x 4 x 13 rows (got $fig8_rows)" [ "$fig8_rows" = 104 ]
charts=$(unzip -l "$W/r.xlsx" | grep -c 'xl/charts/chart[0-9]*\.xml')
check "native charts: 6 for Figure 8, 1 for Figure 9, 2 each for Figures 7 and 10 and the fail-safe case, 4 for Figure 11 (got $charts)" [ "$charts" = 17 ]
# Figure 7's runs (the Impact metrics sheet's gap column, mm): the round gaps
# of the paper about the tuned one, 0.50, 0.57, 0.65 mm with the tuned gap
# (--summary's prelim.gap) in its place between 0.50 and 0.57.
tuned=$(awk -F'\t' '$1 == "prelim.gap" { printf "%.6g", $2 * 1000 }' "$W/summary.txt")
gaps=$(for c in G2 G3 G4 G5; do cut -f1 "$X/cell:Impact metrics!$c"; done |
	awk '{ printf "%s%.6g", (NR > 1 ? " " : ""), $1 }')
check "Figure 7 gaps in the workbook: 0.5 $tuned 0.57 0.65 mm (got $gaps)" [ "$gaps" = "0.5 $tuned 0.57 0.65" ]
check "Figure 7's tuned run is named so ($(cut -f1 "$X/cell:Impact metrics!A3"))" \
    grep -q "^preliminary, tuned h = " "$X/cell:Impact metrics!A3"
set -- $(cat "$X/cell:Figure 8!N2")
check "Figure 8 control ratio is a formula ($1) with its cached value ($2)" \
	sh -c "[ '$1' = '=L2/M2' ] && awk 'BEGIN { exit !($2 > 1) }'"
cell=$(cat "$X/cell:Table 2!C2")
tab=$(printf '\t'); f=${cell%%"$tab"*}; v=${cell#*"$tab"}
case "$f|$v" in
"='Table 1'!D"*"|15"|"='Table 1'!D"*"|15.0") ok "Table 2 stage length is a formula over Table 1 ($f) cached as $v mm" ;;
*) not_ok "Table 2 stage length: formula '$f', cached '$v'" ;;
esac
# Time series to the 7 significant digits the integration gives them: the
# cell is the engine's value (--series, in N) rounded, and says so.
"$report" -q --series "$W/ts.csv"
set -- $(cat "$X/cell:TS 6 Worst final!F100")
fs=$(awk -F, 'NR == 100 { printf "%.7g", $(NF - 7) / 1000 }' "$W/ts.csv")	# Fs, counted from the end: the case name holds a comma
check "a time-series cell (Fs $1 kN) is the engine's $fs kN to 7 digits" \
	awk -v a="$1" -v b="$fs" 'BEGIN { exit !(a == b && length(a) <= 9) }'
check "the time-series sheet says its values are rounded to 7 digits" \
	grep -q "rounded to 7 significant digits" "$X/header:TS 6 Worst final"
# As written: the series' 7 digits, not %.16G's noise after them (render/
# xlsx-cells.c), and the summary's values to all their 16 or 17.
ts_digits=$($read_back xlsx-digits "$W/r.xlsx" "TS 6 Worst final")
check "the time-series cells are written with at most 7 significant digits (most: $ts_digits)" \
	[ "$ts_digits" -le 7 ]
sum_digits=$($read_back xlsx-digits "$W/r.xlsx" Summary)
check "the Summary's cells keep their full precision (most: $sum_digits digits)" \
	[ "$sum_digits" -ge 16 ]
# PDF and XLSX at once: the tables are written by a second process while the
# PDF is drawn; the workbook is the same, a failing lane fails the run.
"$report" -q -o "$W/lanes.pdf" -o "$W/lanes.xlsx"
check "PDF + XLSX together: the same workbook as XLSX alone" cmp -s "$W/r.xlsx" "$W/lanes.xlsx"
check "PDF + XLSX together: the PDF has its $pages pages" \
	sh -c "pdfinfo '$W/lanes.pdf' | grep -q '^Pages: *$pages\$'"
# The lanes, the fonts loaded beside the engine and the PDF's deflate level
# change when the work is done, not what is drawn: the PDF drawn beside the
# workbook is the PDF drawn alone, byte for byte (at a fixed date).
SOURCE_DATE_EPOCH=1700000000 "$report" -q -o "$W/alone.pdf"
SOURCE_DATE_EPOCH=1700000000 "$report" -q -o "$W/lanes4.pdf" -o "$W/lanes4.xlsx"
check "PDF + XLSX together: the same PDF as PDF alone, byte for byte" \
	cmp -s "$W/alone.pdf" "$W/lanes4.pdf"
# A case's files appear together or not at all (issue 14): a failing lane
# leaves no file of the other lane either.
expect 2 "no/such/dir" -q -o "$W/lanes2.pdf" -o "$W/no/such/dir/x.xlsx"
check "a failing XLSX lane: the PDF lane's file is not put in place either" test ! -e "$W/lanes2.pdf"
expect 2 "no/such/dir" -q -o "$W/no/such/dir/x.pdf" -o "$W/lanes3.xlsx"
check "a failing PDF lane: the XLSX lane's file is not put in place either" test ! -e "$W/lanes3.xlsx"
check "failing lanes: no temporary file left" sh -c "! ls -A '$W' | grep -q '^\\.lanes'"
SOURCE_DATE_EPOCH= "$report" -q -o "$W/again.xlsx"
check "the same case gives the same XLSX, byte for byte" cmp -s "$W/r.xlsx" "$W/again.xlsx"

# ---- PNG ----
"$report" -q -o "$W/f72.png" --figure 8 --dpi 72
"$report" -q -o "$W/f144.png" --figure 8 --dpi 144
set -- $($read_back png-info "$W/f72.png"); w72=$1 h72=$2
set -- $($read_back png-info "$W/f144.png"); w144=$1 h144=$2
check "PNG at 72 dpi is the figure's size in points (${w72}x$h72)" [ "$w72" = 483 -a "$h72" = 640 ]
check "PNG at 144 dpi is twice as large (${w144}x$h144)" [ "$w144" = 966 -a "$h144" = 1280 ]
"$report" -q -o "$W/all.png"
check "without --figure, one PNG per figure" sh -c "ls '$W'/all-7.png '$W'/all-8.png '$W'/all-9.png '$W'/all-10.png '$W'/all-11.png '$W'/all-failsafe.png >/dev/null"

# ---- CSV ----
"$report" -q -o "$W/t.csv"
check "CSV summary: header and one row per result" \
	[ "$(head -n1 "$W/t-summary.csv")" = "key,quantity,value,unit" -a "$(($(wc -l < "$W/t-summary.csv") - 1))" = "$(wc -l < "$W/summary.txt")" ]
nkeys=$(($(wc -l < "$W/table1.txt") - 3))
check "CSV Table 1: one row per case key ($nkeys)" [ "$(($(wc -l < "$W/t-table1.csv") - 1))" = "$nkeys" ]
check "CSV Figure 8: header with units and 104 rows" \
	sh -c "head -n1 '$W/t-fig8.csv' | grep -q '^gap h (mm),stages n,wraps,feasible,Bs (T),' && [ \$((\$(wc -l < '$W/t-fig8.csv') - 1)) = 104 ]"
check "CSV metrics: one row per impact (13)" [ "$(($(wc -l < "$W/t-metrics.csv") - 1))" = 13 ]
check "CSV: the shortest text that reads back (gap 0.57, not 0.56999999999999995)" \
    [ "$(sed -n 2p "$W/t-fig8.csv" | cut -d, -f1)" = 0.57 ]
check "CSV series: header with units" sh -c "head -n1 '$W/t-series.csv' | grep -q '^case,t (s),zp (m),'"

# ---- sweeps ----
"$report" -q --sweep valve.h=0.58mm:0.6mm:0.01mm -o "$W/sweep.csv"
check "a 3-point sweep has a header and 3 rows" [ "$(wc -l < "$W/sweep.csv")" = 4 ]
col=$(head -n1 "$W/sweep.csv" | tr ',' '\n' | grep -n '^valve.dp_max (Pa)$' | cut -d: -f1)
for i in 0 1 2; do
	h=$(awk -v i=$i 'BEGIN { printf "%.2f", 0.58 + 0.01 * i }')
	want=$("$report" --summary --set valve.h=${h}mm | awk -F'\t' '$1 == "valve.dp_max" { print $2 }')
	got=$(awk -F, -v r=$((i + 2)) -v c="$col" 'NR == r { printf "%.6g", $c }' "$W/sweep.csv")
	check "sweep row h = $h mm: valve.dp_max $got equals the single run's $want" [ "$got" = "$want" ]
done
check "a sweep shows the swept values in the unit typed: valve.h (mm) 0.58 0.59 0.6" \
	[ "$(cut -d, -f1 "$W/sweep.csv" | tr '\n' ' ')" = "valve.h (mm) 0.58 0.59 0.6 " ]
# The cap is judged on the point count, slack included: exactly 1000 points
# run (on every core), 1001 are refused.
# The columns are every key a point gives: a certification case's drop cases
# and the chosen design among them, each equal to the single run's.
f23="$top_srcdir/templates/far23-example.ini"
"$report" -q --sweep valve.h=0.55mm:0.59mm:0.04mm -o "$W/sweep23.csv" "$f23"
for key in cert.limit.load_factor final.peak_force sizing.gap; do
	col=$(head -n1 "$W/sweep23.csv" | tr ',' '\n' | grep -n "^$key (" | cut -d: -f1)
	i=0
	for h in 0.55 0.59; do
		want=$("$report" --summary --set valve.h=${h}mm "$f23" | awk -v k="$key" '$1 == k { print $2 }')
		got=$(awk -F, -v r=$((i + 2)) -v c="${col:-0}" 'NR == r && c > 0 { printf "%.6g", $c }' "$W/sweep23.csv")
		check "FAR 23 sweep h = $h mm: $key '$got' equals the single run's '$want'" [ -n "$want" ] && [ "$got" = "$want" ]
		i=$((i + 1))
	done
done
"$report" -q --sweep 'valve.h=0.5mm:1.499mm:0.001mm' -o "$W/sweep1000.csv"; rc=$?
check "a sweep of exactly 1000 points runs (exit $rc)" [ "$rc" = 0 ] && \
	[ "$(wc -l < "$W/sweep1000.csv")" = 1001 ] && \
	[ "$(tail -n 1 "$W/sweep1000.csv" | cut -d, -f1)" = 1.499 ]
msg=$("$report" -q --sweep 'valve.h=0.5mm:1.5mm:0.001mm' 2>&1 > /dev/null)
check "1001 points are refused: $msg" [ "$msg" = "mrlg-report: --sweep valve.h: more than 1000 points" ]
"$report" -q --sweep valve.stages=1:4:1 -o "$W/stages.xlsx"
check "an integer sweep to XLSX has 4 rows" [ "$($read_back xlsx-rows "$W/stages.xlsx" Sweep)" = 4 ]

# ---- batch runs ----
cp "$template" "$W/a.ini"; cp "$template" "$W/b.ini"
check "two cases into a directory" "$report" -q --format pdf,xlsx -o "$W/out/" "$W/a.ini" "$W/b.ini"
check "one PDF and one workbook per case" sh -c "ls '$W/out/a.pdf' '$W/out/a.xlsx' '$W/out/b.pdf' '$W/out/b.xlsx' >/dev/null"
check "no temporary files left in the directory" no_leftovers "$W/out"

# ---- exit codes and failures ----
verdicts=$(sort -u "$X/requirements" | tr '\n' '|')
check "the built-in case's requirements hold no 'not met' ($verdicts)" sh -c "case '|$verdicts' in *'|requirement not met|'*) exit 1;; esac"
check "the I-23's coil current is conditional, not met ($verdicts)" sh -c "case '|$verdicts' in *'|requirement conditional|'*) exit 0;; esac; exit 1"
"$report" -q --check -o "$W/c.pdf"; rc=$?
check "--check exits 0 when every requirement is met (advisories aside)" [ "$rc" = 0 ]
"$report" -q --check --set limits.Bs_max=1.1T -o "$W/c.pdf"; rc=$?
check "--check exits 3 when a requirement is not met (Bs over a 1.1 T limit)" [ "$rc" = 3 ]
# --series: the worst case's time series alone, with units in the header.
"$report" -q --series "$W/worst.csv"
check "--series: header with units" sh -c "head -1 '$W/worst.csv' | grep -q '^case,t (s),zp (m),zw (m),stroke (m),stroke rate (m/s),Fs (N),Ft (N),P1 (Pa),P2 (Pa),dP (Pa),Q (m3/s),acceleration (m/s2),Re (-)\$'"
check "--series: one run only, the worst case" sh -c "[ \$(tail -n +2 '$W/worst.csv' | cut -d, -f1 | sort -u | wc -l) = 1 ] && [ \$(wc -l < '$W/worst.csv') -gt 100 ]"
# The summary prints 6 significant digits: no row may pass the peak by more
# than half a unit of the last (5e-6 of it).
peak=$("$report" --summary | awk -F'\t' '$1 == "worst.peak_force" { print $2 }')
check "--series: its largest Fs is the summary's worst.peak_force ($peak N) to 0.5 %" awk -F, -v p="$peak" \
    'NR > 2 { f = $(NF - 7); if (f > m) m = f } END { exit !(m > 0 && m <= p * 1.000005 && m > 0.995 * p) }' "$W/worst.csv"
expect 1 "valve.h: 12 wraps, 3 stages: Eq. 6a has no positive root" --summary --set valve.h=20mm
expect 1 "--dpi 2000: expected a whole number from 36 to 1200" -o "$W/x.png" --dpi 2000
expect 1 "unknown extension" -o "$W/r.doc"
expect 1 "--figure needs a .png or .pdf output" --figure 8 -o "$W/r.xlsx"
expect 1 "--data needs a .csv output" --data fig8 -o "$W/r.xlsx"
expect 1 "valve.hh: unknown key" -o "$W/x.pdf" --set valve.hh=1mm
expect 1 "unit 'kg' cannot be converted to m" -o "$W/x.pdf" --set valve.h=5kg
expect 1 "--sweep valve.h: STEP: unit 'kg'" --sweep valve.h=0.5mm:0.6mm:1kg
expect 1 "need a directory" -o "$W/x.pdf" "$W/a.ini" "$W/b.ini"
expect 1 "--dpi 5" -o "$W/x.png" --dpi 5
mkdir -p "$W/other"; cp "$template" "$W/other/a.ini"
expect 1 "would write the same files" -o "$W/same/" "$W/a.ini" "$W/other/a.ini"
check "--table 2 and the PDF's Table 2 agree on the current" \
	sh -c "'$report' --table 2 | grep -q '^Current to achieve.* $(awk -F'\t' '$1 == "valve.current" { printf "%.4g", $2 }' "$W/summary.txt") '"
check "nothing written for invalid arguments" [ ! -e "$W/x.pdf" -a ! -e "$W/r.doc" ]
: > "$W/plain"
expect 2 "cannot create a file in $W/plain" -o "$W/plain/r.pdf"
expect 2 "cannot create a file in $W/nodir" -o "$W/nodir/r.pdf"
expect 2 "No space left on device" --format pdf -o /dev/full
expect 2 "No space left on device" --format csv --data summary -o /dev/full
check "/dev/full is still a character device" [ -c /dev/full ]
echo old > "$W/keep.pdf"
expect 1 "valve.h: unit" -o "$W/keep.pdf" --set valve.h=5kg
check "a failed run leaves the old file as it was" [ "$(cat "$W/keep.pdf")" = old ]
check "no temporary files left after the failures" no_leftovers "$W"
check "--format csv to /dev/stdout writes to the pipe" \
	sh -c "'$report' -q --format csv --data table2 -o /dev/stdout | head -n1 | grep -q '^parameter,symbol,value,unit,limit,status'"

# An interrupted batch: the reviews written are whole, the rest not begun,
# and no temporary file is left.
mkdir "$W/many"
for i in $(seq 1 40); do cp "$template" "$W/many/c$i.ini"; done
"$report" -q --format pdf,xlsx -o "$W/done/" "$W"/many/c*.ini &
pid=$!
sleep 1
kill -INT $pid
wait $pid; rc=$?
check "an interrupted run dies of SIGINT (status $rc)" [ "$rc" = 130 ]
n=$(ls "$W/done" | grep -c '\.pdf$')
check "an interrupted run stops early ($n of 40 reviews)" [ "$n" -lt 40 ]
whole=1
for f in "$W"/done/*.pdf; do [ -e "$f" ] || continue; pdfinfo "$f" >/dev/null 2>&1 || whole=0; done
check "every PDF an interrupted run left is whole" [ "$whole" = 1 ]
check "an interrupted run leaves no temporary file" no_leftovers "$W/done"
done_testing
