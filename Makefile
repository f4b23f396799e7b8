# rookie's two set-up commands are `make demo` and `make test` (see README.md).
#   make deps    install the missing Debian packages (as root), or print the apt-get command
#   make build   deps, configure Release into build/, build build/rookie
#   make test    build, run the whole suite, then again under address+undefined sanitizers
#   make demo    build, then run `build/rookie demo`
#   make format  reformat the sources; make format-check fails on unformatted files

PACKAGES := cmake g++ make catch2 libfmt-dev libsqlite3-dev sqlite3 libcli11-dev \
            stockfish polyglot gaviotatb libgaviotatb-dev clang-format
JOBS     ?= $(shell nproc 2>/dev/null || echo 2)
SOURCES   = $(shell git ls-files --cached --others --exclude-standard '*.cpp' '*.hpp' 2>/dev/null)

.PHONY: all deps configure build test test-release test-asan demo format format-check clean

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
	cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DROOKIE_WERROR=ON

build: configure
	cmake --build build -j $(JOBS)

test-release: build
	cd build && ctest --output-on-failure -j $(JOBS)

test-asan: deps
	cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DROOKIE_SANITIZE=ON -DROOKIE_WERROR=ON
	cmake --build build-asan -j $(JOBS)
	cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS)

test: format-check test-release test-asan

demo: build
	./build/rookie demo

format:
	clang-format -i $(SOURCES)

format-check: deps
	@clang-format --dry-run -Werror $(SOURCES) && echo "format-check: clean"

clean:
	rm -rf build build-asan
