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
run --summary > builtin.sum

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

# --- 2. A full disk: the temporary file and rename path on a real filesystem --
# A 100 kB tmpfs holds the old file and not a new review (the PDF is some
# 190 kB, Figure 8's PNG 260 kB).  Only root can mount one; the mount point
# is private to this run and always unmounted.
full=$(mktemp -d "${TMPDIR:-/tmp}/mrlg-full.XXXXXX")
trap 'umount "$full" 2>/dev/null; rmdir "$full" 2>/dev/null; rm -rf "$work"' EXIT
if [ "$(id -u)" = 0 ] && mount -t tmpfs -o size=100k mrlg-test "$full" 2>/dev/null; then
	for kind in pdf xlsx png csv; do
		echo "the old $kind" > "$full/keep.$kind"
		fig=; [ "$kind" = png ] && fig="--figure 8"
		run -q -o "$full/keep.$kind" $fig >/dev/null 2>"full-$kind.err"; rc=$?
		check "full disk, -o keep.$kind: exit 2 (got $rc)" [ "$rc" = 2 ]
		check "full disk, -o keep.$kind: the old file is kept" \
		    [ "$(cat "$full/keep.$kind")" = "the old $kind" ]
		check "full disk, -o keep.$kind: the message names keep.$kind, not a temporary file" \
		    grep -q "^mrlg-report: $full/keep[-.a-z0-9]*: .*No space left on device\|^mrlg-report: $full/keep[-.a-z0-9]*: .*[Ee]rror" "full-$kind.err"
		check "full disk, -o keep.$kind: no hidden temporary file, no other table left" \
		    [ "$(ls -A "$full" | tr '\n' ' ')" = "keep.$kind " ]
		rm -f "$full/keep.$kind"
	done
	umount "$full"
else
	ok "# SKIP full disk: cannot mount a tmpfs here (needs root)"
fi

# --- 17. A file replaced keeps its mode -------------------------------------
echo private > priv.pdf
chmod 600 priv.pdf
run -q -o priv.pdf
check "-o over a 0600 file leaves it 0600 (got $(stat -c %a priv.pdf))" \
    [ "$(stat -c %a priv.pdf)" = 600 ]
umask 022
run -q -o new.pdf
check "-o to a new file gives the umask's 0644 (got $(stat -c %a new.pdf))" \
    [ "$(stat -c %a new.pdf)" = 644 ]

# --- 4. Units of the wrong kind, and unit expressions that are not units ----
refuse "a reciprocal unit (s/m for m/s)" "impact.Vsink: unit 's/m' cannot be converted to m/s" \
    --summary --set "impact.Vsink=2.43 s/m"
refuse "a reciprocal unit (Hz for s)" "solver.t_end: unit 'Hz' cannot be converted to s" \
    --summary --set "solver.t_end=2 Hz"
plain="is not a plain unit (such as mm, kg/m3 or Pa s: names and powers, no numbers, offsets or logarithms)"
for u in '1/mm' '9mm' 'mm 2' 'mm since 2000' 'lg(re mm)' 'mm^' 'mm/'; do
	refuse "not a plain unit: '$u'" "valve.h: '$u' $plain" --summary --set "valve.h=0.59 $u"
done
refuse "an offset unit (bar @ 1)" "strut.Pa0: 'bar @ 1' $plain" --summary --set "strut.Pa0=9.5 bar @ 1"
# The spellings people write are all read, to the same value.  The
# envelope.* rows are left out of the comparison: 0.59 mm and 590 um differ
# in the last bit, and the plateau law at some points of the envelope
# (outside the worst case, whose control.* rows are compared) moves by
# ~1e-6 relative on that, which shows in the 6 digits of --summary (open,
# issue 10: the law is well-posed to 1e-11 at the worst case only).
run --summary | grep -v '^envelope\.' > units-ref.sum
for a in 'fluid.rho=3290 kg/m3' 'fluid.rho=3290 kg m-3' 'fluid.rho=3290 kg*m^-3' \
    'fluid.rho=3.29 g/cm3' 'fluid.mu=0.1 Pa s' 'fluid.mu=0.1 Pa.s' 'fluid.mu=100 mPa*s' \
    'impact.g=9.81 m/s2' 'impact.g=9.81 m s-2' 'impact.g=9.81 m/s^2' 'valve.h=590 um' \
    'valve.h=590 µm' 'valve.h=0.59mm' 'strut.va0=170 cm³' 'valve.resistivity=1.7241e-8 ohm m'; do
	run --summary --set "$a" 2>units.err | grep -v '^envelope\.' > units.sum
	check "unit spelling '$a' reads as the template's value ($(cat units.err))" \
	    cmp -s units-ref.sum units.sum
