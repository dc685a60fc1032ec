#!/bin/sh
# test-adversarial.sh - hostile and extreme case files (issue 6).  Each is
# refused with a clear message, exit status 1 and nothing on stdout, or gives
# a correct summary; never a crash, a hang, NaN or inf.
. "${top_srcdir:-$(dirname "$0")/..}/tests/tap.sh"

W=$work
cp "$top_srcdir/templates/1018-steel.bh" "$top_srcdir/templates/mr-fluid.bht" "$W/"
# Every run is bounded: a hang fails the test instead of stalling make check.
run() { timeout 60 "$report" "$@"; }

# refuse NAME 'EXPECTED MESSAGE' ARGS...: mrlg-report --summary ARGS must
# exit 1 with exactly that message and print nothing on stdout.
refuse() {
	local name=$1 want=$2 got rc; shift 2
	got=$(run --summary "$@" 2>&1 >"$W/stdout"); rc=$?
	if [ "$rc" = 1 ] && [ "$got" = "mrlg-report: $want" ] && [ ! -s "$W/stdout" ]; then
		ok "$name: $want"
	else
		not_ok "$name: want exit 1 and '$want', got exit $rc and '$got'"
	fi
}

# summary NAME ARGS...: mrlg-report --summary ARGS must succeed, print
# nothing on stderr and only finite numbers; the summary is left in $W/NAME.
summary() {
	local name=$1 rc; shift
	run --summary "$@" >"$W/$name" 2>"$W/$name.err"; rc=$?
	if [ "$rc" != 0 ] || [ -s "$W/$name.err" ]; then
		not_ok "$name: want a summary, got exit $rc and '$(cat "$W/$name.err")'"
	elif [ ! -s "$W/$name" ] || awk -F '\t' 'NF != 3 || $2 !~ /^-?[0-9.]+(e[-+][0-9]+)?$/ \
	    { bad = 1 } END { exit !bad }' "$W/$name"; then
		not_ok "$name: the summary holds something that is not a finite number"
	else
		ok "$name: a summary of finite numbers"
	fi
}

# value FILE KEY: a quantity of a summary.
value() { awk -F '\t' -v k="$2" '$1 == k { print $2 }' "$1"; }

# edit NAME SED-EXPRESSION: the template edited, as $W/NAME.ini.
edit() { sed -e "$2" "$template" > "$W/$1.ini"; }

# --- Extreme physics -----------------------------------------------------

# A gap of 1 um: the flow runs; the case's own valve then has the zero-field
# drop of a plain slot, dP0 = 12 mu l Q / (pi d h^3), whatever the gap.
edit gap-1um 's/^h = .*/h = 1 um/'
summary gap-1um "$W/gap-1um.ini"
if [ -s "$W/gap-1um" ]; then
	got=$(value "$W/gap-1um" valve.dp0) d=$(value "$W/gap-1um" valve.d) q=$(value "$W/gap-1um" valve.q_max)
	check "gap-1um: dP0 = $got Pa is 12 mu l Q / (pi d h^3) with d = $d m, Q = $q m3/s" \
	    awk -v g="$got" -v d="$d" -v q="$q" \
	    'BEGIN { w = 12 * 0.1 * 0.045 * q / (3.14159265358979 * d * 1e-18);
	    exit !(g > 0 && (g - w) / w < 1e-4 && (w - g) / w < 1e-4) }'
	check "gap-1um: the chosen design does not depend on the case's own gap" sh -c \
	    "run() { '$report' --summary \"\$@\"; }; run | grep '^sizing\.' > '$W/a'; grep '^sizing\.' '$W/gap-1um' > '$W/b'; cmp -s '$W/a' '$W/b'"
fi
refuse gap-zero "$W/gap-zero.ini:$(grep -n '^h =' "$template" | cut -d: -f1): valve.h: must be greater than 0 m" \
    "$(edit gap-zero 's/^h = .*/h = 0 um/'; echo "$W/gap-zero.ini")"

# A sink velocity of 10 m/s bottoms the strut in the first impact of the flow.
refuse vsink-10 "(built-in i23-nose.ini): preliminary design (steps A-E): impact: the strut bottoms at t = 0.033411 s (stroke 122.74 mm reaches the usable 122.74 mm)" --set impact.Vsink=10m/s
summary template
grep '^valve\.' "$W/template" > "$W/template.valve"
refuse vsink-zero "impact.Vsink: must be greater than 0 m/s" --set impact.Vsink=0

