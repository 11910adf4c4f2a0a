/* The fit's step 3 (docs/alignment.md): the reference, every sample's gait events, and every
 * cycle on the reference's timing. Level cycles go through the registration the runtime's
 * binding repeats (src/registration.c); slope cycles either the same way (the paper) or through
 * the same person's level cycle. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "angle.h"
#include "fit/align.h"
#include "fit/reference.h"
#include "io/error_internal.h"
#include "registration.h"

_Static_assert((int)SW_ALIGN_DTW == (int)SW__ALIGN_DTW && (int)SW_ALIGN_EVENTS == (int)SW__ALIGN_EVENTS &&
                   (int)SW_ALIGN_EVENTS_DTW == (int)SW__ALIGN_EVENTS_DTW && (int)SW_ALIGN_LINEAR == (int)SW__ALIGN_LINEAR &&
                   (int)SW_ALIGN_COUNT == (int)SW__ALIGN_COUNT,
               "the offline alignment values are the model file's");
_Static_assert((int)SW_GAIT_EVENT_COUNT == (int)SW__EVENT_COUNT &&
                   (int)SW_GAIT_LEFT_TOE_OFF == (int)SW__EVENT_LEFT_TOE_OFF &&
                   (int)SW_GAIT_LEFT_HEEL_STRIKE == (int)SW__EVENT_LEFT_HEEL_STRIKE &&
                   (int)SW_GAIT_RIGHT_TOE_OFF == (int)SW__EVENT_RIGHT_TOE_OFF,
               "the offline event order is the runtime's");

/* ---- names ------------------------------------------------------------------------------- */

static const char *const alignment_names[] = {"dtw", "events", "events-dtw", "linear"};
static const char *const reference_names[] = {"medoid", "mean"};
static const char *const slope_walk_names[] = {"direct", "own-level", "auto"};
static const char *const cycles_names[] = {"medoid", "mean"};

const char *sw_alignment_name(sw_alignment a) { return (unsigned)a < SW_ALIGN_COUNT ? alignment_names[a] : "?"; }

const char *sw_fit_alignment_name(sw_fit_alignment a) {
    return a >= SW_FIT_ALIGNMENT_DTW && a <= SW_FIT_ALIGNMENT_LINEAR ? alignment_names[a - 1] : "?";
}
const char *sw_fit_reference_name(sw_fit_reference r) {
    return r >= SW_FIT_REFERENCE_MEDOID && r <= SW_FIT_REFERENCE_MEAN ? reference_names[r - 1] : "?";
}
const char *sw_fit_slope_walks_name(sw_fit_slope_walks s) {
    return s >= SW_FIT_SLOPE_WALKS_DIRECT && s <= SW_FIT_SLOPE_WALKS_AUTO ? slope_walk_names[s - 1] : "?";
}

const char *sw_fit_cycles_name(sw_fit_cycles c) {
    return c >= SW_FIT_CYCLES_MEDOID && c <= SW_FIT_CYCLES_MEAN ? cycles_names[c - 1] : "?";
}

/* The 1-based index of name in names[count], or 0. */
static int index_of(const char *name, const char *const *names, int count) {
    for (int i = 0; name && i < count; i++)
        if (strcmp(name, names[i]) == 0) return i + 1;
    return 0;
}

/* name's index in names (1-based, as the enums count after their DEFAULT) into *out. */
#define SW_PARSE_NAME(type, names)                                                     \
    int i = index_of(name, names, (int)(sizeof names / sizeof names[0]));              \
    if (i && out) *out = (type)i;                                                      \
    return i != 0

int sw_fit_alignment_parse(const char *name, sw_fit_alignment *out) { SW_PARSE_NAME(sw_fit_alignment, alignment_names); }
int sw_fit_reference_parse(const char *name, sw_fit_reference *out) { SW_PARSE_NAME(sw_fit_reference, reference_names); }
int sw_fit_cycles_parse(const char *name, sw_fit_cycles *out) { SW_PARSE_NAME(sw_fit_cycles, cycles_names); }
int sw_fit_slope_walks_parse(const char *name, sw_fit_slope_walks *out) {
    SW_PARSE_NAME(sw_fit_slope_walks, slope_walk_names);
}
#undef SW_PARSE_NAME

