# rookie's two set-up commands are `make demo` and `make test` (see README.md).
#   make deps    install the missing Debian packages (as root), or print the apt-get command
#   make build   deps, configure Release into build/, build build/rookie and the Python module
#                (build/python/rookie, for /usr/bin/python3; docs/python.md)
#   make test    build the tests too, run the whole suite, then again under address+undefined sanitizers,
#                fuzz each harness for FUZZ_SECONDS, and run the UCI tests under ThreadSanitizer
#   make fuzz    build the libFuzzer harnesses with clang (build-fuzz/), run each FUZZ_SECONDS
#   make demo    build, then run `build/rookie demo`
#   make demo-deep  the same with the deep-RL baseline (`rookie demo --deep`: five DQN runs)
#   make format  reformat the sources; make format-check fails on unformatted files
#   make cli-docs  write docs/cli.md's last section anew: every command's --help, verbatim

PACKAGES := cmake g++ make catch2 libfmt-dev libsqlite3-dev sqlite3 libcli11-dev nlohmann-json3-dev \
            stockfish polyglot gaviotatb libgaviotatb-dev clang-format \
            clang-14 libclang-rt-14-dev pybind11-dev python3-dev python3-numpy python3-torch \
            libopenblas0-serial \
            libcpp-httplib-dev chromium python3-websocket
JOBS     ?= $(shell nproc 2>/dev/null || echo 2)
SOURCES   = $(shell git ls-files --cached --others --exclude-standard '*.cpp' '*.hpp' 2>/dev/null)

.PHONY: all deps configure build test test-release test-asan demo format format-check clean \
        fuzz test-tsan demo-deep cli-docs

all: build

deps:
	@missing=""; \
	for p in $(PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'install ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -z "$$missing" ]; then echo "deps: all Debian packages present"; exit 0; fi; \
	if [ "$$(id -u)" = 0 ]; then \
	  echo "deps: installing$$missing"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends$$missing; \
	else \
	  echo "deps: missing Debian packages; run as root:"; \
	  echo "  apt-get update && apt-get install -y$$missing"; \
	  exit 1; \
	fi

configure: deps
	cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DROOKIE_WERROR=ON -DPython_EXECUTABLE=/usr/bin/python3

build: configure
	cmake --build build -j $(JOBS) --target rookie rookie_python

test-release: configure
	cmake --build build -j $(JOBS)
	cd build && ctest --output-on-failure -j $(JOBS)

# The sanitizer builds (ASan+UBSan, libFuzzer, TSan) compile with -O1 and line tables only: their
# reports keep every frame's file and line, and the ASan build took 750 s instead of 1,231 s with
# RelWithDebInfo's -O2 -g (its suite ran as fast). They also unity-build the four libraries of
# many files (ROOKIE_UNITY, CMakeLists.txt).
SANITIZED_FLAGS := -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
                   -DROOKIE_UNITY=ON

test-asan: deps
	cmake -S . -B build-asan $(SANITIZED_FLAGS) -DROOKIE_SANITIZE=ON -DROOKIE_WERROR=ON -DROOKIE_PYTHON=OFF
	cmake --build build-asan -j $(JOBS)
	cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS)

test: format-check test-release test-asan fuzz test-tsan

demo: build
	./build/rookie demo

demo-deep: build
	./build/rookie demo --deep

# docs/cli.md ends with every command's and subcommand's --help (tests/test_cli.cpp holds them
# equal to the binary's): this drops that section and writes it again from build/rookie.
SUBCOMMANDS = sed -n '/^Subcommands:/,$$p' | awk 'NR > 1 && NF { print $$1 }'
cli-docs: build
	@sed -i "/^## Every command's --help$$/,\$$d" docs/cli.md
	@{ echo "## Every command's --help"; echo; \
	  for c in "" $$(./build/rookie --help | $(SUBCOMMANDS)); do \
	    for s in "" $$(if [ -n "$$c" ]; then ./build/rookie $$c --help | $(SUBCOMMANDS); fi); do \
	      cmd=$$(echo rookie $$c $$s); \
	      echo "<!-- $$cmd --help -->"; echo '```text'; ./build/$$cmd --help; echo '```'; echo; \
	    done; \
	  done; } >> docs/cli.md
	@echo "cli-docs: docs/cli.md's --help section written"

format:
	clang-format -i $(SOURCES)

format-check: deps
	@clang-format --dry-run -Werror $(SOURCES) && echo "format-check: clean"

clean:
	rm -rf build build-asan build-fuzz build-tsan

# libFuzzer harnesses (fuzz/, docs/robustness.md), each run for FUZZ_SECONDS on a scratch copy
# of its committed seed corpus (new inputs go to build-fuzz/corpus/, never to fuzz/corpus/).
FUZZ_SECONDS ?= 15
FUZZERS      := fuzz_fen fuzz_move fuzz_uci fuzz_console fuzz_database

fuzz: deps
	cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 $(SANITIZED_FLAGS) \
	  -DROOKIE_FUZZ=ON -DROOKIE_SANITIZE=ON -DROOKIE_WERROR=ON -DBUILD_TESTING=OFF \
	  -DROOKIE_PYTHON=OFF
	cmake --build build-fuzz -j $(JOBS) --target rookie_fuzzers
	@mkdir -p build-fuzz/artifacts
	@for f in $(FUZZERS); do \
	  mkdir -p build-fuzz/corpus/$$f && cp fuzz/corpus/$$f/* build-fuzz/corpus/$$f/ && \
	  echo "fuzz: $$f for $(FUZZ_SECONDS) s" && \
	  build-fuzz/fuzz/$$f -max_total_time=$(FUZZ_SECONDS) -timeout=60 -print_final_stats=1 \
	    -artifact_prefix=build-fuzz/artifacts/$$f- build-fuzz/corpus/$$f 2>build-fuzz/$$f.log || \
	    { tail -n 60 build-fuzz/$$f.log; echo "fuzz: $$f failed; the input is in build-fuzz/artifacts/"; exit 1; }; \
	  grep -E '^(Done|stat::number_of_executed_units)' build-fuzz/$$f.log; \
	done

# The UCI engine's threads under ThreadSanitizer (gcc), the uci.* tests only. Not -Werror:
# with -fsanitize=thread GCC 12 reports a false -Wnull-dereference inside CLI11's headers.
test-tsan: deps
	cmake -S . -B build-tsan $(SANITIZED_FLAGS) -DROOKIE_TSAN=ON -DROOKIE_PYTHON=OFF
	cmake --build build-tsan -j $(JOBS) --target rookie test_uci
	cd build-tsan && TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" \
	  ctest --output-on-failure -j $(JOBS) -R '^uci\.'
