/* The fit: from a manifest of walks to the slope components and lines (docs/fit.md).
 * Each step is a module of its own; this file only runs them in order and keeps the
 * results the model, the report and the tool need. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/convert.h"
#include "slopewalk/offline/fit.h"
#include "fit/align.h"
#include "fit/clip_cycle.h"
#include "fit/fit_stats.h"
#include "io/error_internal.h"
#include "registration.h"

#define PROGRESS(fit_options, ...)                                            \
    do {                                                                      \
        if ((fit_options)->progress) fprintf((fit_options)->progress, __VA_ARGS__); \
    } while (0)

void sw_fit_free(sw_fit *fit) {
    if (!fit) return;
    sw_manifest_free(&fit->manifest);
    free(fit->people);
    free(fit->samples);
    sw_skeleton_free(&fit->skeleton);
    free(fit->reference);
    free(fit->weights);
    free(fit->aligned);
    free(fit->time_maps);
    free(fit->events);
    free(fit->medoid_reference);
    free(fit->ranges);
    sw_pca_free(&fit->pca);
    for (int s = 0; s < 2; s++) {
        free(fit->sides[s].average_scores);
        free(fit->sides[s].r);
        free(fit->sides[s].intercept);
        free(fit->sides[s].slope);
        free(fit->sides[s].selected);
        free(fit->sides[s].selected_components);
        free(fit->sides[s].selected_r);
        free(fit->sides[s].selected_intercept);
        free(fit->sides[s].selected_slope);
    }
    memset(fit, 0, sizeof *fit);
}

static sw_result fail(sw_fit *fit, sw_error *err, sw_result r, const char *file, const char *message) {
    sw__error_set(err, r, file, 0, 0, "%s", message);
    sw_fit_free(fit);
    return r;
}

/* The first difference between two skeletons' topologies, or 0 when they match. */
static int skeleton_differs(const sw_skeleton *a, const sw_skeleton *b, char *why, size_t size) {
    int n = a->joint_count < b->joint_count ? a->joint_count : b->joint_count;
    for (int j = 0; j < n; j++) {
        const sw_joint *x = &a->joints[j], *y = &b->joints[j];
        if (strcmp(x->name, y->name) != 0) {
            snprintf(why, size, "joint %d is '%s' where the common skeleton has '%s'", j, y->name, x->name);
            return 1;
        }
        if (x->parent != y->parent) {
            snprintf(why, size, "joint '%s' has parent '%s' where the common skeleton has '%s'", y->name,
                     y->parent >= 0 ? b->joints[y->parent].name : "-", x->parent >= 0 ? a->joints[x->parent].name : "-");
            return 1;
        }
        if (x->channel_count != y->channel_count ||
            memcmp(x->channels, y->channels, (size_t)x->channel_count * sizeof x->channels[0]) != 0) {
            snprintf(why, size, "joint '%s' has another channel layout than the common skeleton", y->name);
            return 1;
        }
    }
    if (a->joint_count != b->joint_count) {
        snprintf(why, size, "it has %d joints, the common skeleton %d", b->joint_count, a->joint_count);
        return 1;
    }
    return 0;
}


/* "JOINT=W,JOINT=W": W on the named joints' rotation channels, 0 elsewhere. */
static sw_result parse_weights(const sw_skeleton *s, const char *spec, double *out, sw_error *err) {
    memset(out, 0, (size_t)s->channel_count * sizeof *out);
    char buf[4096];
    if (strlen(spec) >= sizeof buf) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "--weights", 0, 0, "the weights list is too long");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    strcpy(buf, spec);
    int any = 0;
    for (char *item = buf; item && *item;) {
        char *comma = strchr(item, ',');
        if (comma) *comma = '\0';
        char *eq = strrchr(item, '=');
        char *end = NULL;
        double w = eq ? strtod(eq + 1, &end) : (double)NAN;
        if (!eq || end == eq + 1 || *end != '\0' || !isfinite(w) || w < 0) {
            sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "--weights", 0, 0,
                          "'%s' is not JOINT=WEIGHT with a weight >= 0", item);
            return SW_ERROR_INVALID_ARGUMENT;
        }
        *eq = '\0';
        int j = sw_skeleton_find_joint(s, item);
        if (j < 0) {
            sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "--weights", 0, 0, "the skeleton has no joint '%s'", item);
            return SW_ERROR_INVALID_ARGUMENT;
        }
        const sw_joint *joint = &s->joints[j];
        for (int c = 0; c < joint->channel_count; c++)
            if (joint->channels[c] >= SW_CHANNEL_XROTATION) {
                out[joint->first_channel + c] = w;
                any |= w > 0;
            }
        item = comma ? comma + 1 : NULL;
    }
    if (!any) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "--weights", 0, 0, "every weight is 0: DTW needs at least one");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    return SW_OK;
}

