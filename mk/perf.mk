#   make perf [NATIVE=1] [PERF_SIZE=N]  results/perf.md: CPU ns and callgrind instructions per cell step
#   make scaling [THREADS="1 2"] [RANKS="1 2"]  results/scaling.md + plots/out/scaling.png: speedup against threads and MPI ranks
#   make build-native                     the benchmark build (-march=native) in build-native/
# Per-step cost (issue 11): `make perf` writes results/perf.md and each algorithm README's rows (harness/perf/perf_report.py):
# every algorithm, one thread, psi1024, Blunt and SPX at PERF_SIZE (default 512), CPU time
# and callgrind instructions per cell step (PERF_CALLGRIND_SIZE=N: a smaller image of the same view
# under callgrind, when the full size takes too long there). `make build-native` is the benchmark build
# (-march=native, build dir build-native); `make perf NATIVE=1` measures that build.
NATIVE_BUILD ?= build-native
PERF_SIZE    ?= 512
PERF_REPEAT  ?= 3
PERF_ROUNDS  ?= 3
PERF_CALLGRIND_SIZE ?= $(PERF_SIZE)

.PHONY: perf build-native

perf: $(if $(NATIVE),build-native,build) datasets
	$(PY) harness/perf/perf_report.py --umvr $(if $(NATIVE),$(NATIVE_BUILD)/bin/umvr,$(UMVR)) --size $(PERF_SIZE) --callgrind-size $(PERF_CALLGRIND_SIZE) --repeat $(PERF_REPEAT) --rounds $(PERF_ROUNDS) \
	  $(if $(DATASETS),--datasets $(DATASETS)) $(if $(ALGORITHMS),--algorithms $(ALGORITHMS))

$(NATIVE_BUILD)/CMakeCache.txt:
	cmake -S . -B $(NATIVE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DUMVR_NATIVE=ON

build-native: deps $(NATIVE_BUILD)/CMakeCache.txt
	cmake --build $(NATIVE_BUILD) -j $(JOBS)

# Scaling (issue 13): `make scaling` measures every algorithm on Blunt and SPX at 1024^2 with
# 1..nproc threads and 1, 2 MPI ranks (harness/scaling/scaling_report.py; reruns skip what is
# done) and writes results/scaling.md and plots/out/scaling.png. THREADS="1 2 4 8" RANKS="1 2 4"
# extend it on a bigger machine.
SCALING_SIZE ?= 1024
.PHONY: scaling
scaling: build datasets
	$(PY) harness/scaling/scaling_report.py --umvr $(UMVR) --size $(SCALING_SIZE) \
	  $(if $(THREADS),--threads $(THREADS)) $(if $(RANKS),--ranks $(RANKS)) \
	  $(if $(DATASETS),--datasets $(DATASETS)) $(if $(ALGORITHMS),--algorithms $(ALGORITHMS))
	$(PY) plots/plot_scaling.py && cp plots/out/scaling.png results/figures/scaling.png
