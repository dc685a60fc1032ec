#!/bin/sh
# test-survey-slurm.sh - a survey run as a Slurm job array on a private,
# single-node Slurm cluster started here, then its statistics step, through
# templates/survey.sbatch as a user would: the merged output must be byte for
# byte that of one local run.
#
# The cluster is this machine alone: a munge key and munged in the test's
# temporary directory, a slurm.conf with this host as the only node and
# ports found free, slurmctld and slurmd started there and stopped by their
# PIDs at the end.  Everything lives in the test's own directory and ports,
# so two suites can run at once.  The daemons must run as root; the test is
# skipped, with the reason, only when they cannot start.
. "${top_srcdir:-$(dirname "$0")/..}/tests/tap.sh"

survey="$top_builddir/render/mrlg-survey"
sbatch_script="$top_srcdir/templates/survey.sbatch"
pids=""
cleanup() {
	for p in $pids; do kill "$p" 2> /dev/null; done
	for p in $pids; do
		n=0
		while kill -0 "$p" 2> /dev/null && [ $n -lt 50 ]; do sleep 0.1; n=$((n + 1)); done
		kill -9 "$p" 2> /dev/null
	done
	rm -rf "$work"
}
trap cleanup EXIT
skip() { echo "1..0 # SKIP $*"; exit 0; }

for prog in munged slurmctld slurmd sbatch squeue; do
	command -v $prog > /dev/null 2>&1 || PATH=$PATH:/usr/sbin
	command -v $prog > /dev/null 2>&1 || skip "$prog is not installed (Debian: slurm-wlm, munge)"
done
[ "$(id -u)" = 0 ] || skip "slurmd must run as root to start jobs, and this is uid $(id -u)"

# A TCP port nobody listens on, away from the well-known ones.
free_port() {
	local p
	while :; do
		p=$(( ($(od -An -N2 -tu2 /dev/urandom) % 20000) + 30000 ))
		if ! ss -Htan 2> /dev/null | awk '{ print $4 }' | grep -q ":$p\$"; then
			echo $p
			return
		fi
	done
}

d="$work/slurm"
mkdir -p "$d/state" "$d/spool" "$d/munge" "$d/run"
chmod 700 "$d/munge"
# munged checks that its key and directories are private.
dd if=/dev/urandom of="$d/munge/munge.key" bs=1024 count=1 2> /dev/null
chmod 400 "$d/munge/munge.key"
sock="$d/munge/sock"
munged --force --key-file="$d/munge/munge.key" --socket="$sock" \
	--pid-file="$d/munge/munged.pid" --log-file="$d/munge/munged.log" \
	--seed-file="$d/munge/seed" 2> "$d/munge/start.err" ||
	skip "munged does not start: $(cat "$d/munge/start.err" | head -c 300)"
n=0
while [ ! -s "$d/munge/munged.pid" ] && [ $n -lt 50 ]; do sleep 0.1; n=$((n + 1)); done
pids="$(cat "$d/munge/munged.pid" 2> /dev/null)"
[ -n "$pids" ] || skip "munged wrote no PID file: $(tail -c 300 "$d/munge/munged.log")"

host=$(hostname -s)
cpus=$(nproc)
ctld_port=$(free_port)
slurmd_port=$(free_port)
while [ "$slurmd_port" = "$ctld_port" ]; do slurmd_port=$(free_port); done
export SLURM_CONF="$d/slurm.conf"
cat > "$SLURM_CONF" <<CONF
ClusterName=mrlgtest$$
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$sock
CredType=cred/munge
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/run/slurmctld.pid
SlurmdPidFile=$d/run/slurmd.pid
SlurmctldLogFile=$d/slurmctld.log
SlurmdLogFile=$d/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
MaxArraySize=1001
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
t0=$(date +%s)
slurmctld -D -i -f "$SLURM_CONF" > "$d/slurmctld.out" 2>&1 &
pids="$pids $!"
slurmd -D -f "$SLURM_CONF" -N "$host" > "$d/slurmd.out" 2>&1 &
pids="$pids $!"
# Wait for the node to come up idle.
n=0
until sinfo -h -N -o '%T' 2> /dev/null | grep -q idle; do
	n=$((n + 1))
	if [ $n -gt 150 ]; then
		skip "the private Slurm cluster did not come up in 30 s: $(tail -n 3 "$d/slurmctld.log" "$d/slurmd.log" 2> /dev/null | tr '\n' ' ' | head -c 600)"
	fi
	sleep 0.2
done
ok "a private one-node Slurm cluster is up in $(($(date +%s) - t0)) s (ports $ctld_port, $slurmd_port)"
t0=$(date +%s)

# The survey: a case with a [survey] section, as a user would give it.
cp "$template" "$top_srcdir/templates/1018-steel.bh" "$top_srcdir/templates/mr-fluid.bht" "$work/"
cat >> "$work/i23-nose.ini" <<'CASE'

[survey]
samples = 300
seed = 11
impact.Vsink = truncnormal(2.0 m/s, 0.5 m/s, 0.5 m/s, 4 m/s)
impact.mp = uniform(400, 480 kg)
CASE
"$survey" -q --threads 1 -o "$work/local.csv" "$work/i23-nose.ini"

N=4
cd "$work" || exit 1
jid=$(timeout 300 sbatch --parsable --wait --array=0-$((N - 1)) --cpus-per-task=1 \
	--export=ALL,N=$N,CASE=i23-nose.ini,OUT=survey,MRLG_SURVEY="$survey" \
	"$sbatch_script" 2> "$d/sbatch.err"); rc=$?
check "sbatch --wait of the $N-task array: exit 0 in $(($(date +%s) - t0)) s ($(head -c 300 "$d/sbatch.err"))" [ "$rc" = 0 ]
t0=$(date +%s)
check "each task wrote its shard" [ -s survey.part-0.csv ] && [ -s survey.part-$((N - 1)).csv ]
timeout 300 sbatch --parsable --wait --dependency=afterok:"${jid%%;*}" \
	--export=ALL,N=$N,OUT=survey,STATS=1,LIMIT=load_factor=4,MRLG_SURVEY="$survey" \
	"$sbatch_script" > /dev/null 2> "$d/stats.err"; rc=$?
check "the afterok stats step ran: exit 0 in $(($(date +%s) - t0)) s ($(head -c 300 "$d/stats.err"))" [ "$rc" = 0 ]
check "the merged output of the array is byte for byte the local run" cmp -s survey.csv local.csv
"$survey" --stats --limit load_factor=4 local.csv > local.stats
check "the stats step's statistics are those of the local run" cmp -s survey.stats local.stats
check "the statistics count 300 samples" grep -q "^samples	300	" survey.stats
done_testing
