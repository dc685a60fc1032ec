#!/bin/sh
# bench-report.sh - time the full design review of the I-23 case (PDF + XLSX,
# every impact) with the mrlg-report given, against its 250 ms target, and,
# in the same run, the PDF alone and the XLSX alone: the full review writes
# them side by side (two processes), so it should cost about the longer of
# the two, not their sum.  Prints each run's wall time, the best and the
# median, and whether the full review's median met the target: a missed
# target is a figure like the others (exit 0, so that make bench goes on to
# print the rest); exit 2 only if a run failed.
# Usage: bench-report.sh MRLG-REPORT [RUNS]
set -u
report=$1
runs=${2:-7}
target_ms=250
tmp=$(mktemp -d "${TMPDIR:-/tmp}/mrlg-bench.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT

# time_runs NAME ARGS...: RUNS timed runs; prints a line, sets $median.
time_runs() {
	local name=$1 i=0 t0 t1 best
	shift
	: > "$tmp/times"
	while [ "$i" -lt "$runs" ]; do
		t0=$(date +%s%N)
		"$report" -q "$@" || exit 2
		t1=$(date +%s%N)
		echo $(( (t1 - t0) / 1000000 )) >> "$tmp/times"
		i=$((i + 1))
	done
	sort -n "$tmp/times" > "$tmp/sorted"
	best=$(head -n1 "$tmp/sorted")
	median=$(sed -n "$(( (runs + 1) / 2 ))p" "$tmp/sorted")
	printf '  %-22s median %4d ms, best %4d ms (runs: %s)\n' "$name" "$median" "$best" \
	    "$(tr '\n' ' ' < "$tmp/sorted" | sed 's/ $//')"
}

echo "mrlg-report, the I-23 case, $runs runs each; load $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null):"
time_runs "PDF alone" -o "$tmp/review.pdf"
time_runs "XLSX alone" -o "$tmp/review.xlsx"
time_runs "full review (PDF+XLSX)" -o "$tmp/review.pdf" -o "$tmp/review.xlsx"
full=$median
if [ "$full" -le "$target_ms" ]; then verdict=met; else verdict=MISSED; fi
echo "  full review: median ${full} ms; target ${target_ms} ms: $verdict"