/* ---- events and one registration --------------------------------------------------------- */

static void read_joint(const void *skeleton, int j, sw__skeleton_joint *out) {
    const sw_joint *joint = &((const sw_skeleton *)skeleton)->joints[j];
    out->parent = joint->parent;
    out->channel_count = joint->channel_count;
    out->first_channel = joint->first_channel;
    out->has_end_site = joint->has_end_site;
    for (int k = 0; k < 3; k++) {
        out->offset[k] = joint->offset[k];
        out->end_site[k] = joint->end_site[k];
    }
    for (int c = 0; c < joint->channel_count; c++) out->channels[c] = (unsigned char)joint->channels[c];
}

static int chain_of(const sw_skeleton *s, int foot, sw__chain *chain) {
    return sw__chain_build(s, read_joint, s->joint_count, foot, chain);
}

int sw__cycle_events(const sw_fit *fit, const double *cycle, int n, double out[SW_GAIT_EVENT_COUNT]) {
    sw__chain right, left;
    if (!chain_of(&fit->skeleton, fit->right_foot, &right) || !chain_of(&fit->skeleton, fit->left_foot, &left))
        return 0;
    double *signal = malloc((size_t)n * sizeof *signal);
    if (!signal) return 0;
    int ok = sw__gait_events_detect(&right, &left, cycle, n, fit->channels, signal, out);
    free(signal);
    return ok;
}

/* The cycle at fractional frame t, clamped to [0, n-1] (periodic: t taken modulo the cycle). */
static void cycle_at(const double *x, int n, int C, double t, int periodic, double *out) {
    const double P = (double)(n - 1);
    if (periodic) t -= P * floor(t / P);
    int i = (int)floor(t);
    if (i < 0) i = 0;
    if (i > n - 2) i = n - 2;
    double f = t - (double)i;
    if (f < 0.0) f = 0.0;
    if (f > 1.0) f = 1.0;
    const double *a = x + (size_t)i * (size_t)C, *b = a + C;
    for (int c = 0; c < C; c++) out[c] = (1.0 - f) * a[c] + f * b[c];
}

static void sample_along(const double *x, int n, int C, const double *tau, int M, int periodic, double *out) {
    for (int m = 0; m < M; m++) cycle_at(x, n, C, tau[m], periodic, out + (size_t)m * (size_t)C);
}

sw_result sw__align_onto(const sw_fit *fit, int method, const double *ref, const double *ref_events,
                         const double *cycle, int n, const double *events, double *tau, double *aligned,
                         double *cost, sw_error *err) {
    const int M = fit->frames, C = fit->channels;
    sw__registration reg = {method, ref, M, C, fit->weights, ref_events, fit->dtw.band, fit->dtw.slope_factor,
                            fit->dtw.max_run, fit->events_band, fit->events_smoothing};
    int W = 0;
    for (int c = 0; c < C; c++) W += fit->weights[c] > 0.0;
    size_t size = sw__registration_work_size(&reg, n, W);
    if (size == 0) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, NULL, 0, 0,
                      "the DTW's run limits cannot stretch %d reference frames onto %d", M, n);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    void *work = malloc(size);
    if (!work) {
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, NULL, 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    int status = sw__register(&reg, cycle, n, events, work, tau, cost);
    free(work);
    if (status != SW__DTW_OK) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, NULL, 0, 0,
                      status == SW__DTW_OVERFLOW ? "the weighted values would overflow the DTW's costs"
                                                 : "no warping path fits the DTW's band and run limits");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    sample_along(cycle, n, C, tau, M, 0, aligned);
    return SW_OK;
}

/* ---- the reference ----------------------------------------------------------------------- */

