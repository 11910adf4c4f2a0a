/* Writing a model file (docs/model-format.md). Validates first, against the same rules the
 * runtime's loader applies, so the tool never writes a file the runtime refuses. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/model_write.h"
#include "crc32.h"
#include "gait_events.h"
#include "model_format.h"
#include "io/atomic_file.h"
#include "io/error_internal.h"

/* A growing byte buffer; `failed` sticks after the first allocation failure. */
typedef struct bytes {
    unsigned char *data;
    size_t size, capacity;
    int failed;
} bytes;

static unsigned char *grow(bytes *b, size_t n) {
    if (b->failed) return NULL;
    if (b->capacity - b->size < n) {
        size_t cap = b->capacity ? b->capacity : 4096;
        while (cap - b->size < n) cap *= 2;
        unsigned char *d = realloc(b->data, cap);
        if (!d) {
            b->failed = 1;
            return NULL;
        }
        b->data = d;
        b->capacity = cap;
    }
    unsigned char *p = b->data + b->size;
    memset(p, 0, n);
    b->size += n;
    return p;
}

static void put_u32(bytes *b, uint32_t v) {
    unsigned char *p = grow(b, 4);
    if (p) sw__wr_u32(p, v);
}
static void put_u8(bytes *b, unsigned v) {
    unsigned char *p = grow(b, 1);
    if (p) *p = (unsigned char)v;
}
static void put_f64(bytes *b, double v) {
    unsigned char *p = grow(b, 8);
    if (p) sw__wr_f64(p, v);
}
static void put_f32s(bytes *b, const double *v, size_t count) {
    unsigned char *p = grow(b, 4 * count);
    if (p)
        for (size_t i = 0; i < count; i++) sw__wr_f32(p + 4 * i, (float)v[i]);
}
static void put_name(bytes *b, const char *name, int u32_length) {
    size_t n = strlen(name);
    if (u32_length) put_u32(b, (uint32_t)n);
    else put_u8(b, (unsigned)n);
    unsigned char *p = grow(b, n);
    if (p) memcpy(p, name, n);
}

/* Opens a section: returns where its size goes; close_section fills it and pads to 4. */
static size_t open_section(bytes *b, uint32_t tag) {
    put_u32(b, tag);
    put_u32(b, 0);
    return b->size;
}
static void close_section(bytes *b, size_t body_start) {
    if (b->failed) return;
    sw__wr_u32(b->data + body_start - 4, (uint32_t)(b->size - body_start));
    while (b->size % 4) put_u8(b, 0);
}

static int name_ok(const char *s) {
    size_t n = s ? strlen(s) : 0;
    if (n < 1 || n > SW_MODEL_NAME_MAX) return 0;
    for (size_t i = 0; i < n; i++)
        if ((unsigned char)s[i] < 0x21 || (unsigned char)s[i] > 0x7e) return 0;
    return 1;
}

static int finite_all(const double *v, size_t n) {
    for (size_t i = 0; i < n; i++)
        if (!isfinite(v[i]) || fabs(v[i]) > 3.0e38) return 0; /* must survive the float cast */
    return 1;
}

/* The side's difference vector sum_k slope_k e_k as the loader computes it (double sums of
 * the stored floats): the first value that is not a finite float (mc when none), and the
 * largest magnitude. */
static size_t direction_overflow(const sw_model_side_data *side, size_t mc, double *largest) {
    *largest = 0.0;
    for (size_t i = 0; i < mc; i++) {
        double sum = 0.0;
        for (int q = 0; q < side->component_count; q++)
            sum += side->slope[q] * (double)(float)side->components[(size_t)q * mc + i];
        if (!isfinite((float)sum)) return i;
        *largest = fmax(*largest, fabs((double)(float)sum));
    }
    return mc;
}

#define BAD(...)                                                                   \
    do {                                                                           \
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "model", 0, 0, __VA_ARGS__); \
        return SW_ERROR_INVALID_ARGUMENT;                                          \
    } while (0)

/* The skeleton's presence and the counts that size every array. */
static sw_result check_counts(const sw_model_data *d, sw_error *err) {
    const sw_skeleton *s = d->skeleton;
    if (!s || !s->joints || s->joint_count < 1 || s->joint_count > SW_MODEL_MAX_JOINTS)
        BAD("the skeleton is missing or has no joints");
    int c = s->channel_count, m = d->frame_count;
    if (c < 1 || c > SW_MODEL_MAX_CHANNELS) BAD("%d channels, the format allows 1 to %d", c, SW_MODEL_MAX_CHANNELS);
    if (m < 4 || m > SW_MODEL_MAX_FRAMES) BAD("%d frames, the format allows 4 to %d", m, SW_MODEL_MAX_FRAMES);
    return SW_OK;
}

