# keys.awk - turn `mrlg-report --keys` (tab-separated) into roff for mrlg-case(5).
BEGIN { FS = "\t" }
NR == 1 { next }
{
	split($1, part, ".")
	if (part[1] != section) {
		section = part[1]
		printf ".SS [%s]\n", section
	}
	if ($4 == "-")
		range = ""
	else if ($5 == "-")
		range = ($4 ~ /^>/) ? sprintf("; must exceed %s", substr($4, 2)) : sprintf("; at least %s", $4)
	else
		range = sprintf("; range %s to %s", $4, $5)
	printf ".TP\n.B %s\n", part[2]
	gsub(/\\/, "\\\\", $6)
	printf "%s.\nUnit: %s; default: %s%s.\n", $6, $2, $3, range
}