done

# --- 19. One number grammar for case files and data files -------------------
cp "$top_srcdir/templates/1018-steel.bh" "$top_srcdir/templates/mr-fluid.bht" .
L_first=$(grep -n '^0[[:space:]]' 1018-steel.bh | head -n1 | cut -d: -f1)
sed -e "${L_first}s/^0/0x0/" 1018-steel.bh > hex.bh
sed -e 's/^steel = .*/steel = hex.bh/' "$template" > hex.ini
refuse "hexadecimal in a data file, as in a case file" "./hex.bh:$L_first: expected 2 numbers" \
    --summary hex.ini
refuse "hexadecimal in a case value" "valve.h: '0x1p-10' is not a number" \
    --summary --set valve.h=0x1p-10
{ printf '\357\273\277'; cat 1018-steel.bh; } > bom.bh
sed -e 's/^steel = .*/steel = bom.bh/' "$template" > bom.ini
run --summary bom.ini > bom.sum 2>bom.err
check "a data file with a byte-order mark reads as without ($(cat bom.err))" \
    cmp -s bom.sum builtin.sum
sed -e "${L_first}s/^0/1e-320/" 1018-steel.bh > sub.bh
sed -e 's/^steel = .*/steel = sub.bh/' "$template" > sub.ini
run --summary sub.ini > sub.sum 2>sub.err
check "a subnormal in a data file is a number, as in a case file ($(cat sub.err))" \
    [ -s sub.sum ] && [ ! -s sub.err ]
awk '/^[0-9]/ && !done { print "1e999", $2; done = 1; next } { print }' 1018-steel.bh > big.bh
sed -e 's/^steel = .*/steel = big.bh/' "$template" > big.ini
refuse "an overflowing number in a data file" "./big.bh:$L_first: column 1: '1e999' is out of range" \
    --summary big.ini

# --- 5. The built-in case reads built-in data only -------------------------
mkdir cwd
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

# --- 6. Several tables to one device -----------------------------------------
mkdir dev6
# Standard output is a pipe here, as in "mrlg-report ... | less".
rc=$( { (cd dev6 && run -q --format csv -o /dev/stdout 2> ../dev6.err); echo $? > dev6.rc; } | cat > dev6.out; cat dev6.rc)
check "--format csv -o /dev/stdout: refused, exit 1 (got $rc)" [ "$rc" = 1 ]
check "--format csv -o /dev/stdout: the message says why" grep -q \
    'mrlg-report: -o /dev/stdout: not a regular file, and csv makes several files: give --data WHAT, or a directory DIR/' dev6.err
check "--format csv -o /dev/stdout: no /dev/stdout-summary files, nothing written" \
    [ ! -s dev6.out ] && [ -z "$(ls /dev | grep '^stdout-')" ]
refuse "--format png -o /dev/null" \
    "-o /dev/null: not a regular file, and png makes several files: give --figure N, or a directory DIR/" \
    -q --format png -o /dev/null
run -q --format csv --data summary -o /dev/stdout | cat > dev6.csv
check "--format csv --data summary -o /dev/stdout: the one table on the stream" \
    [ "$(head -n1 dev6.csv)" = "key,quantity,value,unit" ]

