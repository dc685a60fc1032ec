#!/bin/sh
# test-reliability.sh - the faults that hostile testing found in mrlg-report
# (issue 14), each run as the attacker or the careless user ran it: a sweep
# with refused points, data files in the current directory, control
# characters, units of the wrong kind, a full disk, a device as output,
# options that do not apply, and what the flow says of cases it cannot
# design for.  (Case-file syntax is in test-case-errors.sh, the TUI in
# test-tui.sh.)
. "${top_srcdir:-$(cd "$(dirname "$0")/.." && pwd)}/tests/tap.sh"

W=$work
MRLG_BUILTIN="(built-in i23-nose.ini)"
# Every run is bounded: a hang fails the test instead of stalling make check.
run() { timeout 120 "$report" "$@"; }

# refuse NAME 'EXPECTED MESSAGE' ARGS...: mrlg-report ARGS must exit 1 with
# exactly that message and print nothing on stdout.
refuse() {
	local name=$1 want=$2 got rc; shift 2
	got=$(run "$@" 2>&1 >"$W/stdout"); rc=$?
	if [ "$rc" = 1 ] && [ "$got" = "mrlg-report: $want" ] && [ ! -s "$W/stdout" ]; then
		ok "$name: $want"
	else
		not_ok "$name: want exit 1 and '$want', got exit $rc and '$got'"
	fi
}

# value FILE KEY: a quantity of a summary.
value() { awk -F '\t' -v k="$2" '$1 == k { print $2 }' "$1"; }

cd "$W" || exit 1
mkdir cases
cp "$template" cases/a.ini
cp "$template" cases/b.ini
cp "$template" cases/c.ini

# --- 1. A sweep whose points are refused ----------------------------------
# The point h = 0 is refused by the case reader, before the flow runs; with
# three cases, and with malloc filling fresh memory, that used to crash.
run -q --sweep valve.h=0:1e-3:5e-4 cases/a.ini cases/b.ini cases/c.ini >sweep.csv \
    2>sweep.err; rc=$?
check "sweep over three cases with a refused point: exit 0, not a crash (got $rc)" \
    [ "$rc" = 0 ]
n=$(grep -c 'failed: valve.h: must be greater than 0 m' sweep.csv 2>/dev/null)
check "sweep: the refused point is a row with its reason, once per case (got ${n:-0})" \
    [ "${n:-0}" = 3 ]
n=$(grep -c ',ok$' sweep.csv 2>/dev/null)
check "sweep: the other points ran (got ${n:-0} of 6)" [ "${n:-0}" = 6 ]
MALLOC_PERTURB_=165 run -q --sweep valve.h=0:1e-3:5e-4 cases/a.ini >/dev/null 2>&1; rc=$?
check "sweep under MALLOC_PERTURB_=165: exit 0 (got $rc)" [ "$rc" = 0 ]
MALLOC_PERTURB_=165 run -q --sweep valve.wraps=40:45:5 cases/a.ini >wraps.csv 2>&1; rc=$?
check "sweep of wraps with no geometry at all: exit 0 (got $rc), two refused rows" \
    [ "$rc" = 0 ] && [ "$(grep -c 'Eq. 6a has no positive root' wraps.csv)" = 2 ]

# --- 5. The built-in case reads built-in data only -------------------------
mkdir cwd
run --summary > builtin.sum
# A steel curve with H scaled by 1.2 would need a larger current.
awk '/^[0-9]/ { print $1 * 1.2, $2; next } { print }' "$top_srcdir/templates/1018-steel.bh" \
    > cwd/1018-steel.bh
(cd cwd && run --summary) > cwd.sum
check "built-in case: a 1018-steel.bh in the current directory changes nothing" \
    cmp -s builtin.sum cwd.sum
rm cwd/1018-steel.bh
mkfifo cwd/1018-steel.bh
ln -s /dev/zero cwd/mr-fluid.bht
(cd cwd && run --summary) > cwd.sum 2>cwd.err; rc=$?
check "built-in case: a FIFO and a link to /dev/zero there change nothing (exit $rc)" \
    cmp -s builtin.sum cwd.sum
