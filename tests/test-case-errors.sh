#!/bin/sh
# test-case-errors.sh - every kind of bad case file is refused with
# "file:line: key: reason", exit status 1 and nothing on stdout.
. "${top_srcdir:-$(dirname "$0")/..}/tests/tap.sh"

cp "$top_srcdir/templates/1018-steel.bh" "$top_srcdir/templates/mr-fluid.bht" "$work/"

# refuse NAME 'EXPECTED MESSAGE' SED-EXPRESSION: edit the template, expect the message.
refuse() {
	local name=$1 want=$2 expr=$3 f="$work/$1.ini"
	sed -e "$expr" "$template" > "$f"
	expect_error "$name" "$want" "$f"
}

# expect_error NAME 'EXPECTED MESSAGE' ARGS...: run mrlg-report --summary ARGS.
expect_error() {
	local name=$1 want=$2 got rc; shift 2
	got=$("$report" --summary "$@" 2>&1 >"$work/stdout"); rc=$?
	if [ "$rc" = 1 ] && [ "$got" = "mrlg-report: $want" ] && [ ! -s "$work/stdout" ]; then
		ok "$name: $want"
	else
		not_ok "$name: want exit 1 and '$want', got exit $rc and '$got'"
	fi
}

line_of() { grep -n "^$1 *=" "$template" | head -n1 | cut -d: -f1; }
L_h=$(line_of h); L_va0=$(line_of va0); L_mp=$(line_of mp); L_stages=$(line_of stages)
L_wraps=$(line_of wraps); L_Pa0=$(line_of Pa0)