# /dev/stdout redirected to a file: written into, never renamed over (which
# replaced the machine's /dev/stdout link with a regular file).  Tried in a
# private /dev of a mount namespace, so that a regression cannot harm the
# real one.
if [ "$(id -u)" = 0 ] && unshare -m true 2>/dev/null; then
	unshare -m sh -c 'mount -t tmpfs mrlg-test /dev && ln -s /proc/self/fd/1 /dev/stdout &&
	    "$1" -q --format csv --data summary -o /dev/stdout > dev6-file.csv &&
	    { "$1" -q --format csv -o /dev/stdout > dev6-file2.csv 2>/dev/null; true; } &&
	    ls -A /dev > dev6-ls && [ -L /dev/stdout ]' sh "$report"; rc=$?
	check "-o /dev/stdout to a file: /dev/stdout is still a link, nothing else in /dev ($(cat dev6-ls 2>/dev/null | tr '\n' ' '))" \
	    [ "$rc" = 0 ] && [ "$(cat dev6-ls)" = stdout ]
	check "-o /dev/stdout to a file: the table is in the file" \
	    [ "$(head -n1 dev6-file.csv)" = "key,quantity,value,unit" ]
else
	ok "# SKIP /dev/stdout to a file: needs root and unshare -m for a private /dev"
fi
# A symbolic link stays one; the file it names is replaced.
echo old > real.pdf
ln -s real.pdf link.pdf
run -q -o link.pdf
check "-o link.pdf: still a link, to a new real.pdf" \
    [ -L link.pdf ] && [ "$(head -c 4 real.pdf)" = "%PDF" ]

# --- 18. Options that would be ignored ---------------------------------------
for opt in --check --summary '--table 2' '--table 1'; do
	refuse "$opt with --sweep" \
	    "${opt% *} does not go with --sweep, which writes one table row per point" \
	    $opt --sweep valve.h=1e-3:2e-3:1e-3
done
refuse "--check with --sweep and -o" "--check does not go with --sweep, which writes one table row per point" \
    -q --check --sweep valve.h=1e-3:2e-3:1e-3 -o sw.csv
check "--check with --sweep: no table written" [ ! -e sw.csv ]
refuse "-o x.pdf --format xlsx" "-o x.pdf: the name says pdf, --format says otherwise" \
    -q -o x.pdf --format xlsx
check "-o x.pdf --format xlsx: no PDF written" [ ! -e x.pdf ]
refuse "--format without a directory or device" \
    "--format names the kinds written into a directory or a device: give -o DIR/ (or a device)" \
    -q --format xlsx
refuse "--dpi without a PNG output" "--dpi needs a .png output (-o)" -q --dpi 300 -o d.pdf
check "--dpi without a PNG output: no PDF written" [ ! -e d.pdf ]
run -q --dpi 72 --figure 8 -o d72.png
check "--dpi with a PNG output is honoured (483 pt wide at 72 dpi: $(file -b d72.png | cut -d, -f2))" \
    sh -c "file -b d72.png | grep -q ' 483 x '"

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
    "valve.h: '\\x1b[31mred' $plain" --summary --set "valve.h=3 $esc[31mred"
refuse "an escape sequence in a key is quoted escaped" \
    "valve.h\\x1b[31m: unknown key" --summary --set "valve.h$esc[31m=1"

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
# The landing envelope runs only for the [envelope] keys, on a grid one
# point wide in the other direction (1000 x 7 points would take minutes).
run --keys | tail -n +2 | while IFS="$tab" read -r key unit def lo hi help; do
	case $key in
	envelope.n_vsink) env="--set envelope.n_mass=1" ;;
	envelope.n_mass) env="--set envelope.n_vsink=1" ;;
	envelope.*) env= ;;
	*) env=--no-envelope ;;
	esac
	for v in "$lo" "$hi"; do
		case $v in -|'>'*) continue ;; esac
		u=" $unit"; [ "$unit" = - ] && u=
		# shellcheck disable=SC2086
		run --summary $env --set "$key=$v$u" 2>&1 >/dev/null |
		    grep -Ev 'must be at least sizing|valve\.[A-Za-z_]+: [0-9]+ wraps, [0-9]+ stages' |
		    sed "s/^/$key=$v$u: /"
	done
done > ends.err
check "every key at the ends of its range: no engine refusal ($(head -c 300 ends.err))" \
    [ ! -s ends.err ]

