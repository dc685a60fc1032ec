#!/bin/sh
# test-tui.sh - drive the real mrlg-tui in a private tmux server: the
# built-in case's Table 2, an edit of the gap against mrlg-report --set, the
# edit-to-redraw time, a refused value, resizes and the "too small" screen,
# ASCII mode, save and reload, quit restoring the terminal, and SIGHUP
# leaving a recovery file that the next start of that case offers, two
# sessions of one case leaving two, and exports cut short (ulimit -f, SIGHUP).
#
# Every wait polls capture-pane for the text expected, up to a bound; no
# fixed sleeps.  Runs without a terminal (setsid env -i), as in CI.
. "${top_srcdir:-$(cd "$(dirname "$0")/.." && pwd)}/tests/tap.sh"
. "$top_srcdir/tests/tui.sh"

to_gap() { to_key "$1" valve.h; }

summary() { "$report" "$@" --summary; }
value_of() { awk -F'\t' -v k="$1" '$1 == k { print $2 }'; }
fmt3() { printf '%.3g' "$1"; }

# Table 2 as rows of "value unit verdict": from mrlg-report --table 2 (its
# columns are two or more spaces apart) and from the TUI's pane (right of
# the last vertical line; name, value, unit and the verdict, if any).
report_t2() {
	"$report" --table 2 "$@" | awk -F '  +' 'NR > 3 && NF >= 3 { print $3, $2, $5 }' |
	    sed 's/ *$//'
}
tui_t2() {
	screen "$1" | sed 's/.*│//' | sed -n '/Table 2: the valve/,/^ *$/p' | sed -nE \
	    's/^(.*[^ ]) +([-0-9.e+]+) +(mm|-|T|A|W|Ω|V|MPa|ms)( +(met|not met|conditional))? *$/\2 \3 \5/p' |
	    sed 's/ *$//'
}
# t2_value LABEL [--set ...]: the value --table 2 shows on the row whose
# parameter starts with LABEL.
t2_value() {
	local label=$1
	shift
	"$report" --table 2 "$@" | awk -F '  +' -v l="$label" 'index($1, l) == 1 { print $3 }'
}

# 1. The built-in case, in UTF-8: Table 2's numbers as mrlg-report prints them.
start a 80x24 C.UTF-8
check "starts on the built-in case" wait_for a "built-in case"
keys a 4
check "Table 2 is shown" wait_for a "Table 2: the valve"
cur=$(t2_value "Current to achieve")
dpm=$(t2_value "Maximum pressure drop")
re=$(t2_value "Reynolds number")
check "Table 2: current $cur A as mrlg-report --table 2" wait_for a "current I +$cur A +conditional"
check "Table 2: dPmax $dpm MPa as mrlg-report --table 2" wait_for a "dPmax +$dpm MPa +met"
check "Table 2: 3 stages, 12 wraps, 0.59 mm" sh -c "screen() { tmux -L $sock -f /dev/null capture-pane -p -t a; }; \
    screen | grep -Eq 'stages n +3 -\$' && screen | grep -Eq 'wraps +12 -\$' && \
    screen | grep -Eq 'gap h +0.59 mm\$'"
# The last rows are below the pane at 80x24: scroll to them and back.
keys a Tab j j j j j
check "Table 2: Re $re as mrlg-report --table 2, scrolled to" wait_for a "Re +$re - +met"
keys a k k k k k Tab
check "UTF-8 locale: box drawing used" wait_for a "│"

