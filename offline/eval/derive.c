/* Slope walks derived from real level walks (docs/evaluation.md, "The CMU-derived set"): the
 * evaluation's stand-in for a captured slope set on the CMU skeleton. */

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/convert.h"
#include "slopewalk/offline/derive.h"
#include "slopewalk/offline/motion.h"
#include "angle.h"
#include "io/error_internal.h"
#include "io/atomic_file.h"
#include "io/fs.h"

const sw_derive_source sw_derive_cmu_sources[] = {
    {"35", 4, {"35_01", "35_02", "35_03", "35_28"}},
    {"37", 1, {"37_01"}},
    {"38", 2, {"38_01", "38_02"}},
    {"39", 3, {"39_07", "39_08", "39_10"}},
};
const int sw_derive_cmu_source_count = (int)(sizeof sw_derive_cmu_sources / sizeof sw_derive_cmu_sources[0]);

static const double default_slopes[] = {0.0, 5.0, 10.0, 15.0, 20.0};

void sw_derive_gains_of(const char *subject, sw_derive_gains *out) {
    uint64_t h = 1469598103934665603u; /* FNV-1a */
    for (const char *p = subject ? subject : ""; *p; p++) h = (h ^ (unsigned char)*p) * 1099511628211u;
    double g[5];
    for (int i = 0; i < 5; i++) g[i] = 0.7 + 0.6 * (double)((h >> (8 * i)) & 0xff) / 255.0;
    *out = (sw_derive_gains){g[0], g[1], g[2], g[3], g[4]};
}

/* Phase in [0, 1) of frame f between a leg's contacts; outside them the nearest cycle's
 * length continues the count. */
static double phase_of(int f, const int *contacts, int count) {
    int i = 0;
    while (i + 2 < count && f >= contacts[i + 1]) i++;
    double period = contacts[i + 1] - contacts[i];
    double p = (f - contacts[i]) / period;
    return p - floor(p);
}

/* Shapes over a leg's own phase, each 0 to 1 and smooth at its edges: cos^2 bumps of a given
 * half-width around a centre (measured round the cycle), and the late-swing bump of the
 * documented set, sin^2 over 60-100 % of the cycle. */
static double bump(double phase, double centre, double half_width) {
    const double pi = 3.14159265358979323846;
    double d = fabs(phase - centre);
    if (d > 0.5) d = 1.0 - d;
    return d < half_width ? pow(cos(pi * d / (2.0 * half_width)), 2) : 0.0;
}

static double late_swing_bump(double phase) {
    const double pi = 3.14159265358979323846;
    return phase >= 0.6 ? pow(sin(pi * (phase - 0.6) / 0.4), 2) : 0.0;
}

/* Degrees per degree of slope at gain 1 of one joint: a constant plus four shapes. */
typedef struct derive_shape {
    double base, contact, late_swing, mid_stance, early_swing;
} derive_shape;

typedef struct derive_response {
    derive_shape hip, knee, ankle; /* flexion, flexion, dorsiflexion */
    double trunk, cycle;
} derive_response;

static const derive_response responses[SW_DERIVE_RESPONSE_COUNT] = {
    /* contact and late swing (docs/evaluation.md, "The CMU-derived set") */
    {{SW_DERIVE_HIP_BASE, SW_DERIVE_HIP_CONTACT, SW_DERIVE_HIP_SWING, 0, 0},
     {SW_DERIVE_KNEE_BASE, SW_DERIVE_KNEE_CONTACT, SW_DERIVE_KNEE_SWING, 0, 0},
     {SW_DERIVE_ANKLE_BASE, 0, SW_DERIVE_ANKLE_SWING, 0, 0},
     SW_DERIVE_TRUNK,
     SW_DERIVE_CYCLE},
    /* mid-stance and early swing, the knee's share larger, the ankle's at mid-stance */
    {{0.20, 0, 0, 0.50, 0.20}, {0.05, 0, 0, 0.40, 0.90}, {0.10, 0, 0, 0.45, 0}, 0.45, 0.004},
};

