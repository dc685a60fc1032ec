# render/local.mk - mrlg-report: the headless design review.
