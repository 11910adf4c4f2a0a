/*
 * slopewalk/offline/gen.h - the built-in walk generator: synthetic treadmill walks of made-up
 * people at several slopes, their legs calibrated to real ramp walking; and walks of real
 * people from their measured gait curves (curves.h) on the same character (offline/gen; see
 * docs/generator.md).
 *
 * Part of the offline API; slopewalk_offline.h includes every part and states the conventions
 * on errors, threads and allocation that hold here too.
 */
#ifndef SLOPEWALK_OFFLINE_GEN_H
#define SLOPEWALK_OFFLINE_GEN_H

#include <stdint.h>
#include <stdio.h>

#include "bvh.h"
#include "curves.h"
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
    int slope_count;          /* 0 means the default slopes -20, -15, ..., 15, 20 degrees */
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

/* ---------------------------------------------------------------------------------------
 * Walks from per-person measured curves (offline/gen/gen_curves.c; docs/generator.md,
 * "Walks from measured curves")
 * ------------------------------------------------------------------------------------- */

/* A zeroed struct asks for the defaults. */
typedef struct sw_curves_walk_desc {
    double incline_deg;   /* the slope the incline condition is walked at; 0: 10.6 */
    double decline_deg;   /* the slope of the decline condition (< 0); 0: -incline_deg */
    double duration_s;    /* seconds per walk, 1..600; 0: 10 */
    double fps;           /* 10..1000; 0: 120 */
    int write_contacts;   /* sw_gen_write_curves_set: also <file>.contacts */
} sw_curves_walk_desc;

/*
 * One walk of the built-in character (sw_gen_standard_skeleton) driven by person `person`'s
 * curves in `condition`: both legs play the person's right-leg curves (the left half a stride
 * later) at the person's stride duration, on the condition's slope; the pelvis, trunk, head,
 * arms, toes and the root are filled in the same way for everyone. out: the BVH (sw_bvh_free);
 * contacts (optional): the frames of the right heel strikes.
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, person or condition out of range, desc out of
 * range), SW_ERROR_OUT_OF_MEMORY.
 */
sw_result sw_gen_curves_walk(const sw_gait_curves *curves, int person, sw_ramp_condition condition,
                             const sw_curves_walk_desc *desc, sw_bvh *out, sw_gen_contacts *contacts);

/*
 * Writes every person in every condition into out_dir (created if missing): <person>_<slope>.bvh
 * (slope as gen writes it: 0, 10.6, -10.6), manifest.tsv (subject = person, slope_deg, path)
 * and, with write_contacts, <file>.contacts as sw_gen_write_set writes them. source (optional)
 * is named in the manifest's comment line. progress (optional) gets one line per file.
 * Errors: SW_ERROR_INVALID_ARGUMENT (a bad desc, *err names the field), SW_ERROR_IO,
 * SW_ERROR_OUT_OF_MEMORY.
 */
sw_result sw_gen_write_curves_set(const sw_gait_curves *curves, const sw_curves_walk_desc *desc, const char *source,
                                  const char *out_dir, FILE *progress, sw_error *err);

/* ---------------------------------------------------------------------------------------
 * The generator's calibration (offline/gen/gen_calibrate.c)
 * ------------------------------------------------------------------------------------- */

/*
 * Fits the built-in generator's gait model (docs/generator.md, "Calibration") to pooled
 * reference curves (all three conditions) and per-person curves, the ramps taken at
 * incline_deg (> 0) and decline_deg (< 0), and writes it as the C source of the generator's
 * calibration table (offline/gen/gen_calibration.c; source is named in its comment). This is how
 * the table in the library was made (scripts/calibrate-generator.sh).
 * Errors: SW_ERROR_INVALID_ARGUMENT (a reference without incline or decline, fewer than two
 * people, slopes of the wrong sign), SW_ERROR_IO (the stream failed), SW_ERROR_OUT_OF_MEMORY.
 */
sw_result sw_gen_calibration_write(const sw_reference_curves *reference, const sw_gait_curves *people,
                                   double incline_deg, double decline_deg, const char *source, FILE *out,
                                   sw_error *err);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_GEN_H */
