/* Where the phase structure of the slope change is lost (docs/evaluation.md, "Where the
 * structure is lost"): on the CMU-derived set, whose true change is known per person, phase and
 * joint, the change as each stage of the method holds it against the true change. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "eval/eval_shape.h"
#include "angle.h"
#include "io/error_internal.h"
#include "io/fs.h"
#include "slopewalk/offline/convert.h"
#include "slopewalk/offline/stages.h"
#include "slopewalk/offline/synth.h"

const char *const sw_eval_stage_names[SW_EVAL_STAGE_COUNT] = {
    "raw cycles (chosen, prepared)", "aligned slope walks", "model (selected components)", "mean delta",
    "all components", "model vs left-out person", "runtime output", "eval: captured change", "eval: predicted change",
};

/* Channel c of a clip at fractional frame f (clamped), the short way round. */
static double value_at(const sw_bvh *b, int c, double f) {
    const int C = b->skeleton.channel_count;
    if (f < 0) f = 0;
    if (f > b->frame_count - 1) f = b->frame_count - 1;
    int i = (int)floor(f);
    if (i > b->frame_count - 2) i = b->frame_count - 2;
    double t = f - i, a = b->values[(size_t)i * (size_t)C + (size_t)c], n = b->values[(size_t)(i + 1) * (size_t)C + (size_t)c];
    return a + t * sw__angle_wrap(n - a);
}

/* The difference of two clips of the same frames at fractional frame f (wrapped). */
static double change_at(const sw_bvh *changed, const sw_bvh *base, int c, double f) {
    return sw__angle_wrap(value_at(changed, c, f) - value_at(base, c, f));
}

/* Accumulates one comparison (sw__eval_shape_series of `got` against `want`, M values each)
 * into the stage's channel, where `want` varies enough. */
static void add(sw_eval_stage_table *t, int stage, int channel, const double *got, const double *want, int M) {
    sw_eval_shape one;
    sw__eval_shape_series(got, want, M, &one);
    if (!one.count) return;
    sw_eval_shape *s = &t->cells[stage][channel];
    s->count++;
    s->r += one.r;
    s->amplitude += one.amplitude;
}

/* The clip the derived set took for person p's slope index k (0 for level); one_clip: every
 * slope walk from the level clip (no cycle-to-cycle variation). */
static const char *source_clip(int p, int k, int one_clip) {
    const sw_derive_source *src = &sw_derive_cmu_sources[p];
    return src->clips[one_clip ? 0 : k % src->clip_count];
}

static sw_result read_in(const char *dir, const char *name, sw_bvh *out, sw_error *err) {
    char path[4096];
    if (!sw__path_join(path, sizeof path, dir, name)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, dir, 0, 0, "the path is too long");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    return sw_bvh_read_file_oriented(path, NULL, SW_UP_UNKNOWN, out, NULL, err);
}

/* One person's clips, read once: the level clip, and per slope the captured clip, its level
 * counterpart (the time stretch only) and the truth of the level clip (the offsets only). */
typedef struct person_clips {
    sw_bvh level;
    sw_bvh captured[SW_EVAL_STAGE_MAX_SLOPES], counterpart[SW_EVAL_STAGE_MAX_SLOPES], truth[SW_EVAL_STAGE_MAX_SLOPES];
} person_clips;

static void person_clips_free(person_clips *c) {
    sw_bvh_free(&c->level);
    for (int k = 0; k < SW_EVAL_STAGE_MAX_SLOPES; k++) {
        sw_bvh_free(&c->captured[k]);
        sw_bvh_free(&c->counterpart[k]);
        sw_bvh_free(&c->truth[k]);
    }
}

