/* gfst: shaker-structure coupling and ground flutter simulation test library.
 * One header per module; this one includes them all. */
#ifndef GFST_H
#define GFST_H

/* The library and Octave package version (Makefile reads it from here). */
#define GFST_VERSION "0.1.0"

#include "gfst/status.h"
#include "gfst/la.h"
#include "gfst/modal.h"
#include "gfst/fe.h"
#include "gfst/blocks.h"
#include "gfst/frf.h"
#include "gfst/ident.h"
#include "gfst/lsim.h"
#include "gfst/uff.h"
#include "gfst/sscs.h"
#include "gfst/dlm.h"
#include "gfst/spline.h"
#include "gfst/rfa.h"
#include "gfst/flutter.h"
#include "gfst/rt.h"
#include "gfst/rt_backend.h"
#include "gfst/ctrl.h"
#include "gfst/place.h"

#endif
