# gfst: build libgfst, the MEX gateways, and run tests, demo and benchmarks.
# Sources are found by wildcard: a new src/*.c, blocks/*.c, mex/gfst_*_mex.c or
# tests/c/test_*.c is built without editing this file.

CC       ?= gcc
MKOCTFILE ?= mkoctfile
OCTAVE   ?= octave-cli
BUILD    := build

WARN     := -Wall -Wextra
CSTD     := -std=c11 -D_DEFAULT_SOURCE
OPT      ?= -O2
CFLAGS_GFST := $(CSTD) $(WARN) $(OPT) -fPIC -fopenmp -Iinclude -Iblocks
LDLIBS_GFST := -llapacke -lopenblas -lfftw3 -lm -fopenmp

LIB_SRC  := $(sort $(wildcard src/*.c) $(wildcard blocks/*.c))
LIB_OBJ  := $(patsubst %.c,$(BUILD)/obj/%.o,$(LIB_SRC))
LIB      := $(BUILD)/libgfst.a

MEX_SRC  := $(sort $(wildcard mex/gfst_*_mex.c))
MEX_OUT  := $(patsubst mex/%.c,octave/private/%.mex,$(MEX_SRC))
MEX_UTIL := mex/gfst_mex.c
MEX_HDR  := mex/gfst_mex.h

TEST_SRC := $(sort $(wildcard tests/c/test_*.c))
TEST_BIN := $(patsubst tests/c/%.c,$(BUILD)/tests/%,$(TEST_SRC))
TEST_UTIL := $(wildcard tests/c/testutil.c)

EXC_SRC  := $(sort $(wildcard examples/c/*.c))
EXC_BIN  := $(patsubst examples/c/%.c,$(BUILD)/examples/%,$(EXC_SRC))

BENCH_SRC := $(sort $(wildcard bench/*.c))
BENCH_BIN := $(patsubst bench/%.c,$(BUILD)/bench/%,$(BENCH_SRC))

HDR      := $(wildcard include/gfst/*.h) $(wildcard blocks/*.h) $(wildcard src/*.h)

.PHONY: all lib mex tests deps check check-c check-octave check-asan demo bench clean dist examples-c fuzz

all: lib mex tests examples-c $(BENCH_BIN)

lib: $(LIB)
mex: $(MEX_OUT)
tests: $(TEST_BIN)
examples-c: $(EXC_BIN)

$(BUILD)/obj/%.o: %.c $(HDR)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_GFST) -c $< -o $@

# the DLM's vectorised kernel loops need sqrt without errno (its arguments are >= 0)
$(BUILD)/obj/src/dlm.o: CFLAGS_GFST += -fno-math-errno
# the engine's small matrix-vector loops (gfst_matvec) vectorise with the full cost model
$(BUILD)/obj/blocks/engine.o: CFLAGS_GFST += -ftree-vectorize -fvect-cost-model=dynamic

$(LIB): $(LIB_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@
	ar rcs $@ $^

# MEX gateways: only the shared MEX API, interleaved complex (-R2018a).
octave/private/%.mex: mex/%.c $(MEX_UTIL) $(MEX_HDR) $(LIB) $(HDR)
	@mkdir -p $(dir $@)
	CFLAGS="$(CSTD) $(WARN) -O2 -fPIC -fopenmp" $(MKOCTFILE) --mex -R2018a -Iinclude -Iblocks -Imex \
	  -o $@ $< $(MEX_UTIL) $(LIB) $(LDLIBS_GFST) -lgomp
	@rm -f $(notdir $(basename $<)).o $(notdir $(basename $(MEX_UTIL))).o

$(BUILD)/tests/%: tests/c/%.c $(TEST_UTIL) $(LIB) $(HDR)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_GFST) -Itests/c -o $@ $< $(TEST_UTIL) $(LIB) -lcmocka $(LDLIBS_GFST)

# C benchmark programs (bench/*.c), run from their bench/bench_*.m by make bench
$(BUILD)/bench/%: bench/%.c $(LIB) $(HDR)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_GFST) -o $@ $< $(LIB) $(LDLIBS_GFST)

$(BUILD)/examples/%: examples/c/%.c $(LIB) $(HDR)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_GFST) -o $@ $< $(LIB) $(LDLIBS_GFST)

deps:
	@sh scripts/install-deps.sh

check: deps
	$(MAKE) all
	sh scripts/check.sh

check-c: tests
	sh scripts/check.sh c

check-octave: lib mex
	sh scripts/check.sh octave

# C tests under AddressSanitizer and UBSan, in a separate build tree.
check-asan: deps
	$(MAKE) BUILD=build/asan OPT="-O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" \
	  LDLIBS_GFST="-llapacke -lopenblas -lfftw3 -lm -fopenmp -fsanitize=address,undefined" tests
	BUILD=build/asan ASAN_OPTIONS=detect_leaks=1 sh scripts/check.sh c

demo: deps
	$(MAKE) all
	@mkdir -p out
	cd examples && $(OCTAVE) --no-gui --norc --no-history beam_two_shakers.m

bench: deps
	$(MAKE) all
	cd bench && $(OCTAVE) --no-gui --norc --no-history run_benchmarks.m

dist:
	git archive --format=tar.gz --prefix=gfst/ -o gfst.tar.gz HEAD

clean:
	rm -rf $(BUILD) octave/private/*.mex *.o

# Fuzz the UFF reader with libFuzzer (clang); not part of make check.
# make fuzz FUZZ_SECONDS=300 ; tests/fuzz/corpus becomes a minimal set covering every
# edge reached (old corpus + new finds); crashes are left in $(BUILD)/fuzz/crash-*.
FUZZ_SECONDS ?= 120
fuzz:
	@mkdir -p $(BUILD)/fuzz/work
	clang -std=c11 -D_DEFAULT_SOURCE -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -Iinclude \
	  -o $(BUILD)/fuzz/fuzz_uff tests/fuzz/fuzz_uff.c src/uff.c src/uff_read.c src/uff_write.c src/status.c -lm
	cp -n tests/fuzz/corpus/* tests/fuzz/regress/* $(BUILD)/fuzz/work/ 2>/dev/null || true
	nice $(BUILD)/fuzz/fuzz_uff -max_total_time=$(FUZZ_SECONDS) -max_len=8192 -rss_limit_mb=1024 \
	  -artifact_prefix=$(BUILD)/fuzz/ $(BUILD)/fuzz/work
	rm -rf $(BUILD)/fuzz/min && mkdir -p $(BUILD)/fuzz/min
	$(BUILD)/fuzz/fuzz_uff -set_cover_merge=1 -use_counters=0 $(BUILD)/fuzz/min tests/fuzz/corpus $(BUILD)/fuzz/work
	rm -f tests/fuzz/corpus/* && cp $(BUILD)/fuzz/min/* tests/fuzz/corpus/