static sw_result load_person(const char *cmu, const char *work, int p, const double *slopes, int slope_count,
                             sw_derive_response response, int one_clip, person_clips *out, sw_error *err) {
    memset(out, 0, sizeof *out);
    const char *subject = sw_derive_cmu_sources[p].subject;
    char name[128];
    snprintf(name, sizeof name, "%s.bvh", source_clip(p, 0, one_clip));
    sw_result r = read_in(cmu, name, &out->level, err);
    for (int k = 1; r == SW_OK && k < slope_count; k++) {
        sw_bvh source;
        snprintf(name, sizeof name, "s%s_%g.bvh", subject, slopes[k]);
        r = read_in(work, name, &out->captured[k], err);
        snprintf(name, sizeof name, "%s.bvh", source_clip(p, k, one_clip));
        if (r == SW_OK) r = read_in(cmu, name, &source, err);
        if (r != SW_OK) break;
        sw_derive_options timing = {response, 0, 1}, kept = {response, 1, 0};
        r = sw_derive_walk_with(&source, subject, slopes[k], &timing, &out->counterpart[k], err);
        if (r == SW_OK) r = sw_derive_walk_with(&out->level, subject, slopes[k], &kept, &out->truth[k], err);
        sw_bvh_free(&source);
    }
    return r;
}

/* A cycle of a clip (frames first..last), prepared on the reference's branch and DTW-aligned
 * onto the fit's medoid level walk: the evaluation's comparison. */
static sw_result eval_align(const sw_fit *fit, const double *means, const sw_bvh *b, int first, int last,
                            double *out, double *out_tau, sw_error *err) {
    const int C = fit->channels, n = last - first + 1;
    double *cycle = malloc((size_t)n * (size_t)C * sizeof *cycle);
    if (!cycle) return SW_ERROR_OUT_OF_MEMORY;
    memcpy(cycle, b->values + (size_t)first * (size_t)C, (size_t)n * (size_t)C * sizeof *cycle);
    sw_cycle_travel travel;
    sw_result r = sw_cycle_prepare(&b->skeleton, cycle, n, b->frame_time, means, NULL, cycle, &travel, err);
    sw_dtw_result d;
    if (r == SW_OK && (r = sw_dtw_align(fit->medoid_reference, fit->frames, cycle, n, C, fit->weights, &fit->dtw, &d,
                                        err)) == SW_OK) {
        memcpy(out, d.aligned, (size_t)fit->frames * (size_t)C * sizeof *out);
        if (out_tau) memcpy(out_tau, d.time_map, (size_t)fit->frames * sizeof *out_tau);
        sw_dtw_result_free(&d);
    }
    free(cycle);
    return r;
}

/* The representative cycle of a clip (as the fit and the evaluation take it). */
static sw_result representative(const sw_bvh *b, int *first, int *last, sw_error *err) {
    sw_gait g;
    sw_result r = sw_gait_find(b, NULL, &g, err);
    if (r != SW_OK) return r;
    int chosen = 0;
    r = sw_gait_representative(b, &g, NULL, &chosen, err);
    *first = g.contacts[chosen];
    *last = g.contacts[chosen + 1];
    sw_gait_free(&g);
    return r;
}

typedef struct fold_state {
    const sw_fit *fit;
    const sw_model *model;
    person_clips *clips; /* all four people */
    const double *slopes;
    int slope_count;
    int left_out;
    const int *channels; /* the changing leg channels */
    int channel_count;
    double *a, *b, *c;   /* M x C scratch each */
    double *means;       /* C: the medoid's channel means */
} fold_state;

/* The index of a training person (by subject) among the four. */
static int person_of(const sw_fit *fit, int sample) {
    const char *subject = fit->people[fit->samples[sample].person];
    for (int p = 0; p < sw_derive_cmu_source_count; p++)
        if (strcmp(sw_derive_cmu_sources[p].subject, subject) == 0) return p;
    return -1;
}

static int level_sample(const sw_fit *fit, int sample) {
    for (int l = 0; l < fit->sample_count; l++)
        if (fit->samples[l].value == 0.0 && fit->samples[l].person == fit->samples[sample].person) return l;
    return -1;
}