/* A manifest row as a (subject, index) pair, so that qsort needs no context. */
typedef struct subject_row {
    const char *subject;
    int row;
} subject_row;

static int by_subject_then_row(const void *a, const void *b) {
    const subject_row *x = a, *y = b;
    int c = strcmp(x->subject, y->subject);
    return c ? c : (x->row > y->row) - (x->row < y->row);
}

static int by_row(const void *a, const void *b) {
    const subject_row *x = a, *y = b;
    return (x->row > y->row) - (x->row < y->row);
}

static int by_value(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The people in order of first appearance into fit->people, each row's person into
 * fit->samples[i].person, and whether each person has a level walk (level[p]); O(rows log
 * rows) by sorting. */
static sw_result find_people(sw_fit *fit, unsigned char *level) {
    const sw_manifest *m = &fit->manifest;
    subject_row *rows = malloc((size_t)m->row_count * sizeof *rows);
    subject_row *firsts = malloc((size_t)m->row_count * sizeof *firsts); /* one per person */
    if (!rows || !firsts) {
        free(rows);
        free(firsts);
        return SW_ERROR_OUT_OF_MEMORY;
    }
    for (int i = 0; i < m->row_count; i++) rows[i] = (subject_row){m->rows[i].subject, i};
    qsort(rows, (size_t)m->row_count, sizeof *rows, by_subject_then_row);
    int people = 0;
    for (int i = 0; i < m->row_count; i++)
        if (i == 0 || strcmp(rows[i].subject, rows[i - 1].subject) != 0) firsts[people++] = rows[i];
    qsort(firsts, (size_t)people, sizeof *firsts, by_row); /* person p: the p-th to appear */
    for (int p = 0; p < people; p++) {
        snprintf(fit->people[p], SW_NAME_MAX, "%s", firsts[p].subject);
        firsts[p].row = p; /* from here on: the person's index */
    }
    qsort(firsts, (size_t)people, sizeof *firsts, by_subject_then_row); /* by subject again */
    memset(level, 0, (size_t)people);
    for (int i = 0, g = -1; i < m->row_count; i++) {
        if (i == 0 || strcmp(rows[i].subject, rows[i - 1].subject) != 0) g++;
        int p = firsts[g].row;
        fit->samples[rows[i].row].person = p;
        level[p] |= m->rows[rows[i].row].value == 0.0;
    }
    fit->person_count = people;
    free(rows);
    free(firsts);
    return SW_OK;
}

/* How many distinct values the manifest has (== on doubles: -0 and 0 are one). */
static int distinct_values(const sw_manifest *m, double *scratch) {
    for (int i = 0; i < m->row_count; i++) scratch[i] = m->rows[i].value;
    qsort(scratch, (size_t)m->row_count, sizeof *scratch, by_value);
    int values = 0;
    for (int i = 0; i < m->row_count; i++) values += i == 0 || scratch[i] != scratch[i - 1];
    return values;
}

/* Checks the manifest's design: >= 2 people, >= 2 values, a level walk for each person. */
static sw_result check_design(sw_fit *fit, const char *manifest_path, sw_error *err) {
    const sw_manifest *m = &fit->manifest;
    fit->people = calloc((size_t)m->row_count, sizeof *fit->people);
    unsigned char *level = malloc((size_t)m->row_count);
    double *scratch = malloc((size_t)m->row_count * sizeof *scratch);
    sw_result r = fit->people && level && scratch ? find_people(fit, level) : SW_ERROR_OUT_OF_MEMORY;
    int values = r == SW_OK ? distinct_values(m, scratch) : 0;
    free(scratch);
    char count[32];
    if (r != SW_OK) {
        /* out of memory: said by the caller */
    } else if (fit->person_count < 2) {
        snprintf(count, sizeof count, "%d", fit->person_count);
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, manifest_path, 0, 0,
                      "the manifest lists %s person; the fit needs at least 2 to tell people from %s", count,
                      m->parameter);
        r = SW_ERROR_INVALID_ARGUMENT;
    } else if (values < 2) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, manifest_path, 0, 0,
                      "the manifest has only one value of %s; the fit needs at least 2", m->parameter);
        r = SW_ERROR_INVALID_ARGUMENT;
    } else {
        for (int p = 0; p < fit->person_count; p++) {
            if (level[p]) continue;
            sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, manifest_path, 0, 0,
                          "%s has no level walk (%s = 0); every person needs one, it is what the others are compared with",
                          fit->people[p], m->parameter);
            r = SW_ERROR_INVALID_ARGUMENT;
            break;
        }
    }
    free(level);
    return r;
}