# --- 8. A gap so small that the pressure drops overflow -----------------------
refuse "valve.h = 1e-100 mm through --set, as the TUI's editor" \
    "$MRLG_BUILTIN: valve.h: 1e-100 mm is too small: the gap's viscous resistance 12 mu l / (pi d h^3) overflows" \
    --summary --set "valve.h=1e-100 mm"

# --- 13. A case with no flow through the valve -----------------------------------
refuse "lift above the weight: said so" "$MRLG_BUILTIN: preliminary design (steps A-E): the lift, 3120 N, exceeds the weight mp g = 490.5 N and the strut never breaks out, so no fluid flows through the valve: there is no flow to design for" \
    --summary --set impact.mp=50kg
refuse "gas preload above the load: said so" "$MRLG_BUILTIN: preliminary design (steps A-E): the strut never breaks out: the weight less the lift, 1520 N, and the sink velocity do not overcome the gas preload of 1.385e+05 N, so no fluid flows through the valve: there is no flow to design for" \
    --summary --set strut.Pa0=1000bar

# --- 15. A file-size limit, an interrupt of the two writers, a case on stdin ---
mkdir lim
(ulimit -f 64; exec "$report" -q -o lim/r.pdf -o lim/r.xlsx) >/dev/null 2>lim.err; rc=$?
check "ulimit -f: exit 2, a failed write, not killed by SIGXFSZ (got $rc)" [ "$rc" = 2 ]
check "ulimit -f: nothing left in the directory ($(ls -A lim | tr '\n' ' '))" \
    [ -z "$(ls -A lim)" ]
# Two interrupts while the PDF lane and the forked XLSX lane write: each
# process removes its own temporary files (the child used to be orphaned).
mkdir hup
"$report" -q -o hup/r.pdf -o hup/r.xlsx 2>/dev/null & pid=$!
# Signal once the writers' temporary files are there (a fixed delay raced
# a fast machine: the review was done before the signal came).
i=0; while [ -z "$(ls -A hup)" ] && [ $i -lt 2000 ]; do sleep 0.005; i=$((i + 1)); done
kill -HUP $pid; sleep 0.02; kill -HUP $pid 2>/dev/null
wait $pid; rc=$?
# The table writer may outlive its parent by a moment, removing its files.
i=0; while [ -n "$(ls -A hup)" ] && [ $i -lt 100 ]; do sleep 0.05; i=$((i + 1)); done
check "two SIGHUPs while both lanes write: died of SIGHUP (got $rc), nothing left ($(ls -A hup | tr '\n' ' '))" \
    sh -c "[ '$rc' = 129 ] && [ -z \"\$(ls -A hup)\" ]"
run --summary - < cases/a.ini > stdin.sum 2>&1
run --summary cases/a.ini > file.sum 2>&1
check "a case on standard input (-) gives the file's summary" cmp -s stdin.sum file.sum
run -q --stdin-name cases/a.ini -o stdin-out/ - < cases/a.ini
check "--stdin-name names the outputs of -o DIR/ (got: $(ls stdin-out | tr '\n' ' '))" \
    [ -s stdin-out/a.pdf ]
printf '[valve]\nh = x\n' | run --summary --stdin-name cases/typo.ini - >/dev/null 2>stdin.err
check "a message about a case on stdin names it by --stdin-name" \
    grep -q '^mrlg-report: cases/typo.ini:2: valve.h' stdin.err
refuse "--stdin-name without -" "--stdin-name names the case read from standard input, given as -" \
    --stdin-name x.ini --summary
refuse "- twice" "standard input (-) is one case, given twice" --summary - -

