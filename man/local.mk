# man/local.mk - manual pages, version and date filled in at build time.