/* A joint at or below `foot`. */
static int below(const sw_skeleton *s, int j, int foot) {
    for (; j >= 0; j = s->joints[j].parent)
        if (j == foot) return 1;
    return 0;
}

/* sample->floor (see sw_fit_sample) of a prepared cycle, by forward kinematics. */
static sw_result sample_floor(const sw_fit *fit, const double *cycle, int frames, const int feet[2],
                              sw_fit_sample *sample, sw_error *err) {
    const sw_skeleton *s = &fit->skeleton;
    sw_joint_world *w = malloc((size_t)s->joint_count * sizeof *w);
    if (!w) {
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, sample->path, 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    const double rise = strcmp(fit->parameter, "slope_deg") == 0 ? tan(sample->value * 3.14159265358979323846 / 180.0) : 0.0;
    double low = INFINITY;
    for (int f = 0; f < frames; f++) {
        sw_fk_frame(s, cycle + (size_t)f * (size_t)s->channel_count, w);
        for (int j = 0; j < s->joint_count; j++) {
            if (!below(s, j, feet[0]) && !below(s, j, feet[1])) continue;
            low = fmin(low, (double)w[j].position[1] - rise * (double)w[j].position[2]);
            if (s->joints[j].has_end_site) low = fmin(low, (double)w[j].end_site[1] - rise * (double)w[j].end_site[2]);
        }
    }
    free(w);
    sample->floor = low;
    return SW_OK;
}

/* One clip to one prepared cycle (cycle_out: the cycle's frames, malloc'ed). */
static sw_result load_sample(sw_fit *fit, const sw_fit_options *o, int index, int right_foot, double common_leg,
                             double **cycle_out, int *frames_out, sw_error *err) {
    const sw_manifest_row *row = &fit->manifest.rows[index];
    sw_fit_sample *sample = &fit->samples[index];
    sw_bvh bvh;
    sw_result r = sw_bvh_read_file_oriented(row->path, NULL, SW_UP_UNKNOWN, &bvh, NULL, err);
    if (r != SW_OK) return r;
    char why[256];
    if (skeleton_differs(&fit->skeleton, &bvh.skeleton, why, sizeof why)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, row->path, 0, 0, "the skeleton differs: %s", why);
        sw_bvh_free(&bvh);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    /* One common character: its bone lengths, this walk's angles; the root's translation
     * scaled by the ratio of leg lengths so that strides and heights fit the character. */
    double leg = sw_skeleton_leg_length(&bvh.skeleton, right_foot);
    double scale = leg > 0.0 && common_leg > 0.0 ? common_leg / leg : 1.0;
    const sw_joint *root = &fit->skeleton.joints[0];
    for (int f = 0; f < bvh.frame_count; f++)
        for (int c = 0; c < root->channel_count; c++)
            if (root->channels[c] <= SW_CHANNEL_ZPOSITION) bvh.values[(size_t)f * (size_t)fit->channels + (size_t)c] *= scale;
    sw_skeleton_free(&bvh.skeleton);
    sw_skeleton_copy(&fit->skeleton, &bvh.skeleton);

    /* the capture's own heel strikes, when the set gives them beside the file */
    int *known = NULL, known_count = 0;
    r = sw_gait_contacts_read(row->path, &known, &known_count, err);
    if (r != SW_OK) {
        sw_bvh_free(&bvh);
        return r;
    }
    sw_cycle_options co = {o->right_foot, o->left_foot, 0, row->path, known, known_count};
    sw_gait gait;
    r = sw_gait_find(&bvh, &co, &gait, err);
    free(known);
    if (r != SW_OK) {
        sw_bvh_free(&bvh);
        return r;
    }
    int chosen = 0;
    r = sw_gait_representative(&bvh, &gait, fit->weights, &chosen, err);
    if (r != SW_OK) {
        sw_gait_free(&gait);
        sw_bvh_free(&bvh);
        return r;
    }
    sample->value = row->value;
    sample->path = row->path;
    sample->known_contacts = known_count > 0;
    sample->cycle_count = gait.contact_count - 1;
    sample->first_frame = gait.contacts[chosen];
    sample->last_frame = gait.contacts[chosen + 1];
    sample->duration = (sample->last_frame - sample->first_frame) * bvh.frame_time;
    double *cycle = NULL;
    int frames = 0;
    r = sw__clip_cycle(&fit->skeleton, &bvh, &gait, chosen, fit->cycles == SW_FIT_CYCLES_MEAN, &co, &cycle, &frames,
                       &sample->travel, err);
    const int feet[2] = {gait.right_foot, gait.left_foot};
    sw_gait_free(&gait);
    sw_bvh_free(&bvh);
    if (r == SW_OK) r = sample_floor(fit, cycle, frames, feet, sample, err);
    if (r != SW_OK) {
        free(cycle);
        return r;
    }
    PROGRESS(o, "[%d/%d] %s: %d cycle%s, %s %d-%d (%.3f s)\n", index + 1, fit->sample_count, row->path,
             sample->cycle_count, sample->cycle_count == 1 ? "" : "s",
             fit->cycles == SW_FIT_CYCLES_MEAN && sample->cycle_count > 1 ? "their mean on" : "using",
             sample->first_frame, sample->last_frame, sample->duration);
    *cycle_out = cycle;
    *frames_out = frames;
    return SW_OK;
}

static sw_result fit_sides(sw_fit *fit, const char *manifest_path, sw_error *err) {
    int has_down = 0, has_up = 0;
    for (int i = 0; i < fit->sample_count; i++) {
        has_down |= fit->samples[i].value < 0;
        has_up |= fit->samples[i].value > 0;
    }
    fit->side_count = has_down && has_up ? 2 : 1;
    for (int s = 0; s < fit->side_count; s++) {
        sw_fit_side *side = &fit->sides[s];
        side->side = s == 1 || (!has_up && has_down) ? 1 : 0;
        int sign = side->side ? -1 : 1;
        sw_result r = sw__fit_side(fit, side, sign, err);
        if (r != SW_OK) {
            if (err) snprintf(err->file, sizeof err->file, "%s", manifest_path);
            return r;
        }
    }
    return SW_OK;
}

/* The options with their defaults filled in; 0 when one is out of range. */
static int resolve_options(const sw_fit_options *options, sw_fit_options *o) {
    *o = options ? *options : (sw_fit_options){0};
    if (o->frames == 0) o->frames = SW_FIT_DEFAULT_FRAMES;
    if (o->components == 0) o->components = SW_PCA_DEFAULT_COMPONENTS;
    if (o->min_corr == 0) o->min_corr = SW_FIT_DEFAULT_MIN_CORR;
    return !(o->frames < 8 || o->frames > SW_MODEL_MAX_FRAMES || o->components < 1 ||
             o->components > SW_MODEL_MAX_COMPONENTS || !(o->min_corr > 0 && o->min_corr <= 1) ||
             !(o->dtw_band >= 0 && o->dtw_band <= 1) || o->dtw_max_run < 0 ||
             !(o->dtw_slope_factor == 0 || (o->dtw_slope_factor >= 1 && o->dtw_slope_factor <= 1000)) ||
             (unsigned)o->alignment > SW_FIT_ALIGNMENT_LINEAR || (unsigned)o->reference > SW_FIT_REFERENCE_MEAN ||
             (unsigned)o->slope_walks > SW_FIT_SLOPE_WALKS_AUTO || (unsigned)o->cycles > SW_FIT_CYCLES_MEAN);
}

/* The manifest, its design checked, and room for one sample per row. */
static sw_result read_design(sw_fit *fit, const sw_fit_options *o, const char *manifest_path, sw_error *err) {
    PROGRESS(o, "reading the manifest %s\n", manifest_path);
    sw_result r = sw_manifest_read(manifest_path, &fit->manifest, err);
    if (r != SW_OK) return r;
    snprintf(fit->parameter, sizeof fit->parameter, "%s", fit->manifest.parameter);
    fit->sample_count = fit->manifest.row_count;
    fit->samples = calloc((size_t)fit->sample_count, sizeof *fit->samples);
    r = fit->samples ? check_design(fit, manifest_path, err) : SW_ERROR_OUT_OF_MEMORY;
    if (r == SW_ERROR_OUT_OF_MEMORY) sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, manifest_path, 0, 0, "out of memory");
    return r;
}

