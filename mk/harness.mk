# Measurements (issue 6, ARCHITECTURE.md §5): the paper's Tables 2 and 3, cache misses, claims.
#   make reproduce-tables          the full paper matrix (harness/paper.json): hours
#   make reproduce-tables QUICK=1  512^2 and 1024^2 on Blunt and SPX (harness/quick.json)
#   make reproduce-tables MEDIUM=1 512^2 to 2048^2 on Blunt, SPX and Post (harness/medium.json): ~30 min
#   make bench                     umvr-bench (Google Benchmark) on datasets/data or built-in meshes
# A rerun skips the cells already in results/raw/<config>/ (FORCE=1 reruns them;
# RERUN_CONTENDED=1 reruns those whose median frame took over 2% longer on the wall clock than
# on the CPU: another process shared their CPU).
# QUICK=1 and MEDIUM=1 write their tables apart (results/quick/, results/medium/) and leave
# the algorithm READMEs alone, so that trying them never overwrites the full tables.
MATRIX_NAME   = $(if $(QUICK),quick,$(if $(MEDIUM),medium,paper))
MATRIX_CONFIG = harness/$(MATRIX_NAME).json
MATRIX_FLAGS  = $(if $(FORCE),--force,) $(if $(RERUN_CONTENDED),--rerun-contended,)
TABLES_DIR    = $(if $(filter paper,$(MATRIX_NAME)),results,results/$(MATRIX_NAME))

.PHONY: reproduce-tables bench

# The build's own exit status stops the recipe (a compile error must not let an old binary run
# the matrix). Failed cells (matrix exit 1) still get their tables, and then fail the target;
# a bad configuration or an interrupt (exit >= 2) stops at once.
reproduce-tables: $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS) --target umvr
	@test -f datasets/data/index.json || echo "reproduce-tables: datasets/data is empty; run 'make datasets' first (cells without data are recorded as skipped)"
	@status=0; $(UMVR) matrix $(MATRIX_CONFIG) $(MATRIX_FLAGS) || status=$$?; \
	if [ $$status -ge 2 ]; then exit $$status; fi; \
	$(PY) harness/tables/make_tables.py --raw results/raw/$(MATRIX_NAME) --out $(TABLES_DIR) && \
	$(if $(filter paper,$(MATRIX_NAME)),$(PY) harness/tables/readme_tables.py --raw results/raw/$(MATRIX_NAME),echo "algorithm READMEs left as they are (the full matrix writes them)") && exit $$status

bench: $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS) --target umvr-bench
	$(BUILD)/bin/umvr-bench $(BENCH_ARGS)