/* The reference: the medoid among the level walks nearest the mean level walk (fit/reference.h). */
static sw_result choose_reference(sw_fit *fit, double **cycles, const int *frames, sw_error *err) {
    unsigned char *level = malloc((size_t)fit->sample_count);
    if (!level) return SW_ERROR_OUT_OF_MEMORY;
    for (int i = 0; i < fit->sample_count; i++) level[i] = fit->samples[i].value == 0.0;
    sw_result r = sw__fit_choose_reference(cycles, frames, level, fit->sample_count, fit->channels, fit->weights,
                                           &fit->dtw, &fit->reference_sample, err);
    free(level);
    return r;
}

/* Puts every rotation channel of a prepared cycle on the reference's branch (sw_cycle_prepare
 * did this against 0): the rule the runtime's binding applies to a character's cycle
 * (shared/angle.h), so both align the same numbers. */
static void to_reference_branch(const sw_skeleton *s, double *cycle, int frames, const double *reference_means) {
    for (int j = 0; j < s->joint_count; j++) {
        const sw_joint *joint = &s->joints[j];
        for (int k = 0; k < joint->channel_count; k++) {
            if (joint->channels[k] < SW_CHANNEL_XROTATION) continue;
            int c = joint->first_channel + k;
            sw__angles_to_branch(cycle + c, frames, (size_t)s->channel_count, reference_means[c]);
        }
    }
}

/* The mean reference: every level sample registered onto the current reference and averaged,
 * SW_FIT_MEAN_ITERATIONS times. With events the reference's events are the level samples' mean
 * events from the start, so the mean walk has the people's mean timing. scratch: M x C + M. */
static sw_result build_mean_reference(sw_fit *fit, double **cycles, const int *frames, double *scratch,
                                      sw_error *err) {
    const int M = fit->frames, C = fit->channels;
    const size_t mc = (size_t)M * (size_t)C;
    double *aligned = scratch, *tau = scratch + mc, *sum = fit->aligned; /* fit->aligned: free until the end */
    if (fit->alignment == SW_ALIGN_EVENTS || fit->alignment == SW_ALIGN_EVENTS_DTW) {
        int levels = 0;
        double mean[SW_GAIT_EVENT_COUNT] = {0};
        for (int i = 0; i < fit->sample_count; i++) {
            if (fit->samples[i].value != 0.0) continue;
            for (int k = 0; k < SW_GAIT_EVENT_COUNT; k++) mean[k] += fit->events[(size_t)i * SW_GAIT_EVENT_COUNT + (size_t)k];
            levels++;
        }
        for (int k = 0; k < SW_GAIT_EVENT_COUNT; k++) fit->reference_events[k] = mean[k] / levels;
    }
    for (int it = 0; it < SW_FIT_MEAN_ITERATIONS; it++) {
        memset(sum, 0, mc * sizeof *sum);
        int levels = 0;
        for (int i = 0; i < fit->sample_count; i++) {
            if (fit->samples[i].value != 0.0) continue;
            double cost;
            sw_result r = sw__align_onto(fit, fit->alignment, fit->reference, fit->reference_events, cycles[i],
                                         frames[i], fit->events + (size_t)i * SW_GAIT_EVENT_COUNT, tau, aligned, &cost,
                                         err);
            if (r != SW_OK) return r;
            for (size_t e = 0; e < mc; e++) sum[e] += aligned[e];
            levels++;
        }
        for (size_t e = 0; e < mc; e++) fit->reference[e] = sum[e] / levels;
    }
    return SW_OK;
}

/* ---- slope walks through the person's own level walk ------------------------------------- */

/* The weighted channels of the fit, packed once for the own-level search. */
typedef struct weighted {
    int count;
    int *channel;
    double *weight;
} weighted;

/* The sample time of template frame n (fractional, 0..na-1) under a shift and a stretch: the
 * stretch changes the speed of the sample's time by (stretch - base) / base, faster near the
 * template's start and slower at mid-cycle (a sine of the cycle's period), so frame na-1 still
 * reads frame shift + ns-1 and the aligned cycle stays closed. A uniform stretch would open it
 * at the seam, which the runtime's loop plays as a jump. */
static double own_time(double shift, double stretch, double base, double n, int na) {
    const double P = (double)(na - 1), two_pi = 6.283185307179586;
    return shift + n * base + (stretch - base) * P / two_pi * sin(two_pi * n / P);
}

