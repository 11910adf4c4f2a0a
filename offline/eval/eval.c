/* The evaluation (docs/evaluation.md): leave one person out, predict their slope walks from
 * their level walk through the runtime, compare with what was captured, against baselines. */
#define _XOPEN_SOURCE 700 /* realpath, mkdtemp */

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "slopewalk/offline/convert.h"
#include "slopewalk/offline/eval.h"
#include "slopewalk/offline/json.h"
#include "slopewalk/offline/synth.h"
#include "angle.h"
#include "eval/eval_shape.h"
#include "io/atomic_file.h"
#include "io/error_internal.h"

const char *sw_eval_kind_name(sw_eval_kind kind) {
    static const char *const names[SW_EVAL_KIND_COUNT] = {"method", "unchanged", "mean_delta", "all_components"};
    return kind >= 0 && kind < SW_EVAL_KIND_COUNT ? names[kind] : "?";
}

void sw_eval_report_free(sw_eval_report *report) {
    if (!report) return;
    free(report->interpolation.rows);
    free(report->interpolation.summary);
    free(report->extrapolation.rows);
    free(report->extrapolation.summary);
    memset(report, 0, sizeof *report);
}

/* ---- the state of one run ---------------------------------------------------------------- */

typedef struct eval_run {
    const sw_eval_options *options;
    sw_manifest manifest;
    sw_manifest truth;     /* the truth walks (options->truth), or no rows */
    sw_eval_report *report;
    char dir[4096];        /* the temporary directory of the subset manifests */
    char subset[4200];     /* its manifest */
    char **absolute;       /* every row's path, absolute */
    sw_error *err;
} eval_run;

static sw_result set_error(sw_error *err, sw_result r, const char *file, const char *message) {
    sw__error_set(err, r, file ? file : "", 0, 0, "%s", message);
    return r;
}

/* Writes the manifest without `person`'s rows and, when `drop_value` is set, without the rows
 * at that value. Paths are absolute, so the subset may live anywhere. */
typedef struct subset {
    const eval_run *run;
    const char *person;
    int drop;
    double drop_value;
} subset;

static sw_result write_subset_rows(FILE *f, const void *context, sw_error *err) {
    (void)err;
    const subset *sub = context;
    const eval_run *run = sub->run;
    fprintf(f, "subject\t%s\tpath\n", run->manifest.parameter);
    for (int i = 0; i < run->manifest.row_count; i++) {
        const sw_manifest_row *row = &run->manifest.rows[i];
        if (strcmp(row->subject, sub->person) == 0 || (sub->drop && row->value == sub->drop_value)) continue;
        fprintf(f, "%s\t%.17g\t%s\n", row->subject, row->value, run->absolute[i]);
    }
    return SW_OK;
}

static sw_result write_subset(eval_run *run, const char *person, int drop, double drop_value) {
    subset sub = {run, person, drop, drop_value};
    return sw__write_file(run->subset, write_subset_rows, &sub, run->err);
}

/* ---- models from a fit ------------------------------------------------------------------- */

static sw_result load_model(const sw_model_data *data, sw_model **out, sw_error *err) {
    return sw_model_from_data(data, NULL, out, err);
}

/* Baseline 3: the fit's model with every PCA component on each side, each with its line. */
static sw_result load_all_components(const sw_fit *fit, sw_model **out, sw_error *err) {
    int K = fit->pca.component_count;
    int *index = malloc((size_t)K * sizeof *index);
    double *r = malloc(2 * (size_t)K * sizeof *r);
    if (!index || !r) {
        free(index);
        free(r);
        return set_error(err, SW_ERROR_OUT_OF_MEMORY, "eval", "out of memory");
    }
    sw_model_data data;
    sw_fit_model_data(fit, &data);
    for (int k = 0; k < K; k++) index[k] = k;
    for (int s = 0; s < fit->side_count; s++) {
        const sw_fit_side *side = &fit->sides[s];
        for (int k = 0; k < K; k++) /* r is only stored; a NaN r (a flat average) becomes 0 */
            r[s * K + k] = isfinite(side->r[k]) ? fmax(-1.0, fmin(1.0, side->r[k])) : 0.0;
        data.sides[s].component_count = K;
        data.sides[s].pca_index = index;
        data.sides[s].r = r + s * K;
        data.sides[s].intercept = side->intercept;
        data.sides[s].slope = side->slope;
        data.sides[s].components = fit->pca.components;
    }
    sw_result res = load_model(&data, out, err);
    free(index);
    free(r);
    return res;
}

/* Baseline 2 at `value`: the training people's mean (slope - level) difference in the aligned
 * space and their mean ratio of cycle durations, at that value when the training set has it,
 * else from the least-squares line through 0 of those means over the values on its side. */
static sw_result load_mean_delta(const sw_fit *fit, double value, sw_model **out, sw_error *err) {
    const size_t mc = (size_t)fit->frames * (size_t)fit->channels;
    double *delta = calloc(mc, sizeof *delta), *sum = calloc(mc, sizeof *sum);
    double values[SW_FIT_MAX_SIDE_VALUES];
    int value_count = 0;
    if (!delta || !sum) {
        free(delta);
        free(sum);
        return set_error(err, SW_ERROR_OUT_OF_MEMORY, "eval", "out of memory");
    }
    for (int i = 0; i < fit->sample_count; i++) {
        double v = fit->samples[i].value;
        int seen = 0;
        for (int k = 0; k < value_count; k++) seen |= values[k] == v;
        if (!seen && v != 0.0 && (v > 0) == (value > 0) && value_count < SW_FIT_MAX_SIDE_VALUES) values[value_count++] = v;
    }
    int exact = 0;
    for (int k = 0; k < value_count; k++) exact |= values[k] == value;
    double ratio_sum = 0, weight_sum = 0;
    for (int k = 0; k < value_count; k++) {
        if (exact && values[k] != value) continue;
        /* the mean over the people who have both walks */
        memset(sum, 0, mc * sizeof *sum);
        double ratio = 0;
        int people = 0;
        for (int i = 0; i < fit->sample_count; i++) {
            if (fit->samples[i].value != values[k]) continue;
            for (int l = 0; l < fit->sample_count; l++) {
                if (fit->samples[l].value != 0.0 || fit->samples[l].person != fit->samples[i].person) continue;
                const double *a = fit->aligned + (size_t)i * mc, *b = fit->aligned + (size_t)l * mc;
                for (size_t e = 0; e < mc; e++) sum[e] += a[e] - b[e];
                ratio += fit->samples[i].duration / fit->samples[l].duration;
                people++;
            }
        }
        if (people == 0) continue;
        /* exact: the mean itself; else the line through 0, sum_v v D_v / sum_v v^2 per unit */
        double w = exact ? 1.0 / people : values[k] / people;
        for (size_t e = 0; e < mc; e++) delta[e] += w * sum[e];
        ratio_sum += exact ? ratio / people - 1.0 : values[k] * (ratio / people - 1.0);
        weight_sum += exact ? 1.0 : values[k] * values[k];
    }
    free(sum);
    if (weight_sum == 0) {
        free(delta);
        return set_error(err, SW_ERROR_INVALID_ARGUMENT, "eval", "no training walk on this side of level");
    }
    /* as a per-unit direction: delta(value) = value x slope x e, e of unit length */
    double scale = exact ? 1.0 / value : 1.0 / weight_sum, norm = 0;
    for (size_t e = 0; e < mc; e++) {
        delta[e] *= scale;
        norm += delta[e] * delta[e];
    }
    norm = sqrt(norm);
    if (norm > 0)
        for (size_t e = 0; e < mc; e++) delta[e] /= norm;
    else
        delta[0] = 1.0;
    double per_unit_ratio = ratio_sum * scale;

    sw_model_data data;
    sw_fit_model_data(fit, &data);
    int index = 0;
    double r = 1.0, intercept = 0.0, flat = 0.0;
    data.parameter_min = fmin(0.0, value);
    data.parameter_max = fmax(0.0, value);
    data.sides[0] = (sw_model_side_data){0, 1, &index, &r, &intercept, &norm, delta, 1.0, per_unit_ratio};
    data.side_count = 1;
    if (value < 0) { /* a model's first side is uphill: a flat one, then the difference downhill */
        data.sides[1] = data.sides[0];
        data.sides[1].side = 1;
        data.sides[0].slope = &flat;
        data.sides[0].cycle_slope = 0.0;
        data.side_count = 2;
    }
    sw_result res = load_model(&data, out, err);
    free(delta);
    return res;
}