rm cwd/1018-steel.bh cwd/mr-fluid.bht
# A case file of its own still reads its directory's data files, and a FIFO
# there is refused without waiting for a writer.
cp "$template" cwd/own.ini
mkfifo cwd/mr-fluid.bht
refuse "case file: a FIFO for its fluid curve" "cwd/mr-fluid.bht: not a regular file" \
    --summary cwd/own.ini
rm cwd/mr-fluid.bht

# --- 7. Control characters in text values ----------------------------------
esc=$(printf '\033') bel=$(printf '\007') vt=$(printf '\013') tab=$(printf '\t')
L_name=$(grep -n '^name =' "$template" | cut -d: -f1)
sed -e "s/^name = .*/name = x$esc]2;PWNED${bel}y/" "$template" > esc.ini
refuse "an escape sequence in case.name" \
    "esc.ini:$L_name: case.name: holds a control character, which a case file cannot carry" \
    --table 1 esc.ini
sed -e "s/^name = .*/name = a${vt}b/" "$template" > vt.ini
refuse "a vertical tab in case.name" \
    "vt.ini:$L_name: case.name: holds a control character, which a case file cannot carry" \
    -o vt.xlsx vt.ini
check "a vertical tab in case.name: no XLSX written" [ ! -e vt.xlsx ]
refuse "a tab in case.name through --set" \
    "case.name: holds a control character, which a case file cannot carry" \
    --summary --set "case.name=a${tab}b"
# A message quoting what the user gave shows control characters escaped.
refuse "an escape sequence in a unit is quoted escaped" \
    "valve.h: unknown unit '\\x1b[31mred'" --summary --set "valve.h=3 $esc[31mred"

# --- 10. -o DIR/ with the built-in case -------------------------------------
mkdir out10
run -q -o out10/ 2>/dev/null
check "-o DIR/ with the built-in case writes i23-nose.pdf (got: $(ls out10 | tr '\n' ' '))" \
    [ "$(ls out10)" = i23-nose.pdf ]

# --- 12. solver.rtol at its documented maximum -------------------------------
max=$(run --keys | awk -F '\t' '$1 == "solver.rtol" { print $5 }')
run --summary --set "solver.rtol=$max" > rtol.sum 2> rtol.err; rc=$?
check "solver.rtol=$max, the maximum of --keys, is accepted (exit $rc: $(cat rtol.err))" \
    [ "$rc" = 0 ] && [ -s rtol.sum ]
# Every key at each end of its documented range is accepted by the schema
# and then by the engine: a refusal may only come from a rule between keys
# (the valve's geometry, the sweep's bounds).  impact.r = 0.5 was refused by
# the engine ("tyre needs r >= 1").
run --keys | tail -n +2 | while IFS="$tab" read -r key unit def lo hi help; do
	for v in "$lo" "$hi"; do
		case $v in -|'>'*) continue ;; esac
		u=" $unit"; [ "$unit" = - ] && u=
		run --summary --set "$key=$v$u" 2>&1 >/dev/null |
		    grep -Ev 'must be at least sizing|valve\.[A-Za-z_]+: [0-9]+ wraps, [0-9]+ stages' |
		    sed "s/^/$key=$v$u: /"
	done
done > ends.err
check "every key at the ends of its range: no engine refusal ($(head -c 300 ends.err))" \
    [ ! -s ends.err ]

# --- 13. A case with no flow through the valve -----------------------------------
refuse "lift above the weight: said so" "$MRLG_BUILTIN: preliminary design (steps A-E): the lift, 3120 N, exceeds the weight mp g = 490.5 N and the strut never breaks out, so no fluid flows through the valve: there is no flow to design for" \
    --summary --set impact.mp=50kg
refuse "gas preload above the load: said so" "$MRLG_BUILTIN: preliminary design (steps A-E): the strut never breaks out: the weight less the lift, 1520 N, and the sink velocity do not overcome the gas preload of 1.385e+05 N, so no fluid flows through the valve: there is no flow to design for" \
    --summary --set strut.Pa0=1000bar

done_testing