/* The weighted squared distance between a slope cycle read at own_time (periodic) and the
 * template frames n = 0..na-1, over the weighted channels. */
static double shift_distance(const weighted *w, int C, const double *cycle, int ns, const double *template_, int na,
                             double shift, double stretch, int every) {
    const double P = (double)(ns - 1), base = P / (double)(na - 1);
    double total = 0.0;
    for (int n = 0; n < na; n += every) {
        double t = own_time(shift, stretch, base, n, na);
        t -= P * floor(t / P);
        int i = (int)t;
        if (i > ns - 2) i = ns - 2;
        double f = t - (double)i;
        const double *a = cycle + (size_t)i * (size_t)C, *b = a + C, *tp = template_ + (size_t)n * (size_t)C;
        for (int k = 0; k < w->count; k++) {
            int c = w->channel[k];
            double e = a[c] + f * (b[c] - a[c]) - tp[c];
            total += w->weight[k] * e * e;
        }
    }
    return total;
}

/* The phase shift (sample frames) and the stretch that bring a slope cycle closest to its
 * template: a grid of whole frames and stretch steps of SW_FIT_MAX_STRETCH / SW_FIT_STRETCH_STEPS
 * against every third template frame (the poses change little in a frame), then a grid of
 * quarter frames and quarter steps around the best against them all. The first search spans
 * SW_FIT_MAX_SHIFT of the cycle and SW_FIT_MAX_STRETCH of the ratio of the cycles' lengths; a
 * search near the last result (near = 1) spans 3 frames and one step around it. */
static double best_shift(const weighted *w, int C, const double *cycle, int ns, const double *template_, int na,
                         int near, double *shift_io, double *stretch_io) {
    const double base = (double)(ns - 1) / (double)(na - 1), dq = base * SW_FIT_MAX_STRETCH / SW_FIT_STRETCH_STEPS;
    const int steps = near ? 3 : (int)ceil(SW_FIT_MAX_SHIFT * (double)(ns - 1)), qs = near ? 1 : SW_FIT_STRETCH_STEPS;
    const double s0 = near ? round(*shift_io) : 0.0, q0 = near ? *stretch_io : base;
    double best = INFINITY, shift = s0, stretch = q0;
    for (int q = -qs; q <= qs; q++)
        for (int k = -steps; k <= steps; k++) {
            double e = shift_distance(w, C, cycle, ns, template_, na, s0 + k, q0 + q * dq, 3);
            if (e < best) {
                best = e;
                shift = s0 + k;
                stretch = q0 + q * dq;
            }
        }
    const double coarse_shift = shift, coarse_stretch = stretch;
    best = INFINITY;
    for (int q = -2; q <= 2; q++)
        for (int k = -4; k <= 4; k++) {
            double e =
                shift_distance(w, C, cycle, ns, template_, na, coarse_shift + 0.25 * k, coarse_stretch + 0.25 * q * dq, 1);
            if (e < best) {
                best = e;
                shift = coarse_shift + 0.25 * k;
                stretch = coarse_stretch + 0.25 * q * dq;
            }
        }
    *shift_io = shift;
    *stretch_io = stretch;
    return best;
}

/* 1 when sample i is a slope walk registered through its own level walk: always under
 * own-level, under auto when its heel strikes were detected (a known contact has no phase
 * error for the shift to correct, and the least-squares shift would move some of the slope's
 * change of pose into time instead, docs/alignment.md). */
static int through_own_level(const sw_fit *fit, int i) {
    if (fit->samples[i].value == 0.0) return 0;
    return fit->slope_walks == SW_FIT_SLOPE_WALKS_OWN_LEVEL ||
           (fit->slope_walks == SW_FIT_SLOPE_WALKS_AUTO && !fit->samples[i].known_contacts);
}

/* The level sample of each sample's person. */
static int level_of(const sw_fit *fit, int i) {
    for (int l = 0; l < fit->sample_count; l++)
        if (fit->samples[l].value == 0.0 && fit->samples[l].person == fit->samples[i].person) return l;
    return -1;
}

