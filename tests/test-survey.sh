#!/bin/sh
# test-survey.sh - mrlg-survey end to end: shards and threads give the same
# bytes, the [survey] section, every bad input refused before any work, a
# SIGINT that leaves whole rows and a resume that completes them, and the
# statistics checked against sort and awk.
. "${top_srcdir:-$(dirname "$0")/..}/tests/tap.sh"

survey="$top_builddir/render/mrlg-survey"
V='impact.Vsink=truncnormal(2.0 m/s, 0.4 m/s, 1 m/s, 3.2 m/s)'
M='impact.mp=uniform(400, 460 kg)'
G='fluid.mu=grid(0.1, 0.2 Pa s, 3)'
run() { "$survey" -q --vary "$V" --vary "$M" --vary "$G" --samples 40 "$@"; }

# 1. The bytes do not depend on threads or shards.
run --threads 2 > "$work/all.csv"
check "120 rows and a header" test "$(wc -l < "$work/all.csv")" = 121
run --threads 1 > "$work/t1.csv"
check "1 thread gives the bytes of 2" cmp -s "$work/all.csv" "$work/t1.csv"
for k in 0 1 2 3 4 5 6; do run --threads $((k % 2 + 1)) --shard $k/7 -o "$work/part$k.csv"; done
{ cat "$work/part0.csv"; for k in 1 2 3 4 5 6; do tail -n +2 "$work/part$k.csv"; done; } > "$work/cat.csv"
check "7 shards, header once, concatenated: the bytes of one run" cmp -s "$work/all.csv" "$work/cat.csv"
"$survey" --merge "$work"/part6.csv "$work"/part[0-5].csv > "$work/merged.csv"
check "--merge in any file order: the bytes of one run" cmp -s "$work/all.csv" "$work/merged.csv"
check "shard 0/7 holds samples 0 to 16 (contiguous blocks)" \
	test "$(tail -n 1 "$work/part0.csv" | cut -d, -f1)" = 16
head -n 1 "$work/all.csv" > "$work/header"
check "header: units as typed, outputs in SI" grep -q \
	'^index,impact.Vsink \[m/s\],impact.mp \[kg\],fluid.mu \[Pa s\],peak_Fs \[N\],peak_Ft \[N\],load_factor \[1\],max_stroke \[m\],efficiency \[1\],bottomed \[1\],status$' "$work/header"
check "grid: 3 viscosities, 40 landings each, the last grid key fastest" \
	test "$(cut -d, -f4 "$work/all.csv" | sed -n '2p;41p;42p;81p;82p;121p' | tr '\n' ' ')" = "0.1 0.1 0.15 0.15 0.2 0.2 "
check "common random numbers: each viscosity sees the same sink speeds" \
	test "$(sed -n 2p "$work/all.csv" | cut -d, -f2)" = "$(sed -n 42p "$work/all.csv" | cut -d, -f2)"
! "$survey" --merge "$work/part0.csv" "$work/part2.csv" > "$work/gap.csv" 2> "$work/gap.err"
check "--merge refuses a missing shard" grep -q "a shard is missing" "$work/gap.err"
if command -v ldd > /dev/null; then
	check "mrlg-survey links no cairo, pango or libxlsxwriter" \
		sh -c "! ldd '$survey' | grep -Eq 'cairo|pango|xlsx'"
fi

# 2. The same survey from a case file's [survey] section.
cp "$template" "$work/case.ini"
cp "$top_srcdir/templates/1018-steel.bh" "$top_srcdir/templates/mr-fluid.bht" "$work/"
cat >> "$work/case.ini" <<'CASE'

[survey]
samples = 40
impact.Vsink = truncnormal(2.0 m/s, 0.4 m/s, 1 m/s, 3.2 m/s)
impact.mp = uniform(400, 460 kg)
fluid.mu = grid(0.1, 0.2 Pa s, 3)
CASE
"$survey" -q "$work/case.ini" > "$work/file.csv"
check "the [survey] section gives the bytes of --vary" cmp -s "$work/all.csv" "$work/file.csv"
"$survey" -q --vary 'strut.Pa0=normal(9.5, 0.3 bar)' --samples 3 > "$work/bar.csv"
check "a value without a unit takes the distribution's (9.5 bar, not 9.5 Pa)" \
	awk -F, 'NR > 1 && ($2 < 8 || $2 > 11) { exit 1 }' "$work/bar.csv"

