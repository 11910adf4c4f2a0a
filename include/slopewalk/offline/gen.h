/*
 * slopewalk/offline/gen.h - the built-in walk generator: synthetic treadmill walks of made-up
 * people at several slopes (offline/gen; see docs/generator.md).
 *
 * Part of the offline API; slopewalk_offline.h includes every part and states the conventions
 * on errors, threads and allocation that hold here too.
 */
#ifndef SLOPEWALK_OFFLINE_GEN_H
#define SLOPEWALK_OFFLINE_GEN_H

#include <stdint.h>
#include <stdio.h>

#include "bvh.h"
#include "error.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SW_GEN_MAX_PEOPLE 64
#define SW_GEN_MAX_SLOPES 32

/* The standard character: 21 joints, Z-X-Y Euler channels on every joint plus the root's
 * position (66 channels), Y up, walking toward +Z, zero angles = standing. Writes a skeleton
 * to free with sw_skeleton_free. Errors: SW_ERROR_OUT_OF_MEMORY. */
sw_result sw_gen_standard_skeleton(sw_skeleton *out);

/* What to generate; a zeroed struct asks for the defaults given with each field. */
typedef struct sw_gen_desc {
    uint64_t seed;            /* 0 means 1; the output is a pure function of the desc */
    int people;               /* 0 means 6, at most SW_GEN_MAX_PEOPLE */
    int slope_count;          /* 0 means the default slopes 0, 5, 10, 15, 20 degrees */
    const double *slopes_deg; /* slope_count values in [-30, 30] degrees; uphill > 0 */
    double duration_s;        /* length of each walk; 0 means 20 s */
    double fps;               /* frames per second; 0 means 120 */
    int extra_people;         /* level walks of people NOT in the set, written as x<N>_0.bvh */
    int write_contacts;       /* also write the true right-foot contact frames beside each file */
    const char *skeleton;     /* the layout to write the walks on (sw_gen_skeleton_name); NULL or
                                 "" means "builtin", the standard character */
} sw_gen_desc;

/* The skeleton layouts the generator writes: index 0 is "builtin" (the standard character),
 * then "cmu", "mixamo" and "max" (docs/generator.md, "Other skeletons"); NULL past the last.
 * The description is one line for --help. Pure. */
const char *sw_gen_skeleton_name(int index);
const char *sw_gen_skeleton_description(int index);

/* The skeleton of a layout by name (sw_skeleton_free). Its zero pose is the layout's rest pose,
 * except "mixamo", whose rest pose is frame 0 of every walk. Errors: SW_ERROR_INVALID_ARGUMENT
 * (an unknown name), SW_ERROR_OUT_OF_MEMORY. */
sw_result sw_gen_skeleton(const char *name, sw_skeleton *out);

/* The true right-foot contacts of a generated walk: frame indices, increasing. */
typedef struct sw_gen_contacts {
    int count;
    int *frames; /* malloc'ed; free with sw_gen_contacts_free */
} sw_gen_contacts;
void sw_gen_contacts_free(sw_gen_contacts *contacts);

/*
 * Generates one treadmill walk of person `person` (0-based; people at or past desc->people
 * are the extra, out-of-set people) at `slope_deg`, on desc->skeleton's layout (the same
 * motion in the world whatever the layout). out: the BVH (sw_bvh_free); contacts (optional):
 * the true right-foot contact frames (after the rest frame, for a layout that has one).
 * Errors: SW_ERROR_INVALID_ARGUMENT (desc out of range), SW_ERROR_OUT_OF_MEMORY.
 */
sw_result sw_gen_walk(const sw_gen_desc *desc, int person, double slope_deg, sw_bvh *out,
                      sw_gen_contacts *contacts);

/*
 * Writes the whole set into directory out_dir (created if missing): p<N>_<slope>.bvh for
 * every person and slope, x<N>_0.bvh for the extra people, manifest.tsv (header
 * `subject<TAB>slope_deg<TAB>path`, paths relative to the manifest; extra people are listed
 * in a separate extra.tsv) and, when asked, <file>.contacts beside each file (one frame
 * index per line). progress (optional) gets one line per file.
 * Errors: SW_ERROR_INVALID_ARGUMENT, SW_ERROR_IO, SW_ERROR_OUT_OF_MEMORY.
 */
sw_result sw_gen_write_set(const sw_gen_desc *desc, const char *out_dir, FILE *progress, sw_error *err);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_GEN_H */