/* Every joint as SKEL can hold it, its channels laid out in order and adding up. */
static sw_result check_joints(const sw_skeleton *s, sw_error *err) {
    int channels = 0;
    for (int j = 0; j < s->joint_count; j++) {
        const sw_joint *joint = &s->joints[j];
        if (!name_ok(joint->name)) BAD("joint %d's name must be 1 to 63 printable characters without spaces", j);
        if (j == 0 ? joint->parent != -1 : joint->parent < 0 || joint->parent >= j)
            BAD("joint %s has a bad parent", joint->name);
        if (joint->channel_count < 0 || joint->channel_count > 6 || joint->first_channel != channels)
            BAD("joint %s has a bad channel layout", joint->name);
        if (!finite_all(joint->offset, 3) || (joint->has_end_site && !finite_all(joint->end_site, 3)))
            BAD("joint %s has a non-finite offset", joint->name);
        for (int k = 0; k < joint->channel_count; k++)
            if ((unsigned)joint->channels[k] > 5) BAD("joint %s has a bad channel type", joint->name);
        channels += joint->channel_count;
    }
    if (channels != s->channel_count) BAD("the joints have %d channels, the skeleton says %d", channels, s->channel_count);
    return SW_OK;
}

/* META's scalars: the parameter, the sample counts, the reference's duration, the DTW options. */
static sw_result check_meta(const sw_model_data *d, sw_error *err) {
    if (!name_ok(d->parameter)) BAD("the parameter name must be 1 to 63 printable characters without spaces");
    if (d->sample_count < 1 || (unsigned)d->sample_count > SW_MODEL_MAX_SAMPLES || d->people_count < 0 ||
        d->people_count > d->sample_count)
        BAD("%d people in %d samples (at most %u samples)", d->people_count, d->sample_count, SW_MODEL_MAX_SAMPLES);
    if (!isfinite(d->parameter_min) || !isfinite(d->parameter_max) || d->parameter_min > d->parameter_max)
        BAD("the parameter range [%g, %g] is not a finite range", d->parameter_min, d->parameter_max);
    if (!(d->reference_duration > 0.0) || !isfinite(d->reference_duration)) BAD("the reference duration must be > 0");
    if (!(d->dtw_band > 0.0 && d->dtw_band <= 1.0)) BAD("the DTW band must be in (0, 1]");
    if (!(d->dtw_slope_factor >= 1.0 && d->dtw_slope_factor <= 1000.0)) BAD("the DTW slope factor must be in [1, 1000]");
    if (d->dtw_max_run < 0 || d->dtw_max_run > SW_MODEL_MAX_FRAMES) BAD("the DTW run limit must be 0 to %d", SW_MODEL_MAX_FRAMES);
    return SW_OK;
}

/* The reference, mean, DTW weights and channel ranges: present, finite, and usable. */
static sw_result check_arrays(const sw_model_data *d, size_t mc, sw_error *err) {
    int c = d->skeleton->channel_count;
    if (!d->reference || !d->mean || !d->weights || !d->ranges) BAD("an array is missing");
    if (!finite_all(d->reference, mc) || !finite_all(d->mean, mc) || !finite_all(d->weights, (size_t)c) ||
        !finite_all(d->ranges, 2 * (size_t)c))
        BAD("the reference, mean, weights or ranges hold a non-finite value");
    int any = 0;
    for (int k = 0; k < c; k++) {
        if (d->weights[k] < 0) BAD("channel %d has a negative DTW weight", k);
        any |= (float)d->weights[k] > 0.0f;
        if ((float)d->ranges[2 * k] > (float)d->ranges[2 * k + 1]) BAD("channel %d's range is inverted", k);
    }
    if (!any) BAD("every DTW weight is 0");
    return SW_OK;
}

/* Side i's components and lines, and that what the runtime adds at the largest slope a
 * character may ask for stays far from a float's overflow. */