# 3. Bad input: a message, exit 1 or 2, nothing written, no work done.
refuse() { # refuse NAME 'MESSAGE' ARGS...
	local name=$1 want=$2 got rc; shift 2
	rm -f "$work/out.csv"
	got=$("$survey" "$@" 2>&1 > "$work/stdout"); rc=$?
	if { [ "$rc" = 1 ] || [ "$rc" = 2 ]; } && [ "$got" = "mrlg-survey: $want" ] &&
	    [ ! -s "$work/stdout" ] && [ ! -e "$work/out.csv" ]; then
		ok "$name: $want"
	else
		not_ok "$name: want exit 1/2 and '$want', got exit $rc and '$got'"
	fi
}
O="-o $work/out.csv"
refuse unknown-dist "survey.impact.Vsink: unknown distribution 'gauss': expected uniform, normal, lognormal, truncnormal, list or grid" $O --vary 'impact.Vsink=gauss(2, 1)'
refuse file-key "survey.fluid.curve: cannot vary: it is a file name or text" $O --vary 'fluid.curve=list(1, 2)'
refuse int-key "survey.valve.stages: cannot vary: a whole number of the geometry or the sizing sets the design, which the flow chooses once" $O --vary 'valve.stages=list(2, 3)'
refuse design-key "survey.valve.h: cannot vary in a survey: it shapes the design, which the flow chooses once (vary it with mrlg-report --sweep)" $O --vary 'valve.h=normal(0.6 mm, 0.01 mm)'
refuse sd-zero "survey.impact.Vsink: normal(mean, sd): sd must be greater than 0" $O --vary 'impact.Vsink=normal(2 m/s, 0 m/s)'
refuse inverted "survey.impact.mp: uniform(a, b): a must be below b" $O --vary 'impact.mp=uniform(500 kg, 400 kg)'
refuse trunc-inverted "survey.impact.Vsink: truncnormal(mean, sd, lo, hi): lo must be below hi" $O --vary 'impact.Vsink=truncnormal(2, 1, 3, 1 m/s)'
refuse too-many "survey.samples: must be at least 1 and at most 1e+09" $O --vary "$V" --samples 1000000001
refuse too-many-grid "survey: 1000000 grid points × 1001 samples is more than 1000000000 samples" $O --vary "$V" --vary 'impact.mp=grid(400, 500 kg, 1000000)' --samples 1001
refuse shard "--shard 3/3: K must be below N (shards are 0 to N-1)" $O --vary "$V" --shard 3/3
refuse unwritable "$work/no/such/dir/out.csv: No such file or directory" --vary "$V" -o "$work/no/such/dir/out.csv"
refuse wrong-unit "survey.impact.mp: uniform(a, b): unit 'm' cannot be converted to kg" $O --vary 'impact.mp=uniform(1 m, 2 m)'
sed -e 's/^samples = 40/samples = 40\nimpact.Vsink = normal(2 m\/s, -1 m\/s)/' "$work/case.ini" > "$work/bad.ini"
L=$(grep -n 'normal(2 m/s, -1' "$work/bad.ini" | cut -d: -f1)
refuse file-line "$work/bad.ini:$L: survey.impact.Vsink: normal(mean, sd): sd must be greater than 0" $O "$work/bad.ini"

# 4. SIGINT leaves whole rows and says where to resume.
R='impact.Vsink=uniform(1.5, 2.5 m/s)'
"$survey" -q --vary "$R" --samples 4000 --threads 2 -o "$work/full.csv"
"$survey" --vary "$R" --samples 4000 --threads 2 -o "$work/int.csv" 2> "$work/int.err" &
pid=$!
n=0
while [ "$(cat "$work/int.csv" 2> /dev/null | wc -l)" -lt 300 ] && [ $n -lt 600 ]; do
	sleep 0.05; n=$((n + 1))
done
kill -INT $pid
wait $pid; rc=$?
next=$(sed -n 's/.*resume with --start \([0-9]*\).*/\1/p' "$work/int.err")
if [ "$rc" = 130 ] && [ -n "$next" ] && [ "$next" -lt 4000 ]; then
	ok "SIGINT: exit 130, 'resume with --start $next'"
else
	not_ok "SIGINT: exit $rc, $(cat "$work/int.err")"
	next=1
fi
check "SIGINT: the file ends with a whole row, sample $((next - 1))" \
	test "$(tail -c 1 "$work/int.csv" | od -An -c | tr -d ' ')" = '\n' -a \
	"$(tail -n 1 "$work/int.csv" | cut -d, -f1)" = "$((next - 1))"