/* Every slope sample onto its person's level sample: the template is the level cycle plus the
 * current mean change at the sample's value (on the level cycle's own frames, read through its
 * map), the alignment a phase shift and the ratio of the cycles' lengths, composed with the
 * level sample's map. The change is re-estimated from the result, SW_FIT_OWN_LEVEL_ITERATIONS
 * times. fit->aligned and time_maps hold the level samples' registrations on entry. */
static sw_result align_through_own_level(sw_fit *fit, double **cycles, const int *frames, sw_error *err) {
    const int M = fit->frames, C = fit->channels, S = fit->sample_count;
    const size_t mc = (size_t)M * (size_t)C;
    int max_frames = 0;
    for (int i = 0; i < S; i++) max_frames = frames[i] > max_frames ? frames[i] : max_frames;
    double *change = calloc((size_t)S * mc, sizeof *change); /* per sample: the mean change at its value */
    double *template_ = malloc((size_t)max_frames * (size_t)C * sizeof *template_);
    double *row = malloc((size_t)C * sizeof *row);
    int *count = calloc((size_t)S, sizeof *count);
    weighted w = {0, malloc((size_t)C * sizeof(int)), malloc((size_t)C * sizeof(double))};
    const int ok = change && template_ && row && count && w.channel && w.weight;
    if (!ok) sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, NULL, 0, 0, "out of memory");
    for (int c = 0; ok && c < C; c++)
        if (fit->weights[c] > 0.0) {
            w.channel[w.count] = c;
            w.weight[w.count++] = fit->weights[c];
        }
    for (int it = 0; ok && it < SW_FIT_OWN_LEVEL_ITERATIONS; it++) {
        for (int i = 0; i < S; i++) {
            if (!through_own_level(fit, i)) continue;
            int l = level_of(fit, i), na = frames[l], ns = frames[i];
            const double *tau_a = fit->time_maps + (size_t)l * (size_t)M;
            const double *level = cycles[l], *delta = change + (size_t)i * mc;
            for (int n = 0; n < na; n++) {
                double r = sw_time_map_invert(tau_a, M, (double)n);
                cycle_at(delta, M, C, r, 0, row);
                for (int c = 0; c < C; c++)
                    template_[(size_t)n * (size_t)C + (size_t)c] = level[(size_t)n * (size_t)C + (size_t)c] + row[c];
            }
            double shift = fit->samples[i].shift, stretch = fit->samples[i].stretch;
            double distance = best_shift(&w, C, cycles[i], ns, template_, na, it > 0, &shift, &stretch);
            double *tau = fit->time_maps + (size_t)i * (size_t)M;
            for (int m = 0; m < M; m++) tau[m] = own_time(shift, stretch, (double)(ns - 1) / (na - 1), tau_a[m], na);
            sample_along(cycles[i], ns, C, tau, M, 1, fit->aligned + (size_t)i * mc);
            fit->samples[i].shift = shift;
            fit->samples[i].stretch = stretch;
            fit->samples[i].dtw_cost = distance / na;
        }
        /* the change at each value: the mean over its people of (slope - own level), aligned */
        memset(change, 0, (size_t)S * mc * sizeof *change);
        memset(count, 0, (size_t)S * sizeof *count);
        for (int i = 0; i < S; i++) {
            if (fit->samples[i].value == 0.0) continue;
            const double *a = fit->aligned + (size_t)i * mc, *b = fit->aligned + (size_t)level_of(fit, i) * mc;
            for (int k = 0; k < S; k++) {
                if (fit->samples[k].value != fit->samples[i].value) continue;
                double *d = change + (size_t)k * mc;
                for (size_t e = 0; e < mc; e++) d[e] += a[e] - b[e];
                count[k]++;
            }
        }
        for (int k = 0; k < S; k++)
            for (size_t e = 0; count[k] && e < mc; e++) change[(size_t)k * mc + e] /= count[k];
    }
    free(change);
    free(template_);
    free(row);
    free(count);
    free(w.channel);
    free(w.weight);
    return ok ? SW_OK : SW_ERROR_OUT_OF_MEMORY;
}

/* ---- step 3 ------------------------------------------------------------------------------ */

