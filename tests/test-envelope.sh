#!/bin/sh
# test-envelope.sh - the landing envelope's outputs (issue 10 §3) read back:
# the --data envelope and coil_speed CSV tables (headers with units, one row
# per point and strategy), the envelope.* summary keys recomputed by hand
# from the CSV's peak forces, the XLSX's Envelope and Coil speed sheets
# against the CSV (openpyxl), and the PDF's envelope pages (pdftotext).
. "${top_srcdir:-$(dirname "$0")/..}/tests/tap.sh"

py=/usr/bin/python3
W=$work
"$py" -c 'import openpyxl' 2>/dev/null || skip_all "$py has no openpyxl (python3-openpyxl)"

# A small grid keeps the test quick: 4 sink speeds x 3 drop masses.
small="--set envelope.n_vsink=4 --set envelope.n_mass=3"
# shellcheck disable=SC2086
"$report" -q $small -o "$W/e.csv" --data envelope
# shellcheck disable=SC2086
"$report" -q $small -o "$W/c.csv" --data coil_speed
# shellcheck disable=SC2086
"$report" -q $small -o "$W/s.csv" --data summary
# shellcheck disable=SC2086
"$report" -q $small -o "$W/r.xlsx"

# ---- the CSV ----
check "--data envelope: the header names every quantity with its unit" [ "$(head -n1 "$W/e.csv")" = \
    "strategy,Vsink (m/s),mp (kg),finished,bottomed,Fs max (kN),load factor (-),stroke max (mm),efficiency (-),I max (A),P coil (W),Re max (-),tau_y (kPa),gain (%)" ]
rows=$(($(wc -l < "$W/e.csv") - 1))
check "--data envelope: 4 x 3 points x 3 strategies = 36 rows (got $rows)" [ "$rows" = 36 ]
check "--data envelope: each point under constant, plateau and passive, in that order" sh -c \
    "[ \"\$(sed 1d '$W/e.csv' | cut -d, -f1 | paste -sd' ' | sed 's/constant plateau passive//g; s/ //g')\" = '' ]"
# column COL's distinct values, in order, each within 1e-12 of the list WANT
values_are() { # values_are COL 'WANT...'
	sed 1d "$W/e.csv" | cut -d, -f"$1" | sort -gu | awk -v want="$2" '
	    BEGIN { n = split(want, w, " ") }
	    { d = $1 - w[NR]; if (NR > n || d > 1e-12 * w[NR] || -d > 1e-12 * w[NR]) exit 1 }
	    END { exit NR != n }'
}
check "--data envelope: sink speeds 0.5 to 3 m/s in 4 steps (the default range)" \
    values_are 2 "0.5 1.333333333333333 2.166666666666667 3"
# impact.mp = 473 kg: 50 to 110 % of it.
check "--data envelope: drop masses 50, 80 and 110 % of impact.mp (236.5, 378.4, 520.3 kg)" \
    values_are 3 "236.5 378.4 520.3"
check "--data envelope: a run that did not finish shows no peak force (empty, not 0 or NaN)" sh -c \
    "! grep -qi 'nan\|inf' '$W/e.csv' && awk -F, 'NR > 1 && \$4 == 0 && \$6 != \"\" { exit 1 }' '$W/e.csv'"
check "--data coil_speed: header with units and the 7 factors on L" sh -c \
    "[ \"\$(head -n1 '$W/c.csv')\" = 'L factor (-),L/R (ms),finished,Fs max (kN),efficiency (-)' ] &&
     [ \"\$(sed 1d '$W/c.csv' | cut -d, -f1 | paste -sd' ')\" = '0 0.25 0.5 1 2 4 8' ]"
# L/R is proportional to the factor: the factor-1 row's time constant times each factor.
check "--data coil_speed: L/R is the factor times the coil's own time constant" awk -F, '
    NR > 1 { f[NR] = $1; t[NR] = $2; if ($1 == 1) t1 = $2 }
    END { for (i in f) { d = t[i] - f[i] * t1; if (d > 1e-9 || d < -1e-9) exit 1 } }' "$W/c.csv"

# ---- the summary keys: recomputed from the CSV's peak forces ----
sum() { awk -F, -v k="$1" '$1 == k { print $3 }' "$W/s.csv"; }
for k in envelope.gain_mean envelope.gain_worst control.plateau.peak_force control.plateau.efficiency \
    control.plateau.peak_current control.constant.peak_force control.passive.peak_force \
    control.passive.orifice_area envelope.points; do
	check "--summary has $k" [ -n "$(sum "$k")" ]
done
check "envelope.points is 12" [ "$(sum envelope.points)" = 12 ]
# Gain of strategy k at a point = 100 (Fs_passive - Fs_k) / Fs_passive where all
# three strategies finished; the best of constant and plateau; mean and least.
awk -F, 'NR > 1 {
	p = $2 "," $3; fs[p, $1] = $6; fin[p] += $4; pts[p] = 1 }
    END {
	for (p in pts) {
		if (fin[p] != 3) continue
		o = fs[p, "passive"]
		c = 100 * (o - fs[p, "constant"]) / o; l = 100 * (o - fs[p, "plateau"]) / o
		b = c > l ? c : l; s += b; n++
		if (n == 1 || b < w) w = b
	}
	printf "%d %.12g %.12g\n", n, s / n, w }' "$W/e.csv" > "$W/gains"
