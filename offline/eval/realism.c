/* The realism table (slopewalk/offline/realism.h): a model's walks, synthesized through the
 * runtime from a set's level walks, against pooled real curves, per condition and joint. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/realism.h"
#include "slopewalk/offline/manifest.h"
#include "slopewalk/offline/motion.h"
#include "slopewalk/offline/retarget.h"
#include "slopewalk/offline/synth.h"
#include "eval/level_walk.h"
#include "io/error_internal.h"

#define STANCE_END 0.6 /* the stance part of a stride in the figures */

void sw_realism_free(sw_realism *r) {
    if (!r) return;
    free(r->values);
    memset(r, 0, sizeof *r);
}

/* The right leg's hip, knee and foot joints and the X rotation channel of each. */
static int sagittal_channels(const sw_skeleton *s, int out[SW_SAGITTAL_COUNT]) {
    int foot = sw_skeleton_find_foot(s, 1);
    int knee = foot > 0 ? s->joints[foot].parent : -1, hip = knee > 0 ? s->joints[knee].parent : -1;
    int joints[SW_SAGITTAL_COUNT] = {hip, knee, foot};
    for (int j = 0; j < SW_SAGITTAL_COUNT; j++) {
        out[j] = -1;
        if (joints[j] <= 0) return 0;
        const sw_joint *jt = &s->joints[joints[j]];
        for (int k = 0; k < jt->channel_count; k++)
            if (jt->channels[k] == SW_CHANNEL_XROTATION) out[j] = jt->first_channel + k;
        if (out[j] < 0) return 0;
    }
    return 1;
}

/* One level walk as every synthesized cycle takes it: the model and its skeleton, the walk,
 * its known contacts and its rest pose (NULL: the BVH's own). */
typedef struct level_walk {
    const sw_model *model;
    const sw_skeleton *model_skeleton;
    const sw_bvh *level;
    const int *known;
    int known_count;
    const double *rest;
    const char *name;
} level_walk;

/* The synthesized walk on the model's skeleton: itself, or when the model was retargeted onto
 * the walk's skeleton, the walk moved back onto the model's (into *moved, which the caller
 * frees). */
static sw_result on_model_skeleton(const level_walk *w, const sw_synth_result *res, sw_bvh *walk, sw_bvh *moved,
                                   const sw_bvh **out, sw_error *err) {
    memset(moved, 0, sizeof *moved);
    *out = walk;
    if (!res->retargeted) return SW_OK;
    sw_retarget_clip_options ro = {0};
    ro.clip_rest = w->rest;
    ro.clip_name = w->name;
    sw_result r = sw_retarget_clip(walk, w->model_skeleton, &ro, moved, err);
    if (r == SW_OK) *out = moved;
    return r;
}

/* One synthesized cycle's sagittal curves, resampled to n points (phase k / (n - 1)), added
 * into acc[joint] (n each). */
static sw_result add_cycle(const level_walk *w, double slope, int n, double *acc[SW_SAGITTAL_COUNT], sw_error *err) {
    static const double sign[SW_SAGITTAL_COUNT] = {-1.0, 1.0, -1.0};
    sw_synth_options so = {0};
    so.slope = slope;
    so.cycles = 1;
    so.no_ik = 1; /* the method's joint angles, before the feet are planted */
    so.extrapolation = 10.0; /* the reference's slopes are what is measured: never clamp */
    so.name = w->name;
    so.right_contacts = w->known;
    so.right_contact_count = w->known_count;
    so.rest_pose = w->rest;
    sw_bvh walk, moved;
    sw_synth_result res;
    sw_result r = sw_synth(w->model, w->level, &so, &walk, &res, err);
    if (r != SW_OK) return r;
    const sw_bvh *read = &walk;
    r = on_model_skeleton(w, &res, &walk, &moved, &read, err);
    int ch[SW_SAGITTAL_COUNT];
    int last = (int)lround(res.cycle_duration / walk.frame_time);
    if (last > walk.frame_count - 1) last = walk.frame_count - 1;
    if (r == SW_OK && (last < 2 || !sagittal_channels(&read->skeleton, ch))) {
        r = SW_ERROR_INVALID_ARGUMENT;
        sw__error_set(err, r, w->name, 0, 0, "no right foot with a knee and a hip above it, each with an X rotation");
    }
    double *x = r == SW_OK ? malloc((size_t)(last + 1) * sizeof *x) : NULL;
    if (r == SW_OK && !x) {
        r = SW_ERROR_OUT_OF_MEMORY;
        sw__error_set(err, r, w->name, 0, 0, "out of memory");
    }
    for (int j = 0; r == SW_OK && j < SW_SAGITTAL_COUNT; j++) {
        const int C = read->skeleton.channel_count;
        for (int f = 0; f <= last; f++) x[f] = read->values[(size_t)f * (size_t)C + (size_t)ch[j]];
        sw_angles_unwrap(x, last + 1, 1);
        for (int k = 0; k < n; k++) {
            double t = (double)k * last / (n - 1);
            int f = (int)floor(t);
            if (f > last - 1) f = last - 1;
            double u = t - f;
            acc[j][k] += sign[j] * ((1.0 - u) * x[f] + u * x[f + 1]);
        }
    }
    free(x);
    sw_bvh_free(&moved);
    sw_bvh_free(&walk);
    return r;
}