static double shape_at(const derive_shape *s, double phase) {
    return s->base + s->contact * bump(phase, 0.0, 0.15) + s->late_swing * late_swing_bump(phase) +
           s->mid_stance * bump(phase, 0.30, 0.15) + s->early_swing * bump(phase, 0.70, 0.12);
}

static int x_rotation_channel(const sw_skeleton *s, const char *joint) {
    int j = sw_skeleton_find_joint(s, joint);
    if (j < 0) return -1;
    for (int c = 0; c < s->joints[j].channel_count; c++)
        if (s->joints[j].channels[c] == SW_CHANNEL_XROTATION) return s->joints[j].first_channel + c;
    return -1;
}

/* The slope-proportional, phase-dependent offsets of `resp` on hip and knee flexion, ankle
 * dorsiflexion and trunk lean, applied in place to frames w0.. of v (N x C). ch: the Xrotation
 * channels of rThigh, rShin, rFoot, lThigh, lShin, lFoot, abdomen. */
static void offset_joints(double *v, int N, int C, int w0, const int ch[7], const sw_gait *gait,
                          const sw_derive_gains *g, const derive_response *resp, double th) {
    for (int f = w0; f < N; f++) {
        double *row = v + (size_t)f * (size_t)C;
        for (int leg = 0; leg < 2; leg++) {
            double p = phase_of(f, gait->contacts, gait->contact_count);
            if (leg == 1) /* the left leg's own phase, or half a cycle after the right one */
                p = gait->left_contact_count >= 2 ? phase_of(f, gait->left_contacts, gait->left_contact_count)
                                                  : fmod(p + 0.5, 1.0);
            row[ch[3 * leg + 0]] -= th * g->hip * shape_at(&resp->hip, p);
            row[ch[3 * leg + 1]] += th * g->knee * shape_at(&resp->knee, p);
            row[ch[3 * leg + 2]] -= th * g->ankle * shape_at(&resp->ankle, p);
        }
        row[ch[6]] += th * g->trunk * resp->trunk;
    }
}

/* Longer cycles: frames w0.. of v (N x C) resampled by `stretch` into out's frames w0.. (the
 * root's positions too, so the stride is kept and the speed falls), angles interpolated the
 * short way round; frames before w0 copied. out holds w0 + walk_out frames. */
static void stretch_walk(const sw_skeleton *s, const double *v, int N, int w0, double stretch, int walk_out,
                         sw_bvh *out) {
    const int C = s->channel_count, walk = N - w0;
    memcpy(out->values, v, (size_t)w0 * (size_t)C * sizeof *v);
    for (int i = 0; i < walk_out; i++) {
        double t = i / stretch;
        if (t > walk - 1) t = walk - 1;
        int a = (int)floor(t), b = a + 1 < walk ? a + 1 : a;
        double u = t - a;
        const double *ra = v + (size_t)(w0 + a) * (size_t)C, *rb = v + (size_t)(w0 + b) * (size_t)C;
        double *o = out->values + (size_t)(w0 + i) * (size_t)C;
        for (int j = 0; j < s->joint_count; j++) {
            const sw_joint *joint = &s->joints[j];
            for (int k = 0; k < joint->channel_count; k++) {
                int c = joint->first_channel + k;
                double d = rb[c] - ra[c];
                if (joint->channels[k] >= SW_CHANNEL_XROTATION) d = sw__angle_wrap(d);
                o[c] = u == 0.0 ? ra[c] : ra[c] + u * d; /* exact frames stay exact (and -0 stays -0) */
            }
        }
    }
}

sw_result sw_derive_walk(const sw_bvh *level, const char *subject, double slope_deg, sw_bvh *out, sw_error *err) {
    return sw_derive_walk_with(level, subject, slope_deg, NULL, out, err);
}