static sw_result check_side(const sw_model_data *d, int i, size_t mc, sw_error *err) {
    const sw_model_side_data *side = &d->sides[i];
    if (side->side != i && !(d->side_count == 1 && side->side == 0))
        BAD("side %d must be %s", i, i ? "downhill (1)" : "uphill (0)");
    int k = side->component_count;
    if (k < 1 || k > SW_MODEL_MAX_COMPONENTS) BAD("side %d keeps %d components, 1 to %d allowed", i, k, SW_MODEL_MAX_COMPONENTS);
    if (!side->pca_index || !side->r || !side->intercept || !side->slope || !side->components)
        BAD("side %d misses an array", i);
    for (int q = 0; q < k; q++) {
        if (side->pca_index[q] < 0 || side->pca_index[q] >= d->sample_count) BAD("side %d: bad PCA index", i);
        if (!(side->r[q] >= -1.0 && side->r[q] <= 1.0)) BAD("side %d: r out of [-1, 1]", i);
    }
    if (!finite_all(side->intercept, (size_t)k) || !finite_all(side->slope, (size_t)k) ||
        !finite_all(side->components, (size_t)k * mc))
        BAD("side %d holds a non-finite value", i);
    if (!(side->cycle_intercept > 0.0) || !isfinite(side->cycle_intercept) || !isfinite(side->cycle_slope))
        BAD("side %d: the cycle duration line must be finite and positive at 0", i);
    if (side->stride_intercept != 0.0 &&
        (!(side->stride_intercept > 0.0) || !isfinite(side->stride_intercept) || !isfinite(side->stride_slope) ||
         !isfinite(side->ground_linear) || !isfinite(side->ground_square)))
        BAD("side %d: the gait lines must be finite, the stride positive at 0 (or absent, intercept 0)", i);
    double largest, reach = SW_MODEL_MAX_EXTRAPOLATION * fmax(fabs(d->parameter_min), fabs(d->parameter_max));
    if (side->stride_intercept != 0.0 &&
        !(fabs(side->ground_linear) * reach + fabs(side->ground_square) * reach * reach <= SW_MODEL_MAX_DELTA))
        BAD("side %d: the ground curve at the largest slope a character may ask for (%g) passes %g", i, reach,
            SW_MODEL_MAX_DELTA);
    size_t at = direction_overflow(side, mc, &largest);
    if (at < mc) BAD("side %d: the difference vector overflows a float at value %zu", i, at);
    if (largest * reach > SW_MODEL_MAX_DELTA)
        BAD("side %d: the difference vector (up to %g per unit) times the largest slope a character may ask for "
            "(%g) passes %g, so a pose could overflow", i, largest, reach, SW_MODEL_MAX_DELTA);
    return SW_OK;
}

/* ALGN's fields, when the model has them. */
static sw_result check_alignment(const sw_model_data *d, sw_error *err) {
    if (!d->has_alignment) return SW_OK;
    const sw_skeleton *s = d->skeleton;
    if ((unsigned)d->alignment >= SW_ALIGN_COUNT) BAD("alignment %d is not an sw_alignment", d->alignment);
    if (d->right_foot < 1 || d->right_foot >= s->joint_count || d->left_foot < 1 || d->left_foot >= s->joint_count ||
        d->right_foot == d->left_foot)
        BAD("the feet must be two joints below the root");
    /* all zeros: no events, which only the methods that do not align on them allow */
    int none = d->reference_events[0] == 0.0 && d->reference_events[1] == 0.0 && d->reference_events[2] == 0.0;
    int on_events = d->alignment == SW_ALIGN_EVENTS || d->alignment == SW_ALIGN_EVENTS_DTW;
    if (!(none && !on_events) &&
        (!finite_all(d->reference_events, SW_GAIT_EVENT_COUNT) || !sw__gait_events_valid(d->reference_events)))
        BAD("the reference's gait events are not in walking order");
    if (!(d->events_band > 0.0 && d->events_band <= 1.0)) BAD("the events band must be in (0, 1]");
    if (d->events_smoothing < 0 || d->events_smoothing > (int)SW_ALGN_MAX_SMOOTHING)
        BAD("the events smoothing must be 0 to %u passes", SW_ALGN_MAX_SMOOTHING);
    return SW_OK;
}

/* Everything the format and the runtime's limits require of d, in the order a reader meets it. */
static sw_result check(const sw_model_data *d, sw_error *err) {
    sw_result r;
    if ((r = check_counts(d, err)) != SW_OK || (r = check_joints(d->skeleton, err)) != SW_OK ||
        (r = check_meta(d, err)) != SW_OK)
        return r;
    size_t mc = (size_t)d->frame_count * (size_t)d->skeleton->channel_count;
    if ((r = check_arrays(d, mc, err)) != SW_OK) return r;
    if (d->side_count < 1 || d->side_count > 2) BAD("%d sides, a model has 1 or 2", d->side_count);
    for (int i = 0; i < d->side_count; i++)
        if ((r = check_side(d, i, mc, err)) != SW_OK) return r;
    return check_alignment(d, err);
}

/* The META section: counts, the parameter's range, the reference's duration, the DTW options,
 * the parameter's name. */