static double rms_between(const double *a, const double *b, int from, int to) {
    double s = 0.0;
    for (int k = from; k < to; k++) s += (a[k] - b[k]) * (a[k] - b[k]);
    return to > from ? sqrt(s / (to - from)) : 0.0;
}

static double share_within(const double *model, const double *mean, const double *sd, int from, int to) {
    int in = 0;
    for (int k = from; k < to; k++) in += fabs(model[k] - mean[k]) <= sd[k];
    return to > from ? (double)in / (to - from) : 0.0;
}

static double pearson(const double *a, const double *b, int n) {
    double ma = 0, mb = 0, sab = 0, saa = 0, sbb = 0;
    for (int k = 0; k < n; k++) {
        ma += a[k] / n;
        mb += b[k] / n;
    }
    for (int k = 0; k < n; k++) {
        sab += (a[k] - ma) * (b[k] - mb);
        saa += (a[k] - ma) * (a[k] - ma);
        sbb += (b[k] - mb) * (b[k] - mb);
    }
    return saa > 1e-12 && sbb > 1e-12 ? sab / sqrt(saa * sbb) : 0.0;
}

static void figures(sw_realism *r) {
    const int n = r->sample_count, split = (int)lround(STANCE_END * (n - 1));
    double *dm = malloc(2 * (size_t)n * sizeof *dm), *dr = dm ? dm + n : NULL;
    for (int c = 0; c < SW_RAMP_CONDITION_COUNT; c++)
        for (int j = 0; r->present[c] && j < SW_SAGITTAL_COUNT; j++) {
            sw_realism_figures *f = &r->figures[c][j];
            const double *m = r->model[c][j], *mean = r->mean[c][j], *sd = r->sd[c][j];
            f->share_within_sd = share_within(m, mean, sd, 0, n);
            f->share_stance = share_within(m, mean, sd, 0, split);
            f->share_swing = share_within(m, mean, sd, split, n);
            if (c == SW_RAMP_LEVEL || !dm) continue;
            for (int k = 0; k < n; k++) {
                dm[k] = m[k] - r->model[SW_RAMP_LEVEL][j][k];
                dr[k] = mean[k] - r->mean[SW_RAMP_LEVEL][j][k];
            }
            f->change_rms_deg = rms_between(dm, dr, 0, n);
            f->change_rms_stance_deg = rms_between(dm, dr, 0, split);
            f->change_rms_swing_deg = rms_between(dm, dr, split, n);
            f->change_corr = pearson(dm, dr, n);
        }
    free(dm);
}

/* The result's block: the model's accumulators (acc, zeroed), then copies of the reference's
 * means and SDs, for every condition and joint. */
static sw_result layout(sw_realism *out, const sw_reference_curves *ref, double up, double down,
                        double *acc[SW_RAMP_CONDITION_COUNT][SW_SAGITTAL_COUNT]) {
    const int n = ref->sample_count;
    const size_t block = (size_t)SW_RAMP_CONDITION_COUNT * SW_SAGITTAL_COUNT * (size_t)n;
    out->values = calloc(3 * block, sizeof *out->values);
    if (!out->values) return SW_ERROR_OUT_OF_MEMORY;
    out->sample_count = n;
    out->slope_deg[SW_RAMP_LEVEL] = 0.0;
    out->slope_deg[SW_RAMP_INCLINE] = up;
    out->slope_deg[SW_RAMP_DECLINE] = down;
    for (int c = 0; c < SW_RAMP_CONDITION_COUNT; c++) {
        out->present[c] = ref->present[c];
        for (int j = 0; j < SW_SAGITTAL_COUNT; j++) {
            size_t at = ((size_t)c * SW_SAGITTAL_COUNT + (size_t)j) * (size_t)n;
            acc[c][j] = out->values + at;
            out->model[c][j] = acc[c][j];
            if (!ref->present[c]) continue;
            double *mean = out->values + block + at, *sd = out->values + 2 * block + at;
            memcpy(mean, ref->mean[c][j], (size_t)n * sizeof *mean);
            memcpy(sd, ref->sd[c][j], (size_t)n * sizeof *sd);
            out->mean[c][j] = mean;
            out->sd[c][j] = sd;
        }
    }
    return SW_OK;
}