# 2. Change the gap and see the valve and the impact follow.
to_gap a
check "valve.h selected, with its help" wait_for a "valve.h: valve gap"
keys a Enter C-u "0.62 mm" Enter
cur=$(t2_value "Current to achieve" --set valve.h=0.62mm)
dpm=$(t2_value "Maximum pressure drop" --set valve.h=0.62mm)
check "valve.h = 0.62 mm accepted" wait_for a "valve.h = 0.62 mm"
check "current $cur A as mrlg-report --set valve.h=0.62mm" wait_for a "current I +$cur A"
check "dPmax $dpm MPa as mrlg-report --set valve.h=0.62mm" wait_for a "dPmax +$dpm MPa"
lat=$(screen a | sed -n 's/.*edit.*redraw \([0-9.]*\) ms, max \([0-9.]*\).*/\1 \2/p')
echo "# edit to redraw: ${lat:-not shown} ms (last, max)"
# Speed is a measurement, not a pass mark (load varies): the status line must
# show it, and the figure above is what the closing notes report.
check "the status line shows the edit-to-redraw time (${lat:-?} ms)" sh -c "[ -n '$lat' ] && echo '$lat' | awk '{ exit !(\$1 > 0 && \$2 >= \$1) }'"

keys a 1
check "impact view: peak force shown" wait_for a "Fs,max [0-9.]+ kN"
check "impact view: the previous run kept (before: ...)" wait_for a "before: Fs,max [0-9.]+ kN"
fs_now=$(screen a | sed -n 's/^.*│Fs,max \([0-9.]*\) kN.*/\1/p' | head -1)
fs_before=$(screen a | sed -n 's/.*before: Fs,max \([0-9.]*\) kN.*/\1/p' | head -1)
check "peak force changed with the gap ($fs_before -> $fs_now kN)" \
    sh -c "[ -n '$fs_now' ] && [ -n '$fs_before' ] && [ '$fs_now' != '$fs_before' ]"
# The worst case of the case's valve, as mrlg-report computes it.
want=$(summary --set valve.h=0.62mm | value_of worst.peak_force | awk '{ printf "%.4g", $1 * 1e-3 }')
check "peak force $want kN as mrlg-report --set valve.h=0.62mm (worst.peak_force)" \
    [ "$fs_now" = "$want" ]

# A value that is not a length is refused in place, with the reason.
keys a Enter C-u "12 kg" Enter
check "a wrong unit is refused with the reason" wait_for a "refused: valve.h"
# A gap that would make the pressure drops infinite is refused as --set
# refuses it, not shown as NaN (issue 14).
keys a Enter C-u "1e-100 mm" Enter
check "a gap of 1e-100 mm is refused as by --set" wait_for a "refused: .*valve.h: 1e-100 mm is too small"
keys a Escape
check "Esc leaves the field; the value stays 0.62 mm" wait_for a "h +0.62 mm"
# A gap too wide for the valve is refused on the key just edited, not on
# the wraps of a line the user never touched.
keys a Enter C-u "20 mm" Enter
check "h = 20 mm is refused on valve.h" wait_for a "refused: .*valve\.h: 12 wraps, 3 stages"
keys a Escape

# 3. Resize: larger, too small, and back.
T resize-window -t a -x 120 -y 40
check "resized to 120x40: the views follow" wait_for a "Fs,max"
check "resized to 120x40: drawn to the new width" sh -c \
    "tmux -L $sock -f /dev/null capture-pane -p -t a | awk 'length > 100 { f = 1 } END { exit !f }'"
keys a 4
check "120x40: Table 2 shown whole" wait_for a "time constant +[0-9.]+ ms"
report_t2 --set valve.h=0.62mm > "$work/t2-report.txt"
tui_t2 a > "$work/t2-tui.txt"
diff "$work/t2-report.txt" "$work/t2-tui.txt" | sed 's/^/# /'
check "the TUI's Table 2 is mrlg-report --table 2, row for row ($(wc -l < "$work/t2-tui.txt") rows)" \
    sh -c "[ -s '$work/t2-tui.txt' ] && cmp -s '$work/t2-report.txt' '$work/t2-tui.txt'"
keys a 1
T resize-window -t a -x 60 -y 20
check "60x20: terminal too small" wait_for a "terminal too small: 60x20"
T resize-window -t a -x 80 -y 24
check "back at 80x24: the workbench again" wait_for a "Fs,max [0-9.]+ kN"