/* ---- cycles on the reference's timing ---------------------------------------------------- */

struct sw_eval_fold {
    const sw_fit *fit;
    double *reference_means; /* C, of the medoid reference, which every comparison aligns onto */
    int *rotation;           /* C: 1 on rotation channels */
    double *legs;            /* C: sw_leg_weights of the common character */
    int leg_count;           /* the leg rotation channels, for the change's shape */
    int leg_channels[SW_EVAL_MAX_LEGS];
    double *captured;        /* M x C: the captured cycle, aligned */
    double *predicted;       /* M x C scratch */
    double *phases;          /* 3 x SW_EVAL_PHASES x C: level, truth and prediction on the level's phase */
    sw_model *method, *all;  /* the fit's model, and with every component (baseline 3) */
    /* the person's level walk (sw_eval_fold_set_level): the walk, its known right-foot contacts
     * (none: detected), its cycle as sw_synth binds it, that cycle aligned (M x C) and on its
     * own phase (the first block of phases), and in true phase when its contacts are known */
    const sw_bvh *level_walk;
    const char *level_name;
    int *level_contacts, level_contact_count;
    sw_level_cycle level_cycle;
    int level_first, level_last;
    double *level;
    int level_phase_ok;      /* phase_level and level_duration are set */
    double level_duration;
    int *sagittal;           /* C: 1 on the X rotations of both hips, knees and ankles */
    int phase_ready;         /* the true-phase means below are computed (0: not yet; -1: cannot) */
    double *phase_captured;  /* M x C: the captured cycle in true phase */
    double *phase_level;     /* M x C: the person's level cycle in true phase */
    double *phase_delta;     /* M x C: the training people's mean difference at the value */
    double phase_ratio;      /* their mean ratio of cycle durations */
    double phase_value;      /* the value phase_delta is for */
};
typedef sw_eval_fold fold_context;

/* Frames first..last of a clip prepared (heading, travel, branch of the reference) into a new
 * array *out (n x C, free()). */
static sw_result prepared_cycle(const fold_context *fc, const sw_bvh *bvh, int first, int last, const char *name,
                                double **out, sw_error *err) {
    const int C = bvh->skeleton.channel_count, n = last - first + 1;
    double *cycle = malloc((size_t)n * (size_t)C * sizeof *cycle);
    *out = NULL;
    if (!cycle) return set_error(err, SW_ERROR_OUT_OF_MEMORY, name, "out of memory");
    memcpy(cycle, bvh->values + (size_t)first * (size_t)C, (size_t)n * (size_t)C * sizeof *cycle);
    sw_cycle_options co = {NULL, NULL, 0, name};
    sw_cycle_travel travel;
    sw_result r =
        sw_cycle_prepare(&bvh->skeleton, cycle, n, bvh->frame_time, fc->reference_means, &co, cycle, &travel, err);
    if (r != SW_OK) {
        free(cycle);
        return r;
    }
    *out = cycle;
    return SW_OK;
}

/* Frames first..last of a clip, prepared and aligned onto the fit's medoid reference (the
 * same for every alignment option of the fit) with the fit's weights and DTW options. */
static sw_result align_cycle(const fold_context *fc, const sw_bvh *bvh, int first, int last, const char *name,
                             double *out, sw_error *err) {
    const sw_fit *fit = fc->fit;
    const int C = bvh->skeleton.channel_count, n = last - first + 1;
    double *cycle;
    sw_result r = prepared_cycle(fc, bvh, first, last, name, &cycle, err);
    if (r == SW_OK) {
        sw_dtw_result d;
        r = sw_dtw_align(fit->medoid_reference, fit->frames, cycle, n, C, fit->weights, &fit->dtw, &d, err);
        if (r == SW_OK) memcpy(out, d.aligned, (size_t)fit->frames * (size_t)C * sizeof *out);
        sw_dtw_result_free(&d);
    }
    free(cycle);
    return r;
}

/* Frames first..last of a clip (heel strike to heel strike), prepared like align_cycle's and
 * resampled linearly to the fit's M frames, both ends kept: the cycle in true phase. */
static sw_result phase_cycle(const fold_context *fc, const sw_bvh *bvh, int first, int last, const char *name,
                             double *out, sw_error *err) {
    const int C = bvh->skeleton.channel_count, n = last - first + 1, M = fc->fit->frames;
    double *cycle;
    sw_result r = prepared_cycle(fc, bvh, first, last, name, &cycle, err);
    for (int m = 0; r == SW_OK && m < M; m++) {
        double x = (double)m * (n - 1) / (M - 1);
        int f = (int)floor(x);
        if (f > n - 2) f = n - 2;
        double t = x - f;
        for (int c = 0; c < C; c++)
            out[(size_t)m * (size_t)C + (size_t)c] = (1.0 - t) * cycle[(size_t)f * (size_t)C + (size_t)c] +
                                                     t * cycle[(size_t)(f + 1) * (size_t)C + (size_t)c];
    }
    free(cycle);
    return r;
}

static void compare(const fold_context *fc, const double *a, const double *b, double t_predicted, double t_captured,
                    sw_eval_errors *out) {
    const int C = fc->fit->channels;
    double all = 0, legs = 0, sag = 0;
    long n_all = 0, n_legs = 0, n_sag = 0;
    for (int m = 0; m < fc->fit->frames; m++)
        for (int c = 0; c < C; c++) {
            if (!fc->rotation[c]) continue;
            double d = sw__angle_wrap(a[(size_t)m * (size_t)C + (size_t)c] - b[(size_t)m * (size_t)C + (size_t)c]);
            all += d * d;
            n_all++;
            if (fc->legs[c] > 0) {
                legs += d * d;
                n_legs++;
            }
            if (fc->sagittal[c]) {
                sag += d * d;
                n_sag++;
            }
        }
    out->rms_all_deg = n_all ? sqrt(all / (double)n_all) : 0.0;
    out->rms_legs_deg = n_legs ? sqrt(legs / (double)n_legs) : 0.0;
    out->rms_sagittal_deg = n_sag ? sqrt(sag / (double)n_sag) : 0.0;
    out->cycle_err_pct = 100.0 * fabs(t_predicted - t_captured) / t_captured;
}

/* A clip's known right-foot contacts (sw_gait_contacts_read), or none. */
typedef struct sw_gait_known {
    int *frames;
    int count;
} sw_gait_known;

/* The level walk a prediction starts from: the walk, its name for messages, its known
 * right-foot contacts (none: detected), its cycle as found before (NULL: sw_synth finds it) and
 * its rest pose for a model on another skeleton (NULL: its BVH rest). */
typedef struct level_input {
    const sw_bvh *walk;
    const char *name;
    const int *contacts;
    int contact_count;
    const sw_level_cycle *cycle;
    const double *rest_pose;
} level_input;

/* The fold's own level walk (sw_eval_fold_set_level). */
static level_input fold_level(const fold_context *fc) {
    return (level_input){fc->level_walk, fc->level_name, fc->level_contacts, fc->level_contact_count, &fc->level_cycle,
                         NULL};
}

/* A prediction through the runtime from a level walk: the first synthesized cycle, contact to
 * contact, aligned; in true phase (out_phase, optional) and at SW_EVAL_PHASES phases
 * (out_phases, optional). */