read -r n mean worst < "$W/gains"
close() { awk -v a="$1" -v b="$2" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-9 * (1 + (b < 0 ? -b : b))) }'; }
check "envelope.points_compared is the points where all three finished ($n)" [ "$(sum envelope.points_compared)" = "$n" ]
check "envelope.gain_mean = the mean of the best gains from the CSV ($mean %)" close "$(sum envelope.gain_mean)" "$mean"
check "envelope.gain_worst = the least best gain from the CSV ($worst %)" close "$(sum envelope.gain_worst)" "$worst"
# The largest plateau peak force over the finished runs.
pmax=$(awk -F, 'NR > 1 && $1 == "plateau" && $4 == 1 && (m == "" || $6 > m) { m = $6 } END { printf "%.17g\n", m * 1000 }' "$W/e.csv")
check "envelope.plateau.peak_force_max = the CSV's largest finished plateau peak ($pmax N)" \
    close "$(sum envelope.plateau.peak_force_max)" "$pmax"

# ---- the XLSX: the Envelope and Coil speed sheets hold the CSV's numbers ----
cat > "$W/same.py" <<'EOF'
import csv, sys
import openpyxl
wb = openpyxl.load_workbook(sys.argv[1], read_only=True)
for sheet, path in zip(sys.argv[2::2], sys.argv[3::2]):
    rows = list(wb[sheet].iter_rows(values_only=True))
    want = list(csv.reader(open(path)))
    rows = [r for r in rows if any(c is not None for c in r)][:len(want)]
    assert len(rows) == len(want), '%s: %d rows, the CSV %d' % (sheet, len(rows), len(want))
    assert [str(c) for c in rows[0][:len(want[0])]] == want[0], '%s: header %r' % (sheet, rows[0])
    for i, (r, w) in enumerate(zip(rows[1:], want[1:]), 2):
        for j, (c, v) in enumerate(zip(r, w)):
            if v == '':
                assert c is None, '%s row %d col %d: %r, the CSV empty' % (sheet, i, j + 1, c)
            elif isinstance(c, str):
                assert c == v, '%s row %d col %d: %r, the CSV %r' % (sheet, i, j + 1, c, v)
            else:
                assert abs(c - float(v)) <= 1e-14 * max(1, abs(float(v))), \
                    '%s row %d col %d: %r, the CSV %r' % (sheet, i, j + 1, c, v)
    print(sheet, len(rows) - 1)
EOF
check "the XLSX's Envelope and Coil speed sheets equal the CSV tables cell for cell" \
    "$py" "$W/same.py" "$W/r.xlsx" Envelope "$W/e.csv" "Coil speed" "$W/c.csv"

# ---- the PDF: the envelope's pages, the gain table against the summary ----
# shellcheck disable=SC2086
"$report" -q $small -o "$W/r.pdf"
pdftotext -layout "$W/r.pdf" "$W/r.txt"
for want in "Landing envelope: peak strut force" "Landing envelope: gain over the passive strut" \
    "Plateau law: voltage drive against a current driver" \
    "Coil speed: where the closed loop stops paying off" "Envelope gains:" \
    "(a) constant, best" "(b) plateau law" "(c) passive orifice strut" "6.3 V voltage drive" \
    "28 V current driver" "worst case" "soft (Fig. 11)" "(a) efficiency" "(b) peak strut force"; do
	check "the PDF shows '$want'" grep -qF "$want" "$W/r.txt"
done
# row NAME KEY...: the gain table's row NAME shows each summary KEY, as the
# table writes it (4 significant digits; forces in kN).
row() {
	local name=$1 line want k; shift
	line=$(grep -m1 "^ *$name  " "$W/r.txt")
	for k in "$@"; do
		want=$(awk -F, -v k="$k" '$1 == k { v = $3; if (k ~ /peak_force/) v /= 1000; printf "%.4g", v }' "$W/s.csv")
		case " $line " in
		*" $want "*) ok "the gain table's '$name' row shows $k = $want" ;;
		*) not_ok "the gain table's '$name' row: want $k = $want, the line is '$line'" ;;
		esac
	done
}
row constant envelope.constant.gain_worst envelope.constant.gain_mean envelope.constant.peak_force_max
row plateau envelope.plateau.gain_worst envelope.plateau.gain_mean envelope.plateau.peak_force_max
row "better of the" envelope.gain_worst envelope.gain_mean
row passive envelope.passive.peak_force_max
check "the gain table counts the points compared ($(sum envelope.points_compared) of 12)" \
    grep -q "^ *constant .* $(sum envelope.points_compared) of 12 " "$W/r.txt"
"$report" -q $small -o "$W/env.png" --figure envelope --dpi 36
set -- $($py "$top_srcdir/tests/report-read.py" png-info "$W/env.png")
check "--figure envelope draws a PNG with ink (${1:-?} x ${2:-?}, ${3:-0} inked)" [ "${3:-0}" -gt 1000 ]

# ---- --no-envelope: none of it ----
"$report" -q --no-envelope -o "$W/n.pdf" -o "$W/n.csv" --data summary
check "--no-envelope: 14 pages, no envelope page" sh -c \
    "[ \"\$(pdfinfo '$W/n.pdf' | sed -n 's/^Pages: *//p')\" = 14 ] && ! pdftotext '$W/n.pdf' - | grep -q 'Landing envelope'"
check "--no-envelope: no envelope.* summary key" sh -c "! grep -q '^envelope\.' '$W/n.csv'"
"$report" -q --no-envelope -o "$W/n2.csv" --data envelope 2>"$W/n2.err"; rc=$?
check "--no-envelope --data envelope: refused, exit 2, nothing written (got $rc: $(cat "$W/n2.err"))" \
    sh -c "[ $rc = 2 ] && [ ! -e '$W/n2.csv' ] && grep -q 'the landing envelope was not run' '$W/n2.err'"

done_testing