sw_result sw_derive_walk_with(const sw_bvh *level, const char *subject, double slope_deg, const sw_derive_options *options,
                              sw_bvh *out, sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    sw_derive_options opt = options ? *options : (sw_derive_options){0};
    if (!level || !subject || !isfinite(slope_deg) || fabs(slope_deg) > 45 || (unsigned)opt.response >= SW_DERIVE_RESPONSE_COUNT) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, subject ? subject : "", 0, 0,
                      "derive: needs a level walk, a subject, a slope within +-45 degrees and a known response");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    const derive_response *resp = &responses[opt.response];
    const sw_skeleton *s = &level->skeleton;
    /* Signs on the CMU skeleton (checked on its walks, docs/evaluation.md): flexion is -X at
     * the thigh, +X at the shin; dorsiflexion -X at the foot; forward lean +X at the abdomen. */
    static const char *const names[7] = {"rThigh", "rShin", "rFoot", "lThigh", "lShin", "lFoot", "abdomen"};
    int ch[7];
    for (int k = 0; k < 7; k++)
        if ((ch[k] = x_rotation_channel(s, names[k])) < 0) {
            sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, subject, 0, 0,
                          "derive: the transform is defined on the CMU skeleton, and this one has no '%s' "
                          "with an Xrotation channel",
                          names[k]);
            return SW_ERROR_INVALID_ARGUMENT;
        }
    sw_gait gait;
    sw_cycle_options co = {NULL, NULL, 0, subject};
    sw_result r = sw_gait_find(level, &co, &gait, err);
    if (r != SW_OK) return r;

    const int C = s->channel_count, N = level->frame_count, w0 = gait.first_frame;
    double *v = malloc((size_t)N * (size_t)C * sizeof *v);
    if (!v) {
        sw_gait_free(&gait);
        return SW_ERROR_OUT_OF_MEMORY;
    }
    memcpy(v, level->values, (size_t)N * (size_t)C * sizeof *v);
    sw_derive_gains g;
    sw_derive_gains_of(subject, &g);
    offset_joints(v, N, C, w0, ch, &gait, &g, resp, opt.timing_only ? 0.0 : slope_deg);
    sw_gait_free(&gait);

    double stretch = opt.keep_timing ? 1.0 : 1.0 + resp->cycle * g.cycle * slope_deg;
    int walk_out = 1 + (int)lround((N - w0 - 1) * stretch);
    r = sw_bvh_create(s, w0 + walk_out, level->frame_time, out);
    if (r != SW_OK) {
        free(v);
        sw__error_set(err, r, subject, 0, 0, "derive: out of memory");
        return r;
    }
    stretch_walk(s, v, N, w0, stretch, walk_out, out);
    free(v);
    return SW_OK;
}

/* Reads CMU_DIR/<clip>.bvh, derives it at `slope` with `options`, writes OUT_DIR/<name>. */
static sw_result write_one(const sw_derive_desc *d, const char *clip, const char *subject, double slope,
                           const sw_derive_options *options, const char *out_dir, const char *name, int *out_frames,
                           sw_error *err) {
    char path[4096], file[128];
    snprintf(file, sizeof file, "%s.bvh", clip);
    if (!sw__path_join(path, sizeof path, d->cmu_dir, file)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, d->cmu_dir, 0, 0, "the path is too long");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    sw_bvh in, walk;
    sw_result r = sw_bvh_read_file_oriented(path, NULL, SW_UP_UNKNOWN, &in, NULL, err);
    if (r != SW_OK) return r;
    r = sw_derive_walk_with(&in, subject, slope, options, &walk, err);
    sw_bvh_free(&in);
    if (r != SW_OK) return r;
    if (!sw__path_join(path, sizeof path, out_dir, name)) {
        sw_bvh_free(&walk);
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, out_dir, 0, 0, "the path is too long");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    r = sw_bvh_write_file(&walk, path, NULL, err);
    *out_frames = walk.frame_count;
    sw_bvh_free(&walk);
    return r;
}

