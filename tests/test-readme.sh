#!/bin/sh
# test-readme.sh - the README's worked example shows what the program prints.
. "${top_srcdir:-$(dirname "$0")/..}/tests/tap.sh"

readme="$top_srcdir/README.md"
# The indented lines of the README from the one matching $1 to the one matching $2.
shown() { sed -n "/^    $1/,/$2/p" "$readme" | sed -e 's/^    //' -e 's/^ *$//'; }

"$report" --table 2 "$template" > "$work/t2"
shown 'Table 2: geometry' 'Indicators at' > "$work/t2.readme"
check "README: Table 2 as mrlg-report --table 2 prints it" cmp -s "$work/t2" "$work/t2.readme"

"$report" --summary | grep -E '^(prelim|target|sizing|final|soft|vsoft|failsafe)\.' |
    grep -vE 'current|given|zero|max_field' > "$work/flow"
shown 'prelim.gap' 'failsafe.bottoms' > "$work/flow.readme"
check "README: the design flow's summary lines" cmp -s "$work/flow" "$work/flow.readme"

"$report" --set valve.h=0.55mm --summary | grep -E '^valve.(dp_max|current)' > "$work/set"
shown 'valve.current' 'valve.dp_max' > "$work/set.readme"
check "README: the --set example" cmp -s "$work/set" "$work/set.readme"
survey="$top_builddir/render/mrlg-survey"
"$survey" --vary 'impact.Vsink=truncnormal(2 m/s, 0.4 m/s, 0.5 m/s, 3.5 m/s)' \
    --vary 'impact.mp=uniform(430, 520 kg)' --samples 2000 -q -o "$work/survey.csv"
{ head -n 2 "$work/survey.csv"; "$survey" --stats --limit load_factor=4 "$work/survey.csv" |
    grep -E '^(load_factor.p99|exceed.*(probability|ci95))'; } > "$work/survey"
{ shown 'index,impact.Vsink' '^    0,'; shown 'load_factor.p99	' 'ci95_high'; } > "$work/survey.readme"
check "README: the survey example" cmp -s "$work/survey" "$work/survey.readme"
"$report" --check --summary "$top_srcdir/templates/far23-example.ini" 2>&1 |
    sed "s|$top_srcdir/||" | grep -E '^(mrlg-report|cert.(limit|reserve).(drop_height|sink_speed|effective_mass|load_factor|max_stroke|efficiency|bottoms))' > "$work/cert"
shown 'mrlg-report: templates.far23-example.ini: conditional: valve' 'cert.reserve.bottoms' > "$work/cert.readme"
check "README: the certification example" cmp -s "$work/cert" "$work/cert.readme"
"$report" --check --set certification.n_limit=3.8 --summary "$top_srcdir/templates/far23-example.ini" >/dev/null 2>&1
check "README: with n_limit 3.8 --check exits 3" [ $? = 3 ]
(cd "$top_srcdir" && "$report" --set measurement.file=templates/i23-drop.csv \
    --set measurement.tau_y=55kPa --fit fluid.beta,fluid.mu,strut.friction --summary) |
    grep -E '^(measured\.(peak_force_error_pct|nrmse_force|stroke_error|time_offset|rows_used|rows_skipped)|fit\.)' > "$work/meas"
shown 'measured.peak_force_error_pct' 'fit.impacts' > "$work/meas.readme"
# The fit stops where its step no longer lowers the residual, so a change of
# the model by rounding moves the fitted values within their scatter and the
# iteration count with them: the example is kept to what it claims.  The same
# keys in the same order; each fitted value within a quarter of its standard
# error of the README's, the standard errors within 10 %, the metrics and
# residuals within 0.1 % (counts exactly), the iterations and impacts at most
# 100 and 1000.
awk -F'\t' 'NR == FNR { k[FNR] = $1; v[$1] = $2; n = FNR; next }
	function near(a, b, rel) { d = a - b; if (d < 0) d = -d; return d <= rel * (b < 0 ? -b : b) }
	{ m++; if (k[m] != $1) { print "key " m ": " $1 ", README " k[m]; bad = 1; next } }
	$1 ~ /^fit\.(iterations|impacts)$/ { lim = $1 ~ /iter/ ? 100 : 1000
		if (!($2 >= 1 && $2 <= lim)) { print $1 " " $2; bad = 1 }; next }
	$1 ~ /\.stderr$/ { if (!near($2, v[$1], 0.1)) { print $1 " " $2 " README " v[$1]; bad = 1 }; next }
	$1 ~ /^fit\./ && ($1 ".stderr") in v { d = $2 - v[$1]; if (d < 0) d = -d
		if (d > 0.25 * v[$1 ".stderr"]) { print $1 " " $2 " README " v[$1]; bad = 1 }; next }
	v[$1] ~ /^-?[0-9]+$/ { if ($2 != v[$1]) { print $1 " " $2 " README " v[$1]; bad = 1 }; next }
	{ if (!near($2, v[$1], 1e-3)) { print $1 " " $2 " README " v[$1]; bad = 1 } }
	END { if (m != n) { print m " lines, README " n; bad = 1 }; exit bad }' \
	"$work/meas.readme" "$work/meas" > "$work/meas.diff"
check "README: the validation example ($(tr '\n' ';' < "$work/meas.diff"))" test ! -s "$work/meas.diff"
done_testing
