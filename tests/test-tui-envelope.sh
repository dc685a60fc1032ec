#!/bin/sh
# test-tui-envelope.sh - the envelope view of mrlg-tui (key 6, issue 10 §3)
# driven in tmux: the heat map of the built-in case with its axes (the
# grid's masses and speeds), its legend and marks, the engine's least and
# mean gains as mrlg-report gives them, the peak force rising with the sink
# speed, a grid too large for the pane refused with a message, and an edit
# that runs the envelope again in the background: "computing" shown by a
# redraw that did not wait for it (edit-to-redraw below the envelope's own
# time), then the new map; quitting while it runs.
. "${top_srcdir:-$(cd "$(dirname "$0")/.." && pwd)}/tests/tap.sh"
. "$top_srcdir/tests/tui.sh"

summary() { "$report" "$@" --summary; }
value_of() { awk -F'\t' -v k="$1" '$1 == k { print $2 }'; }
# The view pane: what is right of the editor's vertical line.
pane() { screen "$1" | sed 's/.*│//'; }
ready_ms() { pane "$1" | sed -n 's/^ready \([0-9]*\) ms after the key.*/\1/p'; }
least() { pane "$1" | sed -n 's/^least gain \([-0-9.e+]*\) % at.*/\1/p'; }
mean() { pane "$1" | sed -n 's/^mean gain \([-0-9.e+]*\) %,.*/\1/p'; }
# The map's rows: "mass chars", top (heaviest) first.
map_rows() { pane "$1" | grep -E '^ *[0-9.]+ [-.:=+*#%@x?!]+$'; }
# compare WHAT TUI KEY [--set ...]: the TUI's figure against mrlg-report's
# summary key to the 4 digits the TUI shows, skipped while mrlg-report has
# no such key.
compare() {
	local what=$1 got=$2 key=$3 want
	shift 3
	want=$(summary "$@" | value_of "$key")
	if [ -z "$want" ]; then
		ok "$what # SKIP mrlg-report --summary has no $key"
		return
	fi
	# The TUI shows 4 digits of the value, --summary 6: rounding those 6
	# to 4 again can differ from the TUI's (-15.895026 is -15.9, but
	# -15.895 rounds to -15.89), so the TUI's figure must be within half a
	# unit of its 4th digit of the summary's value.
	check "$what: $got % as mrlg-report's $key ($want)" awk -v g="$got" -v w="$want" \
	    'BEGIN { a = w < 0 ? -w : w; u = a > 0 ? 10 ^ (int(log(a) / log(10) + 100) - 100 - 3) : 0
		d = g - w; if (d < 0) d = -d; exit !(g != "" && d <= 0.5 * u * 1.001 + 1e-12) }'
}

# 1. The built-in case: the map, its axes and legend.
start a 80x24 C.UTF-8
check "starts on the built-in case" wait_for a "built-in case"
check "the key bar lists the envelope key" wait_for a "6env"
keys a 6
check "6: the envelope view, the better MR strategy's gain first" \
    wait_for a "Envelope 1/20: best MR, peak force saved over"
check "the envelope is computed in the background, then shown" wait_for a "ready [0-9]+ ms after the key" 300
check "axis: drop mass, kg" wait_for a "│drop mass, kg"
check "axis: sink speed, m/s" wait_for a "│ +sink speed, m/s"
check "sink speeds 0.5 to 3 m/s under the map (every other one)" wait_for a "│ +0\.5 +1 +1\.5 +2 +2\.5 +3 *$"
# The grid's masses, heaviest on top: 50 % to 110 % of the case's mp, 7 rows
# (to 5 digits, as the envelope's drop_mass quantity shows them).
mp=$(awk '/^\[/ { s = $1 } s == "[impact]" && $1 == "mp" { print $3 }' "$template")
want=$(awk -v mp="$mp" 'BEGIN { for (i = 6; i >= 0; i--) printf "%.5g ", mp * (0.5 + 0.1 * i) }')
got=$(map_rows a | awk '{ printf "%s ", $1 }')
check "the mass rows are 0.5-1.1 x mp = $mp kg ($got)" [ "$got" = "$want" ]
check "every row has 11 points, 3 characters each" sh -c \
    "[ \"\$(echo '$(map_rows a | awk '{ print length($2) }' | sort -u)')\" = 33 ]"
check "legend: the scale in %, a character from each bound" wait_for a "│scale \(%\): \. [-0-9.]+ : [-0-9.]+ - [-0-9.]+"
check "legend: the last bound" wait_for a "@ [-0-9.]+ to [-0-9.]+"
check "legend: the marks" wait_for a "│x: a strategy failed, reverse: least gain"
lg=$(least a)
mg=$(mean a)
echo "# least gain ${lg:-?} %, mean ${mg:-?} %"
check "the least gain is shown (${lg:-none})" [ -n "$lg" ]
compare "least gain" "$lg" envelope.gain_worst
compare "mean gain" "$mg" envelope.gain_mean
# The least-gain point is in reverse video (bold too), on the row of the
# mass the summary names.
esc=$(printf '\033')
rev=$(T capture-pane -e -p -t a | grep "$esc\[1;7m" | sed 's/.*│//; s/^ *\([0-9.]*\) .*/\1/')
lm=$(pane a | sed -n 's/^least gain .* m\/s, \([0-9.]*\) kg$/\1/p')
check "the least-gain point is drawn in reverse on its row (${rev:-none} kg = ${lm:-?} kg)" \
    sh -c "[ -n '$rev' ] && [ '$rev' = '$lm' ]"