# 4. Save as, then quit: nothing unsaved, so no question; the terminal is restored.
keys a S C-u "$work/saved.ini" Enter
check "saved" wait_for a "saved $work/saved.ini"
# The save edits the template's text in place: its comments and layout stay,
# only the gap's line differs, its comment where it was.
check "the save keeps the built-in case's comments and layout: one line differs" sh -c \
    "[ \$(diff '$template' '$work/saved.ini' | grep -c '^[<>]') = 2 ]"
check "the edited line keeps its comment" grep -Eq '^h = 0\.62 mm +#' "$work/saved.ini"
check "the saved case reads back with the edited gap" sh -c \
    "'$report' --table 1 '$work/saved.ini' | grep -Eq '^valve.h +h +0.62 mm'"
check "the saved case gives mrlg-report's results for the same edit" sh -c \
    "[ \"\$('$report' --summary '$work/saved.ini')\" = \"\$('$report' --summary --set valve.h=0.62mm)\" ]"
keys a q
check "q quits when everything is saved" wait_file "$work/a.exit"
check "exit status 0" grep -qx "EXIT 0" "$work/a.exit"
check "q: terminal modes restored" cmp -s "$work/a.before" "$work/a.after"
check "q: the shell's screen is back" wait_for a "SHELL-AGAIN"

# 5. Reload the saved case; an edit makes q ask.
start b 80x24 C.UTF-8 "$work/saved.ini"
check "the saved case loads" wait_for b "saved.ini"
keys b 4
check "reloaded: gap 0.62 mm" wait_for b "gap h +0.62 mm"
keys b +
check "+ steps the first key's value? no: case.name is text" wait_for b "step numbers"
keys b j j +
check "+ steps strut.va0 (170 -> 171 cm3)" wait_for b "strut.va0 = 171 cm3"
keys b q
check "q with unsaved changes asks" wait_for b "Unsaved changes"
keys b Escape
check "Esc keeps working" wait_for b "not quitting"

# 6. SIGHUP, as when an SSH connection drops: the unsaved case goes to the
# recovery file and the terminal is restored.
pid=$(tui_pid b)
check "found mrlg-tui's pid ($pid)" [ -n "$pid" ]
[ -n "$pid" ] && kill -HUP "$pid"
check "SIGHUP ends the program" wait_file "$work/b.exit"
check "SIGHUP: terminal modes restored" cmp -s "$work/b.before" "$work/b.after"
rec=$(ls "$state"/mrlg/recovery-saved-*.ini 2>/dev/null | head -n 1)
check "SIGHUP: recovery file written in \$XDG_STATE_HOME/mrlg, named after the case ($rec)" \
    [ -s "$rec" ]
check "the recovery file holds the unsaved value" grep -Eq '^va0 = 171 cm3' "$rec"
check "the recovery file names the case it came from" grep -q "saved.ini" "$rec"

# 7. A start of another case (the built-in one) does not offer it; the next
# start of saved.ini does, and l loads it.
start c0 80x24 C.UTF-8
check "the built-in case starts" wait_for c0 "built-in case"
check "... and is not offered saved.ini's recovery file" \
    sh -c "! tmux -L $sock -f /dev/null capture-pane -p -t c0 | grep -q 'Unsaved case found'"
keys c0 q
start c 80x24 C.UTF-8 "$work/saved.ini"
check "next start offers the recovery file" wait_for c "l load it"
keys c l
check "l loads it" wait_for c "recovered the unsaved case"
check "the recovered value is back" wait_for c "va0 +171 cm3"
check "the recovery file is gone once loaded" [ ! -e "$rec" ]
keys c C-c
check "^C ends the program" wait_file "$work/c.exit"
check "^C: terminal modes restored" cmp -s "$work/c.before" "$work/c.after"

# 8. ASCII: with --ascii, and by itself outside a UTF-8 locale.
rm -f "$rec"
start d 80x24 C.UTF-8 --ascii
check "--ascii starts" wait_for d "built-in case"
keys d 2
check "--ascii: Figure 8 drawn" wait_for d "Fig 8"
check "--ascii: nothing beyond 7 bits on the screen" sh -c \
    "! tmux -L $sock -f /dev/null capture-pane -p -t d | LC_ALL=C grep -q '[^ -~]'"