/* Stages on the training side: each slope sample's change before and after the alignment, and
 * the model's change at each training value, against the true change at the same gait moment
 * (the true change of the person's level clip at the frame the level sample's map gives). */
static void training_stages(const fold_state *s, sw_eval_stage_table *t) {
    const sw_fit *fit = s->fit;
    const int M = fit->frames, C = fit->channels;
    const size_t mc = (size_t)M * (size_t)C;
    double got[SW_MODEL_MAX_FRAMES], want[SW_MODEL_MAX_FRAMES];
    for (int k = 1; k < s->slope_count; k++) {
        /* the training people's mean true change at this value, on the reference */
        memset(s->a, 0, mc * sizeof *s->a);
        memset(s->b, 0, mc * sizeof *s->b);
        int people = 0;
        for (int i = 0; i < fit->sample_count; i++) {
            if (fit->samples[i].value != s->slopes[k]) continue;
            int l = level_sample(fit, i), p = person_of(fit, i);
            const person_clips *pc = &s->clips[p];
            const sw_fit_sample *li = &fit->samples[l], *si = &fit->samples[i];
            const double *tau = fit->time_maps + (size_t)l * (size_t)M;
            for (int q = 0; q < s->channel_count; q++) {
                int c = s->channels[q];
                for (int m = 0; m < M; m++) {
                    double u = (double)m / (M - 1);
                    /* raw: both cycles on their own linear phase */
                    got[m] = sw__angle_wrap(value_at(&pc->captured[k], c, si->first_frame + u * (si->last_frame - si->first_frame)) -
                                     value_at(&pc->level, c, li->first_frame + u * (li->last_frame - li->first_frame)));
                    want[m] = change_at(&pc->truth[k], &pc->level, c, li->first_frame + u * (li->last_frame - li->first_frame));
                }
                add(t, SW_EVAL_STAGE_RAW, q, got, want, M);
                for (int m = 0; m < M; m++) {
                    got[m] = fit->aligned[(size_t)i * mc + (size_t)m * (size_t)C + (size_t)c] -
                             fit->aligned[(size_t)l * mc + (size_t)m * (size_t)C + (size_t)c];
                    want[m] = change_at(&pc->truth[k], &pc->level, c, li->first_frame + tau[m]);
                    s->a[(size_t)m * (size_t)C + (size_t)c] += want[m];
                    s->b[(size_t)m * (size_t)C + (size_t)c] += got[m];
                }
                add(t, SW_EVAL_STAGE_ALIGNED, q, got, want, M);
            }
            people++;
        }
        if (!people) continue;
        /* the model's change at this value against the people's mean true change */
        const float *direction = sw_model_direction(s->model, 0);
        const sw_fit_side *side = &fit->sides[0];
        for (int q = 0; q < s->channel_count; q++) {
            int c = s->channels[q];
            for (int m = 0; m < M; m++) want[m] = s->a[(size_t)m * (size_t)C + (size_t)c] / people;
            for (int m = 0; m < M; m++) got[m] = s->slopes[k] * (double)direction[(size_t)m * (size_t)C + (size_t)c];
            add(t, SW_EVAL_STAGE_MODEL, q, got, want, M);
            for (int m = 0; m < M; m++) got[m] = s->b[(size_t)m * (size_t)C + (size_t)c] / people;
            add(t, SW_EVAL_STAGE_MEAN_DELTA, q, got, want, M);
            for (int m = 0; m < M; m++) {
                double sum = 0;
                for (int e = 0; e < fit->pca.component_count; e++)
                    sum += side->slope[e] * fit->pca.components[(size_t)e * mc + (size_t)m * (size_t)C + (size_t)c];
                got[m] = s->slopes[k] * sum;
            }
            add(t, SW_EVAL_STAGE_ALL_COMPONENTS, q, got, want, M);
        }
    }
}

/* The runtime's synthesis of `level` at `value` (the method's pose, as eval measures it: no
 * foot IK, the feet as the fit leaves them) into *pred; *last is the frame that closes its first
 * cycle. */
