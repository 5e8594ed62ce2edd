/* Universal File Format (UFF) reader and writer.
 *
 * Datasets read and written: 58 / 58b (function at a DOF: ASCII, binary in both byte
 * orders; real or complex; single or double; even or uneven abscissa), 55 (data at
 * nodes: mode shapes), 15 and 2411 (nodes), 164 (units).  Any other ASCII dataset is
 * kept as its raw lines (written back verbatim); another binary dataset ("NNNb") is
 * skipped by its byte count and not returned.
 *
 * The reader never over-reads: every count from a header is checked against the bytes
 * left in the buffer before anything is allocated; errors are GFST_EPARSE with a message
 * "<name>:<line>: ..." (the line of the file where the problem was found). */
#ifndef GFST_UFF_H
#define GFST_UFF_H

#include <stddef.h>

#include "gfst/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Text fields hold at most 80 characters; UTF-8 may need up to 4 bytes per character. */
#define GFST_UFF_TEXT 324

/* Reader flags. */
enum {
    /* A dataset 58 with fewer values than num_pts before its closing -1 (truncated
     * exports) is an error instead of being accepted with a warning. */
    GFST_UFF_STRICT = 1u
};

/* Writer flags. */
enum {
    /* Use the Fortran formats of the dataset descriptions (6E13.5, 4E20.12, ...) so that
     * column-based readers work; values lose precision beyond those digits.  Default:
     * widths that keep every value exact (single: 9 digits, double: 17 digits). */
    GFST_UFF_STANDARD_FORMAT = 1u
};

/* One axis description of dataset 58 (records 8-11). */
typedef struct gfst_uff_axis {
    int spec_data_type, len_unit_exp, force_unit_exp, temp_unit_exp;
    char label[GFST_UFF_TEXT], units_label[GFST_UFF_TEXT];
} gfst_uff_axis;

/* Dataset 58 / 58b: a function (time record, FRF, spectrum) at one DOF. */
typedef struct gfst_uff_fn {
    char id[5][GFST_UFF_TEXT];      /* records 1-5 (trailing blanks removed) */
    int binary;                     /* 1 for 58b */
    int byte_order;                 /* 58b: 1 little endian, 2 big endian; 0 for ASCII */
    int func_type, func_id, ver_num, load_case_id;
    char rsp_ent_name[GFST_UFF_TEXT];
    int rsp_node, rsp_dir;
    char ref_ent_name[GFST_UFF_TEXT];
    int ref_node, ref_dir;
    int ord_data_type;              /* 2 real single, 4 real double, 5 complex single, 6 complex double */
    size_t num_pts;
    int abscissa_spacing;           /* 1 even, 0 uneven */
    double abscissa_min, abscissa_inc, z_axis_value;
    gfst_uff_axis axis[4];          /* abscissa, ordinate (numerator), denominator, z */
    double *x;                      /* num_pts abscissa values (computed when even) */
    double *data;                   /* num_pts values; complex: re, im interleaved */
} gfst_uff_fn;

/* Dataset 55: data at nodes (mode shapes). */
typedef struct gfst_uff_modal {
    char id[5][GFST_UFF_TEXT];
    int model_type, analysis_type, data_ch, spec_data_type, data_type, ndv;
    int nint, nrl;                  /* record 7 counts */
    int *ints;                      /* nint integers of record 7 (load case, mode, ...) */
    double *reals;                  /* nrl reals of record 8 (frequency, modal mass, ...) */
    size_t nnodes;
    int *node;                      /* node numbers */
    double *values;                 /* ndv values per node (row-major: node by node);
                                     * data_type 5: re, im interleaved */
} gfst_uff_modal;

/* Datasets 15 and 2411: nodes. */
typedef struct gfst_uff_nodes {
    size_t n;
    int *label, *def_cs, *disp_cs, *color;
    double *xyz;                    /* 3 x n, column-major (x, y, z of node 1, ...) */
} gfst_uff_nodes;

/* Dataset 164: units. */
typedef struct gfst_uff_units {
    int units_code;
    char units_description[GFST_UFF_TEXT];
    int temp_mode;                  /* 0 when the file leaves it out */
    double length, force, temp, temp_offset;   /* unit factors (SI = factor * unit) */
} gfst_uff_units;

/* Another ASCII dataset: its lines between the type line and the closing -1. */
typedef struct gfst_uff_raw {
    size_t nlines;
    char **lines;
} gfst_uff_raw;

