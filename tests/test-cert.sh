#!/bin/sh
# test-cert.sh - the certification path of mrlg-report on the illustrative
# far23 template: --check's verdicts and exit status, the requirements and
# certification CSV tables read back.
. "${top_srcdir:-$(dirname "$0")/..}/tests/tap.sh"

far23="$top_srcdir/templates/far23-example.ini"
W=$work

# --check: a conditional verdict is printed, the exit status is 0.
"$report" --check --summary "$far23" >"$W/summary" 2>"$W/check"; rc=$?
check "--check exits 0 with conditional verdicts only (got $rc)" [ "$rc" = 0 ]
check "--check prints the conditional coil current" grep -q ": conditional: valve.current: I = 2.593 A " "$W/check"
check "--check prints the conditional reserve-drop load factor" grep -q ": conditional: cert.reserve.load_factor: n = " "$W/check"
check "--check prints nothing not met" sh -c "! grep -q 'not met' '$W/check'"
for k in cert.limit.drop_height cert.limit.sink_speed cert.limit.effective_mass cert.limit.peak_force \
    cert.limit.ground_factor cert.limit.load_factor cert.limit.max_stroke cert.limit.efficiency \
    cert.reserve.drop_height cert.reserve.sink_speed cert.reserve.peak_force cert.reserve.max_stroke \
    cert.reserve.bottoms; do
	check "--summary has $k" grep -q "^$k	" "$W/summary"
done
check "far23 has no take-off keys" sh -c "! grep -q '^cert.takeoff' '$W/summary'"
# 23.725(a) by hand: W/S = 12.288969 lb/ft2, h = 3.6 sqrt(W/S) = 12.620025 in = 0.320549 m.
check "the limit drop height is 0.320549 m" grep -q "^cert.limit.drop_height	0.320549	m" "$W/summary"

# A lower n_limit: exit 3, naming each requirement not met.
"$report" --check --set certification.n_limit=3 --summary "$far23" >/dev/null 2>"$W/check3"; rc=$?
check "--check exits 3 when a requirement is not met (got $rc)" [ "$rc" = 3 ]
check "--check names the limit drop's load factor" grep -q ": not met: cert.limit.load_factor: n = " "$W/check3"
check "--check names the reserve drop's load factor" grep -q ": not met: cert.reserve.load_factor: n = " "$W/check3"

# far25 adds the take-off keys.
"$report" -q --set certification.basis=far25 --set certification.lift_ratio=1 \
    --set "certification.takeoff_mass=1150 kg" --summary "$far23" >"$W/s25"
for k in cert.takeoff.sink_speed cert.takeoff.peak_force cert.takeoff.load_factor; do
	check "far25 --summary has $k" grep -q "^$k	" "$W/s25"
done
check "far25: take-off 6 ft/s = 1.8288 m/s" grep -q "^cert.takeoff.sink_speed	1.8288	m/s" "$W/s25"

# The CSV tables.
"$report" -q -o "$W/req.csv" --data requirements "$far23"
check "requirements CSV header" sh -c "head -n1 '$W/req.csv' | grep -qx 'id,kind,requirement,value,sense,limit,margin,unit,verdict,found'"
check "requirements CSV: the current row is conditional with 2.5 A as its limit" \
    sh -c "grep '^valve.current,requirement,' '$W/req.csv' | grep -q ',2.5,.*,A,conditional,'"
check "requirements CSV: the checks of the computation are marked as checks" \
    sh -c "grep -q '^check.target,check,' '$W/req.csv'"
"$report" -q -o "$W/cert.csv" --data certification "$far23"
check "certification CSV: 4 cases (limit, reserve, each at zero field)" [ "$(($(wc -l < "$W/cert.csv") - 1))" = 4 ]
check "certification CSV: the fail-safe cases are at zero field" \
    sh -c "grep -c '^[a-z ]*drop,23.72[57](a),1,0,' '$W/cert.csv' | grep -qx 2"
"$report" -q -o "$W/none.csv" --data certification 2>"$W/err"; rc=$?
check "--data certification without a basis is an error (exit $rc)" [ "$rc" != 0 -a ! -e "$W/none.csv" ]
check "... saying why" grep -q "no certification basis" "$W/err"
done_testing