/* The common character (--skeleton, or the first file), its feet and the DTW weights. */
static sw_result read_common_character(sw_fit *fit, const sw_fit_options *o, const char *manifest_path,
                                       int *out_right, int *out_left, sw_error *err) {
    const char *path = o->skeleton_path ? o->skeleton_path : fit->manifest.rows[0].path;
    sw_bvh first;
    sw_result r = sw_bvh_read_file_oriented(path, NULL, SW_UP_UNKNOWN, &first, NULL, err);
    if (r != SW_OK) return r;
    fit->skeleton = first.skeleton;
    first.skeleton = (sw_skeleton){0};
    sw_bvh_free(&first);
    fit->channels = fit->skeleton.channel_count;
    int right = o->right_foot ? sw_skeleton_find_joint(&fit->skeleton, o->right_foot) : sw_skeleton_find_foot(&fit->skeleton, 1);
    int left = o->left_foot ? sw_skeleton_find_joint(&fit->skeleton, o->left_foot) : sw_skeleton_find_foot(&fit->skeleton, 0);
    if (right <= 0 || left <= 0) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, path, 0, 0, "%s",
                      right <= 0 ? "no right foot joint found by name (or --right-foot names no joint); name it with --right-foot JOINT"
                                 : "no left foot joint found by name (or --left-foot names no joint); name it with --left-foot JOINT");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    fit->weights = malloc((size_t)fit->channels * sizeof *fit->weights);
    if (!fit->weights) {
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, manifest_path, 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    *out_right = right;
    *out_left = left;
    return o->weights ? parse_weights(&fit->skeleton, o->weights, fit->weights, err)
                      : sw_leg_weights(&fit->skeleton, right, left, fit->weights);
}