static sw_result with_file(sw_error *err, sw_result r, const char *file) {
    if (r != SW_OK && err && !err->file[0]) snprintf(err->file, sizeof err->file, "%s", file);
    return r;
}

sw_result sw__fit_align(sw_fit *fit, double **cycles, const int *frames, sw_error *err) {
    const int M = fit->frames, C = fit->channels, S = fit->sample_count;
    const size_t mc = (size_t)M * (size_t)C;
    const int on_events = fit->alignment == SW_ALIGN_EVENTS || fit->alignment == SW_ALIGN_EVENTS_DTW;
    sw_result r = choose_reference(fit, cycles, frames, err);
    if (r != SW_OK) return r;
    fit->reference = malloc(mc * sizeof *fit->reference);
    fit->medoid_reference = malloc(mc * sizeof *fit->medoid_reference);
    fit->aligned = malloc((size_t)S * mc * sizeof *fit->aligned);
    fit->time_maps = malloc((size_t)S * (size_t)M * sizeof *fit->time_maps);
    fit->events = calloc((size_t)S * SW_GAIT_EVENT_COUNT, sizeof *fit->events);
    double *means = calloc((size_t)C, sizeof *means), *scratch = malloc((mc + (size_t)M) * sizeof *scratch);
    if (!fit->reference || !fit->medoid_reference || !fit->aligned || !fit->time_maps || !fit->events || !means ||
        !scratch) {
        free(means);
        free(scratch);
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, NULL, 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    const int ref = fit->reference_sample;
    sw_resample_cycle(cycles[ref], frames[ref], C, M, fit->medoid_reference);
    memcpy(fit->reference, fit->medoid_reference, mc * sizeof *fit->reference);
    for (int f = 0; f < M; f++)
        for (int c = 0; c < C; c++) means[c] += fit->reference[(size_t)f * (size_t)C + (size_t)c] / M;
    fit->has_events = 1;
    for (int i = 0; i < S; i++) {
        to_reference_branch(&fit->skeleton, cycles[i], frames[i], means);
        int found = sw__cycle_events(fit, cycles[i], frames[i], fit->events + (size_t)i * SW_GAIT_EVENT_COUNT);
        /* a slope walk aligned through its own level walk is registered without its events */
        if (through_own_level(fit, i)) continue;
        if (!found && on_events) {
            sw__error_set(err, SW_ERROR_GAIT_EVENTS, fit->samples[i].path, 0, 0,
                          "the cycle's gait events (toe-offs, left heel strike) are not in walking order; "
                          "fit it with --alignment dtw");
            r = SW_ERROR_GAIT_EVENTS;
            break;
        }
        fit->has_events &= found;
    }
    if (r == SW_OK) {
        memcpy(fit->reference_events, fit->events + (size_t)ref * SW_GAIT_EVENT_COUNT, sizeof fit->reference_events);
        if (fit->reference_kind == SW_FIT_REFERENCE_MEAN) {
            r = build_mean_reference(fit, cycles, frames, scratch, err);
            /* under DTW the mean walk's own events, found like any cycle's */
            if (r == SW_OK && !on_events && fit->has_events)
                fit->has_events = sw__cycle_events(fit, fit->reference, M, fit->reference_events);
        }
    }
    /* level samples (and, the paper's way, slope samples) by the registration binding repeats */
    for (int i = 0; r == SW_OK && i < S; i++) {
        if (through_own_level(fit, i)) continue;
        r = sw__align_onto(fit, fit->alignment, fit->reference, fit->reference_events, cycles[i], frames[i],
                           fit->events + (size_t)i * SW_GAIT_EVENT_COUNT, fit->time_maps + (size_t)i * (size_t)M,
                           fit->aligned + (size_t)i * mc, &fit->samples[i].dtw_cost, err);
        r = with_file(err, r, fit->samples[i].path);
    }
    int own_level = 0;
    for (int i = 0; i < S; i++) own_level |= through_own_level(fit, i);
    if (r == SW_OK && own_level) r = align_through_own_level(fit, cycles, frames, err);
    free(means);
    free(scratch);
    return r;
}
