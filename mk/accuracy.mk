# Accuracy reports and figures (issue 7): image differences, speed against error, robustness
# on the hard cases, and the plots. Scripts: harness/accuracy/*.py and plots/*.py, run with
# /usr/bin/python3; every one fails loudly (non-zero exit, a message naming what is missing).
#
#   make check-images    every dataset x every algorithm vs reference at 512^2 -> results/image-diffs.md
#   make speed-vs-error  algorithm x precision x integrator on Blunt and SPX at 1024^2 -> results/speed-vs-error.csv
#   make robustness      every hard case x every algorithm -> results/robustness.md
#   make plots           every figure -> plots/out/*.png, *.svg
# Variables: SMALL=1 (quick: check-images 128^2, speed-vs-error 256^2 with one repeat),
# DATASETS="blunt spx" (subset, in this order), ALGORITHMS="vfray meray", REUSE=1 (check-images:
# keep images already rendered at the same size; speed-vs-error: keep configurations already
# measured at the same size and repeat count, so an interrupted run resumes), NO_DATA=1 (do not run
# `make datasets` / `make hardcases` first).

ACC_UMVR  = UMVR=$(abspath $(UMVR))
ACC_ALGOS = $(if $(ALGORITHMS),--algorithms $(ALGORITHMS))

.PHONY: check-images speed-vs-error robustness plots accuracy-data accuracy-hardcases

# Build the datasets / hard cases first when their targets exist (mk/datasets.mk) and
# NO_DATA is not set; the scripts note whatever is still missing.
accuracy-data:
	@if [ -z "$(NO_DATA)" ] && grep -qs '^datasets:' Makefile mk/*.mk; then $(MAKE) datasets; \
	else echo "accuracy: not running 'make datasets' (NO_DATA set or no such target)"; fi

accuracy-hardcases:
	@if [ -z "$(NO_DATA)" ] && grep -qs '^hardcases:' Makefile mk/*.mk; then $(MAKE) hardcases; \
	else echo "accuracy: not running 'make hardcases' (NO_DATA set or no such target)"; fi

check-images: build accuracy-data
	$(ACC_UMVR) $(PY) harness/accuracy/check_images.py $(if $(SMALL),--size 128,$(if $(SIZE),--size $(SIZE))) \
	  $(if $(DATASETS),--datasets $(DATASETS)) $(if $(REUSE),--reuse) $(ACC_ALGOS)

speed-vs-error: build accuracy-data
	$(ACC_UMVR) $(PY) harness/accuracy/speed_vs_error.py $(if $(SMALL),--size 256 --repeat 1) $(if $(REUSE),--reuse) \
	  $(if $(DATASETS),--datasets $(DATASETS)) $(ACC_ALGOS)
	$(PY) plots/plot_speed_vs_error.py

robustness: build accuracy-hardcases
	$(ACC_UMVR) $(PY) harness/accuracy/robustness.py $(ACC_ALGOS)

# Every figure; a figure whose input is missing fails with its message, the others are still
# drawn, and the target fails at the end naming the ones that did not.
PLOT_SCRIPTS = plot_resolution plot_paper_ratios plot_cache plot_speed_vs_error plot_gallery plot_peer_gallery
plots:
	@failed=""; for p in $(PLOT_SCRIPTS); do \
	  echo "plots: $$p"; $(PY) plots/$$p.py || failed="$$failed $$p"; done; \
	if [ -n "$$failed" ]; then echo "plots: FAILED:$$failed (see the messages above)"; exit 1; fi; \
	echo "plots: all figures written under plots/out/"