# A gas volume that the stroke exhausts.
L_va0=$(grep -n '^va0 =' "$template" | cut -d: -f1)
edit gas-exhausted 's/^m = 1.1 .*/&\nstroke = 125 mm/'
refuse gas-exhausted "$W/gas-exhausted.ini:$L_va0: strut.va0: 170 cm3 of gas is exhausted by the 125 mm stroke at zero load (a2o stroke = 173.125 cm3)" "$W/gas-exhausted.ini"
refuse gas-exhausted-set "(built-in i23-nose.ini):$L_va0: strut.va0: 170 cm3 of gas is exhausted by the 125 mm stroke at zero load (a2o stroke = 173.125 cm3)" --set strut.stroke=125mm
edit chamber-emptied 's/^m = 1.1 .*/&\nstroke = 130 mm/; s/^va0 = .*/va0 = 400 cm3/'
refuse chamber-emptied "$W/chamber-emptied.ini:$(($(grep -n '^m = 1.1' "$template" | cut -d: -f1) + 1)): strut.stroke: 130 mm would empty chamber 2 (v20 / a2i = 129.666 mm)" "$W/chamber-emptied.ini"

# A yield stress far beyond what the fluid curve (and so the coil) can make.
refuse tau-10MPa "mr-fluid.bht (built-in): gives tau_y = 55 kPa at Hf = 236 kA/m, but fluid.tau_y_max is 1e+04 kPa" --set fluid.tau_y_max=10MPa
edit tau-beyond-data 's/^tau_y_max = .*/tau_y_max = 95 kPa/; s/^Bf = .*/Bf = 1.275 T/; s/^Hf = .*/Hf = 1000 kA\/m/'
refuse tau-beyond-data "$W/mr-fluid.bht: its data span H = 0-500 kA/m, fluid.Hf = 1000 kA/m lies outside" "$W/tau-beyond-data.ini"
# At the curve's last point the case's own valve needs 6.2 A, beyond the
# 2.65 A allowance: the summary says so, and the sweep still finds a design.
edit tau-curve-end 's/^tau_y_max = .*/tau_y_max = 75 kPa/; s/^Bf = .*/Bf = 0.925 T/; s/^Hf = .*/Hf = 500 kA\/m/'
summary tau-curve-end "$W/tau-curve-end.ini"
check "tau-curve-end: the case's valve needs more current than the 2.65 A allowance" awk -v i="$(value "$W/tau-curve-end" valve.current)" 'BEGIN { exit !(i > 2.65) }'
refuse tau-level "(built-in i23-nose.ini): control.tau_levels: 80 kPa exceeds fluid.tau_y_max = 55 kPa" --set 'control.tau_levels=0, 80 kPa'

# Values the schema allows one by one that overflow together.
refuse resistivity-1e300 "(built-in i23-nose.ini): results: valve.power (power to achieve tau_y_max) is out of range: the case's values are too extreme for it" --set valve.resistivity=1e300
refuse underflow "valve.h: must be greater than 0 m" --set valve.h=1e-999mm

# B-H curves that are not monotone.
sed -e 's/^795.775		0.925/795.775		0.2/' "$top_srcdir/templates/1018-steel.bh" > "$W/b-falls.bh"
sed -e 's/^1591.55	/700	/' "$top_srcdir/templates/1018-steel.bh" > "$W/h-falls.bh"
sed -e 's/^795.775		0.925/795.775		0.2503/' "$top_srcdir/templates/1018-steel.bh" > "$W/b-flat.bh"
printf '0 0\n1 1\n' > "$W/two-points.bh"
for bh in b-falls h-falls b-flat two-points; do
	edit "steel-$bh" "s/^steel = .*/steel = $bh.bh/"
done
refuse b-falls "$W/b-falls.bh:5: curve is not monotone: column 2 must increase strictly (0.2 after 0.2503)" "$W/steel-b-falls.ini"
refuse h-falls "$W/h-falls.bh:6: curve is not monotone: column 1 must increase strictly (700 after 795.775)" "$W/steel-h-falls.ini"
refuse b-flat "$W/b-flat.bh:5: curve is not monotone: column 2 must increase strictly (0.2503 after 0.2503)" "$W/steel-b-flat.ini"
refuse two-points "$W/two-points.bh: needs at least 3 points, has 2" "$W/steel-two-points.ini"

# --- Files that are not sensible case files ------------------------------

: > "$W/empty.ini"
refuse empty "$W/empty.ini: case.name: missing (required: name of the design, shown on the report)" "$W/empty.ini"
# 10 MB: refused from its size, without reading it.
{ cat "$template"; head -c 10485760 /dev/zero | tr '\0' '#'; } > "$W/10mb.ini"
refuse 10mb "$W/10mb.ini: $(wc -c < "$W/10mb.ini" | tr -d ' ') bytes is too large for a case file (at most 1048576)" "$W/10mb.ini"
# Just under the limit, but one line of it: refused at that line.
{ cat "$template"; head -c 1000000 /dev/zero | tr '\0' 'x'; } > "$W/1mb-line.ini"
refuse 1mb-line "$W/1mb-line.ini:$(($(wc -l < "$template") + 1)): line is 1000000 characters long, more than 199" "$W/1mb-line.ini"
mkdir "$W/dir.ini"
refuse directory "$W/dir.ini: not a regular file" "$W/dir.ini"
refuse dev-null "/dev/null: not a regular file" /dev/null
# A FIFO must not wait for a writer.
if mkfifo "$W/fifo.ini" 2>/dev/null; then
	refuse fifo "$W/fifo.ini: not a regular file" "$W/fifo.ini"
