/* Private: the evaluation's comparisons on the cycle's own phase and of the change's shape
 * (docs/evaluation.md, "Against the truth", "Shape of the change"). */
#ifndef SW_OFFLINE_EVAL_SHAPE_H
#define SW_OFFLINE_EVAL_SHAPE_H

#include "slopewalk/offline/eval.h"

/* The leg rotation channels (weight > 0) of a skeleton, at most SW_EVAL_MAX_LEGS, into
 * channels[], with their names "joint.X" into names (optional); returns their count. */
int sw__eval_leg_channels(const sw_skeleton *skeleton, const double *leg_weights, int *channels,
                          char (*names)[SW_NAME_MAX + 4]);

/* Frames first..last of a clip at `phases` evenly spaced phases, both ends included, every
 * channel interpolated linearly (rotation channels the short way round, so the values stay
 * continuous from the first frame's). out: phases x C. */
void sw__eval_phase_sample(const sw_bvh *bvh, int first, int last, int phases, double *out);

/* RMS of the wrapped differences of a and b (frames x C) over the given channels. */
double sw__eval_rms(const double *a, const double *b, int frames, int C, const int *channels, int count);

/* The longest series the shape compares: the truth's phases or the model's frames. */
#define SW_EVAL_MAX_FRAMES (SW_EVAL_PHASES > SW_MODEL_MAX_FRAMES ? SW_EVAL_PHASES : SW_MODEL_MAX_FRAMES)

/* The shape of one predicted change against one reference change (n values each): count 1 when
 * the reference varies by a standard deviation of at least SW_EVAL_SHAPE_MIN_STD, Pearson's r
 * and the ratio of standard deviations (0 and 0 for a predicted change without variation). */
void sw__eval_shape_series(const double *pred, const double *ref, int n, sw_eval_shape *out);

/* The shape of a predicted change (pred - pred_base) against a reference change
 * (ref - ref_base) per channel (frames x C each, frames <= SW_EVAL_MAX_FRAMES, differences
 * wrapped), as sw__eval_shape_series. out: count entries. */
void sw__eval_shape(const double *pred, const double *pred_base, const double *ref, const double *ref_base,
                    int frames, int C, const int *channels, int count, sw_eval_shape *out);



/* The truth table (when any row has a truth) and the shape table of a report, as text or
 * Markdown, and as the JSON members "truth" and "shape" (each preceded by ",\n  "). */
void sw__eval_print_truth(const sw_eval_report *report, int markdown, FILE *out);
void sw__eval_print_shape(const sw_eval_report *report, int markdown, FILE *out);
void sw__eval_json_truth_shape(const sw_eval_report *report, FILE *out);
#endif