/* One level walk of the manifest (its known contacts read beside it, its rest frame taken when
 * the options give one) synthesized at every condition the reference has, each cycle added
 * into acc. */
static sw_result add_walk(const sw_model *model, const sw_skeleton *model_skeleton, const char *path,
                          const sw_realism_options *o, const sw_realism *out,
                          double *acc[SW_RAMP_CONDITION_COUNT][SW_SAGITTAL_COUNT], sw_error *err) {
    sw_bvh level;
    int *known = NULL, known_count = 0;
    level_walk w = {model, model_skeleton, &level, NULL, 0, NULL, path};
    sw_result r = sw__level_walk_read(path, o->has_rest_frame, o->rest_frame, &level, &w.rest, err);
    if (r != SW_OK) return r;
    r = sw_gait_contacts_read(path, &known, &known_count, err);
    w.known = known;
    w.known_count = known_count;
    for (int c = 0; r == SW_OK && c < SW_RAMP_CONDITION_COUNT; c++) {
        if (!out->present[c]) continue;
        r = add_cycle(&w, out->slope_deg[c], out->sample_count, acc[c], err);
        if (r == SW_OK && o->progress) fprintf(o->progress, "realism: %s at %g\n", path, out->slope_deg[c]);
    }
    free(known);
    sw_bvh_free(&level);
    return r;
}

sw_result sw_realism_run(const sw_model *model, const char *manifest_path, const sw_reference_curves *ref,
                         const sw_realism_options *options, sw_realism *out, sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    sw_realism_options o = options ? *options : (sw_realism_options){0};
    double up = o.incline_deg != 0.0 ? o.incline_deg : 10.6, down = o.decline_deg != 0.0 ? o.decline_deg : -up;
    if (!model || !manifest_path || !ref || !ref->present[SW_RAMP_LEVEL] || ref->sample_count < SW_CURVES_MIN_SAMPLES ||
        !(up > 0.0 && up <= 60.0) || !(down < 0.0 && down >= -60.0)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "", 0, 0,
                      "a model, a manifest, reference curves with level and slopes of the right sign are needed");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    sw_manifest man;
    sw_result r = sw_manifest_read(manifest_path, &man, err);
    if (r != SW_OK) return r;
    double *acc[SW_RAMP_CONDITION_COUNT][SW_SAGITTAL_COUNT];
    if (layout(out, ref, up, down, acc) != SW_OK) {
        sw_manifest_free(&man);
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, manifest_path, 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    sw_skeleton model_skeleton;
    if (sw_model_skeleton(model, &model_skeleton) != SW_OK) {
        sw_manifest_free(&man);
        sw_realism_free(out);
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, manifest_path, 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    for (int i = 0; r == SW_OK && i < man.row_count; i++) {
        if (man.rows[i].value != 0.0) continue;
        r = add_walk(model, &model_skeleton, man.rows[i].path, &o, out, acc, err);
        out->people++;
    }
    sw_skeleton_free(&model_skeleton);
    sw_manifest_free(&man);
    if (r == SW_OK && out->people == 0) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, manifest_path, 0, 0, "the manifest has no level walk (value 0)");
        r = SW_ERROR_INVALID_ARGUMENT;
    }
    if (r != SW_OK) {
        sw_realism_free(out);
        return r;
    }
    for (int c = 0; c < SW_RAMP_CONDITION_COUNT; c++)
        for (int j = 0; j < SW_SAGITTAL_COUNT; j++)
            for (int k = 0; k < out->sample_count; k++) acc[c][j][k] /= out->people;
    figures(out);
    return SW_OK;
}

/* ---- output ------------------------------------------------------------------------------ */