static sw_result predict(const fold_context *fc, const sw_model *model, const level_input *in, double value,
                         double *out_aligned, double *out_phase, double *out_phases, double *out_duration, sw_error *err) {
    const sw_bvh *level = in->walk;
    const char *name = in->name;
    sw_synth_options so = {0};
    so.right_contacts = in->contacts;
    so.right_contact_count = in->contact_count;
    so.rest_pose = in->rest_pose;
    so.slope = value;
    so.cycles = 2;
    so.no_ik = 1; /* the method's pose: what the fit predicts, the feet as it leaves them */
    so.extrapolation = 10.0; /* never clamp here: the extrapolation is what is measured */
    so.name = name;
    so.cycle = in->cycle;
    sw_bvh walk;
    sw_synth_result res;
    sw_result r = sw_synth(model, level, &so, &walk, &res, err);
    if (r != SW_OK) return r;
    /* cycle 0 of the synthesized walk: frames 0 .. one cycle later, the next contact */
    int last = (int)lround(res.cycle_duration / level->frame_time);
    if (last > walk.frame_count - 1) last = walk.frame_count - 1;
    r = align_cycle(fc, &walk, 0, last, name, out_aligned, err);
    if (r == SW_OK && out_phase) r = phase_cycle(fc, &walk, 0, last, name, out_phase, err);
    if (r == SW_OK && out_phases) sw__eval_phase_sample(&walk, 0, last, SW_EVAL_PHASES, out_phases);
    *out_duration = res.cycle_duration;
    sw_bvh_free(&walk);
    return r;
}

/* The captured walk's representative cycle (as the fit takes it), aligned; and its duration.
 * When its heel strikes are known, also the cycle in true phase into out_phase (*out_known 1). */
static sw_result captured(const fold_context *fc, const char *path, double *out_aligned, double *out_phase,
                          int *out_known, double *out_duration, sw_error *err) {
    *out_known = 0;
    sw_bvh bvh;
    sw_result r = sw_bvh_read_file_oriented(path, NULL, SW_UP_UNKNOWN, &bvh, NULL, err);
    if (r != SW_OK) return r;
    sw_gait_known known = {NULL, 0};
    r = sw_gait_contacts_read(path, &known.frames, &known.count, err);
    sw_cycle_options co = {NULL, NULL, 0, path, known.frames, known.count};
    sw_gait gait;
    if (r == SW_OK) r = sw_gait_find(&bvh, &co, &gait, err);
    free(known.frames);
    int chosen = 0;
    if (r == SW_OK) {
        r = sw_gait_representative(&bvh, &gait, NULL, &chosen, err);
        if (r == SW_OK) {
            int first = gait.contacts[chosen], last = gait.contacts[chosen + 1];
            *out_duration = (last - first) * bvh.frame_time;
            r = align_cycle(fc, &bvh, first, last, path, out_aligned, err);
            if (r == SW_OK && known.count > 0) {
                r = phase_cycle(fc, &bvh, first, last, path, out_phase, err);
                *out_known = 1;
            }
        }
        sw_gait_free(&gait);
    }
    sw_bvh_free(&bvh);
    return r;
}

/* ---- folds ------------------------------------------------------------------------------- */

static sw_result append_row(sw_eval_table *t, const sw_eval_row *row) {
    sw_eval_row *rows = realloc(t->rows, (size_t)(t->row_count + 1) * sizeof *rows);
    if (!rows) return SW_ERROR_OUT_OF_MEMORY;
    t->rows = rows;
    t->rows[t->row_count++] = *row;
    return SW_OK;
}

void sw_eval_fold_free(sw_eval_fold *fc) {
    if (!fc) return;
    free(fc->reference_means);
    free(fc->rotation);
    free(fc->legs);
    free(fc->captured);
    free(fc->predicted);
    free(fc->sagittal);
    free(fc->phase_captured);
    free(fc->phase_level);
    free(fc->phase_delta);
    free(fc->level);
    free(fc->phases);
    free(fc->level_contacts);
    sw_level_cycle_free(&fc->level_cycle);
    sw_model_destroy(fc->method);
    sw_model_destroy(fc->all);
    free(fc);
}

sw_result sw_eval_fold_create(const sw_fit *fit, const sw_fit_options *options, sw_eval_fold **out, sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    *out = NULL;
    if (!fit || !fit->reference) return set_error(err, SW_ERROR_INVALID_ARGUMENT, "eval", "no fit");
    sw_fit_options fo = options ? *options : (sw_fit_options){0};
    sw_eval_fold *fc = calloc(1, sizeof *fc);
    if (!fc) return set_error(err, SW_ERROR_OUT_OF_MEMORY, "eval", "out of memory");
    fc->fit = fit;
    const int C = fit->channels;
    const size_t mc = (size_t)fit->frames * (size_t)C;
    fc->reference_means = calloc((size_t)C, sizeof *fc->reference_means);
    fc->rotation = calloc((size_t)C, sizeof *fc->rotation);
    fc->legs = calloc((size_t)C, sizeof *fc->legs);
    fc->captured = malloc(mc * sizeof *fc->captured);
    fc->predicted = malloc(2 * mc * sizeof *fc->predicted); /* DTW-aligned, then true phase */
    fc->sagittal = calloc((size_t)C, sizeof *fc->sagittal);
    fc->phase_captured = malloc(mc * sizeof *fc->phase_captured);
    fc->phase_level = malloc(mc * sizeof *fc->phase_level);
    fc->phase_delta = malloc(mc * sizeof *fc->phase_delta);
    fc->level = malloc(mc * sizeof *fc->level);
    fc->phases = malloc(3 * SW_EVAL_PHASES * (size_t)C * sizeof *fc->phases);
    if (!fc->reference_means || !fc->rotation || !fc->legs || !fc->captured || !fc->predicted || !fc->sagittal ||
        !fc->phase_captured || !fc->phase_level || !fc->phase_delta || !fc->level || !fc->phases) {
        sw_eval_fold_free(fc);
        return set_error(err, SW_ERROR_OUT_OF_MEMORY, "eval", "out of memory");
    }
    for (int m = 0; m < fit->frames; m++)
        for (int c = 0; c < C; c++)
            fc->reference_means[c] += fit->medoid_reference[(size_t)m * (size_t)C + (size_t)c] / fit->frames;
    const sw_skeleton *s = &fit->skeleton;
    for (int j = 0; j < s->joint_count; j++)
        for (int k = 0; k < s->joints[j].channel_count; k++)
            fc->rotation[s->joints[j].first_channel + k] = s->joints[j].channels[k] >= SW_CHANNEL_XROTATION;
    int right = fo.right_foot ? sw_skeleton_find_joint(s, fo.right_foot) : sw_skeleton_find_foot(s, 1);
    int left = fo.left_foot ? sw_skeleton_find_joint(s, fo.left_foot) : sw_skeleton_find_foot(s, 0);
    sw_result r = sw_leg_weights(s, right, left, fc->legs);
    if (r != SW_OK) r = set_error(err, r, "eval", "no leg channels: the feet of the common character are not found");
    else fc->leg_count = sw__eval_leg_channels(s, fc->legs, fc->leg_channels, NULL);
    for (int foot = 0; r == SW_OK && foot < 2; foot++) /* the foot, its parent (knee), grandparent (hip) */
        for (int j = foot ? right : left, up = 0; j > 0 && up < 3; j = s->joints[j].parent, up++)
            for (int k = 0; k < s->joints[j].channel_count; k++)
                if (s->joints[j].channels[k] == SW_CHANNEL_XROTATION) fc->sagittal[s->joints[j].first_channel + k] = 1;
    sw_model_data data;
    sw_fit_model_data(fit, &data);
    if (r == SW_OK) r = load_model(&data, &fc->method, err);
    if (r == SW_OK) r = load_all_components(fit, &fc->all, err);
    if (r != SW_OK) {
        sw_eval_fold_free(fc);
        return r;
    }
    *out = fc;
    return SW_OK;
}

/* The person's level cycle of known contacts (the representative one) in true phase, into
 * fc->phase_level, and its duration. */
