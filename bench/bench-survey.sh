#!/bin/sh
# bench-survey.sh - the figures of mrlg-survey: process start (--version, an
# engine-only binary) and start to the first sample (case, design flow, one
# landing), the cost of many landings to the end of the compression stroke
# and to the end of the rebound on every core and on one, whether the cost
# is linear in the samples, whether 1 and 2 threads write the same bytes,
# and the memory (flat in the samples).  Wall times are medians; CPU times
# (user + system) are given too, since a loaded machine stretches the wall
# clock but not the work.
# Usage: bench-survey.sh MRLG-SURVEY [N_STROKE [N_REBOUND]]
#   (defaults 1000000 and 100000: the issue's targets, 60 s and 15 s;
#   N_STROKE 0: the start figures alone)
set -u
survey=$1
n_stroke=${2:-1000000}
n_rebound=${3:-100000}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/mrlg-bench.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
V='impact.Vsink=truncnormal(2.0 m/s, 0.4 m/s, 0.5 m/s, 3.2 m/s)'
M='impact.mp=uniform(430, 520 kg)'

median() { sort -n | awk '{ x[NR] = $1 } END { print "median " x[int((NR + 1) / 2)] " us, best " x[1] " us" }'; }

# starts NAME RUNS COMMAND...: the wall time and the CPU time (user +
# system from getrusage, what a loaded machine does not stretch) of RUNS
# runs, in us.
starts() {
	name=$1 runs=$2 i=0; shift 2
	: > "$tmp/w"; : > "$tmp/c"
	while [ $i -lt "$runs" ]; do
		t0=$(date +%s%N)
		/usr/bin/python3 -c 'import resource, subprocess, sys
subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL, check=True)
r = resource.getrusage(resource.RUSAGE_CHILDREN)
print(round((r.ru_utime + r.ru_stime) * 1e6))' "$@" >> "$tmp/c" || exit 2
		t1=$(date +%s%N)
		echo $(( (t1 - t0) / 1000 )) >> "$tmp/w"
		i=$((i + 1))
	done
	echo "$name, $runs runs: CPU $(median < "$tmp/c"); wall (with the timer's python) $(median < "$tmp/w")"
}
starts "mrlg-survey --version (process start, engine only)" 21 "$survey" --version
starts "start to first sample (case read, design alone, one landing), 1 thread" 21 \
    "$survey" -q --vary "$V" --samples 1 --threads 1
# The design alone runs what the strategy needs: nothing more for constant
# yield stress, the passive strut's orifice tuning for passive.
for strategy in constant passive; do
	starts "start to first sample, control.strategy = $strategy, 1 thread" 21 \
	    "$survey" -q --vary "$V" --samples 1 --threads 1 --set control.strategy=$strategy
done
[ "$n_stroke" -gt 0 ] || exit 0

# run NAME N THREADS END: one timed survey; prints wall, CPU and memory.
run() {
	/usr/bin/time -f '%e %U %S %M' -o "$tmp/time" "$survey" -q --vary "$V" --vary "$M" \
	    --samples "$2" --threads "$3" --end "$4" -o "$tmp/$1.csv" || exit 2
	read -r wall user sys rss < "$tmp/time"
	cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.1f", u + s }')
	per=$(awk -v c="$cpu" -v n="$2" 'BEGIN { printf "%.0f", c / n * 1e6 }')
	echo "$2 landings to the end of the $4, $3 thread(s): wall $wall s, CPU $cpu s ($per us a landing), max RSS $rss kB"
}
uptime | sed 's/^/load: /'
run s10k $((n_stroke / 100)) 2 stroke
run s100k $((n_stroke / 10)) 2 stroke
run s1m "$n_stroke" 2 stroke
run r10k $((n_rebound / 10)) 2 rebound
run r100k "$n_rebound" 2 rebound
run r100k-1 "$n_rebound" 1 rebound
if cmp -s "$tmp/r100k.csv" "$tmp/r100k-1.csv"; then
	echo "$n_rebound landings to the end of the rebound: the same bytes on 1 and 2 threads ($(sha256sum < "$tmp/r100k.csv" | cut -c1-16))"
else
	echo "$n_rebound landings: 1 and 2 threads DIFFER"; exit 1
fi
uptime | sed 's/^/load: /'
