/*
 * slopewalk/offline/fit.h - the fit: manifest -> cycles -> alignment -> PCA -> slope components
 * -> model (offline/fit/fit.c, align.c, clip_cycle.c, fit_stats.c; docs/fit.md, docs/alignment.md).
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

/* How the fit puts cycles on the reference's timing (docs/alignment.md). */
typedef enum sw_fit_alignment {
    SW_FIT_ALIGNMENT_DEFAULT = 0, /* the measured default (docs/alignment.md) */
    SW_FIT_ALIGNMENT_DTW,         /* the paper's DTW */
    SW_FIT_ALIGNMENT_EVENTS,      /* landmark registration on the gait events */
    SW_FIT_ALIGNMENT_EVENTS_DTW,  /* DTW in a narrow band around the landmark map, smoothed */
    SW_FIT_ALIGNMENT_LINEAR       /* time normalisation between the heel strikes */
} sw_fit_alignment;

typedef enum sw_fit_reference {
    SW_FIT_REFERENCE_DEFAULT = 0,
    SW_FIT_REFERENCE_MEDOID, /* the paper: the level walk most like the other level walks */
    SW_FIT_REFERENCE_MEAN    /* the mean of the aligned level walks, built iteratively from the medoid */
} sw_fit_reference;

typedef enum sw_fit_slope_walks {
    SW_FIT_SLOPE_WALKS_DEFAULT = 0,
    SW_FIT_SLOPE_WALKS_DIRECT,   /* the paper: each slope walk onto the reference like a level walk */
    SW_FIT_SLOPE_WALKS_OWN_LEVEL, /* each slope walk onto the same person's level walk (a phase shift
                                     and a periodic stretch, against that walk plus the change at its
                                     slope, iterated), then through that walk's map onto the reference */
    SW_FIT_SLOPE_WALKS_AUTO       /* own-level for a slope walk whose heel strikes were detected, direct
                                     for one whose heel strikes are known (FILE.contacts): the shift
                                     corrects the detector's phase error, and a known contact has none */
} sw_fit_slope_walks;

/* The cycle that stands for a clip. */
typedef enum sw_fit_cycles {
    SW_FIT_CYCLES_DEFAULT = 0,
    SW_FIT_CYCLES_MEDOID, /* the paper's one cycle: the clip's medoid (sw_gait_representative) */
    SW_FIT_CYCLES_MEAN    /* the mean of the clip's cycles, each time-normalised onto the medoid */
} sw_fit_cycles;

/* What the zeroed options ask for: chosen by measurement (docs/alignment.md). */
#define SW_FIT_DEFAULT_ALIGNMENT SW_FIT_ALIGNMENT_LINEAR
#define SW_FIT_DEFAULT_REFERENCE SW_FIT_REFERENCE_MEDOID
#define SW_FIT_DEFAULT_SLOPE_WALKS SW_FIT_SLOPE_WALKS_AUTO
#define SW_FIT_DEFAULT_CYCLES SW_FIT_CYCLES_MEAN

/* "dtw", "events", "events-dtw", "linear" / "medoid", "mean" / "direct", "own-level", "auto" /
 * "medoid", "mean"; parse returns 0 for an unknown name (and writes nothing). "default" is not
 * a name. */
const char *sw_fit_alignment_name(sw_fit_alignment alignment);
int sw_fit_alignment_parse(const char *name, sw_fit_alignment *out);
const char *sw_fit_reference_name(sw_fit_reference reference);
int sw_fit_reference_parse(const char *name, sw_fit_reference *out);
const char *sw_fit_slope_walks_name(sw_fit_slope_walks slope_walks);
int sw_fit_slope_walks_parse(const char *name, sw_fit_slope_walks *out);
const char *sw_fit_cycles_name(sw_fit_cycles cycles);
int sw_fit_cycles_parse(const char *name, sw_fit_cycles *out);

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
    sw_fit_alignment alignment;   /* level walks onto the reference (binding repeats it) */
    sw_fit_reference reference;   /* the reference */
    sw_fit_slope_walks slope_walks; /* slope walks onto the reference (the fit only) */
    sw_fit_cycles cycles;         /* the cycle that stands for a clip */
} sw_fit_options;

/* One sample: the cycle that represents one clip. */
typedef struct sw_fit_sample {
    int person;                /* index into sw_fit.people */
    double value;              /* the parameter */
    const char *path;          /* the clip (points into the manifest) */
    int cycle_count;           /* complete cycles found in the clip */
    int first_frame, last_frame; /* the representative cycle: contact to contact, inclusive */
    double duration;           /* seconds, of the representative cycle */
    sw_cycle_travel travel;    /* what preparation removed */
    double dtw_cost;           /* mean weighted pose distance to the reference along the map */
    int known_contacts;        /* 1: its heel strikes came from FILE.contacts, not the detector */
    double shift, stretch;     /* own-level slope walks: the phase shift found (frames) and the
                                  stretch, sample frames per level frame at the cycle's start
                                  (its mean over the cycle is the ratio of their lengths) */
    double floor;              /* the feet's lowest point (feet and toes, joints and End Sites)
                                  over the prepared cycle, as a height over the plane of the
                                  sample's slope through the prepared frame's origin (level for a
                                  parameter other than slope_deg) */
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
    /* The alignment as used, defaults resolved (docs/alignment.md). */
    sw_alignment alignment;
    sw_fit_reference reference_kind;
    sw_fit_slope_walks slope_walks;
    sw_fit_cycles cycles;
    double events_band;         /* SW_ALIGN_EVENTS_DTW's band and smoothing passes */
    int events_smoothing;
    int right_foot, left_foot;  /* the common character's feet */
    int has_events;             /* 1 when the gait events of every sample registered on them
                                   were found (the level walks; the slope walks too when direct) */
    double *events;             /* sample_count x SW_GAIT_EVENT_COUNT: each sample's own, phases */
    double reference_events[SW_GAIT_EVENT_COUNT]; /* the reference's (when has_events) */
    double *medoid_reference;   /* M x C: the medoid level walk resampled (= reference for the
                                   medoid); the evaluation compares on it whatever the fit */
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