static sw_result level_phase(fold_context *fc, const sw_bvh *level, const char *name, const sw_gait_known *known,
                             double *out_duration, sw_error *err) {
    sw_cycle_options co = {NULL, NULL, 0, name, known->frames, known->count};
    sw_gait gait;
    sw_result r = sw_gait_find(level, &co, &gait, err);
    if (r != SW_OK) return r;
    int chosen = 0;
    r = sw_gait_representative(level, &gait, NULL, &chosen, err);
    if (r == SW_OK) {
        int first = gait.contacts[chosen], last = gait.contacts[chosen + 1];
        *out_duration = (last - first) * level->frame_time;
        r = phase_cycle(fc, level, first, last, name, fc->phase_level, err);
    }
    sw_gait_free(&gait);
    return r;
}

/* One training sample's cycle (the one the fit took) in true phase; *known 0 when its file
 * has no known contacts (then the fit detected them, and there is no true phase). */
static sw_result sample_phase(const fold_context *fc, const sw_fit_sample *sample, double *out, int *known,
                              sw_error *err) {
    int *frames = NULL, count = 0;
    sw_result r = sw_gait_contacts_read(sample->path, &frames, &count, err);
    free(frames);
    *known = count > 0;
    if (r != SW_OK || !*known) return r;
    sw_bvh bvh;
    r = sw_bvh_read_file_oriented(sample->path, NULL, SW_UP_UNKNOWN, &bvh, NULL, err);
    if (r != SW_OK) return r;
    if (bvh.skeleton.channel_count != fc->fit->channels || sample->last_frame >= bvh.frame_count)
        r = set_error(err, SW_ERROR_INVALID_ARGUMENT, sample->path, "the file changed since the fit read it");
    else r = phase_cycle(fc, &bvh, sample->first_frame, sample->last_frame, sample->path, out, err);
    sw_bvh_free(&bvh);
    return r;
}

/* The oracle's difference at `value`: over the training people with a walk at exactly that
 * value and a level walk, the mean of (slope - level) in true phase and of their duration
 * ratios, into fc->phase_delta and fc->phase_ratio. *ready 0 when a walk has no known
 * contacts or nobody has the value (extrapolation). */
static sw_result training_phase_delta(fold_context *fc, double value, int *ready, sw_error *err) {
    const sw_fit *fit = fc->fit;
    const size_t mc = (size_t)fit->frames * (size_t)fit->channels;
    *ready = 0;
    if (fc->phase_ready && fc->phase_value == value) {
        *ready = fc->phase_ready > 0;
        return SW_OK;
    }
    double *a = malloc(2 * mc * sizeof *a);
    if (!a) return set_error(err, SW_ERROR_OUT_OF_MEMORY, "eval", "out of memory");
    double *b = a + mc, ratio = 0.0;
    memset(fc->phase_delta, 0, mc * sizeof *fc->phase_delta);
    int people = 0, all_known = 1;
    sw_result r = SW_OK;
    for (int i = 0; r == SW_OK && all_known && i < fit->sample_count; i++) {
        if (fit->samples[i].value != value) continue;
        for (int l = 0; r == SW_OK && all_known && l < fit->sample_count; l++) {
            if (fit->samples[l].value != 0.0 || fit->samples[l].person != fit->samples[i].person) continue;
            int ka = 0, kb = 0;
            r = sample_phase(fc, &fit->samples[i], a, &ka, err);
            if (r == SW_OK) r = sample_phase(fc, &fit->samples[l], b, &kb, err);
            all_known = ka && kb;
            if (r != SW_OK || !all_known) break;
            for (size_t e = 0; e < mc; e++) fc->phase_delta[e] += a[e] - b[e];
            ratio += fit->samples[i].duration / fit->samples[l].duration;
            people++;
        }
    }
    free(a);
    if (r != SW_OK) return r;
    fc->phase_value = value;
    fc->phase_ready = all_known && people > 0 ? 1 : -1;
    if (fc->phase_ready > 0) {
        for (size_t e = 0; e < mc; e++) fc->phase_delta[e] /= people;
        fc->phase_ratio = ratio / people;
    }
    *ready = fc->phase_ready > 0;
    return SW_OK;
}

sw_result sw_eval_fold_set_level(sw_eval_fold *fc, const sw_bvh *level, const char *level_name, sw_error *err) {
    sw__error_clear(err);
    if (!fc || !level) return set_error(err, SW_ERROR_INVALID_ARGUMENT, "eval", "a fold and a level walk");
    sw_level_cycle_free(&fc->level_cycle);
    free(fc->level_contacts);
    fc->level_contacts = NULL;
    fc->level_contact_count = 0;
    fc->level_walk = NULL;
    fc->level_phase_ok = 0;
    const char *name = level_name ? level_name : "<level walk>";
    int foot = sw_skeleton_find_foot(&level->skeleton, 1);
    if (foot <= 0) return set_error(err, SW_ERROR_INVALID_ARGUMENT, name, "no right foot joint found");
    /* the walk's known contacts, read from the file it came from (level_name) */
    sw_result r = level_name ? sw_gait_contacts_read(level_name, &fc->level_contacts, &fc->level_contact_count, err)
                             : SW_OK;
    if (r != SW_OK) return r;
    sw_cycle_options co = {NULL, NULL, 0, name, fc->level_contacts, fc->level_contact_count};
    r = sw_level_cycle_from_bvh(level, &co, sw_root_scale_to_model(fc->method, &level->skeleton, foot),
                                &fc->level_cycle, err);
    if (r != SW_OK) return r;
    fc->level_first = fc->level_cycle.first_frame;
    fc->level_last = fc->level_first + fc->level_cycle.frame_count - 1;
    r = align_cycle(fc, level, fc->level_first, fc->level_last, name, fc->level, err);
    if (r != SW_OK) return r;
    sw__eval_phase_sample(level, fc->level_first, fc->level_last, SW_EVAL_PHASES, fc->phases);
    if (fc->level_contact_count > 0) {
        sw_gait_known known = {fc->level_contacts, fc->level_contact_count};
        r = level_phase(fc, level, name, &known, &fc->level_duration, err);
        if (r != SW_OK) return r;
        fc->level_phase_ok = 1;
    }
    fc->level_walk = level;
    fc->level_name = name;
    return SW_OK;
}

/* The truth walk's frames over the level cycle's, at the level's phases. */
static sw_result truth_phases(const sw_bvh *level, const char *truth_path, int first, int last, double *out,
                              sw_error *err) {
    sw_bvh truth;
    sw_result r = sw_bvh_read_file_oriented(truth_path, NULL, SW_UP_UNKNOWN, &truth, NULL, err);
    if (r != SW_OK) return r;
    if (truth.frame_count != level->frame_count || truth.skeleton.channel_count != level->skeleton.channel_count)
        r = set_error(err, SW_ERROR_INVALID_ARGUMENT, truth_path,
                      "a truth walk has the level walk's frames and channels, frame for frame");
    else sw__eval_phase_sample(&truth, first, last, SW_EVAL_PHASES, out);
    sw_bvh_free(&truth);
    return r;
}