start e 80x24 C
check "C locale starts" wait_for e "built-in case"
keys e 3
check "C locale: Figure 9 drawn" wait_for e "Fig 9"
check "C locale: ASCII by itself" sh -c \
    "! tmux -L $sock -f /dev/null capture-pane -p -t e | LC_ALL=C grep -q '[^ -~]'"
keys e ?
check "? shows the keys" wait_for e "mrlg-tui keys"
keys e x q
check "q after the help quits" wait_file "$work/e.exit"

# 9. e: the review PDF through mrlg-report.
cp "$template" "$work/gear.ini"
start f 80x24 C.UTF-8 "$work/gear.ini"
check "gear.ini loads" wait_for f "gear.ini"
# A symbolic link planted where the export log used to be made (issue 14):
# the export must not follow it and truncate its target.
echo "precious" > "$work/victim"
ln -s "$work/victim" "$work/mrlg-tui-export-$(tui_pid f).log"
keys f e
check "e exports the review" wait_for f "exported $work/gear.pdf" 60
check "the review is a PDF" sh -c "head -c 5 '$work/gear.pdf' | grep -q '%PDF-'"
check "the export log does not follow a planted link" [ "$(cat "$work/victim")" = precious ]
rm -f "$work/mrlg-tui-export-$(tui_pid f).log"
check "the export leaves no log or hidden case behind" \
    sh -c "! ls -A '$work' | grep -q '^mrlg-tui-\|^\.mrlg-tui-export\|^\.gear'"
if command -v pdftotext >/dev/null 2>&1; then
	pdftotext "$work/gear.pdf" "$work/gear.txt" 2>/dev/null
	check "the cover names the case file, not a hidden one (issue 14)" \
	    sh -c "grep -qx '$work/gear.ini' '$work/gear.txt' && ! grep -q 'mrlg-tui' '$work/gear.txt'"
else
	ok "# SKIP the cover names the case file: pdftotext is not installed"
fi
keys f q

# 9b. An export interrupted (issue 14): past the file-size limit (ulimit -f,
# SIGXFSZ), and by SIGHUP while mrlg-report runs.  Nothing hidden may stay
# in the case's directory (mrlg-report's temporary PDF) or in $TMPDIR (the
# case and the log, which are unnamed files now).
x=$work/x15
mkdir "$x"
cp "$template" "$x/gear.ini"
echo old > "$x/gear.pdf"
hidden() { ls -A "$x" | grep '^\.' ; ls -A "$work" | grep '^mrlg-tui-\|^\.mrlg'; }
printf 'ulimit -f 64\nexec "$@"\n' > "$work/limited.sh"
tui_plain=$tui
tui="sh $work/limited.sh $tui"
start u 80x24 C.UTF-8 "$x/gear.ini"
tui=$tui_plain
check "ulimit -f 64: gear.ini loads" wait_for u "gear.ini"
keys u e
check "ulimit -f: the export fails with a message, the session goes on" \
    wait_for u "export failed: " 60
check "ulimit -f: the old PDF is kept" [ "$(cat "$x/gear.pdf")" = old ]
check "ulimit -f: no hidden file left behind ($(hidden | tr '\n' ' '))" [ -z "$(hidden)" ]
keys u q
check "ulimit -f: q quits" wait_file "$work/u.exit"
# An 8 mm gap takes mrlg-report seconds (a stiff review): time to hang up.
sed 's/^h = 0.59 mm/h = 8 mm/' "$template" > "$x/slow.ini"
start v 80x24 C.UTF-8 "$x/slow.ini"
check "slow.ini loads" wait_for v "slow.ini"
keys v e
check "e: the export starts" wait_for v "exporting $x/slow.pdf"
pid=$(tui_pid v)
[ -n "$pid" ] && kill -HUP "$pid"
check "SIGHUP during an export ends the session" wait_file "$work/v.exit" 30
check "SIGHUP during an export: no hidden file left behind ($(hidden | tr '\n' ' '))" \
    [ -z "$(hidden)" ]
