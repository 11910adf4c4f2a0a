/*
 * slopewalk/offline/fit.h - the fit: manifest -> cycles -> DTW -> PCA -> slope components ->
 * model (offline/fit/fit.c, fit_stats.c; docs/fit.md).
 *
 * Part of the offline API; slopewalk_offline.h includes every part and states the conventions
 * on errors, threads and allocation that hold here too.
 */
#ifndef SLOPEWALK_OFFLINE_FIT_H
#define SLOPEWALK_OFFLINE_FIT_H

#include <stdio.h>

#include "../slopewalk.h"
#include "bvh.h"
#include "dtw.h"
#include "error.h"
#include "manifest.h"
#include "model_write.h"
#include "motion.h"
#include "pca.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SW_FIT_DEFAULT_FRAMES 40      /* M: see docs/fit.md for why 40 */
#define SW_FIT_DEFAULT_MIN_CORR 0.7   /* the paper's threshold on |r| */
#define SW_FIT_MAX_SIDE_VALUES 256

/* Options; a zeroed struct asks for the defaults. */
typedef struct sw_fit_options {
    const char *skeleton_path; /* the common character; NULL: the manifest's first file */
    const char *right_foot;    /* foot joint names; NULL: found by name */
    const char *left_foot;
    const char *weights;       /* DTW weights "JOINT=W,JOINT=W" on those joints' rotation
                                  channels (others 0); NULL: the legs (sw_leg_weights) */
    int frames;                /* M, frames of the time-aligned cycle; 0: SW_FIT_DEFAULT_FRAMES */
    int components;            /* PCA components kept; 0: SW_PCA_DEFAULT_COMPONENTS */
    double min_corr;           /* |r| threshold; 0: SW_FIT_DEFAULT_MIN_CORR */
    double dtw_band;           /* 0: the DTW default; the values used are stored in the model */
    double dtw_slope_factor;   /* 0: the DTW default */
    int dtw_max_run;           /* 0: from the slope factor */
    FILE *progress;            /* one line per step and file; NULL: silent */
} sw_fit_options;

/* One sample: the cycle that represents one clip. */
typedef struct sw_fit_sample {
    int person;                /* index into sw_fit.people */
    double value;              /* the parameter */
    const char *path;          /* the clip (points into the manifest) */
    int cycle_count;           /* complete cycles found in the clip */
    int first_frame, last_frame; /* the chosen cycle: contact to contact, inclusive */
    double duration;           /* seconds */
    sw_cycle_travel travel;    /* what preparation removed */
    double floor;              /* the feet's lowest point (feet and toes, joints and End Sites)
                                  over the prepared cycle, as a height over the plane of the
                                  sample's slope through the prepared frame's origin (level for a
                                  parameter other than slope_deg) */
    double dtw_cost;
} sw_fit_sample;

/* The fit of one side: uphill (values >= 0) or downhill (values <= 0). */
typedef struct sw_fit_side {
    int side;                   /* 0 uphill (or the only side), 1 downhill */
    int value_count;            /* distinct parameter values on this side, ascending */
    double values[SW_FIT_MAX_SIDE_VALUES];
    double *average_scores;     /* value_count x pca.component_count: scores averaged over people */
    double *r;                  /* pca.component_count: Pearson's r of those against the values */
    double *intercept, *slope;  /* pca.component_count: least-squares lines of the averages */
    int selected_count;         /* components with |r| >= min_corr */
    int *selected;              /* their indices, ascending */
    /* The selected components packed for the model: selected_count x (M x C), and their r,
     * intercepts and slopes. */
    double *selected_components, *selected_r, *selected_intercept, *selected_slope;
    double cycle_intercept, cycle_slope, cycle_r; /* cycle duration (s) against the parameter */
    /* stride length (units per cycle: ground speed x cycle duration, on the common character)
     * against the parameter; intercept 0 when a sample's ground speed is unknown */
    double stride_intercept, stride_slope, stride_r;
    /* the ground's height at the prepared frame's origin against the parameter, through 0 (the
     * level walk's floor is y = 0): ground(v) = ground_linear v + ground_square v^2, from every
     * sample's floor less its person's level floor. On a treadmill it is where the walker
     * stands on the belt: up a slope the hips stay behind the belt's origin, so the prepared
     * root stands over a ground that is lower */
    double ground_linear, ground_square;
} sw_fit_side;

typedef struct sw_fit {
    sw_manifest manifest;
    char parameter[SW_NAME_MAX];
    int person_count;
    char (*people)[SW_NAME_MAX];
    int sample_count;
    sw_fit_sample *samples;
    sw_skeleton skeleton;       /* the common character */
    int frames, channels;       /* M, C */
    int reference_sample;       /* the level walk the others are aligned to */
    double *reference;          /* M x C */
    double *weights;            /* C */
    double *aligned;            /* sample_count x (M x C): the PCA's data */
    double *time_maps;          /* sample_count x M */
    double *ranges;             /* C x 2 */
    sw_pca pca;
    double min_corr;
    sw_dtw_options dtw;         /* as used, defaults resolved */
    int side_count;
    sw_fit_side sides[2];
    double parameter_min, parameter_max;
} sw_fit;

/*
 * Runs the whole fit on a manifest (see docs/fit.md for every step).
 * Errors, each with the file and the reason in *err: those of sw_manifest_read and
 * sw_bvh_read_file; SW_ERROR_INVALID_ARGUMENT for fewer than 2 people or 2 parameter values,
 * a person without a level (0) walk, skeletons that differ (the first joint whose name, parent
 * or channel layout differs is named), bad options, or no component with |r| >= min_corr (the
 * best r is given); SW_ERROR_FRAME_MISMATCH for a clip without a complete cycle;
 * SW_ERROR_OUT_OF_MEMORY. Allocates *out (sw_fit_free).
 */
sw_result sw_fit_run(const char *manifest_path, const sw_fit_options *options, sw_fit *out, sw_error *err);
void sw_fit_free(sw_fit *fit);

/* The model file's content as views into a fit (valid while the fit lives). */
void sw_fit_model_data(const sw_fit *fit, sw_model_data *out);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_FIT_H */