static void put_meta(bytes *b, const sw_model_data *d) {
    const sw_skeleton *s = d->skeleton;
    size_t at = open_section(b, SW_TAG_META);
    put_u32(b, (uint32_t)s->channel_count);
    put_u32(b, (uint32_t)d->frame_count);
    put_u32(b, (uint32_t)s->joint_count);
    put_u32(b, (uint32_t)d->people_count);
    put_u32(b, (uint32_t)d->sample_count);
    put_u32(b, (uint32_t)d->side_count);
    put_f64(b, d->parameter_min);
    put_f64(b, d->parameter_max);
    put_f64(b, d->reference_duration);
    put_f64(b, d->dtw_band);
    put_f64(b, d->dtw_slope_factor);
    put_u32(b, (uint32_t)d->dtw_max_run);
    put_name(b, d->parameter, 1);
    close_section(b, at);
}

/* The SKEL section: every joint's name, parent, offset, channels and End Site. */
static void put_skeleton(bytes *b, const sw_skeleton *s) {
    size_t at = open_section(b, SW_TAG_SKEL);
    for (int j = 0; j < s->joint_count; j++) {
        const sw_joint *joint = &s->joints[j];
        put_name(b, joint->name, 0);
        put_u32(b, (uint32_t)joint->parent);
        for (int k = 0; k < 3; k++) put_f64(b, joint->offset[k]);
        put_u8(b, (unsigned)joint->channel_count);
        for (int k = 0; k < joint->channel_count; k++) put_u8(b, (unsigned)joint->channels[k]);
        put_u8(b, joint->has_end_site ? 1u : 0u);
        if (joint->has_end_site)
            for (int k = 0; k < 3; k++) put_f64(b, joint->end_site[k]);
    }
    close_section(b, at);
}

/* One SIDE section: its number, the cycle line, each selected component's index, r and line,
 * then the components themselves (mc floats each). */
static void put_side(bytes *b, const sw_model_side_data *side, size_t mc) {
    size_t at = open_section(b, SW_TAG_SIDE);
    put_u32(b, (uint32_t)side->side);
    put_u32(b, (uint32_t)side->component_count);
    put_f64(b, side->cycle_intercept);
    put_f64(b, side->cycle_slope);
    for (int q = 0; q < side->component_count; q++) {
        put_u32(b, (uint32_t)side->pca_index[q]);
        put_f64(b, side->r[q]);
        put_f64(b, side->intercept[q]);
        put_f64(b, side->slope[q]);
    }
    put_f32s(b, side->components, (size_t)side->component_count * mc);
    close_section(b, at);
}

/* ALGN (docs/model-format.md): the alignment method, the feet, the reference's events. */
static void put_alignment(bytes *b, const sw_model_data *d) {
    size_t at = open_section(b, SW_TAG_ALGN);
    put_u32(b, (uint32_t)d->alignment);
    put_u32(b, (uint32_t)d->right_foot);
    put_u32(b, (uint32_t)d->left_foot);
    for (int k = 0; k < SW_GAIT_EVENT_COUNT; k++) put_f64(b, d->reference_events[k]);
    put_f64(b, d->events_band);
    put_u32(b, (uint32_t)d->events_smoothing);
    close_section(b, at);
}

/* The sides that carry gait lines. */
static int gait_lines(const sw_model_data *d) {
    int n = 0;
    for (int i = 0; i < d->side_count; i++) n += d->sides[i].stride_intercept > 0.0;
    return n;
}

/* The GAIT section (when a side has gait lines): their count, then per side its number, the
 * stride length line and the ground curve. */
static void put_gait(bytes *b, const sw_model_data *d) {
    size_t at = open_section(b, SW_TAG_GAIT);
    put_u32(b, (uint32_t)gait_lines(d));
    for (int i = 0; i < d->side_count; i++) {
        const sw_model_side_data *side = &d->sides[i];
        if (!(side->stride_intercept > 0.0)) continue;
        put_u32(b, (uint32_t)side->side);
        put_f64(b, side->stride_intercept);
        put_f64(b, side->stride_slope);
        put_f64(b, side->ground_linear);
        put_f64(b, side->ground_square);
    }
    close_section(b, at);
}

/* The header (docs/model-format.md) over the first SW_MODEL_HEADER_SIZE bytes, the CRC-32 of
 * the payload after it. */
