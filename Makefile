# gfst: build libgfst, the MEX gateways, and run tests, demo and benchmarks.
# Sources are found by wildcard: a new src/*.c, blocks/*.c, mex/gfst_*_mex.c or
# tests/c/test_*.c is built without editing this file.

CC       ?= gcc
MKOCTFILE ?= mkoctfile
OCTAVE   ?= octave-cli
BUILD    := build

# WERROR=-Werror (as .ci/run builds) turns every warning into an error
WERROR   ?=
WARN     := -Wall -Wextra $(WERROR)
CSTD     := -std=c11 -D_DEFAULT_SOURCE
OPT      ?= -O2
CFLAGS_GFST := $(CSTD) $(WARN) $(OPT) -fPIC -fopenmp -Iinclude -Iblocks -Isrc
LDLIBS_GFST := -llapacke -lopenblas -lfftw3 -lm -fopenmp

LIB_SRC  := $(sort $(wildcard src/*.c) $(wildcard blocks/*.c))
LIB_OBJ  := $(patsubst %.c,$(BUILD)/obj/%.o,$(LIB_SRC))
LIB      := $(BUILD)/libgfst.a

MEX_SRC  := $(sort $(wildcard mex/gfst_*_mex.c))
MEX_OUT  := $(patsubst mex/%.c,octave/private/%.mex,$(MEX_SRC))
MEX_UTIL := mex/gfst_mex.c
MEX_HDR  := $(wildcard mex/*.h)

TEST_SRC := $(sort $(wildcard tests/c/test_*.c))
TEST_BIN := $(patsubst tests/c/%.c,$(BUILD)/tests/%,$(TEST_SRC))
TEST_UTIL := $(wildcard tests/c/testutil.c)
# the public headers compiled and called from C++ (run with the C tests)
CXX_TEST := $(BUILD)/tests/test_cxx_headers

EXC_SRC  := $(sort $(wildcard examples/c/*.c))
EXC_BIN  := $(patsubst examples/c/%.c,$(BUILD)/examples/%,$(EXC_SRC))

# the real-time runner (apps/gfst-rt-run.c), installed into $(BINDIR)
RUNNER   := $(BUILD)/gfst-rt-run

BENCH_SRC := $(sort $(wildcard bench/*.c))
BENCH_BIN := $(patsubst bench/%.c,$(BUILD)/bench/%,$(BENCH_SRC))

HDR      := $(wildcard include/gfst/*.h) $(wildcard blocks/*.h) $(wildcard src/*.h)

# one version, in include/gfst/gfst.h; the shared library's soname carries its major
VERSION  := $(shell sed -n 's/^\#define GFST_VERSION "\(.*\)"/\1/p' include/gfst/gfst.h)
SOMAJOR  := $(firstword $(subst ., ,$(VERSION)))
SOLIB    := $(BUILD)/libgfst.so.$(VERSION)

PREFIX     ?= /usr/local
LIBDIR     ?= $(PREFIX)/lib
BINDIR     ?= $(PREFIX)/bin
INCLUDEDIR ?= $(PREFIX)/include
PCDIR      ?= $(LIBDIR)/pkgconfig

.PHONY: all lib mex tests deps need-deps check check-c check-octave check-layers check-asan check-install \
        check-pkg check-asan-mex check-badinput demo bench clean dist contents install uninstall examples-c fuzz \
        fuzz-uff fuzz-blocks

all: lib mex tests examples-c $(BENCH_BIN) $(RUNNER)

lib: $(LIB) $(SOLIB)
mex: $(MEX_OUT)
tests: $(TEST_BIN) $(CXX_TEST) $(BUILD)/openblas_core
examples-c: $(EXC_BIN)

$(BUILD)/obj/%.o: %.c $(HDR)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_GFST) -c $< -o $@

# the DLM's vectorised kernel loops need sqrt without errno (its arguments are >= 0)
$(BUILD)/obj/src/dlm.o: CFLAGS_GFST += -fno-math-errno
# the block kit's small matrix-vector loops (gfst_matvec) and the solver loops vectorise
# with the full cost model
$(BUILD)/obj/blocks/block_kit.o $(BUILD)/obj/blocks/engine.o: CFLAGS_GFST += -ftree-vectorize -fvect-cost-model=dynamic

$(LIB): $(LIB_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@
	ar rcs $@ $^

$(SOLIB): $(LIB_OBJ)
	$(CC) -shared -Wl,-soname,libgfst.so.$(SOMAJOR) -o $@ $^ $(LDLIBS_GFST)

# MEX gateways: only the shared MEX API, interleaved complex (-R2018a).
octave/private/%.mex: mex/%.c $(MEX_UTIL) $(MEX_HDR) $(LIB) $(HDR)
	@mkdir -p $(dir $@)
	CFLAGS="$(CSTD) $(WARN) -O2 -fPIC -fopenmp" $(MKOCTFILE) --mex -R2018a -Iinclude -Iblocks -Imex \
	  -o $@ $< $(MEX_UTIL) $(LIB) $(LDLIBS_GFST) -lgomp
	@rm -f $(notdir $(basename $<)).o $(notdir $(basename $(MEX_UTIL))).o

$(BUILD)/tests/%: tests/c/%.c $(TEST_UTIL) $(wildcard tests/c/*.h) $(LIB) $(HDR)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_GFST) -Itests/c -o $@ $< $(TEST_UTIL) $(LIB) -lcmocka $(LDLIBS_GFST)

# the OpenBLAS core type in use, printed by scripts/check.sh before each pass
$(BUILD)/openblas_core: scripts/openblas_core.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_GFST) -o $@ $< $(LDLIBS_GFST)

$(CXX_TEST): tests/cxx/test_cxx_headers.cpp $(LIB) $(HDR)
	@mkdir -p $(dir $@)
	$(CXX) -std=c++11 -pedantic -Wall -Wextra -Werror $(OPT) -Iinclude -o $@ $< $(LIB) $(LDLIBS_GFST)

# C benchmark programs (bench/*.c), run from their bench/bench_*.m by make bench
$(BUILD)/bench/%: bench/%.c $(LIB) $(HDR)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_GFST) -o $@ $< $(LIB) $(LDLIBS_GFST)

$(RUNNER): apps/gfst-rt-run.c $(LIB) $(HDR)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_GFST) -o $@ $< $(LIB) $(LDLIBS_GFST)

$(BUILD)/examples/%: examples/c/%.c $(LIB) $(HDR)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_GFST) -o $@ $< $(LIB) $(LDLIBS_GFST)

# make deps installs the Debian packages (as root; otherwise it prints the command);
# the other targets only check that what they need is there (scripts/check-deps.sh).
deps:
	@sh scripts/install-deps.sh

# a quick probe without dpkg or apt; only when something is missing, install it as root
# on Debian (make deps), or print the apt-get command to run
need-deps:
	@sh scripts/check-deps.sh || sh scripts/install-deps.sh

check: need-deps
	$(MAKE) all
	sh scripts/check.sh

check-c: tests
	sh scripts/check.sh c

check-octave: lib mex
	sh scripts/check.sh octave

# blocks/ in three layers (kit, types, engine) with no cycle: scripts/include_graph.sh
# prints the graph of includes and cross-file references (make check runs it too)
check-layers: lib
	sh scripts/check.sh layers

# make install into a temporary prefix, then build and run both examples/c programs
# through pkg-config: gfst.pc with an rpath (libgfst.so), gfst-static.pc (libgfst.a).
check-install: lib
	sh scripts/check.sh install

# the Octave package: make dist, pkg install into a temporary prefix, pkg load in a fresh
# octave-cli and a smoke test; INDEX and octave/gfst.m agree with octave/gfst_*.m.
check-pkg:
	sh scripts/check.sh pkg

# C tests under AddressSanitizer and UBSan, in a separate build tree.
check-asan: need-deps
	$(MAKE) BUILD=build/asan OPT="-O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" \
	  LDLIBS_GFST="-llapacke -lopenblas -lfftw3 -lm -fopenmp -fsanitize=address,undefined" tests
	BUILD=build/asan ASAN_OPTIONS=detect_leaks=1 sh scripts/check.sh c

# The Octave tests with ASan+UBSan MEX files (libasan preloaded into octave-cli).
check-asan-mex: need-deps
	$(MAKE) BUILD=build/asan OPT="-O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" \
	  LDLIBS_GFST="-llapacke -lopenblas -lfftw3 -lm -fopenmp -fsanitize=address,undefined" lib
	sh scripts/check_asan_mex.sh

# The whole bad-input matrix (tests/badinput: every public function's generated bad
# inputs in child processes, table by class); make check runs every 15th case.
check-badinput: lib mex
	BADINPUT_STRIDE=1 sh scripts/check.sh badinput

demo: need-deps
	$(MAKE) all
	@mkdir -p out
	cd examples && $(OCTAVE) --no-gui --norc --no-history gfst_table4.m

bench: need-deps
	$(MAKE) all
	cd bench && $(OCTAVE) --no-gui --norc --no-history run_benchmarks.m

# install libgfst (shared with soname, static), its headers, gfst.pc (libgfst.so) and
# gfst-static.pc (libgfst.a); DESTDIR for staging
install: lib $(RUNNER)
	install -d $(DESTDIR)$(LIBDIR) $(DESTDIR)$(INCLUDEDIR)/gfst $(DESTDIR)$(PCDIR) $(DESTDIR)$(BINDIR)
	install -m 755 $(RUNNER) $(DESTDIR)$(BINDIR)/gfst-rt-run
	install -m 644 $(LIB) $(DESTDIR)$(LIBDIR)/libgfst.a
	install -m 755 $(SOLIB) $(DESTDIR)$(LIBDIR)/libgfst.so.$(VERSION)
	ln -sf libgfst.so.$(VERSION) $(DESTDIR)$(LIBDIR)/libgfst.so.$(SOMAJOR)
	ln -sf libgfst.so.$(SOMAJOR) $(DESTDIR)$(LIBDIR)/libgfst.so
	install -m 644 include/gfst/*.h $(DESTDIR)$(INCLUDEDIR)/gfst/
	for pc in gfst gfst-static; do \
	  sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@LIBDIR@|$(LIBDIR)|' -e 's|@INCLUDEDIR@|$(INCLUDEDIR)|' \
	    -e 's|@VERSION@|$(VERSION)|' scripts/$$pc.pc.in > $(DESTDIR)$(PCDIR)/$$pc.pc; done
	@if [ -z "$(DESTDIR)" ] && [ "$$(id -u)" -eq 0 ] && [ "$(PREFIX)" = /usr/local ]; then ldconfig; fi

uninstall:
	rm -f $(DESTDIR)$(LIBDIR)/libgfst.a $(DESTDIR)$(LIBDIR)/libgfst.so $(DESTDIR)$(LIBDIR)/libgfst.so.$(SOMAJOR) \
	  $(DESTDIR)$(LIBDIR)/libgfst.so.$(VERSION) $(DESTDIR)$(PCDIR)/gfst.pc $(DESTDIR)$(PCDIR)/gfst-static.pc \
	  $(DESTDIR)$(BINDIR)/gfst-rt-run
	rm -f $(addprefix $(DESTDIR)$(INCLUDEDIR)/gfst/,$(notdir $(wildcard include/gfst/*.h)))
	-rmdir $(DESTDIR)$(INCLUDEDIR)/gfst 2>/dev/null

# the Octave package gfst-VERSION.tar.gz: inst/ the functions, src/ libgfst and the MEX
# gateways with scripts/pkg-src.mk as src/Makefile (pkg install builds them), doc/examples
# the examples with their private helpers (pkg install copies doc/ into the package)
PKGDIR := $(BUILD)/dist/gfst-$(VERSION)
dist:
	rm -rf $(BUILD)/dist
	mkdir -p $(PKGDIR)/inst/private $(PKGDIR)/src/lib $(PKGDIR)/src/blocks $(PKGDIR)/src/include/gfst $(PKGDIR)/src/mex \
	  $(PKGDIR)/src/apps
	cp DESCRIPTION COPYING INDEX NEWS README.md $(PKGDIR)/
	cp octave/*.m $(PKGDIR)/inst/
	cp octave/private/*.m $(PKGDIR)/inst/private/
	mkdir -p $(PKGDIR)/inst/testdata && cp -r tests/data/uff $(PKGDIR)/inst/testdata/
	mkdir -p $(PKGDIR)/doc/examples/private $(PKGDIR)/doc/examples/c
	cp examples/*.m $(PKGDIR)/doc/examples/
	cp examples/private/*.m $(PKGDIR)/doc/examples/private/
	cp examples/c/*.c $(PKGDIR)/doc/examples/c/
	cp src/*.c src/*.h $(PKGDIR)/src/lib/
	cp blocks/*.c blocks/*.h $(PKGDIR)/src/blocks/
	cp include/gfst/*.h $(PKGDIR)/src/include/gfst/
	cp mex/*.c mex/*.h $(PKGDIR)/src/mex/
	cp apps/*.c $(PKGDIR)/src/apps/
	cp scripts/pkg-src.mk $(PKGDIR)/src/Makefile
	tar -C $(BUILD)/dist -czf gfst-$(VERSION).tar.gz gfst-$(VERSION)
	@echo "wrote gfst-$(VERSION).tar.gz"

# octave/gfst.m (help gfst) from INDEX
contents: mex
	$(OCTAVE) --no-gui --norc --no-history --eval "addpath('scripts'); gfst_contents('write');"
	$(OCTAVE) --no-gui --norc --no-history --eval "addpath('scripts'); gfst_blocks_help('write');"

clean:
	rm -rf $(BUILD) octave/private/*.mex *.o gfst-*.tar.gz

# Fuzz the UFF reader and the block engine's parameter parsing with libFuzzer (clang),
# FUZZ_SECONDS each; not part of make check (which replays both corpora).
# make fuzz FUZZ_SECONDS=300 ; tests/fuzz/corpus and corpus_blocks become minimal sets
# covering every edge reached (old corpus + new finds); crashes are left in
# $(BUILD)/fuzz/crash-* (uff) and $(BUILD)/fuzz/blocks-crash-* (blocks).
FUZZ_SECONDS ?= 60
FUZZ_CC := clang -std=c11 -D_DEFAULT_SOURCE -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -Iinclude
fuzz: fuzz-uff fuzz-blocks

fuzz-uff:
	@mkdir -p $(BUILD)/fuzz/work
	$(FUZZ_CC) -o $(BUILD)/fuzz/fuzz_uff tests/fuzz/fuzz_uff.c src/uff.c src/uff_read.c src/uff_write.c src/status.c -lm
	cp -n tests/fuzz/corpus/* tests/fuzz/regress/* $(BUILD)/fuzz/work/ 2>/dev/null || true
	nice $(BUILD)/fuzz/fuzz_uff -max_total_time=$(FUZZ_SECONDS) -max_len=8192 -rss_limit_mb=1024 \
	  -artifact_prefix=$(BUILD)/fuzz/ $(BUILD)/fuzz/work
	rm -rf $(BUILD)/fuzz/min && mkdir -p $(BUILD)/fuzz/min
	$(BUILD)/fuzz/fuzz_uff -set_cover_merge=1 -use_counters=0 $(BUILD)/fuzz/min tests/fuzz/corpus $(BUILD)/fuzz/work
	rm -f tests/fuzz/corpus/* && cp $(BUILD)/fuzz/min/* tests/fuzz/corpus/

# the engine and its block library built with the fuzzer's instrumentation, the rest of
# libgfst linked from the library
fuzz-blocks: $(LIB)
	@mkdir -p $(BUILD)/fuzz/work_blocks
	rm -f $(BUILD)/fuzz/libsrc.a && ar rcs $(BUILD)/fuzz/libsrc.a $(filter $(BUILD)/obj/src/%,$(LIB_OBJ))
	$(FUZZ_CC) -Iblocks -Isrc -o $(BUILD)/fuzz/fuzz_blocks tests/fuzz/fuzz_blocks.c $(wildcard blocks/*.c) \
	  $(BUILD)/fuzz/libsrc.a -llapacke -lopenblas -lfftw3 -lm -lgomp
	cp -n tests/fuzz/corpus_blocks/* $(BUILD)/fuzz/work_blocks/ 2>/dev/null || true
	nice $(BUILD)/fuzz/fuzz_blocks -max_total_time=$(FUZZ_SECONDS) -max_len=512 -rss_limit_mb=1024 \
	  -artifact_prefix=$(BUILD)/fuzz/blocks- $(BUILD)/fuzz/work_blocks
	rm -rf $(BUILD)/fuzz/min_blocks && mkdir -p $(BUILD)/fuzz/min_blocks
	$(BUILD)/fuzz/fuzz_blocks -set_cover_merge=1 -use_counters=0 $(BUILD)/fuzz/min_blocks tests/fuzz/corpus_blocks \
	  $(BUILD)/fuzz/work_blocks
	rm -f tests/fuzz/corpus_blocks/* && cp $(BUILD)/fuzz/min_blocks/* tests/fuzz/corpus_blocks/
