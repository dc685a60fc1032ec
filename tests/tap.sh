# tap.sh - sourced by the shell tests: TAP output and a private work directory.
# Each test runs in its own directory, removed on exit.
set -u
tap_n=0 tap_failed=0
work=$(mktemp -d "${TMPDIR:-/tmp}/mrlg-test.XXXXXX")
trap 'rm -rf "$work"' EXIT
: "${top_srcdir:=$(cd "$(dirname "$0")/.." && pwd)}"
: "${top_builddir:=$top_srcdir}"
report="$top_builddir/render/mrlg-report"
tui="$top_builddir/ui/mrlg-tui"
template="$top_srcdir/templates/i23-nose.ini"

ok() { tap_n=$((tap_n + 1)); echo "ok $tap_n - $*"; }
not_ok() { tap_n=$((tap_n + 1)); tap_failed=$((tap_failed + 1)); echo "not ok $tap_n - $*"; }
check() { # check DESCRIPTION COMMAND...: passes when the command succeeds
	local what=$1; shift
	if "$@"; then ok "$what"; else not_ok "$what"; fi
}
done_testing() { echo "1..$tap_n"; [ "$tap_failed" = 0 ]; }

# A test of a program left out by configure (--without-report, --without-tui)
# is skipped as a whole; make check passes with_report and with_tui.  Shell
# tests drive mrlg-report unless they say otherwise, by setting
# tap_engine_only=yes before sourcing this file.
skip_all() { echo "1..0 # SKIP $*"; exit 0; }
need() { # need report|tui
	case $1 in
	report) [ "${with_report:-yes}" != no ] || skip_all "mrlg-report not built (--without-report)" ;;
	tui) [ "${with_tui:-yes}" != no ] || skip_all "mrlg-tui not built (--without-tui)" ;;
	esac
}
[ "${tap_engine_only:-no}" = yes ] || need report