static sw_result write_set(const sw_derive_desc *d, const double *slopes, int slope_count,
                           const sw_derive_source *sources, int source_count, const char *out_dir, FILE *progress,
                           FILE *manifest, FILE *truth, sw_error *err) {
    char name[128];
    sw_derive_options derived = {d->response, 0}, kept = {d->response, 1};
    for (int p = 0; p < source_count; p++) {
        const sw_derive_source *src = &sources[p];
        int k = 0;
        for (int i = 0; i < slope_count; i++) {
            const char *clip = src->clips[slopes[i] == 0.0 ? 0 : (++k) % src->clip_count];
            int frames = 0;
            snprintf(name, sizeof name, "s%s_%g.bvh", src->subject, slopes[i]);
            sw_result r = write_one(d, clip, src->subject, slopes[i], &derived, out_dir, name, &frames, err);
            if (r != SW_OK) return r;
            fprintf(manifest, "# %s at %g deg: derived from %s.bvh\n%s\t%g\t%s\n", src->subject, slopes[i], clip,
                    src->subject, slopes[i], name);
            if (progress) fprintf(progress, "wrote %s/%s (%d frames, from %s.bvh)\n", out_dir, name, frames, clip);
            if (!truth || slopes[i] == 0.0) continue;
            snprintf(name, sizeof name, "s%s_%g_truth.bvh", src->subject, slopes[i]);
            r = write_one(d, src->clips[0], src->subject, slopes[i], &kept, out_dir, name, &frames, err);
            if (r != SW_OK) return r;
            fprintf(truth, "%s\t%g\t%s\n", src->subject, slopes[i], name);
        }
    }
    return SW_OK;
}

sw_result sw_derive_write_set(const sw_derive_desc *desc, const char *out_dir, FILE *progress, sw_error *err) {
    sw__error_clear(err);
    if (!desc || !desc->cmu_dir || !out_dir) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "", 0, 0, "derive: needs the CMU folder and an output folder");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    const double *slopes = desc->slope_count ? desc->slopes : default_slopes;
    int slope_count = desc->slope_count ? desc->slope_count : (int)(sizeof default_slopes / sizeof default_slopes[0]);
    const sw_derive_source *sources = desc->source_count ? desc->sources : sw_derive_cmu_sources;
    int source_count = desc->source_count ? desc->source_count : sw_derive_cmu_source_count;
    int level = 0, ok = slopes && sources && slope_count > 0 && source_count > 0;
    for (int i = 0; ok && i < slope_count; i++) {
        ok = isfinite(slopes[i]) && fabs(slopes[i]) <= 45;
        level |= slopes[i] == 0.0;
    }
    for (int p = 0; ok && p < source_count; p++)
        ok = sources[p].subject && sources[p].clip_count >= 1 && sources[p].clip_count <= SW_DERIVE_MAX_CLIPS;
    if (!ok || !level) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, out_dir, 0, 0,
                      "derive: slopes within +-45 degrees including 0, and people with 1 to %d clips each",
                      SW_DERIVE_MAX_CLIPS);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    sw_result r = sw__mkdir_p(out_dir, err);
    if (r != SW_OK) return r;
    char path[4096], truth_path[4096];
    if (!sw__path_join(path, sizeof path, out_dir, "manifest.tsv") ||
        !sw__path_join(truth_path, sizeof truth_path, out_dir, "truth.tsv")) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, out_dir, 0, 0, "the path is too long");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    /* The manifest goes first and comes back last: a directory with one holds a whole set
     * (and its truth walks, when asked for). */
    r = sw__remove_if_present(path, err);
    if (r == SW_OK && desc->write_truth) r = sw__remove_if_present(truth_path, err);
    if (r != SW_OK) return r;
    sw__text_file manifest, truth = {0};
    if (!sw__text_open(&manifest, err)) return SW_ERROR_OUT_OF_MEMORY;
    if (desc->write_truth && !sw__text_open(&truth, err)) {
        sw__text_discard(&manifest);
        return SW_ERROR_OUT_OF_MEMORY;
    }
    fprintf(manifest.f, "# Slope walks DERIVED from real CMU level walks (docs/evaluation.md), not captured.\n"
                        "subject\tslope_deg\tpath\n");
    if (truth.f)
        fprintf(truth.f, "# What a perfect method predicts from each person's level walk (docs/evaluation.md).\n"
                         "subject\tslope_deg\tpath\n");
    r = write_set(desc, slopes, slope_count, sources, source_count, out_dir, progress, manifest.f, truth.f, err);
    if (desc->write_truth) r = sw__text_commit(&truth, truth_path, r, err);
    return sw__text_commit(&manifest, path, r, err);
}
