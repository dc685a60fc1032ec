#!/bin/sh
# bench-report.sh - time the full design review of the I-23 case (PDF + XLSX,
# every impact) with the mrlg-report given; target 1 s.  Prints each run's
# wall time, then the best and the median; exits 1 if the median misses the
# target.  Usage: bench-report.sh MRLG-REPORT [RUNS]
set -u
report=$1
runs=${2:-7}
target_ms=1000
tmp=$(mktemp -d "${TMPDIR:-/tmp}/mrlg-bench.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT

: > "$tmp/times"
i=0
while [ "$i" -lt "$runs" ]; do
	t0=$(date +%s%N)
	"$report" -q -o "$tmp/review.pdf" -o "$tmp/review.xlsx" || exit 2
	t1=$(date +%s%N)
	echo $(( (t1 - t0) / 1000000 )) >> "$tmp/times"
	i=$((i + 1))
done
sort -n "$tmp/times" > "$tmp/sorted"
best=$(head -n1 "$tmp/sorted")
median=$(sed -n "$(( (runs + 1) / 2 ))p" "$tmp/sorted")
cpu=$( { /usr/bin/time -f '%U %S' "$report" -q -o "$tmp/review.pdf" -o "$tmp/review.xlsx"; } 2>&1 | awk '{ printf "%d", ($1 + $2) * 1000 }')
echo "mrlg-report full review of the I-23 case (PDF + XLSX), $runs runs:"
echo "  wall ms: $(tr '\n' ' ' < "$tmp/times")"
echo "  best ${best} ms, median ${median} ms, CPU ${cpu:-?} ms; target ${target_ms} ms;" \
    "load $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null)"
[ "$median" -le "$target_ms" ]
