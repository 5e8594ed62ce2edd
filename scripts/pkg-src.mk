# src/Makefile of the gfst Octave package (copied there by `make dist`).
# pkg install runs make here (in parallel): libgfst from lib/ and blocks/, then the MEX
# gateways of mex/, written straight into ../inst/private so they stay private functions,
# and the real-time runner gfst-rt-run (apps/) there too, for gfst_rt_run.

MKOCTFILE ?= mkoctfile
CSTD      := -std=c11 -D_DEFAULT_SOURCE
GFST_CFLAGS := $(CSTD) -O2 -fPIC -fopenmp -Iinclude -Iblocks -Ilib -Imex
GFST_LIBS := -llapacke -lopenblas -lfftw3 -lm -fopenmp -lgomp

LIB_OBJ := $(patsubst %.c,%.o,$(sort $(wildcard lib/*.c) $(wildcard blocks/*.c)))
MEX_SRC := $(sort $(wildcard mex/gfst_*_mex.c))
MEX_OUT := $(patsubst mex/%.c,../inst/private/%.mex,$(MEX_SRC))
HDR     := $(wildcard include/gfst/*.h lib/*.h blocks/*.h mex/*.h)

all: $(MEX_OUT) ../inst/private/gfst-rt-run

%.o: %.c $(HDR)
	CFLAGS="$(GFST_CFLAGS) $(EXTRA_CFLAGS)" $(MKOCTFILE) -c $< -o $@

# the DLM's vectorised kernel loops need sqrt without errno (its arguments are >= 0)
lib/dlm.o: EXTRA_CFLAGS := -fno-math-errno

libgfst.a: $(LIB_OBJ)
	rm -f $@
	ar rcs $@ $^

../inst/private/%.mex: mex/%.o mex/gfst_mex.o libgfst.a
	@mkdir -p ../inst/private
	$(MKOCTFILE) --mex -R2018a -o $@ $< mex/gfst_mex.o libgfst.a $(GFST_LIBS)

../inst/private/gfst-rt-run: apps/gfst-rt-run.c libgfst.a $(HDR)
	@mkdir -p ../inst/private
	$(CC) $(GFST_CFLAGS) -o $@ $< libgfst.a $(GFST_LIBS)

# the gateways use interleaved complex (-R2018a)
mex/%.o: mex/%.c $(HDR)
	CFLAGS="$(GFST_CFLAGS)" $(MKOCTFILE) --mex -R2018a -c $< -o $@

clean:
	rm -f lib/*.o blocks/*.o mex/*.o libgfst.a ../inst/private/*.mex ../inst/private/gfst-rt-run

.PHONY: all clean
