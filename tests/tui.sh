# tui.sh - sourced by the tmux tests of mrlg-tui after tap.sh: a private
# tmux server, sessions running mrlg-tui under a shell that notes how it
# ended, and waits that poll the pane (never fixed sleeps).
need tui

sock="mrlg-test-$$"
T() { tmux -L "$sock" -f /dev/null "$@"; }
trap 'T kill-server 2>/dev/null; rm -rf "$work"' EXIT

if ! command -v tmux >/dev/null 2>&1; then
	echo "1..0 # SKIP tmux is not installed"
	exit 0
fi

state="$work/state"
# The pane's environment: nothing from the caller's but what is named here.
pterm=screen
penv="env -i PATH=/usr/bin:/bin HOME=$work XDG_STATE_HOME=$state TMPDIR=$work"

# The program runs under a shell that notes the terminal's modes before and
# after, and how it ended; the pane stays for capture after it exits.
cat > "$work/run.sh" <<'EOF'
out=$1
shift
trap '' INT	# ^C is for mrlg-tui; this shell goes on to note how it ended
stty -g > "$out.before"
echo $$ > "$out.shpid"
"$@"
rc=$?
stty -g > "$out.after"	# before .exit, which the test waits for
echo "EXIT $rc" > "$out.exit"
echo "SHELL-AGAIN"
sleep 60
EOF

# start NAME COLSxLINES LANG ARGS...: a session running mrlg-tui.
start() {
	local name=$1 size=$2 lang=$3 cols lines
	shift 3
	cols=${size%x*} lines=${size#*x}
	T start-server \; set -g remain-on-exit on \; set -g default-terminal screen \; \
	    new-session -d -s "$name" -x "$cols" -y "$lines" \
	    "$penv TERM=$pterm LANG=$lang sh $work/run.sh $work/$name $tui $*"
}

screen() { T capture-pane -p -t "$1"; }

# wait_for NAME TEXT [SECONDS]: poll the pane until it shows TEXT (grep -E).
wait_for() {
	local i=0 n=$(( ${3:-10} * 20 ))
	while [ $i -lt $n ]; do
		if screen "$1" | grep -Eq -- "$2"; then
			return 0
		fi
		sleep 0.05
		i=$((i + 1))
	done
	echo "# timed out waiting for '$2'; the screen was:"
	screen "$1" | sed 's/^/#   /'
	return 1
}

# wait_file PATH [SECONDS]
wait_file() {
	local i=0 n=$(( ${2:-10} * 20 ))
	while [ $i -lt $n ]; do
		[ -s "$1" ] && return 0
		sleep 0.05
		i=$((i + 1))
	done
	return 1
}

keys() { local name=$1; shift; T send-keys -t "$name" "$@"; }

# The pid of the mrlg-tui that the run.sh of session NAME started.
tui_pid() {
	local sh p
	sh=$(cat "$work/$1.shpid")
	for p in /proc/[0-9]*; do
		if [ "$(awk '{ print $4 }' "$p/stat" 2>/dev/null)" = "$sh" ]; then
			echo "${p#/proc/}"
			return 0
		fi
	done
	return 1
}

# to_key NAME KEY: select KEY in the editor from case.name: as many rows
# down as mrlg-report --keys lists keys before it (the schema's order,
# which the editor follows).
to_key() {
	local n
	n=$("$report" --keys | awk -F'\t' -v k="$2" 'NR > 1 && $1 == k { print NR - 2 }')
	while [ "$n" -gt 0 ]; do keys "$1" j; n=$((n - 1)); done
}