static void put_header(bytes *b, const sw_model_data *d) {
    int downhill = d->side_count == 2;
    unsigned char *h = b->data;
    memcpy(h, sw__model_magic, sizeof sw__model_magic);
    sw__wr_u32(h + 8, SW_MODEL_FORMAT_VERSION);
    sw__wr_u32(h + 12, SW_MODEL_HEADER_SIZE);
    sw__wr_u32(h + 16, downhill ? SW_MODEL_FLAG_DOWNHILL : 0u);
    /* META, SKEL, 4 arrays, the sides, ALGN, GAIT when a side has gait lines */
    sw__wr_u32(h + 20, (uint32_t)(6 + d->side_count + (d->has_alignment ? 1 : 0) + (gait_lines(d) > 0)));
    sw__wr_u64(h + 24, (uint64_t)(b->size - SW_MODEL_HEADER_SIZE));
    sw__wr_u32(h + 32, sw__crc32(0, h + SW_MODEL_HEADER_SIZE, b->size - SW_MODEL_HEADER_SIZE));
    sw__wr_u32(h + 36, 0);
}

sw_result sw_model_write_memory(const sw_model_data *d, unsigned char **out_bytes, size_t *out_size,
                                sw_error *err) {
    sw__error_clear(err);
    if (!out_bytes || !out_size) return SW_ERROR_INVALID_ARGUMENT;
    *out_bytes = NULL;
    *out_size = 0;
    if (!d) return SW_ERROR_INVALID_ARGUMENT;
    sw_result r = check(d, err);
    if (r != SW_OK) return r;
    const sw_skeleton *s = d->skeleton;
    size_t mc = (size_t)d->frame_count * (size_t)s->channel_count;
    /* The loader refuses files over SW_MODEL_MAX_SIZE: the arrays (all but a few bytes per
     * joint and component) are counted before gigabytes are allocated for them. */
    size_t k_total = (size_t)d->sides[0].component_count + (d->side_count == 2 ? (size_t)d->sides[1].component_count : 0);
    size_t arrays_size = 4 * (2 * mc + 3 * (size_t)s->channel_count + k_total * mc);
    if (arrays_size > SW_MODEL_MAX_SIZE)
        BAD("the model would be more than %zu MiB, over the loader's cap of %zu MiB (SW_MODEL_MAX_SIZE)",
            arrays_size >> 20, SW_MODEL_MAX_SIZE >> 20);

    bytes b = {0};
    grow(&b, SW_MODEL_HEADER_SIZE);
    put_meta(&b, d);
    put_skeleton(&b, s);
    const struct {
        uint32_t tag;
        const double *v;
        size_t n;
    } arrays[] = {{SW_TAG_REFC, d->reference, mc},
                  {SW_TAG_WGHT, d->weights, (size_t)s->channel_count},
                  {SW_TAG_MEAN, d->mean, mc},
                  {SW_TAG_RANG, d->ranges, 2 * (size_t)s->channel_count}};
    for (size_t i = 0; i < sizeof arrays / sizeof arrays[0]; i++) {
        size_t at = open_section(&b, arrays[i].tag);
        put_f32s(&b, arrays[i].v, arrays[i].n);
        close_section(&b, at);
    }
    for (int i = 0; i < d->side_count; i++) put_side(&b, &d->sides[i], mc);
    if (d->has_alignment) put_alignment(&b, d);
    if (gait_lines(d) > 0) put_gait(&b, d);
    if (b.failed) {
        free(b.data);
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, "model", 0, 0, "out of memory while writing the model");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    if (b.size > SW_MODEL_MAX_SIZE) {
        free(b.data);
        BAD("the model is %zu bytes, over the loader's cap of %zu (SW_MODEL_MAX_SIZE)", b.size, SW_MODEL_MAX_SIZE);
    }
    put_header(&b, d);
    *out_bytes = b.data;
    *out_size = b.size;
    return SW_OK;
}

sw_result sw_model_write_file(const sw_model_data *d, const char *path, sw_error *err) {
    if (!path) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "", 0, 0, "the path is NULL");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    unsigned char *data;
    size_t size;
    sw_result r = sw_model_write_memory(d, &data, &size, err);
    if (r != SW_OK) return r;
    r = sw__write_bytes(path, data, size, err);
    free(data);
    return r;
}

sw_result sw_model_from_data(const sw_model_data *d, const sw_model_desc *desc, sw_model **out, sw_error *err) {
    if (out) *out = NULL;
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    unsigned char *file = NULL;
    size_t size = 0;
    sw_result r = sw_model_write_memory(d, &file, &size, err);
    if (r != SW_OK) return r;
    r = sw_model_load_memory(file, size, desc, out);
    free(file);
    if (r != SW_OK) sw__error_set(err, r, "model", 0, 0, "the runtime refused the model: %s", sw_result_string(r));
    return r;
}
