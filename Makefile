# umvr: user-facing orchestration. `make run` and `make test` install what they need.
# Feature targets live in mk/*.mk, one file per area.
BUILD      ?= build
ASAN_BUILD ?= build-asan
JOBS       ?= $(shell nproc)
UMVR        = $(BUILD)/bin/umvr
PY          = /usr/bin/python3

# Debian packages the project needs (header, library and tool names as in Debian 12).
DEB_PACKAGES = build-essential cmake git pkg-config clang libclang-rt-14-dev \
  libgtest-dev libgmock-dev libbenchmark-dev libopenimageio-dev openimageio-tools \
  libtet1.5-dev libcgal-dev libgmp-dev libmpfr-dev nlohmann-json3-dev libcli11-dev libfmt-dev libcurl4-openssl-dev \
  libtbb-dev valgrind python3 python3-matplotlib python3-numpy \
  libvtk9-dev xvfb xauth libgl1-mesa-dri libopenmpi-dev openmpi-bin

.PHONY: all deps build build-asan test test-asan run clean help

all: build

# Every target a user runs; the mk/*.mk ones are listed from their "#   make TARGET  what" header
# lines (tests/make_help_test.sh checks that no .PHONY target is missing).
HELP_INTERNAL = all accuracy-data accuracy-hardcases
help:
	@echo "make run        render the built-in default scene with every algorithm (results/run/)"
	@echo "make test       build and run all tests (ctest)"
	@echo "make test-asan  the tests under AddressSanitizer + UndefinedBehaviorSanitizer"
	@echo "make deps       install the Debian packages the project needs"
	@echo "make build      configure (build/, RelWithDebInfo) and build everything; JOBS=N"
	@echo "make build-asan the Debug + ASan/UBSan build in build-asan/"
	@echo "make clean      remove build/ and build-asan/"
	@echo "make help       this list"
	@sed -n 's/^#  *\(make [a-z][a-z0-9-]*\)/\1/p' $(sort $(wildcard mk/*.mk))

# Install missing packages (apt-get update once); print the command when not root.
deps:
	@missing=$$(for p in $(DEB_PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' || echo $$p; done); \
	if [ -z "$$missing" ]; then echo "deps: all packages present"; \
	elif [ "$$(id -u)" = 0 ]; then \
	  echo "deps: installing $$missing"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing; \
	else echo "deps: missing packages; run:  sudo apt-get update && sudo apt-get install -y $$missing"; exit 1; fi

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

$(ASAN_BUILD)/CMakeCache.txt:
	cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=Debug -DUMVR_SANITIZE=ON -DUMVR_BENCH=OFF

build-asan: deps $(ASAN_BUILD)/CMakeCache.txt
	cmake --build $(ASAN_BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# intercept_tls_get_addr=0: GCC 12's LeakSanitizer, with Debian 12's glibc, can read a stale
# dynamic-TLS entry at exit and crash its tracer ("Tracer caught signal 11"; seen in
# Cli.BackgroundMakesAnOpaqueImage once OpenEXR's threads had run), which fails the run although
# nothing leaked. Leaks are still checked; only pointers held in dynamic TLS are not roots.
test-asan: build-asan
	cd $(ASAN_BUILD) && ASAN_OPTIONS=detect_leaks=1:intercept_tls_get_addr=0 UBSAN_OPTIONS=print_stacktrace=1 UMVR_SANITIZED=1 ctest --output-on-failure -j $(JOBS)

run: build
	$(UMVR) demo --out-dir results/run

-include $(sort $(wildcard mk/*.mk))

clean:
	rm -rf $(BUILD) $(ASAN_BUILD)
