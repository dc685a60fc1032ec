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

# The PDF: the certification page, the load-stroke figure, metrics under every impact figure.
read_back="/usr/bin/python3 $top_srcdir/tests/report-read.py"
"$report" -q -o "$W/c.pdf" -o "$W/c.xlsx" "$far23"
pages=$(pdfinfo "$W/c.pdf" | sed -n 's/^Pages: *//p')
# page_of HEADING: the page whose first line starts with HEADING (0: none).
page_of() {
	local p=1
	while [ "$p" -le "$pages" ]; do
		pdftotext -f $p -l $p -layout "$W/c.pdf" - | grep -v '^ *$' | head -n1 |
		    grep -q "^ *$1" && { echo $p; return; }
		p=$((p + 1))
	done
	echo 0
}
P_cert=$(page_of "Certification drop cases"); P_fig=$(page_of "Certification: load")
P_req=$(page_of "Requirements")
check "the certification page and figure come after the fail-safe page, before the requirements (pages $P_cert, $P_fig, $P_req)" \
    [ "$P_cert" -gt 0 -a "$P_fig" = $((P_cert + 1)) -a "$P_req" = $((P_fig + 1)) -a \
    "$(page_of "Fail-safe")" = $((P_cert - 1)) ]
pdftotext -layout "$W/c.pdf" "$W/c.txt"
for want in "Certification drop cases" "Certification: load against stroke" "Drop-rig mass" \
    "Inertia load factor" "23.727(a)" "usable stroke 122.7 mm" "Checks of the computation"; do
	check "the PDF shows '$want'" grep -q "$want" "$W/c.txt"
done
# The certification page: W/S = 12.29 lb/ft2, h = 320.5 mm (12.62 in) by hand above.
check "the certification page gives W/S = 12.29 lb/ft2" grep -q "12.29 lb/ft" "$W/c.txt"
check "the certification page gives h = 320.5 mm" sh -c "grep 'Drop height' '$W/c.txt' | grep -q '320.5'"
check "the certification page's reserve drop is conditional" sh -c "grep '^ *Verdict' '$W/c.txt' | grep -q 'met *conditional *met *met'"
for p in $(page_of "Figure 7") $(page_of "Figure 10") $(page_of "Figure 11") \
    $(page_of "Fail-safe") $P_fig; do
	pdftotext -f $p -l $p -layout "$W/c.pdf" "$W/p$p.txt"
	check "page $p ($(head -n1 "$W/p$p.txt" | sed 's/^ *//')) has the metrics table (peak Fs, n, margin, efficiency, energies)" \
	    sh -c "grep -q 'Margin' '$W/p$p.txt' && grep -q 'diss' '$W/p$p.txt' && grep -q 'Impact' '$W/p$p.txt'"
done
check "the load-stroke page's table has the four drop cases" sh -c "grep -cE '^ *(limit|reserve).* %' '$W/p$P_fig.txt' | grep -qx 4"
pdftoppm -r 40 -png -f $P_fig -l $P_fig "$W/c.pdf" "$W/cert"
set -- $($read_back png-info "$W"/cert-*.png)
check "the load-stroke figure has ink (${3:-none})" [ "${3:-0}" -gt 1000 ]
"$report" -q -o "$W/fig.png" --figure cert "$far23"
check "--figure cert writes the figure as PNG" test -s "$W/fig.png"
"$report" -q -o "$W/none.png" --figure cert 2>"$W/err"; rc=$?
check "--figure cert without a basis fails (exit $rc), writing nothing" [ "$rc" != 0 -a ! -e "$W/none.png" ]
"$report" -q -o "$W/all.png" "$far23"
check "without --figure, the PNGs include the certification figure" test -s "$W/all-cert.png"
"$report" -q -o "$W/i23.png"
check "... and the built-in case (no basis) has none" test ! -e "$W/i23-cert.png"

# The workbook: Certification and Requirements sheets, the same rows as the PDF and CSV.
sheets=$($read_back xlsx-sheets "$W/c.xlsx" | tr '\n' '|')
for s in Certification Requirements; do
	case "|$sheets" in *"|$s|"*) ok "sheet '$s'" ;; *) not_ok "no sheet '$s' in $sheets" ;; esac
done
check "the Requirements sheet has the CSV's rows ($($read_back xlsx-rows "$W/c.xlsx" Requirements))" \
    [ "$($read_back xlsx-rows "$W/c.xlsx" Requirements)" = "$(($(wc -l < "$W/req.csv") - 1))" ]
check "the Certification sheet: a header, the rule, 18 numbers, bottoms and verdict ($($read_back xlsx-rows "$W/c.xlsx" Certification) rows)" \
    [ "$($read_back xlsx-rows "$W/c.xlsx" Certification)" = 21 ]
done_testing
