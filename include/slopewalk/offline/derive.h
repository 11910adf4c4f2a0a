/*
 * slopewalk/offline/derive.h - slope walks derived from real level walks by a documented
 * transform (offline/eval/derive.c; docs/evaluation.md), so that the evaluation can run on
 * real captures on the CMU skeleton, for which no slope set was captured. The transform is a
 * stand-in for captured slope walks, not a claim about how people walk uphill.
 *
 * Part of the offline API; slopewalk_offline.h includes every part and states the conventions
 * on errors, threads and allocation that hold here too.
 */
#ifndef SLOPEWALK_OFFLINE_DERIVE_H
#define SLOPEWALK_OFFLINE_DERIVE_H

#include <stdio.h>

#include "../slopewalk.h"
#include "bvh.h"
#include "error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Per-degree sizes of the transform at gain 1 (degrees of joint angle per degree of slope, and
 * relative cycle lengthening per degree). See docs/evaluation.md for the shapes. */
#define SW_DERIVE_HIP_BASE 0.45     /* hip flexion, all through the cycle */
#define SW_DERIVE_HIP_CONTACT 0.35  /* + around that leg's contact */
#define SW_DERIVE_HIP_SWING 0.35    /* + in that leg's swing */
#define SW_DERIVE_KNEE_BASE 0.15
#define SW_DERIVE_KNEE_CONTACT 0.45
#define SW_DERIVE_KNEE_SWING 0.60
#define SW_DERIVE_ANKLE_BASE 0.25   /* dorsiflexion */
#define SW_DERIVE_ANKLE_SWING 0.20
#define SW_DERIVE_TRUNK 0.30        /* forward lean at the abdomen */
#define SW_DERIVE_CYCLE 0.006       /* cycle duration x (1 + 0.006 x gain x slope) */

/* How strongly one person responds, per part: each gain in [0.7, 1.3], a pure function of the
 * subject's name (FNV-1a hash), so every person differs and the set is reproducible. */
typedef struct sw_derive_gains {
    double hip, knee, ankle, trunk, cycle;
} sw_derive_gains;
/* The gains of `subject` (NULL counts as ""). out must not be NULL. Pure; allocates nothing. */
void sw_derive_gains_of(const char *subject, sw_derive_gains *out);

/* The phase pattern of the derived change. The first is the documented set; the second is a
 * differently shaped response for checking that the method does not depend on the first one's
 * phases (docs/evaluation.md, "A second response"). */
typedef enum sw_derive_response {
    SW_DERIVE_RESPONSE_CONTACT_SWING = 0,     /* more flexion around contact and in late swing */
    SW_DERIVE_RESPONSE_STANCE_EARLY_SWING,    /* mid-stance and early swing; the knee's share larger */
    SW_DERIVE_RESPONSE_COUNT
} sw_derive_response;

typedef struct sw_derive_options {
    sw_derive_response response;
    int keep_timing; /* 1: the offsets only, no time stretch: frame f is the level walk's frame f
                        changed, the walk the method should predict from this level walk */
    int timing_only; /* 1: the time stretch only, no offsets: the slope walk's level counterpart,
                        frame for frame (the diagnostics subtract it to get the true change) */
} sw_derive_options;

/*
 * Derives a walk at slope_deg (degrees, uphill > 0; 0 gives the input's values) from a level
 * walk on the CMU skeleton (joints rThigh, rShin, rFoot, lThigh, lShin, lFoot, abdomen, with
 * an Xrotation channel each): slope-proportional, phase-dependent offsets on hip and knee
 * flexion, ankle dorsiflexion and trunk lean, with the gains of `subject`, then the walking
 * part's time stretched by 1 + SW_DERIVE_CYCLE x gain x slope (the frames before walking
 * starts, the T-pose, are kept as they are). out: a new BVH on the input's skeleton.
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, a skeleton without those joints, |slope| > 45),
 * those of sw_gait_find (the phases come from the clip's own contacts), SW_ERROR_OUT_OF_MEMORY.
 * Allocates *out (sw_bvh_free) and scratch freed before returning; thread-safe.
 */
sw_result sw_derive_walk(const sw_bvh *level, const char *subject, double slope_deg, sw_bvh *out,
                         sw_error *err);
/* The same with options (NULL: the defaults, as sw_derive_walk). Adds SW_ERROR_INVALID_ARGUMENT
 * for a response outside the enum. */
sw_result sw_derive_walk_with(const sw_bvh *level, const char *subject, double slope_deg,
                              const sw_derive_options *options, sw_bvh *out, sw_error *err);

#define SW_DERIVE_MAX_CLIPS 8

/* One person of the derived set: the level walk is clips[0]; the k-th non-zero slope (k = 1,
 * 2, ...) is derived from clips[k % clip_count], so where a person has several captures the
 * slope walks come from other real cycles than the level walk. */
typedef struct sw_derive_source {
    const char *subject;
    int clip_count;
    const char *clips[SW_DERIVE_MAX_CLIPS]; /* file names without ".bvh" */
} sw_derive_source;

/* What to write; a zeroed struct (besides cmu_dir) asks for the defaults. */
typedef struct sw_derive_desc {
    const char *cmu_dir;             /* the folder with the CMU files; required */
    int slope_count;                 /* 0: 0, 5, 10, 15, 20 */
    const double *slopes;
    int source_count;                /* 0: the four CMU walkers 35, 37, 38, 39 (docs/evaluation.md) */
    const sw_derive_source *sources;
    sw_derive_response response;     /* the phase pattern of the change */
    /* 1: also the truth of every slope walk: s<SUBJECT>_<SLOPE>_truth.bvh, the person's LEVEL
     * walk (clips[0]) changed at that slope with its timing kept (keep_timing), and truth.tsv
     * listing them like a manifest. `slopewalk eval --truth` scores predictions against them:
     * the slope walks themselves come from other captures (real cycle-to-cycle variation),
     * the truth is what a perfect method makes of the level walk it is given. */
    int write_truth;
} sw_derive_desc;

/* The default people: 35 (35_01, 35_02, 35_03, 35_28), 37 (37_01), 38 (38_01, 38_02),
 * 39 (39_07, 39_08, 39_10). */
extern const sw_derive_source sw_derive_cmu_sources[];
extern const int sw_derive_cmu_source_count;

/* Writes the derived set into out_dir (created if missing): s<SUBJECT>_<SLOPE>.bvh per person
 * and slope (and the truth files, when asked), and manifest.tsv (`subject<TAB>slope_deg<TAB>path`, with a comment line naming
 * each file's source clip). progress (optional): one line per file.
 * Errors: SW_ERROR_INVALID_ARGUMENT (no cmu_dir, bad slopes or sources, no level slope 0),
 * those of sw_bvh_read_file, sw_derive_walk and sw_bvh_write_file, SW_ERROR_IO. */
sw_result sw_derive_write_set(const sw_derive_desc *desc, const char *out_dir, FILE *progress, sw_error *err);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_DERIVE_H */