/* Step 3 (offline/fit/align.c, docs/alignment.md): the reference, every sample on its branch
 * and on the reference's timing. The DTW defaults and the alignment are resolved here, so the
 * model stores what was used and the runtime's binding repeats exactly this alignment. */
static sw_result align_samples(sw_fit *fit, const sw_fit_options *o, double **cycles, const int *frames, int right,
                               int left, sw_error *err) {
    fit->dtw = (sw_dtw_options){o->dtw_band > 0 ? o->dtw_band : 0.2, o->dtw_slope_factor > 0 ? o->dtw_slope_factor : 2.0,
                                o->dtw_max_run, SW_DTW_MERGE_DEFAULT};
    fit->alignment = (sw_alignment)((o->alignment ? o->alignment : SW_FIT_DEFAULT_ALIGNMENT) - 1);
    fit->reference_kind = o->reference ? o->reference : SW_FIT_DEFAULT_REFERENCE;
    fit->slope_walks = o->slope_walks ? o->slope_walks : SW_FIT_DEFAULT_SLOPE_WALKS;
    fit->events_band = SW__EVENTS_DTW_BAND;
    fit->events_smoothing = SW__EVENTS_DTW_SMOOTHING;
    fit->right_foot = right;
    fit->left_foot = left;
    int detected = 0; /* slope walks whose heel strikes the detector found: auto's own-level ones */
    for (int i = 0; i < fit->sample_count; i++) detected += fit->samples[i].value != 0.0 && !fit->samples[i].known_contacts;
    char how[64] = "";
    if (fit->slope_walks == SW_FIT_SLOPE_WALKS_AUTO) snprintf(how, sizeof how, ": %d own-level", detected);
    PROGRESS(o, "aligning %d samples (%s, %s reference, slope walks %s%s, %d frames)\n", fit->sample_count,
             sw_alignment_name(fit->alignment), sw_fit_reference_name(fit->reference_kind),
             sw_fit_slope_walks_name(fit->slope_walks), how, fit->frames);
    return sw__fit_align(fit, cycles, frames, err);
}