sw_result sw_eval_fold_predict(sw_eval_fold *fc, const char *captured_path, const char *truth_path, double value,
                               sw_eval_row *out, sw_error *err) {
    sw__error_clear(err);
    if (!fc || !fc->level_walk || !captured_path || !out || !isfinite(value) || value == 0.0)
        return set_error(err, SW_ERROR_INVALID_ARGUMENT, "eval",
                         "a fold with its level walk set, a captured walk and a value other than 0");
    const int C = fc->fit->channels, M = fc->fit->frames;
    memset(out, 0, sizeof *out);
    out->value = value;
    out->count = 1;
    out->truth_count = truth_path != NULL;
    double *level_phases = fc->phases, *truth = level_phases + SW_EVAL_PHASES * (size_t)C,
           *predicted = truth + SW_EVAL_PHASES * (size_t)C;
    double t_captured = 0, t = 0;
    int captured_known = 0;
    sw_result r = captured(fc, captured_path, fc->captured, fc->phase_captured, &captured_known, &t_captured, err);
    if (r == SW_OK && truth_path) r = truth_phases(fc->level_walk, truth_path, fc->level_first, fc->level_last, truth, err);
    /* true phase: the level cycle of known contacts, the training people's mean difference */
    if (r == SW_OK && captured_known && fc->level_phase_ok) {
        int ready = 0;
        r = training_phase_delta(fc, value, &ready, err);
        out->has_phase = r == SW_OK;
        out->has_oracle = r == SW_OK && ready;
    }
    double *phase = out->has_phase ? fc->predicted + (size_t)M * (size_t)C : NULL;
    const level_input in = fold_level(fc);
    /* The change each predictor adds is measured from the level walk as the runtime plays it
     * (the unchanged baseline's prediction: the own cycle closed at its seam, docs/runtime.md),
     * so the closing, which is no part of any slope's change, stays out of the change's shape.
     * That baseline goes first and keeps its prediction in `played`. */
    double *played = malloc(((size_t)M + 2 * SW_EVAL_PHASES) * (size_t)C * sizeof *played), *played_phases = NULL,
           *changed = NULL;
    if (r == SW_OK && !played) r = SW_ERROR_OUT_OF_MEMORY;
    if (played) {
        played_phases = played + (size_t)M * (size_t)C;
        changed = played_phases + SW_EVAL_PHASES * (size_t)C;
    }
    for (int i = 0; r == SW_OK && i < SW_EVAL_KIND_COUNT; i++) {
        const int k = i == 0 ? SW_EVAL_UNCHANGED : i == SW_EVAL_UNCHANGED ? 0 : i;
        double *aligned = k == SW_EVAL_UNCHANGED ? played : fc->predicted;
        double *phases = k == SW_EVAL_UNCHANGED ? played_phases : predicted;
        sw_model *mean = NULL;
        if (k == SW_EVAL_METHOD) r = predict(fc, fc->method, &in, value, aligned, phase, phases, &t, err);
        else if (k == SW_EVAL_UNCHANGED) r = predict(fc, fc->method, &in, 0.0, aligned, phase, phases, &t, err);
        else if (k == SW_EVAL_ALL_COMPONENTS) r = predict(fc, fc->all, &in, value, aligned, phase, phases, &t, err);
        else if ((r = load_mean_delta(fc->fit, value, &mean, err)) == SW_OK)
            r = predict(fc, mean, &in, value, aligned, phase, phases, &t, err);
        sw_model_destroy(mean);
        if (r != SW_OK) break;
        compare(fc, aligned, fc->captured, t, t_captured, &out->errors[k]);
        if (phase) compare(fc, phase, fc->phase_captured, t, t_captured, &out->phase[k]);
        if (truth_path) {
            /* the predicted change put on the captured level walk, against the truth (the same
             * walk changed exactly): what the predictor misses of the slope's effect */
            for (size_t n = 0; n < SW_EVAL_PHASES * (size_t)C; n++)
                changed[n] = level_phases[n] + sw__angle_wrap(phases[n] - played_phases[n]);
            out->truth_legs_deg[k] = sw__eval_rms(changed, truth, SW_EVAL_PHASES, C, fc->leg_channels, fc->leg_count);
            sw__eval_shape(phases, played_phases, truth, level_phases, SW_EVAL_PHASES, C, fc->leg_channels,
                           fc->leg_count, out->shape[k]);
        } else {
            sw__eval_shape(aligned, played, fc->captured, fc->level, M, C, fc->leg_channels, fc->leg_count,
                           out->shape[k]);
        }
    }
    free(played);
    if (r == SW_OK && out->has_oracle) {
        const size_t mc = (size_t)M * (size_t)C;
        for (size_t e = 0; e < mc; e++) fc->predicted[e] = fc->phase_level[e] + fc->phase_delta[e];
        compare(fc, fc->predicted, fc->phase_captured, fc->level_duration * fc->phase_ratio, t_captured, &out->oracle);
    }
    return r;
}

sw_result sw_eval_fold_predict_model(sw_eval_fold *fc, const sw_model *model, const double *rest_pose, const sw_bvh *level,
                                     const char *level_name, const char *captured_path, double value, sw_eval_errors *out,
                                     sw_error *err) {
    sw__error_clear(err);
    if (!fc || !model || !level || !captured_path || !out || !isfinite(value) || value == 0.0)
        return set_error(err, SW_ERROR_INVALID_ARGUMENT, "eval", "a fold, a model, a level walk, a captured walk and a value other than 0");
    memset(out, 0, sizeof *out);
    double t_captured = 0, t = 0;
    sw_gait_known known = {NULL, 0};
    int captured_known = 0;
    sw_result r = level_name ? sw_gait_contacts_read(level_name, &known.frames, &known.count, err) : SW_OK;
    if (r == SW_OK) r = captured(fc, captured_path, fc->captured, fc->phase_captured, &captured_known, &t_captured, err);
    /* the cycle is found by sw_synth: the model may be another skeleton's, retargeted there */
    const level_input in = {level, level_name ? level_name : "<level walk>", known.frames, known.count, NULL, rest_pose};
    if (r == SW_OK) r = predict(fc, model, &in, value, fc->predicted, NULL, NULL, &t, err);
    if (r == SW_OK) compare(fc, fc->predicted, fc->captured, t, t_captured, out);
    free(known.frames);
    return r;
}

/* Fits without `person` (and without `drop_value` when drop), then predicts each of the
 * person's captured non-zero values (only drop_value when drop) with the four predictors. */
static sw_result run_fold(eval_run *run, const char *person, int drop, double drop_value, sw_eval_table *table,
                          int *out_selected, int *out_components) {
    sw_error *err = run->err;
    FILE *progress = run->options->progress;
    sw_result r = write_subset(run, person, drop, drop_value);
    if (r != SW_OK) return r;
    sw_fit_options fo = run->options->fit;
    fo.progress = NULL;
    sw_fit fit;
    r = sw_fit_run(run->subset, &fo, &fit, err);
    if (r != SW_OK) {
        char why[SW_ERROR_MESSAGE_MAX];
        snprintf(why, sizeof why, "%s", err ? err->message : "");
        sw__error_set(err, r, "eval", 0, 0, "the fit without %s%s failed: %.200s", person,
                      drop ? " and the steepest value" : "", why);
        return r;
    }
    int selected = 0;
    for (int s = 0; s < fit.side_count; s++) selected += fit.sides[s].selected_count;
    *out_selected = selected;
    *out_components = fit.pca.component_count * fit.side_count; /* each side selects from all */
    if (progress)
        fprintf(progress, "eval: without %s%s: %d walks of %d people, %d of %d components selected\n", person,
                drop ? " and the steepest value" : "", fit.sample_count, fit.person_count, selected,
                fit.pca.component_count);
    const char *level_path = NULL;
    for (int i = 0; i < run->manifest.row_count; i++)
        if (strcmp(run->manifest.rows[i].subject, person) == 0 && run->manifest.rows[i].value == 0.0)
            level_path = run->manifest.rows[i].path;
    sw_eval_fold *fold = NULL;
    sw_bvh level = {0};
    r = sw_eval_fold_create(&fit, &fo, &fold, err);
    if (r == SW_OK) r = sw_bvh_read_file_oriented(level_path, NULL, SW_UP_UNKNOWN, &level, NULL, err);
    if (r == SW_OK) r = sw_eval_fold_set_level(fold, &level, level_path, err);
    if (r == SW_OK && run->report->leg_count == 0) {
        int channels[SW_EVAL_MAX_LEGS];
        run->report->leg_count = sw__eval_leg_channels(&fit.skeleton, fit.weights, channels, run->report->leg_names);
        run->report->alignment = fit.alignment;
        run->report->reference = fit.reference_kind;
        run->report->slope_walks = fit.slope_walks;
    }
    for (int i = 0; r == SW_OK && i < run->manifest.row_count; i++) {
        const sw_manifest_row *row = &run->manifest.rows[i];
        if (strcmp(row->subject, person) != 0 || row->value == 0.0 || (drop && row->value != drop_value)) continue;
        sw_eval_row out;
        const char *truth = NULL;
        for (int t = 0; t < run->truth.row_count; t++)
            if (strcmp(run->truth.rows[t].subject, person) == 0 && run->truth.rows[t].value == row->value)
                truth = run->truth.rows[t].path;
        r = sw_eval_fold_predict(fold, row->path, truth, row->value, &out, err);
        if (r != SW_OK) break;
        snprintf(out.person, sizeof out.person, "%s", person);
        if (append_row(table, &out) != SW_OK) r = set_error(err, SW_ERROR_OUT_OF_MEMORY, "eval", "out of memory");
        if (progress)
            fprintf(progress, "eval: %s at %g: legs %.2f deg (unchanged %.2f), cycle %.1f %% (unchanged %.1f %%)\n",
                    person, row->value, out.errors[0].rms_legs_deg, out.errors[1].rms_legs_deg, out.errors[0].cycle_err_pct,
                    out.errors[1].cycle_err_pct);
    }
    sw_bvh_free(&level);
    sw_eval_fold_free(fold);
    sw_fit_free(&fit);
    return r;
}