# --- 3 (the class). A link planted by another user in a shared directory ----
# mrlg-report keeps a symbolic link and replaces the file it names; realpath
# reads the link itself, so with root (or with fs.protected_symlinks off) a
# link that another user left in /tmp had its target replaced.  Now such a
# link is refused, as the kernel's rule would; the user's own link is kept.
if [ "$(id -u)" = 0 ] && id nobody >/dev/null 2>&1; then
	mkdir shared && chmod 1777 shared
	echo precious > victim
	ln -s "$W/victim" shared/review.pdf && chown -h nobody shared/review.pdf
	run -q -o shared/review.pdf 2>planted.err; rc=$?
	check "a link of another user in a sticky shared directory: refused (exit $rc)" \
	    sh -c "[ '$rc' = 2 ] && grep -q 'a symbolic link of another user (uid [0-9]*) in a shared directory: not followed' planted.err"
	check "... and the file it names is untouched" [ "$(cat victim)" = precious ]
	ln -s "$W/victim" shared/s.csv && chown -h nobody shared/s.csv
	timeout 60 "$top_builddir/render/mrlg-survey" -o shared/s.csv --samples 1 >/dev/null \
	    2>planted.err; rc=$?
	check "mrlg-survey -o: the same link refused, nothing truncated (exit $rc)" \
	    sh -c "[ '$rc' = 2 ] && [ \"\$(cat victim)\" = precious ]"
	ln -s "$W/victim" shared/mine.pdf
	run -q -o shared/mine.pdf; rc=$?
	check "the user's own link in the shared directory is kept and its file replaced (exit $rc)" \
	    sh -c "[ '$rc' = 0 ] && [ -L shared/mine.pdf ] && head -c 5 victim | grep -q '%PDF-'"
else
	ok "# SKIP links of another user: needs root and a user nobody"
fi

# --- 14. A wide gap: a weakly damped what-if, not a refused review ------------
# A 3 mm gap (4.5 mm, 8 mm) relaxes the valve drop in microseconds: the
# explicit stepper stopped at its 100 000-step limit and the whole review
# was refused.  Now the run goes on with the stiff stepper, and the review
# judges what happens: the stroke stops early and goes on (the gear rings
# on its tyre), a design requirement not met.
# The landing envelope is left out: with such a gap every plateau landing of
# it runs to its step limit (~30 s CPU for the 77 points), and it is not
# what this test is about.
for h in 3 4.5 8; do
	run --check --no-envelope --set "valve.h=${h}mm" >wide.sum 2>wide.err; rc=$?
	check "valve.h=${h}mm: the review runs, --check exits 3 (got $rc: $(head -c 200 wide.err))" \
	    [ "$rc" = 3 ]
	check "valve.h=${h}mm: no step limit, results in the summary" \
	    sh -c '! grep -q "step limit" wide.err && grep -q "^failsafe.peak_force	[0-9]" wide.sum'
	check "valve.h=${h}mm: the finding says the stroke stops and goes on, the gear oscillates" \
	    grep -q "not met: worst.one_stroke: the stroke stops at .* mm (t = .* s) and then goes on to .* mm: the gear oscillates on its tyre" wide.err
done
# The same class: a worst case that bottoms the strut with the case's valve
# (an 8 m/s landing, a 500 kg wheel, a 0.1 bar gas charge) refused the whole
# review; it is a requirement not met, with the review written.
# (The PDF of the last two failed on the fail-safe figure's metrics table,
# whose "eta" column over two zeros is 7 pt wide: a column narrow by nature
# was taken for one squeezed too far.)
for s in impact.Vsink=8m/s impact.mw=500kg strut.Pa0=0.1bar; do
	out=bottoms-${s%%=*}.pdf
	run --check --set "$s" -o "$out" >/dev/null 2>bottoms.err; rc=$?
	check "$s: the review is written ($out), --check exits 3 (got $rc: $(grep -v 'not met\|conditional' bottoms.err | head -c 200))" \
	    sh -c "[ '$rc' = 3 ] && [ -s '$out' ]"
	check "$s: not met: worst.stroke, the strut bottoms at a time and stroke" \
	    grep -q "not met: worst.stroke: the strut bottoms: impact: the strut bottoms at t = [0-9.]* s (stroke [0-9.]* mm" bottoms.err
done
check "the built-in case's worst-case landing is one stroke (met)" sh -c \
    "$report --set valve.h=0.59mm -o one.csv --data requirements && grep -q '^worst.one_stroke,.*,met,one stroke to' one.csv && grep -q '^failsafe.one_stroke,.*,met,' one.csv"

done_testing