W=$work
refuse unknown-key "$W/unknown-key.ini:$L_Pa0: strut.Pa00: unknown key" 's/^Pa0 =/Pa00 =/'
L_strut=$(grep -n '^\[strut\]' "$template" | cut -d: -f1)
refuse unknown-section "$W/unknown-section.ini:$L_strut: [strutt]: unknown section" 's/^\[strut\]/[strutt]/'
# A header alone, an empty one, or one with text after it (issue 14 item 11).
refuse lone-section "$W/lone-section.ini:$L_strut: [bogus]: unknown section" 's/^\[strut\]/[bogus]\n&/'
refuse empty-section "$W/empty-section.ini:$L_strut: []: a section header needs a name" 's/^\[strut\]/[]\n&/'
refuse header-junk "$W/header-junk.ini:$L_strut: expected '[section]' or 'key = value'" 's/^\[strut\]/[strut] junk/'
refuse header-blanks "$W/header-blanks.ini:$L_strut: [ strut ]: unknown section" 's/^\[strut\]/[ strut ]/'
refuse missing "$W/missing.ini: strut.Pa0: missing (required: initial gas pressure (Table 1))" '/^Pa0 =/d'
refuse malformed "$W/malformed.ini:$L_h: valve.h: 'abc' is not a number" 's/^h = .*/h = abc/'
refuse nan "$W/nan.ini:$L_h: valve.h: 'nan mm' is not a number" 's/^h = .*/h = nan mm/'
refuse inf "$W/inf.ini:$L_h: valve.h: 'inf' is not a number" 's/^h = .*/h = inf/'
refuse huge "$W/huge.ini:$L_h: valve.h: '1e999 mm' is out of range" 's/^h = .*/h = 1e999 mm/'
refuse stiff-fluid "$W/stiff-fluid.ini:$(line_of beta): fluid.beta: must be greater than 0 and at most 2e+10 Pa" 's/^beta = .*/beta = 25 GPa/'
refuse wrong-unit "$W/wrong-unit.ini:$L_h: valve.h: unit 'kg' cannot be converted to m" 's/^h = .*/h = 5 kg/'
refuse unknown-unit "$W/unknown-unit.ini:$L_h: valve.h: unknown unit 'furlongz'" 's/^h = .*/h = 3 furlongz/'
refuse zero-gap "$W/zero-gap.ini:$L_h: valve.h: must be greater than 0 m" 's/^h = .*/h = 0 mm/'
refuse negative-volume "$W/negative-volume.ini:$L_va0: strut.va0: must be greater than 0 m3" 's/^va0 = .*/va0 = -170 cm3/'
refuse negative-mass "$W/negative-mass.ini:$L_mp: impact.mp: must be greater than 0 kg" '0,/^mp = .*/s//mp = -473 kg/'
refuse zero-stages "$W/zero-stages.ini:$L_stages: valve.stages: must be at least 1 and at most 20" 's/^stages = .*/stages = 0/'
refuse fractional-stages "$W/fractional-stages.ini:$L_stages: valve.stages: '2.5' is not a whole number" 's/^stages = .*/stages = 2.5/'
refuse no-root "$W/no-root.ini:$L_wraps: valve.wraps: 40 wraps, 3 stages: Eq. 6a has no positive root: coil width 20.6 mm plus gap 0.59 mm must be less than D/2 = 18 mm" 's/^wraps = .*/wraps = 40/'
refuse no-coil "$W/no-coil.ini:$L_wraps: valve.wraps: 4 wraps, 4 stages: no room for a coil: stage length 11.2 mm is less than the two flanges, 2 tb = 11.3 mm" 's/^wraps = .*/wraps = 4/; s/^stages = .*/stages = 4/'
refuse gas-exhausted "$W/gas-exhausted.ini:$L_va0: strut.va0: 170 cm3 of gas is exhausted by the 125 mm stroke at zero load (a2o stroke = 173.125 cm3)" 's/^m = 1.1 .*/&\nstroke = 125 mm/'
refuse areas "$W/areas.ini:$(line_of a2o): strut.a2o: must exceed strut.a2i (10.18 cm2)" 's/^a2o = .*/a2o = 9 cm2/'
refuse duplicate "$W/duplicate.ini:$((L_h + 1)): valve.h: given twice (first on line $L_h)" 's/^h = .*/&\nh = 0.6 mm/'
refuse syntax "$W/syntax.ini:$((L_h + 1)): expected '[section]' or 'key = value'" 's/^h = .*/&\nthis line has no equals sign/'
refuse tau-level "$W/tau-level.ini:$(line_of tau_levels): control.tau_levels: 80 kPa exceeds fluid.tau_y_max = 55 kPa" 's/^tau_levels = .*/tau_levels = 0, 80 kPa/'
# [control] and [envelope] (issue 10): a supply of no voltage, a delay longer than the impact,
# an envelope of more than 10 000 landings (the later of the two counts is named), a strategy
# or a driver that does not exist.
L_ctl=$(($(line_of tau_levels) + 1))
refuse supply-zero "$W/supply-zero.ini:$L_ctl: control.supply_voltage: must be greater than 0 and at most 1e+06 V" 's/^tau_levels = .*/&\nsupply_voltage = 0 V/'
refuse supply-negative "$W/supply-negative.ini:$L_ctl: control.supply_voltage: must be greater than 0 and at most 1e+06 V" 's/^tau_levels = .*/&\nsupply_voltage = -28 V/'
refuse delay-long "$W/delay-long.ini:$L_ctl: control.delay: 300 ms is longer than the impact (solver.t_end = 0.2 s)" 's/^tau_levels = .*/&\ndelay = 0.3 s/; s/^t_end = .*/t_end = 0.2 s/'
refuse strategy "$W/strategy.ini:$L_ctl: control.strategy: 'bang-bang' is not a strategy (constant, plateau or passive)" 's/^tau_levels = .*/&\nstrategy = bang-bang/'
refuse driver "$W/driver.ini:$L_ctl: control.driver: 'pwm' is not a driver (current or voltage)" 's/^tau_levels = .*/&\ndriver = pwm/'
refuse envelope-grid "$W/envelope-grid.ini:$((L_ctl + 2)): envelope.n_mass: a grid of 200 x 51 = 10200 points is over 10000" 's/^tau_levels = .*/&\n[envelope]\nn_vsink = 200\nn_mass = 51/'
refuse envelope-grid-v "$W/envelope-grid-v.ini:$((L_ctl + 2)): envelope.n_vsink: a grid of 101 x 100 = 10100 points is over 10000" 's/^tau_levels = .*/&\n[envelope]\nn_mass = 100\nn_vsink = 101/'
sed -e 's/^tau_levels = .*/&\n[envelope]\nn_vsink = 100\nn_mass = 100/' "$template" > "$W/envelope-10000.ini"
check "an envelope of exactly 10 000 landings is accepted" sh -c "'$report' --summary '$W/envelope-10000.ini' >/dev/null"
long=$(printf 'name = %0210d' 0)
refuse long-line "$W/long-line.ini:$(line_of name): line is 217 characters long, more than 199" "s/^name = .*/$long/"

# Files that are not case files at all.
expect_error missing-file "$W/nope.ini: No such file or directory" "$W/nope.ini"
expect_error directory "$W: not a regular file" "$W"

# A B-H curve that is not monotone.
sed -e 's/^795.775		0.925/795.775		0.2/' "$top_srcdir/templates/1018-steel.bh" > "$W/bad.bh"
sed -e 's/^steel = .*/steel = bad.bh/' "$template" > "$W/bad-steel.ini"
expect_error non-monotone "$W/bad.bh:5: curve is not monotone: column 2 must increase strictly (0.2 after 0.2503)" "$W/bad-steel.ini"

