#!/bin/sh
# test-plot-output.sh - the sample pages of tests/plot-sample read back with
# poppler-utils: page count and size (pdfinfo), the text of labels, ticks,
# legends and table cells (pdftotext), and pages that are not blank
# (pdftoppm, then plot-sample ink).  PNG pixel sizes follow the dpi.
# Skips if poppler-utils is missing.  Works in a private directory.
set -u
if [ "${with_report:-yes}" = no ]; then
	echo "1..0 # SKIP the plot library is not built (--without-report)"; exit 0
fi

builddir=${top_builddir:-.}
sample=$builddir/tests/test-plot-sample

for tool in pdfinfo pdftotext pdftoppm; do
	if ! command -v "$tool" >/dev/null 2>&1; then
		echo "1..0 # SKIP $tool not installed (Debian package poppler-utils)"
		exit 0
	fi
done

tmp=$(mktemp -d "${TMPDIR:-/tmp}/test-plot-output.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT

n=0
failed=0
ok() {
	n=$((n + 1))
	echo "ok $n - $*"
}
not_ok() {
	n=$((n + 1))
	failed=1
	echo "not ok $n - $*"
}
# check DESCRIPTION COMMAND...: ok if the command succeeds.
check() {
	what=$1
	shift
	if "$@"; then ok "$what"; else not_ok "$what"; fi
}
# has FILE TEXT: the extracted text contains TEXT.
has() {
	grep -q -F -- "$2" "$1"
}
# A clean environment, so the user's locale and settings cannot matter;
# the sanitizers' options pass through.
run() {
	env -i PATH="$PATH" LC_ALL=C.UTF-8 \
	    ${ASAN_OPTIONS+ASAN_OPTIONS="$ASAN_OPTIONS"} \
	    ${LSAN_OPTIONS+LSAN_OPTIONS="$LSAN_OPTIONS"} \
	    ${UBSAN_OPTIONS+UBSAN_OPTIONS="$UBSAN_OPTIONS"} "$@"
}
# ink PNG: "WIDTH HEIGHT INK" of an image.
ink() {
	run "$sample" ink "$1"
}

# --- the two-page sample: a six-panel figure and a table page ---
check "plot-sample writes the 2-page PDF" run "$sample" pdf "$tmp/sample.pdf"
run pdfinfo "$tmp/sample.pdf" >"$tmp/info" 2>&1
check "pdfinfo: 2 pages" grep -q '^Pages: *2$' "$tmp/info"
check "pdfinfo: A4 portrait" grep -q '^Page size: *595 x 842 pts (A4)' "$tmp/info"
check "pdfinfo: title from the metadata" grep -q '^Title: *mrlg plot sample' "$tmp/info"

run pdftotext -f 1 -l 1 "$tmp/sample.pdf" "$tmp/p1.txt"
for text in "(a) Magnetic flux density" "(f) Maximum pressure drop" \
    "Wrap number" "limit 1.3 T" "chosen design" "critical Re 2000" \
    "n = 3, h = 0.59 mm" "MR valve sizing" "Figure 8:"; do
	check "page 1 text: \"$text\"" has "$tmp/p1.txt" "$text"
done
# Rotated y labels lose their spaces in pdftotext.
check "page 1 text: y label B / T" grep -q '^B */ *T$' "$tmp/p1.txt"
# Subscripts come out as plain letters after the symbol.
check "page 1 text: τ with subscript y (τy)" grep -q 'τ *y' "$tmp/p1.txt"
check "page 1 text: ΔP with subscript max" grep -q 'ΔP *max' "$tmp/p1.txt"
# Tick labels of panel (a) (0.8 .. 1.8 T) and (e) (0 .. 2500).
for tick in 0.8 1.2 1.8 2000 2500 16; do
	check "page 1 tick label $tick" grep -q -x -F -- "$tick" "$tmp/p1.txt"
done

run pdftotext -f 2 -l 2 "$tmp/sample.pdf" "$tmp/p2.txt"
for text in "Table 1:" "Parameter" "Symbol" "Initial gas pressure" "473" \
    "Maximum yield stress" "kPa" "Findings" "saturation limit"; do
	check "page 2 text: \"$text\"" has "$tmp/p2.txt" "$text"
done
check "page 2 footer with page number" grep -q '^2$' "$tmp/p2.txt"

run pdftoppm -r 50 -png "$tmp/sample.pdf" "$tmp/page"
for page in 1 2; do
	png=$(ls "$tmp"/page-*"$page".png 2>/dev/null | head -n 1)
	if [ -z "$png" ]; then
		not_ok "pdftoppm rendered page $page"
		continue
	fi
	set -- $(ink "$png")
	# A4 at 50 dpi is 413 × 585 pixels (give or take rounding).
	check "page $page at 50 dpi is about 413 × 585 pixels (got ${1:-?} × ${2:-?})" \
	    test "${1:-0}" -ge 412 -a "${1:-0}" -le 414 -a "${2:-0}" -ge 584 -a "${2:-0}" -le 586
	check "page $page is not blank (${3:-0} non-white pixels)" test "${3:-0}" -gt 2000
done

# --- a table longer than a page continues, header repeated ---
check "plot-sample writes the long table" run "$sample" long "$tmp/long.pdf"
pages=$(run pdfinfo "$tmp/long.pdf" | sed -n 's/^Pages: *//p')
check "long table: 3 or more pages (got ${pages:-?})" test "${pages:-0}" -ge 3
run pdftotext "$tmp/long.pdf" "$tmp/long.txt"
check "long table: \"(continued)\" on later pages" has "$tmp/long.txt" "(continued)"
heads=$(grep -c -x 'Square' "$tmp/long.txt")
check "long table: header on every page (${heads} times)" test "$heads" -ge "${pages:-3}"
check "long table: last row 100 / 10000" grep -q -x '10000' "$tmp/long.txt"

# --- PNG pixel size follows the dpi ---
for dpi in 72 144; do
	check "plot-sample writes a PNG at $dpi dpi" run "$sample" png "$tmp/fig$dpi.png" "$dpi"
	set -- $(ink "$tmp/fig$dpi.png")
	want_w=$((400 * dpi / 72))
	want_h=$((250 * dpi / 72))
	check "400 × 250 pt at $dpi dpi is $want_w × $want_h pixels (got ${1:-?} × ${2:-?})" \
	    test "${1:-0}" -eq "$want_w" -a "${2:-0}" -eq "$want_h"
	check "PNG at $dpi dpi is not blank (${3:-0} non-white pixels)" test "${3:-0}" -gt 1000
done

# --- an unwritable path: an error naming it, no file, no crash ---
run "$sample" pdf "$tmp/no/such/dir/x.pdf" 2>"$tmp/err"
status=$?
check "unwritable path: exit status 1 (got $status)" test "$status" -eq 1
check "unwritable path: the message names the path" grep -q 'no/such/dir/x.pdf' "$tmp/err"
check "unwritable path: nothing created" test ! -e "$tmp/no"
left=$(ls "$tmp" | grep -c '\.XXXXXX\|\.pdf\.' || true)
check "no temporary files left behind" test "$left" -eq 0

echo "1..$n"
exit $failed
