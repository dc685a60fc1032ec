/* requirements.h - the design review's verdicts, judged once from a design
 * flow: the requirements of the design (the valve's limits, the landings,
 * and with a certification basis the drop cases of the rules) and, kept
 * apart, the checks of the computation (the tuning, the sizing target),
 * which are listed but never counted as requirements met.  The PDF, the
 * XLSX, the CSV, --check and the TUI all show these results. */
#ifndef MRLG_REQUIREMENTS_H
#define MRLG_REQUIREMENTS_H

#include <stddef.h>

struct mrlg_flow;

enum mrlg_verdict {
	MRLG_MET,		/* the requirement is met */
	MRLG_CONDITIONAL,	/* met only under a stated condition (never "met") */
	MRLG_NOT_MET,
	MRLG_ADVISORY,		/* reported for the reviewer; judges nothing */
};

enum mrlg_req_kind {
	MRLG_REQ_DESIGN,	/* a requirement of the design */
	MRLG_REQ_CHECK,		/* a check of the computation */
};

struct mrlg_requirement {
	const char *id;		/* stable name, e.g. "valve.current", "cert.limit.load_factor" */
	enum mrlg_req_kind kind;
	char statement[160];	/* the requirement in words (plain UTF-8) */
	int has_value;		/* 1: value, limit and margin are numbers; 0: yes/no */
	double value;		/* what was found, SI */
	double limit;		/* what it is judged against, SI */
	const char *unit;	/* SI unit of value, limit and margin; "1" for a number */
	const char *sense;	/* how value meets limit: "<", "≤", "≥", "= ± 5 %" */
	double margin;		/* distance to the limit, positive on the right side, SI */
	enum mrlg_verdict verdict;
	char detail[320];	/* the numbers that decide it, in words (plain UTF-8) */
	int cert_case;		/* the drop case judged, an index of flow.cert.cases; -1: none */
};

#define MRLG_REQUIREMENTS_MAX 32

/* The relative tolerance of the review's comparisons (ΔPmax band, target). */
#define MRLG_REVIEW_TOLERANCE 0.05

/* Judge flow f (its case, valve, impacts and certification cases) into out
 * (max entries); returns how many there are, the design requirements first. */
size_t mrlg_requirements_judge(const struct mrlg_flow *f, struct mrlg_requirement *out,
    size_t max);

/* How many of req[0, n) are of kind with verdict v. */
size_t mrlg_requirements_count(const struct mrlg_requirement *req, size_t n,
    enum mrlg_req_kind kind, enum mrlg_verdict v);

/* The overall verdict in words, e.g. "9 requirements: 8 met, 1 conditional;
 * 4 checks of the computation: 4 met"; NULL when out of memory; the caller
 * frees it. */
char *mrlg_requirements_summary(const struct mrlg_requirement *req, size_t n);

/* The verdict of drop case k of the certification (an index of the flow's
 * cert.cases): not met if one of its requirements is not met, else
 * conditional if one is, else met. */
enum mrlg_verdict mrlg_requirements_case_verdict(const struct mrlg_requirement *req, size_t n,
    int k);

/* The verdict as shown: "met", "conditional", "not met" or "advisory". */
const char *mrlg_verdict_name(enum mrlg_verdict v);

/* The kind as shown: "requirement" or "check". */
const char *mrlg_req_kind_name(enum mrlg_req_kind k);

#endif