check "SIGHUP during an export: no PDF half made, no mrlg-report left running" \
    sh -c "[ ! -e '$x/slow.pdf' ] && ! pgrep -f 'stdin-nam[e] $x/slow.ini' >/dev/null"
check "SIGHUP during an export: the session says the export was stopped" \
    wait_for v "the export of $x/slow.pdf was stopped"

# 9c. Two sessions of one case with unsaved edits, both hung up (issue 14):
# both recovery files are kept, neither over the other, and the next start
# of that case offers each in turn; a start of another case offers neither.
cp "$template" "$x/two.ini"
start s1 80x24 C.UTF-8 "$x/two.ini"
start s2 80x24 C.UTF-8 "$x/two.ini"
check "session 1 of two.ini starts" wait_for s1 "two.ini"
check "session 2 of two.ini starts" wait_for s2 "two.ini"
keys s1 j j +
keys s2 j j -
check "session 1 edits strut.va0 to 171 cm3" wait_for s1 "strut.va0 = 171 cm3"
check "session 2 edits strut.va0 to 169 cm3" wait_for s2 "strut.va0 = 169 cm3"
p1=$(tui_pid s1) p2=$(tui_pid s2)
[ -n "$p1" ] && [ -n "$p2" ] && kill -HUP "$p1" "$p2"
check "both sessions end on SIGHUP" sh -c "wait_file() { i=0; while [ \$i -lt 200 ] && \
    [ ! -s \"\$1\" ]; do sleep 0.05; i=\$((i+1)); done; [ -s \"\$1\" ]; }; \
    wait_file '$work/s1.exit' && wait_file '$work/s2.exit'"
recs() { ls "$state"/mrlg/recovery-two-*.ini 2>/dev/null; }
check "two recovery files, one per session ($(recs | wc -l))" [ "$(recs | wc -l)" = 2 ]
check "... holding each session's value (171 and 169 cm3)" \
    sh -c "grep -l '^va0 = 171 cm3' $(recs | tr '\n' ' ') && grep -l '^va0 = 169 cm3' $(recs | tr '\n' ' ')"
start s4 80x24 C.UTF-8 "$x/gear.ini"
check "another case (gear.ini) starts" wait_for s4 "gear.ini"
check "... and is offered neither" \
    sh -c "! tmux -L $sock -f /dev/null capture-pane -p -t s4 | grep -q 'Unsaved case found'"
keys s4 q
start s3 80x24 C.UTF-8 "$x/two.ini"
check "the next start of two.ini offers the first (1 of 2)" wait_for s3 "Unsaved case found.*1 of 2"
keys s3 k
check "k keeps it and offers the second (2 of 2)" wait_for s3 "Unsaved case found.*2 of 2"
keys s3 d
check "d discards the second" wait_for s3 "recovery file discarded"
check "one recovery file of two.ini left ($(recs | wc -l))" [ "$(recs | wc -l)" = 1 ]
keys s3 q
start s5 80x24 C.UTF-8 "$x/two.ini"
check "the next start offers the kept one" wait_for s5 "Unsaved case found: l load it"
keys s5 l
check "l loads it" wait_for s5 "recovered the unsaved case of $x/two.ini"
check "no recovery file of two.ini is left" [ -z "$(recs)" ]
keys s5 C-c

# TERM=dumb cannot place the cursor: refused with a message, not a blank screen.
pterm=dumb
start d2 80x24 C
pterm=screen
check "TERM=dumb: refused with a message" wait_for d2 "terminal 'dumb' cannot move the cursor"
check "TERM=dumb: exit status 1" sh -c "wait_file_() { :; }; i=0; while [ \$i -lt 200 ] && [ ! -s '$work/d2.exit' ]; do sleep 0.05; i=\$((i+1)); done; grep -q 'EXIT 1' '$work/d2.exit'"