static void add_errors(sw_eval_errors *sum, const sw_eval_errors *e) {
    sum->rms_all_deg += e->rms_all_deg;
    sum->rms_legs_deg += e->rms_legs_deg;
    sum->cycle_err_pct += e->cycle_err_pct;
    sum->rms_sagittal_deg += e->rms_sagittal_deg;
}

static void scale_errors(sw_eval_errors *e, double f) {
    e->rms_all_deg *= f;
    e->rms_legs_deg *= f;
    e->cycle_err_pct *= f;
    e->rms_sagittal_deg *= f;
}

/* The mean of every figure over the rows at each value, values ascending. */
static sw_result summarize(sw_eval_table *t) {
    t->summary = calloc((size_t)(t->row_count ? t->row_count : 1), sizeof *t->summary);
    if (!t->summary) return SW_ERROR_OUT_OF_MEMORY;
    for (int i = 0; i < t->row_count; i++) {
        const sw_eval_row *row = &t->rows[i];
        int s = 0;
        while (s < t->summary_count && t->summary[s].value != row->value) s++;
        if (s == t->summary_count) {
            /* insert keeping the values ascending */
            int at = 0;
            while (at < t->summary_count && t->summary[at].value < row->value) at++;
            memmove(t->summary + at + 1, t->summary + at, (size_t)(t->summary_count - at) * sizeof *t->summary);
            memset(&t->summary[at], 0, sizeof t->summary[at]);
            t->summary[at].value = row->value;
            t->summary_count++;
            s = at;
        }
        sw_eval_row *sum = &t->summary[s];
        /* a value's true-phase figures stand only when every person's row has them */
        sum->has_phase = sum->count == 0 ? row->has_phase : sum->has_phase && row->has_phase;
        sum->has_oracle = sum->count == 0 ? row->has_oracle : sum->has_oracle && row->has_oracle;
        sum->count++;
        sum->truth_count += row->truth_count;
        for (int k = 0; k < SW_EVAL_KIND_COUNT; k++) {
            add_errors(&sum->errors[k], &row->errors[k]);
            add_errors(&sum->phase[k], &row->phase[k]);
            sum->truth_legs_deg[k] += row->truth_legs_deg[k];
            for (int c = 0; c < SW_EVAL_MAX_LEGS; c++) {
                if (!row->shape[k][c].count) continue;
                sum->shape[k][c].count++;
                sum->shape[k][c].r += row->shape[k][c].r;
                sum->shape[k][c].amplitude += row->shape[k][c].amplitude;
            }
        }
        add_errors(&sum->oracle, &row->oracle);
    }
    for (int s = 0; s < t->summary_count; s++) {
        sw_eval_row *sum = &t->summary[s];
        double n = sum->count;
        for (int k = 0; k < SW_EVAL_KIND_COUNT; k++) {
            scale_errors(&sum->errors[k], 1.0 / n);
            scale_errors(&sum->phase[k], 1.0 / n);
            if (sum->truth_count) sum->truth_legs_deg[k] /= sum->truth_count;
            for (int c = 0; c < SW_EVAL_MAX_LEGS; c++) {
                if (!sum->shape[k][c].count) continue;
                sum->shape[k][c].r /= sum->shape[k][c].count;
                sum->shape[k][c].amplitude /= sum->shape[k][c].count;
            }
        }
        scale_errors(&t->summary[s].oracle, 1.0 / n);
    }
    return SW_OK;
}

/* Absolute paths of the manifest's rows (they are relative to the working directory when the
 * manifest was named by a relative path). */
static sw_result absolute_paths(eval_run *run, const char *manifest_path) {
    run->absolute = calloc((size_t)run->manifest.row_count, sizeof *run->absolute);
    if (!run->absolute) return set_error(run->err, SW_ERROR_OUT_OF_MEMORY, manifest_path, "out of memory");
    for (int i = 0; i < run->manifest.row_count; i++) {
        const char *path = run->manifest.rows[i].path;
        if (!(run->absolute[i] = realpath(path, NULL))) {
            sw__error_set(run->err, SW_ERROR_IO, manifest_path, run->manifest.rows[i].line, 0,
                          "cannot find the file %s", path);
            return SW_ERROR_IO;
        }
        if (strpbrk(run->absolute[i], "\t\r\n")) {
            sw__error_set(run->err, SW_ERROR_INVALID_ARGUMENT, manifest_path, run->manifest.rows[i].line, 0,
                          "the path %s holds a tab or a line break, which a manifest cannot carry", path);
            return SW_ERROR_INVALID_ARGUMENT;
        }
    }
    return SW_OK;
}

