/* Private: what the generator's files share. The standard character's geometry (so that the
 * walk synthesis solves its legs on the same bones the skeleton file states) and the
 * resolved, validated form of a sw_gen_desc. */
#ifndef SW_OFFLINE_GEN_H
#define SW_OFFLINE_GEN_H

#include "slopewalk/offline/gen.h"
#include "io/atomic_file.h"

/* Joint indices of the standard character, in file order (parents first). */
enum {
    SW__J_HIPS = 0,
    SW__J_SPINE,
    SW__J_CHEST,
    SW__J_NECK,
    SW__J_HEAD,
    SW__J_LSHOULDER,
    SW__J_LARM,
    SW__J_LFOREARM,
    SW__J_LHAND,
    SW__J_RSHOULDER,
    SW__J_RARM,
    SW__J_RFOREARM,
    SW__J_RHAND,
    SW__J_LUPLEG,
    SW__J_LLEG,
    SW__J_LFOOT,
    SW__J_LTOE,
    SW__J_RUPLEG,
    SW__J_RLEG,
    SW__J_RFOOT,
    SW__J_RTOE,
    SW__J_COUNT
};

/* Geometry in cm (an adult of about 1.75 m). The hip joints stand 92 cm above the floor,
 * the root (pelvis centre) 96 cm. */
#define SW__GEN_HIP_HALF_WIDTH 9.0   /* hip joint: +-X from the root */
#define SW__GEN_HIP_DROP 4.0         /* hip joint: below the root */
#define SW__GEN_THIGH 43.0           /* hip to knee */
#define SW__GEN_SHIN 42.0            /* knee to ankle */
#define SW__GEN_ANKLE_HEIGHT 7.0     /* ankle above the sole */
#define SW__GEN_HEEL_BACK 5.0        /* heel sole point behind the ankle */
#define SW__GEN_TOE_FORWARD 13.0     /* toe (ball) joint in front of the ankle */
#define SW__GEN_TOE_UP 2.0           /* toe joint above the sole */
#define SW__GEN_TOE_TIP 6.0          /* toe tip (End Site) in front of the toe joint */
#define SW__GEN_STAND_HEIGHT                                                                  \
    (SW__GEN_HIP_DROP + SW__GEN_THIGH + SW__GEN_SHIN + SW__GEN_ANKLE_HEIGHT) /* 96 cm */

/* The sole points of a foot, for contact: the heel (in the Foot joint's frame), the ball and
 * the toe tip (both in the Toe joint's frame; the tip is the Toe End Site). */
#define SW__GEN_SOLE_HEEL_FOOT {0.0, -SW__GEN_ANKLE_HEIGHT, -SW__GEN_HEEL_BACK}
#define SW__GEN_SOLE_BALL_TOE {0.0, -SW__GEN_TOE_UP, 0.0}
#define SW__GEN_SOLE_TIP_TOE {0.0, -SW__GEN_TOE_UP, SW__GEN_TOE_TIP}

/* A desc with the defaults filled in. slopes points into the desc or at the default table. */
typedef struct sw__gen_resolved {
    uint64_t seed;
    int people;
    int slope_count;
    const double *slopes;
    double duration_s;
    double fps;
    int extra_people;
    int write_contacts;
    int frame_count;
    int variant; /* the layout: 0 the standard character, else sw__gen_variant_index's */
} sw__gen_resolved;

#define SW__GEN_MAX_EXTRA_PEOPLE 64

/* (gen_desc.c) Fills the defaults and checks every field (counts within the caps, slopes finite, in
 * [-30, 30] and distinct, fps in [10, 1000], duration in [1, 600] s). On failure returns
 * SW_ERROR_INVALID_ARGUMENT with a sentence naming the field in *err (optional). */
sw_result sw__gen_resolve(const sw_gen_desc *desc, sw__gen_resolved *out, sw_error *err);

/* (gen_variant.c) The layout of this name: 0 for the standard character ("builtin", "" or
 * NULL), 1.. for the others, -1 for an unknown name. Pure. */
int sw__gen_variant_index(const char *name);

/* (gen_variant.c) A walk of the standard character written on layout `index` (>= 1): out gets
 * the variant's skeleton and frames (a rest frame first when the layout has one; *first_frame
 * says 1 then, else 0). Errors: SW_ERROR_OUT_OF_MEMORY, SW_ERROR_INVALID_ARGUMENT. */
sw_result sw__gen_on_variant(int index, const sw_bvh *standard, sw_bvh *out, int *first_frame);

/* Makes one walk of `person` at `slope_deg` (the generator, or walks from measured curves). */
typedef sw_result (*sw__gen_walk_fn)(const void *context, int person, double slope_deg, sw_bvh *out,
                                     sw_gen_contacts *contacts);

/* (gen_set.c) Makes one walk through `make`, writes it as <subject>_<slope>.bvh into out_dir
 * (slope as an integer when integral, else its shortest exact form: p3_-5.bvh, AB06_10.6.bvh)
 * with, when with_contacts, <file>.contacts (a # line, then one frame index per line), and adds
 * its row to the manifest. progress (optional) gets a `wrote <path>` line. Errors: those of make (named
 * with the path), SW_ERROR_INVALID_ARGUMENT (a path too long), SW_ERROR_IO. */
sw_result sw__gen_write_walk(sw__gen_walk_fn make, const void *context, int person, const char *subject, double slope,
                             double fps, int with_contacts, const char *out_dir, FILE *manifest, FILE *progress,
                             sw_error *err);

/* A manifest being written (docs/reliability.md): its rows gather in memory (text.f) while the
 * walks are written, and the file is written, atomically, after them; the old file is removed
 * when it starts. So a directory with a manifest holds a whole set. */
typedef struct sw__gen_manifest {
    sw__text_file text;
    char path[4096];
} sw__gen_manifest;

/* Removes out_dir/file and starts the manifest with its comment line (`# comment`) and
 * header. Returns 1, or 0 with *err filled (and nothing to close). */
int sw__gen_manifest_open(sw__gen_manifest *m, const char *out_dir, const char *file, const char *comment,
                          sw_error *err);
/* Writes the manifest when r is SW_OK, else drops it; returns r, or the write's failure. */
sw_result sw__gen_manifest_close(sw__gen_manifest *m, sw_result r, sw_error *err);

#endif