static sw_result runtime_cycle(const sw_model *model, const sw_bvh *level, double value, sw_bvh *pred, int *last,
                               sw_error *err) {
    sw_synth_options so = {0};
    so.no_ik = 1;
    so.slope = value;
    so.cycles = 2;
    so.extrapolation = 10.0;
    sw_synth_result res;
    sw_result r = sw_synth(model, level, &so, pred, &res, err);
    if (r != SW_OK) return r;
    *last = (int)lround(res.cycle_duration / level->frame_time);
    if (*last > pred->frame_count - 1) *last = pred->frame_count - 1;
    return SW_OK;
}

/* The runtime's synthesis of `level` at `value`, one cycle sampled at P phases into out (P x C). */
static sw_result runtime_phases(const sw_model *model, const sw_bvh *level, double value, int P, double *out,
                                sw_error *err) {
    sw_bvh pred;
    int last;
    sw_result r = runtime_cycle(model, level, value, &pred, &last, err);
    if (r != SW_OK) return r;
    sw__eval_phase_sample(&pred, 0, last, P, out);
    sw_bvh_free(&pred);
    return SW_OK;
}

/* The left-out person's level walk bound to the model by the runtime; *walk and *info on success. */
static sw_result bind_person(const fold_state *s, sw_walk **walk, sw_walk_info *info, sw_error *err) {
    const person_clips *pc = &s->clips[s->left_out];
    sw_level_cycle cycle;
    sw_result r = sw_level_cycle_from_bvh(&pc->level, NULL, 1.0, &cycle, err);
    if (r != SW_OK) return r;
    sw_walk_desc wd = sw_level_cycle_walk_desc(&cycle);
    *walk = NULL;
    r = sw_walk_create(s->model, &wd, walk);
    sw_level_cycle_free(&cycle);
    if (r != SW_OK) {
        sw__error_set(err, r, sw_derive_cmu_sources[s->left_out].subject, 0, 0, "the runtime cannot bind the level walk");
        return r;
    }
    sw_walk_get_info(*walk, info);
    return SW_OK;
}

/* The model's change at slope k against the person's true change on the reference, through the
 * binding's time map. */
static void person_model_stage(const fold_state *s, sw_eval_stage_table *t, int k, int first, const double *time_map) {
    const person_clips *pc = &s->clips[s->left_out];
    const int M = s->fit->frames, C = s->fit->channels;
    const float *direction = sw_model_direction(s->model, 0);
    double got[SW_EVAL_MAX_FRAMES], want[SW_EVAL_MAX_FRAMES];
    for (int q = 0; q < s->channel_count; q++) {
        int c = s->channels[q];
        for (int m = 0; m < M; m++) {
            got[m] = s->slopes[k] * (double)direction[(size_t)m * (size_t)C + (size_t)c];
            want[m] = change_at(&pc->truth[k], &pc->level, c, first + time_map[m]);
        }
        add(t, SW_EVAL_STAGE_PERSON, q, got, want, M);
    }
}

/* One cycle of a walk and of the walk it changes, each sampled at SW_EVAL_PHASES phases (P x C). */
typedef struct phase_pair {
    const double *changed, *base;
} phase_pair;

/* The runtime's output change (pred from played) against the true change (truth from level),
 * phase by phase. */
static void output_stage(const fold_state *s, sw_eval_stage_table *t, phase_pair output, phase_pair truth) {
    enum { P = SW_EVAL_PHASES };
    const size_t C = (size_t)s->fit->channels;
    double got[SW_EVAL_MAX_FRAMES], want[SW_EVAL_MAX_FRAMES];
    for (int q = 0; q < s->channel_count; q++) {
        int c = s->channels[q];
        for (int p = 0; p < P; p++) {
            got[p] = sw__angle_wrap(output.changed[(size_t)p * C + (size_t)c] - output.base[(size_t)p * C + (size_t)c]);
            want[p] = sw__angle_wrap(truth.changed[(size_t)p * C + (size_t)c] - truth.base[(size_t)p * C + (size_t)c]);
        }
        add(t, SW_EVAL_STAGE_OUTPUT, q, got, want, P);
    }
}