# 2. The maps: Up/Down in the view pane.
keys a Tab j
check "Down: the plateau law's gain" wait_for a "Envelope 2/20: plateau, peak force saved"
keys a j j j
check "the constant strategy's peak force" wait_for a "Envelope 5/20: constant, peak strut force"
check "... its legend in kN" wait_for a "│scale \(kN\): \. [0-9.]+ : [0-9.]+"
# A harder landing is a larger peak: along every row the characters climb
# the scale (the ramp's order) from the slowest sink speed to the fastest.
rows=$(map_rows a | awk '{ print $2 }')
mono=$(echo "$rows" | awk 'BEGIN { r = ".:-=+*#%@" } {
	last = 0
	for (i = 1; i <= length($0); i++) {
		l = index(r, substr($0, i, 1))
		if (l == 0 || l < last) { print "no"; next }
		last = l
	}
	print "yes" }' | sort -u)
check "constant: the peak force rises with sink speed at every mass" [ "$mono" = yes ]
keys a k k k k k
check "Up wraps round to the last map" wait_for a "Envelope 20/20: constant, best constant yield"
# Every map is drawn, with its scale.
keys a j
wait_for a "Envelope 1/20: " >/dev/null
i=1
while [ $i -lt 20 ]; do
	keys a j
	i=$((i + 1))
	wait_for a "Envelope $i/20: " >/dev/null && wait_for a "│scale \([^)]+\): " >/dev/null || break
done
check "Down goes through all 20 maps, each with its scale (to $i)" [ "$i" = 20 ]
keys a Tab q
check "q quits" wait_file "$work/a.exit"
check "... with status 0" grep -qx "EXIT 0" "$work/a.exit"

# 3. A denser grid: too large for an 80x24 pane, shown at 120x40; an edit
# runs it again beside the loop.
cp "$template" "$work/dense.ini"
printf '\n[envelope]\nn_vsink = 21\nn_mass = 13\n' >> "$work/dense.ini"
start b 80x24 C.UTF-8 "$work/dense.ini"
check "the dense case loads" wait_for b "dense.ini"
keys b 6
check "dense grid at 80x24: the map does not fit, said so" \
    wait_for b "│The 21 x 13 map needs a pane" 300
# Wide enough for the longest mass label, a space and a column a speed; high
# enough for the 11 lines of text and a line a mass.
lw=$(awk -v mp="$mp" 'BEGIN { for (i = 0; i < 13; i++) {
	l = length(sprintf("%.5g", mp * (0.5 + 0.05 * i))); if (l > w) w = l }
	print w + 1 }')
check "... of $((lw + 21)) x 24 characters ($lw for the labels + 21 points, 11 lines + 13 rows)" \
    wait_for b "│of $((lw + 21)) x 24 characters, this one"
check "... and what to do" wait_for b "│is 45 x 20: enlarge the terminal,"
T resize-window -t b -x 120 -y 40
check "at 120x40 the 21 x 13 map is drawn" wait_for b "│ +sink speed, m/s"
check "... 13 rows" [ "$(map_rows b | wc -l)" = 13 ]
lg0=$(least b)
to_key b impact.Vsink
keys b +
check "+ steps impact.Vsink to 2.44 m/s" wait_for b "Vsink +2\.44 m/s"
check "the envelope of the edited case is computing, the last one faint" \
    wait_for b "│computing… \(faint: before the last change\)"
check "the new envelope comes in" wait_for b "│ready [0-9]+ ms after the key" 300
lat=$(screen b | sed -n 's/.*edit.*redraw \([0-9.]*\) ms, max \([0-9.]*\).*/\1/p' | awk '{ print $1 }')
rd=$(ready_ms b)
echo "# 21 x 13 envelope: edit to redraw ${lat:-?} ms, envelope ready ${rd:-?} ms after the key"
# Not a timed pass mark: the redraw came before the envelope it started.
check "the redraw did not wait for the envelope (${lat:-?} < ${rd:-?} ms)" \
    awk -v a="${lat:-x}" -v b="${rd:-x}" 'BEGIN { exit !(a + 0 > 0 && a + 0 < b + 0) }'
lg1=$(least b)
echo "# least gain ${lg0:-?} % -> ${lg1:-?} % with Vsink 2.44 m/s"
# r tunes the preliminary gap again, as mrlg-report does for the edited case.
keys b r
check "r: the full run, and its envelope" wait_for b "full run done"
check "... ready again" wait_for b "│ready [0-9]+ ms after the key" 300
compare "dense grid, Vsink 2.44 m/s: least gain" "$(least b)" envelope.gain_worst "$work/dense.ini" \
    --set impact.Vsink=2.44
# Quit while a run is under way: the worker is waited for, not left behind.
keys b +
keys b q
check "q with unsaved changes asks" wait_for b "Unsaved changes"
keys b q
check "quit while the envelope runs" wait_file "$work/b.exit" 120
check "... with status 0" grep -qx "EXIT 0" "$work/b.exit"

done_testing