/* The design the folds need: >= 3 people (a fit needs 2 once one is out), a level walk each. */
static sw_result check_design(eval_run *run, const char *manifest_path, char (*people)[SW_NAME_MAX], int *out_count) {
    const sw_manifest *m = &run->manifest;
    int count = 0;
    for (int i = 0; i < m->row_count; i++) {
        int seen = 0;
        for (int p = 0; p < count; p++) seen |= strcmp(people[p], m->rows[i].subject) == 0;
        if (!seen) snprintf(people[count++], SW_NAME_MAX, "%s", m->rows[i].subject);
    }
    *out_count = count;
    if (count < 3) {
        sw__error_set(run->err, SW_ERROR_INVALID_ARGUMENT, manifest_path, 0, 0,
                      "the manifest lists %d people; leaving one out needs at least 3", count);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    for (int p = 0; p < count; p++) {
        int level = 0;
        for (int i = 0; i < m->row_count; i++) level |= strcmp(m->rows[i].subject, people[p]) == 0 && m->rows[i].value == 0.0;
        if (!level) {
            sw__error_set(run->err, SW_ERROR_INVALID_ARGUMENT, manifest_path, 0, 0,
                          "%s has no level walk (%s = 0), which every prediction starts from", people[p], m->parameter);
            return SW_ERROR_INVALID_ARGUMENT;
        }
    }
    return SW_OK;
}

/* The value the extrapolation leaves out: the largest uphill value, else the most negative;
 * 0 when its side has fewer than 2 non-zero values (nothing left to fit a line on). */
static double steepest_value(const sw_manifest *m) {
    double up = 0, down = 0;
    int up_values = 0, down_values = 0;
    for (int i = 0; i < m->row_count; i++) {
        double v = m->rows[i].value;
        int seen = 0;
        for (int k = 0; k < i; k++) seen |= m->rows[k].value == v;
        if (seen || v == 0.0) continue;
        if (v > 0) {
            up_values++;
            up = fmax(up, v);
        } else {
            down_values++;
            down = fmin(down, v);
        }
    }
    if (up_values >= 2) return up;
    if (up_values == 0 && down_values >= 2) return down;
    return 0.0;
}

sw_result sw_eval_run(const char *manifest_path, const sw_eval_options *options, sw_eval_report *out, sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    if (!manifest_path) return set_error(err, SW_ERROR_INVALID_ARGUMENT, "eval", "no manifest");
    sw_eval_options o = options ? *options : (sw_eval_options){0};
    eval_run run = {0};
    run.options = &o;
    run.err = err;
    run.report = out;
    sw_result r = sw_manifest_read(manifest_path, &run.manifest, err);
    if (r != SW_OK) return r;
    if (o.truth && (r = sw_manifest_read(o.truth, &run.truth, err)) != SW_OK) {
        sw_manifest_free(&run.manifest);
        return r;
    }
    snprintf(out->parameter, sizeof out->parameter, "%s", run.manifest.parameter);
    char(*people)[SW_NAME_MAX] = calloc((size_t)run.manifest.row_count, sizeof *people);
    int person_count = 0;
    if (!people) r = set_error(err, SW_ERROR_OUT_OF_MEMORY, manifest_path, "out of memory");
    if (r == SW_OK) r = check_design(&run, manifest_path, people, &person_count);
    if (r == SW_OK && o.holdout) {
        int known = 0;
        for (int p = 0; p < person_count; p++) known |= strcmp(people[p], o.holdout) == 0;
        if (!known) {
            sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, manifest_path, 0, 0, "the manifest has no person '%s'",
                          o.holdout);
            r = SW_ERROR_INVALID_ARGUMENT;
        }
    }
    if (r == SW_OK) r = absolute_paths(&run, manifest_path);
    if (r == SW_OK) {
        const char *tmp = getenv("TMPDIR");
        snprintf(run.dir, sizeof run.dir, "%s/sw_eval_XXXXXX", tmp && *tmp ? tmp : "/tmp");
        if (!mkdtemp(run.dir)) {
            r = set_error(err, SW_ERROR_IO, run.dir, "cannot create a temporary directory");
            run.dir[0] = '\0';
        } else {
            snprintf(run.subset, sizeof run.subset, "%s/manifest.tsv", run.dir);
        }
    }
    double steep = steepest_value(&run.manifest);
    out->has_extrapolation = !o.no_extrapolation && steep != 0.0;
    out->extrapolation_value = out->has_extrapolation ? steep : 0.0;
    out->selected_min = 1 << 30;
    for (int p = 0; r == SW_OK && p < person_count; p++) {
        if (o.holdout && strcmp(people[p], o.holdout) != 0) continue;
        int selected = 0, components = 0;
        r = run_fold(&run, people[p], 0, 0.0, &out->interpolation, &selected, &components);
        if (r != SW_OK) break;
        out->fold_count++;
        out->component_count = components;
        if (selected < out->selected_min) out->selected_min = selected;
        if (selected > out->selected_max) out->selected_max = selected;
        if (out->has_extrapolation) r = run_fold(&run, people[p], 1, steep, &out->extrapolation, &selected, &components);
    }
    if (out->fold_count == 0) out->selected_min = 0;
    if (r == SW_OK && (summarize(&out->interpolation) != SW_OK || summarize(&out->extrapolation) != SW_OK))
        r = set_error(err, SW_ERROR_OUT_OF_MEMORY, manifest_path, "out of memory");
    if (run.dir[0]) {
        remove(run.subset);
        rmdir(run.dir);
    }
    for (int i = 0; run.absolute && i < run.manifest.row_count; i++) free(run.absolute[i]);
    free(run.absolute);
    free(people);
    sw_manifest_free(&run.manifest);
    sw_manifest_free(&run.truth);
    if (r != SW_OK) sw_eval_report_free(out);
    return r;
}

/* ---- output ------------------------------------------------------------------------------ */

static void text_rows(FILE *f, const sw_eval_row *rows, int count, int summary, const char *note) {
    for (int i = 0; i < count; i++) {
        const sw_eval_row *row = &rows[i];
        char who[SW_NAME_MAX + 16];
        if (summary) snprintf(who, sizeof who, "mean of %d", row->count);
        else snprintf(who, sizeof who, "%s", row->person);
        fprintf(f, "%8g%-3s %-10.10s", row->value, note, who);
        for (int k = 0; k < SW_EVAL_KIND_COUNT; k++)
            fprintf(f, " | %6.2f %6.2f %6.1f", row->errors[k].rms_all_deg, row->errors[k].rms_legs_deg,
                    row->errors[k].cycle_err_pct);
        fputc('\n', f);
    }
}

static int table_has_phase(const sw_eval_table *t) {
    for (int i = 0; i < t->summary_count; i++)
        if (t->summary[i].has_phase) return 1;
    return 0;
}

static void phase_rows(FILE *f, const sw_eval_row *rows, int count, int summary) {
    for (int i = 0; i < count; i++) {
        const sw_eval_row *row = &rows[i];
        if (!row->has_phase) continue;
        char who[SW_NAME_MAX + 16];
        if (summary) snprintf(who, sizeof who, "mean of %d", row->count);
        else snprintf(who, sizeof who, "%s", row->person);
        fprintf(f, "%11g %-10.10s", row->value, who);
        for (int k = 0; k <= SW_EVAL_KIND_COUNT; k++) {
            const sw_eval_errors *e = k < SW_EVAL_KIND_COUNT ? &row->phase[k] : &row->oracle;
            if (k == SW_EVAL_KIND_COUNT && !row->has_oracle) fprintf(f, " | %6s %6s", "-", "-");
            else fprintf(f, " | %6.2f %6.2f", e->rms_legs_deg, e->rms_sagittal_deg);
        }
        fputc('\n', f);
    }
}

int sw_eval_print_text(const sw_eval_report *r, FILE *f) {
    fprintf(f, "Leave one person out: %d fold%s, %s; %d-%d of %d components selected; alignment %s, %s\n"
               "reference, slope walks %s.\n",
            r->fold_count, r->fold_count == 1 ? "" : "s", r->parameter, r->selected_min, r->selected_max,
            r->component_count, sw_alignment_name(r->alignment), sw_fit_reference_name(r->reference),
            sw_fit_slope_walks_name(r->slope_walks));
    fprintf(f, "Errors against the captured walk, both cycles DTW-aligned onto the fit's medoid level walk:\n"
               "RMS joint-angle error in degrees over every rotation channel (all) and the legs, and the\n"
               "cycle-duration error in percent. Lower is better.\n\n");
    fprintf(f, "%11s %-10s", r->parameter, "person");
    for (int k = 0; k < SW_EVAL_KIND_COUNT; k++) fprintf(f, " | %-20.20s", sw_eval_kind_name((sw_eval_kind)k));
    fprintf(f, "\n%11s %-10s", "", "");
    for (int k = 0; k < SW_EVAL_KIND_COUNT; k++) fprintf(f, " | %6s %6s %6s", "all", "legs", "cyc%");
    fputc('\n', f);
    text_rows(f, r->interpolation.rows, r->interpolation.row_count, 0, "");
    fputc('\n', f);
    text_rows(f, r->interpolation.summary, r->interpolation.summary_count, 1, "");
    if (r->has_extrapolation) {
        fprintf(f, "\nExtrapolation (x): %g left out of the fit as well and predicted from the line:\n",
                r->extrapolation_value);
        text_rows(f, r->extrapolation.rows, r->extrapolation.row_count, 0, " x");
        text_rows(f, r->extrapolation.summary, r->extrapolation.summary_count, 1, " x");
    }
    if (table_has_phase(&r->interpolation)) {
        fprintf(f, "\nIn true phase (every walk's heel strikes known): each cycle resampled linearly, no DTW;\n"
                   "RMS over the legs and over the hip, knee and ankle X rotations (sag), degrees. The oracle\n"
                   "adds the others' mean difference in true phase: the floor of a mean-based predictor.\n\n");
        fprintf(f, "%11s %-10s", r->parameter, "person");
        for (int k = 0; k <= SW_EVAL_KIND_COUNT; k++)
            fprintf(f, " | %-13.13s", k < SW_EVAL_KIND_COUNT ? sw_eval_kind_name((sw_eval_kind)k) : "oracle");
        fputc('\n', f);
        phase_rows(f, r->interpolation.rows, r->interpolation.row_count, 0);
        fputc('\n', f);
        phase_rows(f, r->interpolation.summary, r->interpolation.summary_count, 1);
    }
    sw__eval_print_truth(r, 0, f);
    sw__eval_print_shape(r, 0, f);
    return !ferror(f);
}