/* The evaluation's view at slope k: the captured walk and its level counterpart, and the
 * prediction (frames 0..pred_last of pred) and the level walk (s->a, aligned by the caller),
 * each DTW-aligned onto the medoid on its own. */
static sw_result eval_view_stage(const fold_state *s, sw_eval_stage_table *t, int k, const sw_bvh *pred, int pred_last,
                                 sw_error *err) {
    const sw_fit *fit = s->fit;
    const int M = fit->frames, C = fit->channels;
    const person_clips *pc = &s->clips[s->left_out];
    int cf, cl;
    double tau[SW_MODEL_MAX_FRAMES];
    sw_result r = representative(&pc->captured[k], &cf, &cl, err);
    if (r == SW_OK) r = eval_align(fit, s->means, &pc->captured[k], cf, cl, s->b, NULL, err);
    if (r == SW_OK) r = eval_align(fit, s->means, &pc->counterpart[k], cf, cl, s->c, tau, err);
    double *pred_aligned = malloc((size_t)M * (size_t)C * sizeof *pred_aligned);
    if (r == SW_OK && !pred_aligned) r = SW_ERROR_OUT_OF_MEMORY;
    if (r == SW_OK) r = eval_align(fit, s->means, pred, 0, pred_last, pred_aligned, NULL, err);
    double got[SW_EVAL_MAX_FRAMES], want[SW_EVAL_MAX_FRAMES];
    for (int q = 0; r == SW_OK && q < s->channel_count; q++) {
        int c = s->channels[q];
        double seen[SW_MODEL_MAX_FRAMES];
        for (int m = 0; m < M; m++) {
            seen[m] = s->b[(size_t)m * (size_t)C + (size_t)c] - s->c[(size_t)m * (size_t)C + (size_t)c];
            /* the true change where the counterpart's alignment puts each reference frame */
            want[m] = change_at(&pc->captured[k], &pc->counterpart[k], c, cf + tau[m]);
            got[m] = pred_aligned[(size_t)m * (size_t)C + (size_t)c] - s->a[(size_t)m * (size_t)C + (size_t)c];
        }
        add(t, SW_EVAL_STAGE_EVAL_CAPTURED, q, seen, want, M);
        add(t, SW_EVAL_STAGE_EVAL_PREDICTED, q, got, seen, M);
    }
    free(pred_aligned);
    return r;
}

/* Stages on the left-out person: the model's change against the person's true change on the
 * reference (through the binding's map), the runtime's output on the person's own phase, and
 * the evaluation's DTW comparison of the captured and of the predicted change. */
static sw_result person_stages(const fold_state *s, sw_eval_stage_table *t, sw_error *err) {
    const sw_fit *fit = s->fit;
    const int C = fit->channels;
    const person_clips *pc = &s->clips[s->left_out];
    int first, last;
    sw_result r = representative(&pc->level, &first, &last, err);
    if (r != SW_OK) return r;
    sw_walk *walk;
    sw_walk_info info;
    if ((r = bind_person(s, &walk, &info, err)) != SW_OK) return r;
    enum { P = SW_EVAL_PHASES };
    double *phases = malloc(4 * P * (size_t)C * sizeof *phases);
    if (!phases) r = SW_ERROR_OUT_OF_MEMORY;
    double *level_ph = phases, *truth_ph = phases + P * (size_t)C, *pred_ph = truth_ph + P * (size_t)C,
           *played_ph = pred_ph + P * (size_t)C;
    if (r == SW_OK) {
        sw__eval_phase_sample(&pc->level, first, last, P, level_ph);
        r = eval_align(fit, s->means, &pc->level, first, last, s->a, NULL, err);
    }
    /* the level walk as the runtime plays it (closed at its seam): the output's change is
     * measured from it, as eval measures the change's shape */
    if (r == SW_OK) r = runtime_phases(s->model, &pc->level, 0.0, P, played_ph, err);
    for (int k = 1; r == SW_OK && k < s->slope_count; k++) {
        person_model_stage(s, t, k, first, info.time_map);
        sw_bvh pred;
        int pred_last;
        r = runtime_cycle(s->model, &pc->level, s->slopes[k], &pred, &pred_last, err);
        if (r != SW_OK) break;
        sw__eval_phase_sample(&pred, 0, pred_last, P, pred_ph);
        sw__eval_phase_sample(&pc->truth[k], first, last, P, truth_ph);
        output_stage(s, t, (phase_pair){pred_ph, played_ph}, (phase_pair){truth_ph, level_ph});
        r = eval_view_stage(s, t, k, &pred, pred_last, err);
        sw_bvh_free(&pred);
    }
    free(phases);
    sw_walk_destroy(walk);
    return r;
}

