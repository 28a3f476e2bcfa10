/* Both forms of every FMEPF and recognizer kernel (natural C *_cn and intrinsics) on a committed vector or on a
 * seeded random case, outputs compared byte for byte (memcmp) with each other and, for a
 * committed vector, with its expected arrays (the natural C's output when it was generated). C89. */
#ifndef OMNINAV_VC_KERNELS_H
#define OMNINAV_VC_KERNELS_H

#include "firmware/vector_check/vc_case.h"

typedef struct vc_result {
  int pass;                 /* 1: both forms reproduce every expected array */
  unsigned long cycles_cn;  /* TSCL cycles of the natural-C call (0 without a clock) */
  unsigned long cycles_i;   /* TSCL cycles of the intrinsic call */
  unsigned long model;      /* the cycle model's prediction for the intrinsic call */
  char why[96];             /* the first mismatch, when !pass */
} vc_result;

/* Runs a loaded committed case. 0 (r filled) or -1 (unknown kernel or a missing parameter). */
int vc_run_case(const vc_case *c, vc_result *r);

#define VC_KERNELS 8
extern const char *const vc_kernel_names[VC_KERNELS];

/* `cases` random cases of kernel k (0 .. VC_KERNELS - 1) from `seed`: returns the mismatches;
 * *first_bad the first failing case index (or -1). */
unsigned long vc_random_cases(int k, unsigned long cases, unsigned long seed, long *first_bad);

#endif
