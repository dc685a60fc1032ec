#!/bin/sh
# survey.sbatch - a landing survey as a Slurm job array, and its statistics.
#
# Submit both steps with (N shards; the stats step waits for every shard):
#
#   N=16 CASE=case.ini OUT=survey
#   jid=$(sbatch --parsable --array=0-$((N - 1)) --export=ALL,N=$N,CASE=$CASE,OUT=$OUT \
#         survey.sbatch)
#   sbatch --dependency=afterok:$jid --export=ALL,N=$N,OUT=$OUT,STATS=1 survey.sbatch
#
# Each array task computes one contiguous block of the samples
# (mrlg-survey --shard K/N) on every core Slurm gives it, into
# $OUT.part-K.csv; the stats step merges the parts in order into $OUT.csv
# (checking that no block is missing or overlaps) and writes the
# statistics to $OUT.stats and the histograms to $OUT.hist.csv.  A task
# that was interrupted (preempted, timed out with --signal) leaves whole
# rows and its log says "resume with --start I": resubmit that task with
# START=I.  See mrlg-survey(1).
#SBATCH --job-name=mrlg-survey
#SBATCH --cpus-per-task=2
#SBATCH --output=mrlg-survey-%A_%a.log
#SBATCH --signal=INT@60
set -eu
: "${N:?set N, the number of shards}" "${OUT:?set OUT, the output prefix}"
MRLG_SURVEY=${MRLG_SURVEY:-mrlg-survey}

if [ -n "${STATS:-}" ]; then
	parts=""
	k=0
	while [ "$k" -lt "$N" ]; do
		parts="$parts $OUT.part-$k.csv"
		k=$((k + 1))
	done
	# shellcheck disable=SC2086
	"$MRLG_SURVEY" --merge -o "$OUT.csv" $parts
	"$MRLG_SURVEY" --stats ${LIMIT:+--limit "$LIMIT"} --histogram "$OUT.hist.csv" \
	    -o "$OUT.stats" "$OUT.csv"
	exit 0
fi

: "${CASE:?set CASE, the case file with its [survey] section}"
K=${SLURM_ARRAY_TASK_ID:?submit with --array=0-(N-1)}
exec "$MRLG_SURVEY" -q --shard "$K/$N" --threads "${SLURM_CPUS_PER_TASK:-1}" \
    ${START:+--start "$START"} -o "$OUT.part-$K.csv" "$CASE"