int sw_realism_print_text(const sw_realism *r, FILE *f) {
    fprintf(f, "Against real ramp walking: the model's walks from %d level walks (right leg, people-averaged)\n"
               "against the reference's mean and between-person SD. Share of the stride within the SD (whole,\n"
               "stance 0-60 %%, swing 60-100 %%); RMS of the model's change from level against the real change\n"
               "(degrees), and its correlation.\n\n",
            r->people);
    fprintf(f, "%-9s %6s %-6s | %6s %6s %6s | %6s %6s %6s | %5s\n", "condition", "slope", "joint", "within", "stance",
            "swing", "change", "stance", "swing", "r");
    for (int c = 0; c < SW_RAMP_CONDITION_COUNT; c++)
        for (int j = 0; r->present[c] && j < SW_SAGITTAL_COUNT; j++) {
            const sw_realism_figures *g = &r->figures[c][j];
            fprintf(f, "%-9s %6g %-6s | %6.2f %6.2f %6.2f |", sw_ramp_condition_name((sw_ramp_condition)c),
                    r->slope_deg[c], sw_sagittal_joint_name((sw_sagittal_joint)j), g->share_within_sd, g->share_stance,
                    g->share_swing);
            if (c == SW_RAMP_LEVEL) fprintf(f, "\n");
            else
                fprintf(f, " %6.2f %6.2f %6.2f | %5.2f\n", g->change_rms_deg, g->change_rms_stance_deg,
                        g->change_rms_swing_deg, g->change_corr);
        }
    return !ferror(f);
}

int sw_realism_print_markdown(const sw_realism *r, FILE *f) {
    fprintf(f, "| condition | joint | within real SD: stride / stance / swing | change RMS (deg): stride / stance / "
               "swing | change r |\n|---|---|---|---|---|\n");
    for (int c = 0; c < SW_RAMP_CONDITION_COUNT; c++)
        for (int j = 0; r->present[c] && j < SW_SAGITTAL_COUNT; j++) {
            const sw_realism_figures *g = &r->figures[c][j];
            fprintf(f, "| %s (%g deg) | %s | %.2f / %.2f / %.2f |", sw_ramp_condition_name((sw_ramp_condition)c),
                    r->slope_deg[c], sw_sagittal_joint_name((sw_sagittal_joint)j), g->share_within_sd, g->share_stance,
                    g->share_swing);
            if (c == SW_RAMP_LEVEL) fprintf(f, " - | - |\n");
            else
                fprintf(f, " %.2f / %.2f / %.2f | %.2f |\n", g->change_rms_deg, g->change_rms_stance_deg,
                        g->change_rms_swing_deg, g->change_corr);
        }
    fprintf(f, "\nThe model's walks from %d level walks, right leg, people-averaged; stance is 0-60 %% of the stride.\n",
            r->people);
    return !ferror(f);
}

int sw_realism_print_json(const sw_realism *r, FILE *f) {
    fprintf(f, "{\n  \"people\": %d,\n  \"conditions\": [", r->people);
    int first = 1;
    for (int c = 0; c < SW_RAMP_CONDITION_COUNT; c++) {
        if (!r->present[c]) continue;
        fprintf(f, "%s\n    {\"condition\": \"%s\", \"slope_deg\": %.17g, \"joints\": [", first ? "" : ",",
                sw_ramp_condition_name((sw_ramp_condition)c), r->slope_deg[c]);
        first = 0;
        for (int j = 0; j < SW_SAGITTAL_COUNT; j++) {
            const sw_realism_figures *g = &r->figures[c][j];
            fprintf(f, "%s{\"joint\": \"%s\", \"share_within_sd\": %.6g, \"share_stance\": %.6g, \"share_swing\": %.6g",
                    j ? ", " : "", sw_sagittal_joint_name((sw_sagittal_joint)j), g->share_within_sd, g->share_stance,
                    g->share_swing);
            if (c != SW_RAMP_LEVEL)
                fprintf(f, ", \"change_rms_deg\": %.6g, \"change_rms_stance_deg\": %.6g, \"change_rms_swing_deg\": %.6g, "
                           "\"change_corr\": %.6g",
                        g->change_rms_deg, g->change_rms_stance_deg, g->change_rms_swing_deg, g->change_corr);
            fputc('}', f);
        }
        fprintf(f, "]}");
    }
    fprintf(f, "\n  ]\n}\n");
    return !ferror(f);
}
