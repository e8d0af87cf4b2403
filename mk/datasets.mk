# Datasets (issue 5, ARCHITECTURE.md §6): the paper's meshes, the hard-case scenes and Table 1.
#   make datasets   download missing raw files, then build datasets/manifest.json into datasets/data/
#                   (downloads: datasets/downloads/, resumed, sha256-checked; NO_FETCH=1 skips them;
#                   a no-op when up to date; stand-ins where raw files are still missing)
#   make hardcases  write the hard-case scenes into datasets/data/hardcases/
#   make table1     results/table1.md: the paper's Table 1 beside the measured counts
UMVR_DATA_TOOL = $(BUILD)/bin/umvr-data
UMVR_GEN_TOOL  = $(BUILD)/bin/umvr-gen
DATA_DIR       = datasets/data

.PHONY: datasets hardcases table1

datasets: $(BUILD)/CMakeCache.txt
	@cmake --build $(BUILD) -j $(JOBS) --target umvr-data umvr | grep -v -e '^\[' -e '^gmake' || true
	@test -n "$(NO_FETCH)" || $(UMVR_DATA_TOOL) fetch --manifest datasets/manifest.json || \
	  echo "datasets: some raw files could not be downloaded (what to fetch by hand is above); building stand-ins for them"
	$(UMVR_DATA_TOOL) build --manifest datasets/manifest.json --out $(DATA_DIR)

hardcases: $(BUILD)/CMakeCache.txt
	@cmake --build $(BUILD) -j $(JOBS) --target umvr-data | grep -v -e '^\[' -e '^gmake' || true
	@cmake --build $(BUILD) -j $(JOBS) --target umvr-gen 2>/dev/null | grep -v -e '^\[' -e '^gmake' || true
	$(UMVR_DATA_TOOL) hardcases --out $(DATA_DIR)/hardcases $$(test -x $(UMVR_GEN_TOOL) && echo --gen $(UMVR_GEN_TOOL))

table1: datasets
	$(PY) datasets/table1.py --umvr $(UMVR) --manifest datasets/manifest.json --data $(DATA_DIR) --out results/table1.md
