# make fuzz: build the libFuzzer targets (clang++, ASan + UBSan) and run each for
# FUZZ_SECONDS, seeded from fuzz/seeds and tests/data (good and bad files).
FUZZ_BUILD   ?= build-fuzz
FUZZ_SECONDS ?= 30
FUZZ_LOADERS  = off vtk vtu tetgen plot3d tf

.PHONY: fuzz
fuzz: deps
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
	  -DUMVR_FUZZ=ON -DUMVR_BENCH=OFF -DUMVR_GEN=OFF
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target $(addprefix fuzz_,$(FUZZ_LOADERS))
	sh fuzz/make_corpus.sh $(FUZZ_BUILD)/corpus
	@for t in $(FUZZ_LOADERS); do \
	  echo "fuzz: $$t for $(FUZZ_SECONDS) s"; \
	  mkdir -p $(FUZZ_BUILD)/artifacts/$$t; \
	  $(FUZZ_BUILD)/fuzz/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2048 \
	    -malloc_limit_mb=512 -print_final_stats=1 -artifact_prefix=$(FUZZ_BUILD)/artifacts/$$t/ \
	    $(FUZZ_BUILD)/corpus/$$t 2> $(FUZZ_BUILD)/fuzz_$$t.log \
	    || { tail -40 $(FUZZ_BUILD)/fuzz_$$t.log; echo "fuzz: $$t FAILED (log $(FUZZ_BUILD)/fuzz_$$t.log)"; exit 1; }; \
	  grep -E '^stat::number_of_executed_units|^Done' $(FUZZ_BUILD)/fuzz_$$t.log | tr '\n' ' '; echo; \
	done
	@echo "fuzz: all targets ran $(FUZZ_SECONDS) s without a finding"