# 10. Monochrome: a terminal without colours (vt100) still shows the views.
pterm=vt100
start g 80x24 C
pterm=screen
check "vt100 (no colour): starts" wait_for g "built-in case"
keys g 4
check "vt100: Table 2 with its verdicts in words" wait_for g "Bs +[0-9.]+ T +met"
keys g 2
check "vt100: Figure 8 drawn" wait_for g "Fig 8"
keys g q
check "vt100: q quits" wait_file "$work/g.exit"

# 11. A case with a measured drop test: the impact view draws it and shows the
# engine's comparison, the numbers mrlg-report --summary gives.
cp "$template" "$work/meas.ini"
cp "$top_srcdir/templates/i23-drop.csv" "$work/"
printf '\n[measurement]\nfile = i23-drop.csv\ntau_y = 55 kPa\n' >> "$work/meas.ini"
nrmse=$(summary "$work/meas.ini" | value_of measured.nrmse_force)
start h 100x32 C.UTF-8 "$work/meas.ini"
check "measurement: the impact view compares with it (NRMSE $(printf '%.3f' "$nrmse"))" \
    wait_for h "vs i23-drop.csv: Fs,max .* NRMSE $(printf '%.3f' "$nrmse")"
keys h q
check "measurement: q quits" wait_file "$work/h.exit"

# 12. Monochrome in UTF-8 (braille): the soft impacts at 0, 6 and 55 kPa are
# told apart by attributes, as mrlg-tui(1) promises; their metric lines,
# the legend, carry each one's attribute.
pterm=vt100
start i 80x24 C.UTF-8
pterm=screen
check "vt100, UTF-8: starts" wait_for i "built-in case"
keys i Tab Down
check "vt100, UTF-8: the soft impacts' lines" wait_for i "55 kPa: Fs,max"
n=$(T capture-pane -e -p -t i | grep 'kPa: Fs,max' | sed 's/.*│//; s/─.*//' | sort -u | wc -l)
check "monochrome: the three soft impacts have three attributes ($n)" [ "$n" = 3 ]
keys i q

# 13. The requirements view (5), live as the case is edited, and a drop case
# of [certification] chosen in the impact view.
cp "$top_srcdir/templates/far23-example.ini" "$work/far23.ini"
start r 110x50 C.UTF-8 "$work/far23.ini"
check "the far23 example loads" wait_for r "far23.ini"
check "the key bar lists the requirements key" wait_for r "5reqs"
keys r 5
check "5: the requirements view" wait_for r "Requirements of the design"
check "Reqs: the 2.593 A coil current is conditional" wait_for r "conditional +valve.current: 2.593 A ≤ 2.5 A"
check "Reqs: the reserve drop's load factor is conditional" wait_for r "conditional +cert.reserve.load_factor"
check "Reqs: the limit drop's load factor is met" wait_for r "met +cert.limit.load_factor: [0-9.]+ ≤ 4.4"
check "Reqs: the checks of the computation apart" wait_for r "Checks of the computation"
# certification.n_limit is key number NR - 1 of --keys: that many j from case.name.
n=$("$report" --keys | awk -F'\t' '$1 == "certification.n_limit" { print NR - 2 }')
i=0; while [ "$i" -lt "$n" ]; do keys r j; i=$((i + 1)); done
check "certification.n_limit selected" wait_for r "certification.n_limit: design limit"
keys r Enter C-u "3" Enter
check "n_limit = 3: the limit drop's load factor is not met, live" wait_for r "not met +cert.limit.load_factor: [0-9.]+ ≤ 3"
keys r 1 Tab Down Down Down
check "the impact view shows the far23 limit drop" wait_for r "far23 limit drop: Fs"
check "... with its load factor and verdict" wait_for r "n [0-9.]+ = n_gr [0-9.]+ \+ L +\(limit 3\) +not met"
keys r Down
check "Down: the reserve energy drop" wait_for r "far23 reserve energy drop: Fs"
keys r C-c
check "^C ends the program" wait_file "$work/r.exit"

done_testing
