#!/bin/sh
# test-survey-parallel.sh - a survey sharded through GNU parallel, as
# mrlg-survey(1) gives the recipe: the merged shards are byte for byte one
# local run, whatever the order the jobs finish in and the threads each had.
. "${top_srcdir:-$(dirname "$0")/..}/tests/tap.sh"

survey="$top_builddir/render/mrlg-survey"
command -v parallel > /dev/null 2>&1 || { echo "1..0 # SKIP GNU parallel is not installed (Debian: parallel)"; exit 0; }
parallel --version 2> /dev/null | grep -q 'GNU parallel' ||
	{ echo "1..0 # SKIP parallel is not GNU parallel"; exit 0; }

cp "$template" "$top_srcdir/templates/1018-steel.bh" "$top_srcdir/templates/mr-fluid.bht" "$work/"
cat >> "$work/i23-nose.ini" <<'CASE'

[survey]
samples = 100
seed = 5
impact.Vsink = normal(2.0 m/s, 0.4 m/s)
fluid.beta = grid(1.2, 2.2 GPa, 3)
CASE
cd "$work" || exit 1
"$survey" -q --threads 2 -o local.csv i23-nose.ini
N=7
# The recipe of mrlg-survey(1), on this machine (":"), jobs in any order.
seq 0 $((N - 1)) | HOME="$work" parallel --will-cite --jobs 3 --sshlogin : \
	"$survey" -q --threads '$(( {} % 2 + 1 ))' --shard {}/$N -o part-{}.csv i23-nose.ini \
	2> parallel.err; rc=$?
check "parallel ran the $N shards: exit 0 ($(head -c 300 parallel.err))" [ "$rc" = 0 ]
"$survey" --merge -o survey.csv part-*.csv 2> merge.err
check "--merge of the shards: the bytes of the local run ($(head -c 200 merge.err))" \
	cmp -s survey.csv local.csv
check "300 samples: 3 bulk moduli × 100 landings" [ "$(tail -n +2 survey.csv | wc -l)" = 300 ]
"$survey" --stats survey.csv > merged.stats
"$survey" --stats part-*.csv > parts.stats
check "--stats of the parts equals --stats of the merge" cmp -s merged.stats parts.stats
done_testing