fi
# A directory name too long to keep is refused, not cut short (that would
# read the built-in curves instead of the ones beside the case).
long_dir=$W/$(printf '%0120d' 0)/$(printf '%0120d' 1)
mkdir -p "$long_dir" && cp "$template" "$long_dir/case.ini"
refuse long-dir "$long_dir/case.ini: the directory name is longer than 255 bytes" "$long_dir/case.ini"
printf '0 0\n1 1\000junk\n2 2\n' > "$W/nul.bh"
edit steel-nul "s/^steel = .*/steel = nul.bh/"
refuse nul-curve "$W/nul.bh:2: contains a NUL byte" "$W/steel-nul.ini"
if [ "$(id -u)" != 0 ]; then
	cp "$template" "$W/unreadable.ini"; chmod 000 "$W/unreadable.ini"
	refuse unreadable "$W/unreadable.ini: Permission denied" "$W/unreadable.ini"
fi
L_h=$(grep -n '^h =' "$template" | cut -d: -f1)
printf '[case]\nname = x\0y\n' > "$W/nul.ini"
refuse nul "$W/nul.ini:2: contains a NUL byte" "$W/nul.ini"
head -c 4096 /dev/urandom > "$W/random.ini"
check "random bytes: exit 1 with one message, nothing on stdout" sh -c \
    "timeout 60 '$report' --summary '$W/random.ini' >'$W/stdout' 2>'$W/stderr'; [ \$? = 1 ] && [ ! -s '$W/stdout' ] && [ \$(wc -l < '$W/stderr') = 1 ]"

# Non-UTF-8 bytes: in a name (it reaches Pango and terminals) or a unit.
L_name=$(grep -n '^name =' "$template" | cut -d: -f1)
edit latin1-name "s/^name = .*/name = Stra$(printf '\337')e/"
refuse latin1-name "$W/latin1-name.ini:$L_name: case.name: holds bytes that are not UTF-8, which a case file cannot carry" "$W/latin1-name.ini"
edit overlong "s/^name = .*/name = $(printf '\300\257')/"
refuse overlong-utf8 "$W/overlong.ini:$L_name: case.name: holds bytes that are not UTF-8, which a case file cannot carry" "$W/overlong.ini"
refuse latin1-set "case.name: holds bytes that are not UTF-8, which a case file cannot carry" --set "case.name=$(printf 'caf\351')"
edit utf8-name "s/^name = .*/name = Straße – nose gear/"
summary utf8-name "$W/utf8-name.ini"
edit latin1-unit "s/^h = .*/h = 590 $(printf '\265')m/"
refuse latin1-unit "$W/latin1-unit.ini:$L_h: valve.h: unknown unit '$(printf '\265')m'" "$W/latin1-unit.ini"
edit utf8-unit "s/^h = .*/h = 590 µm/"
summary utf8-unit "$W/utf8-unit.ini"
check "utf8-unit: 590 um is the template's 0.59 mm" sh -c "grep '^valve\.' '$W/utf8-unit' | cmp -s - '$W/template.valve'"

# CRLF line ends and a byte-order mark read the same as the template.
sed -e 's/$/\r/' "$template" > "$W/crlf.ini"
printf '\357\273\277' | cat - "$template" > "$W/bom.ini"
printf '\357\273\277' | cat - "$W/crlf.ini" > "$W/bom-crlf.ini"
for f in crlf bom bom-crlf; do
	summary "$f" "$W/$f.ini"
	check "$f: same summary as the template" cmp -s "$W/$f" "$W/template"
done
# A BOM anywhere but at the start is part of the key; the message says so,
# since the key looks right on a terminal.
printf '\357\273\277[case]\n\357\273\277name = x\n' > "$W/bom-twice.ini"
refuse bom-twice "$W/bom-twice.ini:2: case.$(printf '\357\273\277')name: unknown key (it holds bytes that are not ASCII, such as a byte-order mark)" "$W/bom-twice.ini"
# Old Mac line ends (CR only) make one long line.
tr '\n' '\r' < "$template" > "$W/cr.ini"
refuse cr-only "$W/cr.ini:1: line is $(($(wc -c < "$template") - 1)) characters long, more than 199" "$W/cr.ini"

# --set values a case file could not carry back are refused, not saved broken.
refuse set-comment "case.name: holds a '#' or ';' that would start a comment, which a case file cannot carry" --set 'case.name=gear #2'
refuse set-blanks "case.name: holds blanks at the start or end, which a case file cannot carry" --set 'case.name= gear'
refuse set-long "case.name: 193 characters long, more than the 192 a case-file line holds for it" --set "case.name=$(printf '%0193d' 0)"
done_testing