/* The leg channels the derived set changes: hip, knee and ankle flexion of both legs. */
static int changing_channels(const sw_skeleton *s, int *out, char (*names)[SW_NAME_MAX + 4]) {
    static const char *const joints[6] = {"rThigh", "rShin", "rFoot", "lThigh", "lShin", "lFoot"};
    int n = 0;
    for (int q = 0; q < 6; q++) {
        int j = sw_skeleton_find_joint(s, joints[q]);
        for (int k = 0; j >= 0 && k < s->joints[j].channel_count; k++)
            if (s->joints[j].channels[k] == SW_CHANNEL_XROTATION) {
                out[n] = s->joints[j].first_channel + k;
                snprintf(names[n++], SW_NAME_MAX + 4, "%s.X", joints[q]);
            }
    }
    return n;
}

static sw_result write_subset(const char *work, int left_out, const double *slopes, int slope_count, char *path,
                              size_t size, sw_error *err) {
    if (!sw__path_join(path, size, work, "stages.tsv")) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, work, 0, 0, "the path is too long");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    FILE *f = fopen(path, "w");
    if (!f) {
        sw__error_set(err, SW_ERROR_IO, path, 0, 0, "cannot write the subset manifest");
        return SW_ERROR_IO;
    }
    fprintf(f, "subject\tslope_deg\tpath\n");
    for (int p = 0; p < sw_derive_cmu_source_count; p++)
        for (int k = 0; p != left_out && k < slope_count; k++)
            fprintf(f, "%s\t%g\ts%s_%g.bvh\n", sw_derive_cmu_sources[p].subject, slopes[k],
                    sw_derive_cmu_sources[p].subject, slopes[k]);
    return fclose(f) == 0 ? SW_OK : SW_ERROR_IO;
}