# Past a file-size limit the write fails as on a full disk (SIGXFSZ would
# kill the run mid-row): exit 2, the reason, whole rows only.
(ulimit -f 16; "$survey" -q --vary "$R" --samples 4000 -o "$work/fsz.csv") 2> "$work/fsz.err"
rc=$?
check "ulimit -f: exit 2 and 'File too large', not killed by SIGXFSZ (got $rc)" \
	test "$rc" = 2 -a -n "$(grep 'write error after sample [0-9]*: File too large' "$work/fsz.err")"
check "ulimit -f: the file ends with a whole row" \
	test "$(tail -c 1 "$work/fsz.csv" | od -An -c | tr -d ' ')" = '\n'
refuse resume-wrong "--start $((next + 5)): the last row of $work/int.csv is sample $((next - 1)): resume with --start $next" --vary "$R" --samples 4000 --start $((next + 5)) -o "$work/int.csv"
"$survey" -q --vary "$R" --samples 4000 --start "$next" -o "$work/int.csv"
check "resumed with --start: the bytes of an uninterrupted run" cmp -s "$work/full.csv" "$work/int.csv"

# 5. Statistics, against sort and awk (definition 7 percentiles).
"$survey" --stats --limit 'load_factor=3.5' --histogram "$work/h.csv" --bins 10 \
	"$work"/part*.csv > "$work/stats.txt"
stat() { awk -F'\t' -v k="$1" '$1 == k { print $2 }' "$work/stats.txt"; }
col=$(head -n 1 "$work/all.csv" | tr ',' '\n' | grep -n '^load_factor' | cut -d: -f1)
tail -n +2 "$work/all.csv" | cut -d, -f"$col" | sort -g > "$work/lf"
pct() { awk -v p="$1" '{ x[NR - 1] = $1 } END { h = (NR - 1) * p; r = int(h);
	v = x[r] + (h - r) * (x[r + 1 < NR ? r + 1 : r] - x[r]); printf "%.6g\n", v }' "$work/lf"; }
for p in 0.01 0.5 0.95 0.999; do
	name=p$(awk -v p=$p 'BEGIN { printf "%g", p * 100 }')
	check "load_factor.$name is that of sort and awk" \
		test "$(printf '%.6g' "$(stat "load_factor.$name")")" = "$(pct $p)"
done
k=$(awk '$1 > 3.5' "$work/lf" | wc -l)
check "exceedance count: $k of 120 above 3.5 (awk)" test "$(stat exceed.load_factor.count)" = "$k"
check "exceedance probability k/n" test "$(stat exceed.load_factor.probability)" = \
	"$(awk -v k="$k" 'BEGIN { printf "%.9g", k / 120 }')"
check "histogram: every column's 10 bins count the 120 rows" test "$(awk -F, \
	'NR > 1 && $1 == "load_factor" { n += $6 } END { print n }' "$work/h.csv")" = 120
check "--stats of the merged file equals --stats of the shards" \
	sh -c "'$survey' --stats --limit load_factor=3.5 '$work/merged.csv' | cmp -s - '$work/stats.txt'"
cp "$top_srcdir/templates/far23-example.ini" "$work/far23.ini"
"$survey" --stats --case "$work/far23.ini" "$work/all.csv" > "$work/stats-case.txt" 2> "$work/stats-case.err"
want=$(sed -n 's/^n_limit *= *\([0-9.]*\).*/\1/p' "$work/far23.ini")
check "--stats --case: the limit is the case's certification.n_limit ($want)" \
	grep -q "^exceed.load_factor.limit	$want	1" "$work/stats-case.txt"
refuse stats-no-limit "--case $template: certification.n_limit is not given: give it, or the limit with --limit" --stats --case "$template" "$work/all.csv"
refuse stats-mixed "$work/bar.csv:1: not the same survey as $work/all.csv (the headers differ)" --stats "$work/all.csv" "$work/bar.csv"
refuse stats-limit "--limit peak_Fs=3 kg: unit 'kg' cannot be converted to N" --stats --limit 'peak_Fs=3 kg' "$work/all.csv"
head -c 300 "$work/all.csv" > "$work/partial.csv"
refuse stats-partial "$work/partial.csv:3: a partial row (no line end): the run that wrote it was killed; resume it with --start" --stats "$work/partial.csv"

done_testing
