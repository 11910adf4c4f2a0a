/*
 * slopewalk/offline/feet.h - the feet table (offline/eval/feet.c; docs/evaluation.md, "Feet on
 * the ground"): for every level walk of a set (and of the people outside it), the walk the
 * runtime makes at each slope, without and with the foot IK, measured against the slope's
 * plane: stance penetration, hover in foot-flat, stance slip, swing clearance, the loop's seam
 * kink, the legs' high-frequency share, the largest frame-to-frame change.
 *
 * Part of the offline API; slopewalk_offline.h includes every part and states the conventions
 * on errors, threads and allocation that hold here too.
 */
#ifndef SLOPEWALK_OFFLINE_FEET_H
#define SLOPEWALK_OFFLINE_FEET_H

#include <stdio.h>

#include "../slopewalk.h"
#include "bvh.h"
#include "error.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SW_FEET_MAX_SLOPES 32

/* A zeroed struct asks for the defaults. */
typedef struct sw_feet_options {
    const double *slopes;       /* the slopes to measure (degrees); NULL: 0, 5, ..., 30 */
    int slope_count;            /* 1..SW_FEET_MAX_SLOPES when slopes is given */
    const char *extra_manifest; /* optional: a manifest of people outside the set (their level
                                   walks), as slopewalk gen --extra-people writes extra.tsv */
    int cycles;                 /* cycles synthesized per walk; 0: 4 */
    FILE *progress;             /* one line per walk; NULL: silent */
} sw_feet_options;

/*
 * The figures of one synthesized walk, lengths in the data's units (centimetres for the
 * built-in set). The sole's points are the ankle, the toe joint and the toe's tip (End Site)
 * of each foot, each as a height over the slope's plane (y = z tan(slope) through the walk's
 * origin, the ground the runtime stands the pose on) less that point's own height in the
 * person's captured level walk (its lowest there: the sole on the floor); the lowest of them is
 * the foot's lowest point. Stance, foot-flat and swing are phases of the person's captured
 * level walk (the runtime keeps each person's own timing): a foot stands where its lowest point
 * is within half a percent of the leg's length of the floor; foot-flat is the middle of that
 * stance (25 % to 60 % of it), mid-swing the middle of the swing (30 % to 70 %).
 */
typedef struct sw_feet_figures {
    double penetration;    /* the deepest a standing foot's lowest point goes below the ground */
    double hover;          /* the highest a foot's lowest point stands over the ground in foot-flat */
    double slip;           /* peak to peak of the toe joint's place along the ground in foot-flat
                              (a treadmill walk measured on its belt: the belt's travel added) */
    double clearance;      /* the least height of a swinging foot's lowest point in mid-swing */
    double seam;           /* the largest second difference of a leg angle at the loop's seams
                              over the largest elsewhere */
    double hf_share;       /* the leg angles' share of velocity power above 10 Hz */
    double largest_change; /* the largest change of a leg angle from one frame to the next, degrees */
    double foot_accel;     /* 99th percentile of the ankles' and toes' acceleration, units/frame^2 */
} sw_feet_figures;

typedef struct sw_feet_row {
    char person[SW_NAME_MAX];
    int outside;             /* 1: a person outside the fitted set */
    double slope;
    sw_feet_figures off, on; /* without and with the foot IK */
    double captured_hf;      /* the captured walk's share at this slope (0: none captured) */
} sw_feet_row;

typedef struct sw_feet {
    int row_count;
    sw_feet_row *rows;       /* person-major, slopes in the options' order */
    int slope_count;
    double slopes[SW_FEET_MAX_SLOPES];
} sw_feet;

/*
 * Runs the measurement: every level walk (value 0) of the manifest and of the extra manifest,
 * synthesized through the runtime (sw_synth, with and without no_ik) at every slope.
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, options out of range, no level walk), those of
 * sw_manifest_read, sw_bvh_read_file, sw_level_cycle_from_bvh, sw_synth; SW_ERROR_OUT_OF_MEMORY.
 * Allocates *out (sw_feet_free).
 */
sw_result sw_feet_run(const sw_model *model, const char *manifest_path, const sw_feet_options *options, sw_feet *out,
                      sw_error *err);
void sw_feet_free(sw_feet *feet);

/* The table per slope, the worst over the set's people and the worst over the people outside
 * it, each figure without / with the IK: as text, as Markdown, or every row as JSON ({"slopes":
 * [..], "rows": [{"person": .., "outside": .., "slope": .., "captured_hf": .., "off": {..},
 * "on": {..}}]}). Return 0 when the stream fails. */
int sw_feet_print_text(const sw_feet *feet, FILE *out);
int sw_feet_print_markdown(const sw_feet *feet, FILE *out);
int sw_feet_print_json(const sw_feet *feet, FILE *out);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_FEET_H */