sw_result sw_eval_stages_run(const char *cmu_dir, const char *work_dir, sw_derive_response response, int one_clip,
                             const sw_fit_options *options, sw_eval_stage_table *out, FILE *progress, sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    static const double slopes[] = {0.0, 5.0, 10.0, 15.0, 20.0};
    const int slope_count = (int)(sizeof slopes / sizeof slopes[0]);
    sw_derive_desc d = {0};
    d.cmu_dir = cmu_dir;
    d.response = response;
    sw_derive_source one[SW_EVAL_STAGE_MAX_PEOPLE];
    for (int p = 0; one_clip && p < sw_derive_cmu_source_count && p < SW_EVAL_STAGE_MAX_PEOPLE; p++) {
        one[p] = sw_derive_cmu_sources[p];
        one[p].clip_count = 1;
    }
    if (one_clip) {
        d.sources = one;
        d.source_count = sw_derive_cmu_source_count;
    }
    sw_result r = sw_derive_write_set(&d, work_dir, NULL, err);
    person_clips *clips = calloc((size_t)sw_derive_cmu_source_count, sizeof *clips);
    if (r == SW_OK && !clips) r = SW_ERROR_OUT_OF_MEMORY;
    for (int p = 0; r == SW_OK && p < sw_derive_cmu_source_count; p++)
        r = load_person(cmu_dir, work_dir, p, slopes, slope_count, response, one_clip, &clips[p], err);
    int channels[SW_EVAL_MAX_LEGS];
    if (r == SW_OK) out->channel_count = changing_channels(&clips[0].level.skeleton, channels, out->channel_names);
    for (int p = 0; r == SW_OK && p < sw_derive_cmu_source_count; p++) {
        char manifest[4200];
        r = write_subset(work_dir, p, slopes, slope_count, manifest, sizeof manifest, err);
        sw_fit fit;
        sw_fit_options fo = options ? *options : (sw_fit_options){0};
        fo.progress = NULL;
        if (r == SW_OK) r = sw_fit_run(manifest, &fo, &fit, err);
        if (r != SW_OK) break;
        out->alignment = fit.alignment;
        out->reference = fit.reference_kind;
        out->slope_walks = fit.slope_walks;
        sw_model_data data;
        sw_fit_model_data(&fit, &data);
        sw_model *model = NULL;
        const size_t mc = (size_t)fit.frames * (size_t)fit.channels;
        fold_state s = {&fit, NULL, clips, slopes, slope_count, p, channels, out->channel_count, NULL, NULL, NULL, NULL};
        s.a = malloc(3 * mc * sizeof *s.a);
        s.means = calloc((size_t)fit.channels, sizeof *s.means);
        if (!s.a || !s.means) r = SW_ERROR_OUT_OF_MEMORY;
        if (r == SW_OK) r = sw_model_from_data(&data, NULL, &model, err);
        if (r == SW_OK) {
            s.model = model;
            s.b = s.a + mc;
            s.c = s.b + mc;
            for (size_t e = 0; e < mc; e++) s.means[e % (size_t)fit.channels] += fit.medoid_reference[e] / fit.frames;
            if (progress) fprintf(progress, "stages: without %s\n", sw_derive_cmu_sources[p].subject);
            training_stages(&s, out);
            r = person_stages(&s, out, err);
        }
        sw_model_destroy(model);
        free(s.a);
        free(s.means);
        sw_fit_free(&fit);
    }
    for (int p = 0; clips && p < sw_derive_cmu_source_count; p++) person_clips_free(&clips[p]);
    free(clips);
    for (int st = 0; st < SW_EVAL_STAGE_COUNT; st++)
        for (int q = 0; q < out->channel_count; q++) {
            sw_eval_shape *c = &out->cells[st][q];
            if (c->count) {
                c->r /= c->count;
                c->amplitude /= c->count;
            }
        }
    return r;
}

void sw_eval_stages_print(const sw_eval_stage_table *t, int markdown, FILE *f) {
    fprintf(f, markdown ? "\n| stage |" : "\nalignment %s, %s reference, slope walks %s\n%-30s",
            markdown ? "" : sw_alignment_name(t->alignment), markdown ? "" : sw_fit_reference_name(t->reference),
            markdown ? "" : sw_fit_slope_walks_name(t->slope_walks), markdown ? "" : "stage");
    for (int q = 0; q < t->channel_count; q++) fprintf(f, markdown ? " %s |" : " | %9s", t->channel_names[q]);
    if (markdown) {
        fprintf(f, "\n|---|");
        for (int q = 0; q < t->channel_count; q++) fprintf(f, "---|");
    }
    fputc('\n', f);
    for (int st = 0; st < SW_EVAL_STAGE_COUNT; st++) {
        fprintf(f, markdown ? "| %s |" : "%-30.30s", sw_eval_stage_names[st]);
        for (int q = 0; q < t->channel_count; q++) {
            const sw_eval_shape *c = &t->cells[st][q];
            if (markdown) fprintf(f, " %.2f / %.2f |", c->r, c->amplitude);
            else fprintf(f, " | %4.2f/%4.2f", c->r, c->amplitude);
        }
        fputc('\n', f);
    }
}