static void markdown_row(FILE *f, const sw_eval_row *row, const char *label) {
    fprintf(f, "| %s |", label);
    for (int k = 0; k < SW_EVAL_KIND_COUNT; k++)
        fprintf(f, " %.2f / %.2f / %.1f |", row->errors[k].rms_all_deg, row->errors[k].rms_legs_deg,
                row->errors[k].cycle_err_pct);
    fputc('\n', f);
}

int sw_eval_print_markdown(const sw_eval_report *r, FILE *f) {
    fprintf(f, "| %s | method | unchanged | mean delta | all components |\n|---|---|---|---|---|\n", r->parameter);
    char label[96];
    for (int i = 0; i < r->interpolation.summary_count; i++) {
        snprintf(label, sizeof label, "%g", r->interpolation.summary[i].value);
        markdown_row(f, &r->interpolation.summary[i], label);
    }
    for (int i = 0; r->has_extrapolation && i < r->extrapolation.summary_count; i++) {
        snprintf(label, sizeof label, "%g, extrapolated", r->extrapolation.summary[i].value);
        markdown_row(f, &r->extrapolation.summary[i], label);
    }
    fprintf(f, "\nRMS joint-angle error over all rotation channels / over the legs (degrees) / cycle-duration\n"
               "error (%%), mean over %d left-out people; %d-%d of %d components selected.\n",
            r->fold_count, r->selected_min, r->selected_max, r->component_count);
    if (table_has_phase(&r->interpolation)) {
        fprintf(f, "\nIn true phase (heel strikes known, cycles resampled linearly, no DTW):\n\n"
                   "| %s | method | unchanged | mean delta | all components | oracle (floor) | method / floor |\n"
                   "|---|---|---|---|---|---|---|\n",
                r->parameter);
        for (int i = 0; i < r->interpolation.summary_count; i++) {
            const sw_eval_row *row = &r->interpolation.summary[i];
            if (!row->has_phase) continue;
            fprintf(f, "| %g |", row->value);
            for (int k = 0; k < SW_EVAL_KIND_COUNT; k++)
                fprintf(f, " %.2f / %.2f / %.1f |", row->phase[k].rms_legs_deg, row->phase[k].rms_sagittal_deg,
                        row->phase[k].cycle_err_pct);
            if (row->has_oracle)
                fprintf(f, " %.2f / %.2f / %.1f | %.2f / %.2f |\n", row->oracle.rms_legs_deg, row->oracle.rms_sagittal_deg,
                        row->oracle.cycle_err_pct, row->phase[0].rms_legs_deg / row->oracle.rms_legs_deg,
                        row->phase[0].rms_sagittal_deg / row->oracle.rms_sagittal_deg);
            else
                fprintf(f, " - | - |\n");
        }
        fprintf(f, "\nRMS over the legs / over the hip, knee and ankle X rotations (degrees) / cycle-duration error (%%);\n"
                   "the oracle adds the other people's mean difference with perfect alignment.\n");
    }
    sw__eval_print_truth(r, 1, f);
    sw__eval_print_shape(r, 1, f);
    return !ferror(f);
}

static void json_rows(FILE *f, const sw_eval_row *rows, int count, int summary) {
    fputc('[', f);
    for (int i = 0; i < count; i++) {
        const sw_eval_row *row = &rows[i];
        fprintf(f, "%s\n    {", i ? "," : "");
        if (summary) fprintf(f, "\"count\": %d", row->count);
        else {
            fprintf(f, "\"person\": ");
            sw_json_write_string(f, row->person);
        }
        fprintf(f, ", \"slope\": %.17g", row->value);
        for (int k = 0; k < SW_EVAL_KIND_COUNT; k++)
            fprintf(f, ", \"%s\": {\"rms_all_deg\": %.6g, \"rms_legs_deg\": %.6g, \"cycle_err_pct\": %.6g}",
                    sw_eval_kind_name((sw_eval_kind)k), row->errors[k].rms_all_deg, row->errors[k].rms_legs_deg,
                    row->errors[k].cycle_err_pct);
        if (row->has_phase) {
            fprintf(f, ", \"phase\": {");
            for (int k = 0; k < SW_EVAL_KIND_COUNT + row->has_oracle; k++) {
                const sw_eval_errors *e = k < SW_EVAL_KIND_COUNT ? &row->phase[k] : &row->oracle;
                fprintf(f, "%s\"%s\": {\"rms_all_deg\": %.6g, \"rms_legs_deg\": %.6g, \"rms_sagittal_deg\": %.6g, "
                           "\"cycle_err_pct\": %.6g}",
                        k ? ", " : "", k < SW_EVAL_KIND_COUNT ? sw_eval_kind_name((sw_eval_kind)k) : "oracle",
                        e->rms_all_deg, e->rms_legs_deg, e->rms_sagittal_deg, e->cycle_err_pct);
            }
            fputc('}', f);
        }
        fputc('}', f);
    }
    fprintf(f, "%s]", count ? "\n  " : "");
}

int sw_eval_print_json(const sw_eval_report *r, FILE *f) {
    fprintf(f, "{\n  \"parameter\": ");
    sw_json_write_string(f, r->parameter);
    fprintf(f, ",\n  \"comparison\": \"each cycle DTW-aligned onto the fit's medoid level walk with the fit's weights\",\n"
               "  \"alignment\": \"%s\",\n  \"reference\": \"%s\",\n  \"slope_walks\": \"%s\",\n"
               "  \"folds\": %d,\n  \"components\": %d,\n  \"selected_min\": %d,\n  \"selected_max\": %d,\n"
               "  \"rows\": ",
            sw_alignment_name(r->alignment), sw_fit_reference_name(r->reference), sw_fit_slope_walks_name(r->slope_walks),
            r->fold_count, r->component_count, r->selected_min, r->selected_max);
    json_rows(f, r->interpolation.rows, r->interpolation.row_count, 0);
    fprintf(f, ",\n  \"summary\": ");
    json_rows(f, r->interpolation.summary, r->interpolation.summary_count, 1);
    fprintf(f, ",\n  \"extrapolation\": ");
    if (!r->has_extrapolation) fprintf(f, "null");
    else {
        fprintf(f, "{\"slope\": %.17g, \"rows\": ", r->extrapolation_value);
        json_rows(f, r->extrapolation.rows, r->extrapolation.row_count, 0);
        fprintf(f, ", \"summary\": ");
        json_rows(f, r->extrapolation.summary, r->extrapolation.summary_count, 1);
        fputc('}', f);
    }
    sw__eval_json_truth_shape(r, f);
    fprintf(f, "\n}\n");
    return !ferror(f);
}

typedef struct eval_output {
    const sw_eval_report *report;
    sw_eval_format format;
} eval_output;

static sw_result write_report(FILE *f, const void *context, sw_error *err) {
    (void)err;
    const eval_output *o = context;
    if (o->format == SW_EVAL_JSON) sw_eval_print_json(o->report, f);
    else if (o->format == SW_EVAL_MARKDOWN) sw_eval_print_markdown(o->report, f);
    else sw_eval_print_text(o->report, f);
    return SW_OK;
}

sw_result sw_eval_write_file(const sw_eval_report *report, sw_eval_format format, const char *path, sw_error *err) {
    sw__error_clear(err);
    if (!report || !path) return set_error(err, SW_ERROR_INVALID_ARGUMENT, path, "no report or no path");
    eval_output o = {report, format};
    return sw__write_file(path, write_report, &o, err);
}