/* The PCA's data matrix is the largest thing the fit holds (with the cycles, about twice its
 * size): a design over its caps is refused here, before any clip is read, rather than after
 * all of them. */
static sw_result check_pca_caps(const sw_fit *fit, const char *manifest_path, sw_error *err) {
    size_t values_per_sample = (size_t)fit->frames * (size_t)fit->channels;
    if ((size_t)fit->sample_count > SW_PCA_MAX_VALUES / values_per_sample) {
        sw__error_set(err, SW_ERROR_LIMIT_EXCEEDED, manifest_path, 0, 0,
                      "%d samples x %d frames x %d channels are more than the PCA's cap of %zu values "
                      "(SW_PCA_MAX_VALUES, 1 GiB); fit fewer samples or fewer --frames",
                      fit->sample_count, fit->frames, fit->channels, (size_t)SW_PCA_MAX_VALUES);
        return SW_ERROR_LIMIT_EXCEEDED;
    }
    if ((size_t)fit->sample_count > SW_EIGEN_MAX_N && values_per_sample > SW_EIGEN_MAX_N) {
        sw__error_set(err, SW_ERROR_LIMIT_EXCEEDED, manifest_path, 0, 0,
                      "%d samples of %zu values need a %d x %d eigenproblem (the smaller of the two), more than "
                      "the cap of %d (SW_EIGEN_MAX_N); fit fewer samples or fewer --frames",
                      fit->sample_count, values_per_sample, fit->sample_count, fit->sample_count, SW_EIGEN_MAX_N);
        return SW_ERROR_LIMIT_EXCEEDED;
    }
    return SW_OK;
}

/* Steps 1-3: one prepared cycle per clip (load_sample), aligned onto the reference. The
 * cycles live only for these steps. */
static sw_result prepare_and_align(sw_fit *fit, const sw_fit_options *o, const char *manifest_path, int right,
                                   int left, sw_error *err) {
    double common_leg = sw_skeleton_leg_length(&fit->skeleton, right);
    double **cycles = calloc((size_t)fit->sample_count, sizeof *cycles);
    int *frames = calloc((size_t)fit->sample_count, sizeof *frames);
    sw_result r = cycles && frames ? SW_OK : SW_ERROR_OUT_OF_MEMORY;
    for (int i = 0; i < fit->sample_count && r == SW_OK; i++)
        r = load_sample(fit, o, i, right, common_leg, &cycles[i], &frames[i], err);
    if (r == SW_OK) r = align_samples(fit, o, cycles, frames, right, left, err);
    for (int i = 0; cycles && i < fit->sample_count; i++) free(cycles[i]);
    free(cycles);
    free(frames);
    if (r == SW_ERROR_OUT_OF_MEMORY) sw__error_set(err, r, manifest_path, 0, 0, "out of memory");
    else if (r != SW_OK && err && !err->file[0]) snprintf(err->file, sizeof err->file, "%s", manifest_path);
    return r;
}