typedef struct gfst_uff_dataset {
    int type;                       /* 58, 55, 15, 2411, 164, or another number (raw) */
    long line;                      /* line of the file where the dataset starts */
    char warning[200];              /* non-empty if the dataset was accepted with a warning */
    gfst_uff_fn *fn;                /* exactly one of these is non-NULL */
    gfst_uff_modal *modal;
    gfst_uff_nodes *nodes;
    gfst_uff_units *units;
    gfst_uff_raw *raw;
} gfst_uff_dataset;

typedef struct gfst_uff_file {
    size_t n;
    gfst_uff_dataset *ds;
} gfst_uff_file;

/* Parse len bytes of buf; name is used in error messages.  On success *out owns its
 * datasets (free with gfst_uff_free); on failure *out is empty. */
gfst_status gfst_uff_parse(const char *buf, size_t len, const char *name, unsigned flags,
                           gfst_uff_file *out, gfst_err *err);

/* Read a file (GFST_EIO if it cannot be read). */
gfst_status gfst_uff_read(const char *path, unsigned flags, gfst_uff_file *out, gfst_err *err);

/* Format datasets into a new malloc'ed buffer *buf of *len bytes (caller frees). */
gfst_status gfst_uff_format(const gfst_uff_file *f, unsigned flags, char **buf, size_t *len,
                            gfst_err *err);

/* Write datasets to a file. */
gfst_status gfst_uff_write(const char *path, const gfst_uff_file *f, unsigned flags, gfst_err *err);

/* Free everything a gfst_uff_file holds and empty it (NULL is fine). */
void gfst_uff_free(gfst_uff_file *f);

/* Allocate an empty dataset of the given kind at the end of f (for writers building
 * a file): kind 58, 55, 15, 2411, 164 or other (raw).  Returns NULL on no memory. */
gfst_uff_dataset *gfst_uff_append(gfst_uff_file *f, int type);

/* Values per abscissa point of dataset 58 for an ordinate data type (1 or 2), 0 if bad. */
int gfst_uff_values_per_point(int ord_data_type);

/* The record tables: the scalar header fields of datasets 58, 55 and 164 under the names
 * the front ends give them (octave/gfst_uff_read.m documents them), in record order, so
 * that every reader and writer of structs names and defaults them alike. */
typedef enum gfst_uff_field_kind {
    GFST_UFF_FIELD_INT = 1,    /* an int member */
    GFST_UFF_FIELD_REAL = 2,   /* a double member */
    GFST_UFF_FIELD_TEXT = 3,   /* a char[GFST_UFF_TEXT] member */
    GFST_UFF_FIELD_SIZE = 4    /* a size_t member (a count) */
} gfst_uff_field_kind;

typedef struct gfst_uff_field {
    const char *name;
    int kind;              /* a gfst_uff_field_kind */
    size_t offset;         /* of the member in gfst_uff_fn (58), gfst_uff_modal (55), gfst_uff_units (164) */
    int derived;           /* 1: a writer derives its default from the data (the count, the data
                            * type, ...); 0: a missing field takes dflt / dflt_text */
    double dflt;
    const char *dflt_text;
} gfst_uff_field;

/* The table of dataset type 58, 55 or 164 and its length *n; NULL (*n = 0) for others. */
const gfst_uff_field *gfst_uff_fields(int type, int *n);

/* Address of a table field in the dataset struct p (a gfst_uff_fn, _modal or _units). */
void *gfst_uff_field_ptr(void *p, const gfst_uff_field *f);

/* Named values of records 7 (integers) and 8 (reals) of dataset 55 for an analysis type:
 * 2 normal modes: load_case, mode_n; freq, modal_m, modal_damp_vis, modal_damp_his;
 * 3 complex modes: load_case, mode_n; eig, modal_a, modal_b (complex: re, im pairs).
 * A record shorter than gfst_uff_modal_record_len carries none of them (a writer pads it
 * to that length with zeros). */
typedef struct gfst_uff_modal_value {
    const char *name;
    int record;            /* 7: m->ints, 8: m->reals */
    int index;             /* 0-based in that record */
    int complex_value;     /* 1: reals[index] + i reals[index + 1] */
} gfst_uff_modal_value;

/* The named values of an analysis type and their number *n (NULL, *n = 0, for others). */
const gfst_uff_modal_value *gfst_uff_modal_values(int analysis_type, int *n);

/* The length record 7 or 8 needs to hold the named values of an analysis type (0: none). */
int gfst_uff_modal_record_len(int analysis_type, int record);

#ifdef __cplusplus
}
#endif
#endif