# --set goes through the same checks.
expect_error set-unit "valve.h: unit 'kg' cannot be converted to m" --set valve.h=5kg
expect_error set-key "valve.hh: unknown key" --set valve.hh=1mm
expect_error set-syntax "valve.h: expected section.key=value" --set valve.h

# [certification]: the keys a basis needs and the rules' limits (on the far23 template).
far23="$top_srcdir/templates/far23-example.ini"
cline() { grep -n "^$1 *=" "$far23" | head -n1 | cut -d: -f1; }
refuse23() {
	local name=$1 want=$2 expr=$3 f="$work/$1.ini"
	sed -e "$expr" "$far23" > "$f"
	expect_error "$name" "$want" "$f"
}
L_basis=$(cline basis)
for k in mass wing_area unit_mass n_limit; do
	refuse23 "cert-no-$k" "$W/cert-no-$k.ini:$L_basis: certification.$k: missing: certification.basis = far23 needs it" "/^$k =/d"
done
refuse23 cert-lift "$W/cert-lift.ini:$(cline lift_ratio): certification.lift_ratio: 0.7 exceeds the 0.667 that far23 allows (23.725(b))" 's/^lift_ratio = .*/lift_ratio = 0.7/'
refuse23 cert-lift-range "$W/cert-lift-range.ini:$(cline lift_ratio): certification.lift_ratio: must be at least -1 and at most 1" 's/^lift_ratio = .*/lift_ratio = 1.2/'
refuse23 cert-lift-negative "$W/cert-lift-negative.ini:$(cline lift_ratio): certification.lift_ratio: must be -1 (the rule's) or from 0 to 1" 's/^lift_ratio = .*/lift_ratio = -0.5/'
refuse23 cert-n-limit "$W/cert-n-limit.ini:$(cline n_limit): certification.n_limit: 2.5 is below the 2.67 that far23 asks for (23.473(g))" 's/^n_limit = .*/n_limit = 2.5/'
refuse23 cert-unit-mass "$W/cert-unit-mass.ini:$(cline unit_mass): certification.unit_mass: 1200 kg exceeds the aircraft's certification.mass = 1080 kg" 's/^unit_mass = .*/unit_mass = 1200 kg/'
refuse23 cert-takeoff-far23 "$W/cert-takeoff-far23.ini:$(($(cline n_limit) + 1)): certification.takeoff_mass: is for far25 only: far23 has no take-off drop case" 's/^n_limit = .*/&\ntakeoff_mass = 1100 kg/'
refuse23 cert-basis "$W/cert-basis.ini:$L_basis: certification.basis: 'far26' is not a basis: none, far23 or far25" 's/^basis = .*/basis = far26/'
refuse23 cert-far25-takeoff "$W/cert-far25-takeoff.ini:$L_basis: certification.takeoff_mass: missing: certification.basis = far25 needs it" 's/^basis = .*/basis = far25/; s/^lift_ratio = .*/lift_ratio = 1/'
refuse23 cert-far25-light "$W/cert-far25-light.ini:$(($(cline n_limit) + 1)): certification.takeoff_mass: 1000 kg is below the landing mass certification.mass = 1080 kg" 's/^basis = .*/basis = far25/; s/^lift_ratio = .*/lift_ratio = 1/; s/^n_limit = .*/&\ntakeoff_mass = 1000 kg/'
expect_error cert-set "(built-in i23-nose.ini): certification.mass: missing: certification.basis = far23 needs it" --set certification.basis=far23
# Nothing is written for a refused case.
sed -e '/^mass =/d' "$far23" > "$W/cert-nothing.ini"
"$report" -o "$W/cert-nothing.pdf" -o "$W/cert-nothing.csv" --data requirements "$W/cert-nothing.ini" 2>/dev/null
check "a refused certification case writes no file" test ! -e "$W/cert-nothing.pdf" -a ! -e "$W/cert-nothing.csv"
check "the far23 template is accepted" sh -c "'$report' --summary '$far23' >/dev/null"

# The template itself is accepted, from another directory too (its data files are built in).
check "the template is accepted" sh -c "'$report' --summary '$template' >/dev/null"
cp "$template" "$W/copy.ini"; rm "$W/1018-steel.bh" "$W/mr-fluid.bht"
check "a copy without its data files uses the built-in curves" sh -c "'$report' --summary '$W/copy.ini' >/dev/null"
# CRLF line ends read the same.
sed -e 's/$/\r/' "$template" > "$W/crlf.ini"
check "CRLF line ends give the same summary" sh -c "'$report' --summary '$W/crlf.ini' | cut -f1,2 > '$W/a'; '$report' --summary '$template' | cut -f1,2 > '$W/b'; cmp -s '$W/a' '$W/b'"
done_testing