/* Channel ranges over every aligned sample, for the runtime's optional limits. */
static sw_result channel_ranges(sw_fit *fit, const char *manifest_path, sw_error *err) {
    fit->ranges = malloc(2 * (size_t)fit->channels * sizeof *fit->ranges);
    if (!fit->ranges) {
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, manifest_path, 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    for (int c = 0; c < fit->channels; c++) {
        fit->ranges[2 * c] = INFINITY;
        fit->ranges[2 * c + 1] = -INFINITY;
    }
    for (size_t i = 0; i < (size_t)fit->sample_count * (size_t)fit->frames; i++)
        for (int c = 0; c < fit->channels; c++) {
            double v = fit->aligned[i * (size_t)fit->channels + (size_t)c];
            if (v < fit->ranges[2 * c]) fit->ranges[2 * c] = v;
            if (v > fit->ranges[2 * c + 1]) fit->ranges[2 * c + 1] = v;
        }
    return SW_OK;
}

/* Steps 5-7: the parameter's range, then slope components, lines and cycle time per side. */
static sw_result fit_lines(sw_fit *fit, const sw_fit_options *o, const char *manifest_path, sw_error *err) {
    fit->parameter_min = INFINITY;
    fit->parameter_max = -INFINITY;
    for (int i = 0; i < fit->sample_count; i++) {
        if (fit->samples[i].value < fit->parameter_min) fit->parameter_min = fit->samples[i].value;
        if (fit->samples[i].value > fit->parameter_max) fit->parameter_max = fit->samples[i].value;
    }
    sw_result r = fit_sides(fit, manifest_path, err);
    if (r != SW_OK) return r;
    for (int s = 0; s < fit->side_count; s++) {
        const sw_fit_side *side = &fit->sides[s];
        PROGRESS(o, "%s: %d of %d components with |r| >= %.2f; cycle %.3f s %+.4f s/unit\n",
                 side->side ? "downhill" : "uphill", side->selected_count, fit->pca.component_count, fit->min_corr,
                 side->cycle_intercept, side->cycle_slope);
    }
    return SW_OK;
}

sw_result sw_fit_run(const char *manifest_path, const sw_fit_options *options, sw_fit *out, sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    if (!manifest_path) return SW_ERROR_INVALID_ARGUMENT;
    sw_fit_options o;
    if (!resolve_options(options, &o))
        return fail(out, err, SW_ERROR_INVALID_ARGUMENT, "slopewalk fit",
                    "an option is out of range (frames 8..1024, components 1..64, min-corr (0, 1], band [0, 1], "
                    "slope factor [1, 1000], alignment, reference, slope walks and cycles one of their enums)");
    sw_fit *fit = out;
    fit->frames = o.frames;
    fit->cycles = o.cycles ? o.cycles : SW_FIT_DEFAULT_CYCLES;
    fit->min_corr = o.min_corr;
    int right = 0, left = 0;
    sw_result r = read_design(fit, &o, manifest_path, err);
    if (r == SW_OK) r = read_common_character(fit, &o, manifest_path, &right, &left, err);
    if (r == SW_OK) r = check_pca_caps(fit, manifest_path, err);
    if (r == SW_OK) r = prepare_and_align(fit, &o, manifest_path, right, left, err);
    if (r == SW_OK) r = channel_ranges(fit, manifest_path, err);
    if (r == SW_OK) {
        /* 4. PCA */
        PROGRESS(&o, "PCA of %d samples x %zu values\n", fit->sample_count, (size_t)fit->frames * (size_t)fit->channels);
        r = sw_pca_fit(fit->aligned, fit->sample_count, fit->frames * fit->channels, o.components, &fit->pca, err);
    }
    if (r == SW_OK) r = fit_lines(fit, &o, manifest_path, err);
    if (r != SW_OK) sw_fit_free(fit);
    return r;
}

void sw_fit_model_data(const sw_fit *fit, sw_model_data *out) {
    memset(out, 0, sizeof *out);
    if (!fit) return;
    out->skeleton = &fit->skeleton;
    out->frame_count = fit->frames;
    out->people_count = fit->person_count;
    out->sample_count = fit->sample_count;
    out->parameter = fit->parameter;
    out->parameter_min = fit->parameter_min;
    out->parameter_max = fit->parameter_max;
    out->reference_duration = fit->samples[fit->reference_sample].duration;
    out->dtw_band = fit->dtw.band;
    out->dtw_slope_factor = fit->dtw.slope_factor;
    out->dtw_max_run = fit->dtw.max_run;
    out->reference = fit->reference;
    out->mean = fit->pca.mean;
    out->weights = fit->weights;
    out->ranges = fit->ranges;
    /* DTW without events is what a file without the section means; every other method is
     * written, with zeros for the events when the reference has none (they are then unused) */
    out->has_alignment = fit->has_events || fit->alignment != SW_ALIGN_DTW;
    out->alignment = fit->alignment;
    out->right_foot = fit->right_foot;
    out->left_foot = fit->left_foot;
    if (fit->has_events) memcpy(out->reference_events, fit->reference_events, sizeof out->reference_events);
    out->events_band = fit->events_band;
    out->events_smoothing = fit->events_smoothing;
    out->side_count = fit->side_count;
    for (int s = 0; s < fit->side_count; s++) {
        const sw_fit_side *side = &fit->sides[s];
        out->sides[s] = (sw_model_side_data){side->side,           side->selected_count,     side->selected,
                                             side->selected_r,     side->selected_intercept, side->selected_slope,
                                             side->selected_components, side->cycle_intercept, side->cycle_slope,
                                             side->stride_intercept,    side->stride_slope,
                                             side->ground_linear,       side->ground_square};
    }
}
