/* Loading a model file: validate every byte first (docs/model-format.md), then copy what the
 * runtime keeps into one allocation. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "allocator.h"
#include "crc32.h"
#include "desc.h"
#include "loop.h"
#include "model_format.h"
#include "model_internal.h"

/* A known section found in the payload: where its body is. */
typedef struct section {
    const unsigned char *body;
    uint32_t size;
} section;

typedef struct parsed {
    section meta, skel, refc, wght, mean, rang, side[2], gait;
    int side_seen[2];
    uint32_t channels, frames, joints, people, samples, side_count;
    double parameter_min, parameter_max, reference_duration, dtw_band, dtw_slope_factor;
    uint32_t dtw_max_run, name_len;
    const unsigned char *name;
    uint32_t component_count[2];
    uint64_t name_bytes; /* all joint names with their NULs */
} parsed;

static int all_finite_f32(const unsigned char *p, uint64_t count) {
    for (uint64_t i = 0; i < count; i++)
        if (!isfinite(sw__rd_f32(p + 4 * i))) return 0;
    return 1;
}

/* Walks the payload's sections, remembering the known ones. */
static sw_result find_sections(const unsigned char *payload, uint64_t size, uint32_t count, parsed *m) {
    uint64_t pos = 0;
    for (uint32_t s = 0; s < count; s++) {
        if (size - pos < 8) return SW_ERROR_BAD_SECTION;
        uint32_t tag = sw__rd_u32(payload + pos), body = sw__rd_u32(payload + pos + 4);
        pos += 8;
        if (body > size - pos) return SW_ERROR_BAD_SECTION;
        const unsigned char *b = payload + pos;
        uint64_t padded = ((uint64_t)body + 3u) & ~(uint64_t)3u;
        if (padded > size - pos) return SW_ERROR_BAD_SECTION;
        for (uint64_t k = body; k < padded; k++)
            if (payload[pos + k] != 0) return SW_ERROR_BAD_SECTION; /* keeps files canonical */
        pos += padded;
        section *slot = NULL;
        switch (tag) {
        case SW_TAG_META: slot = &m->meta; break;
        case SW_TAG_SKEL: slot = &m->skel; break;
        case SW_TAG_REFC: slot = &m->refc; break;
        case SW_TAG_WGHT: slot = &m->wght; break;
        case SW_TAG_MEAN: slot = &m->mean; break;
        case SW_TAG_RANG: slot = &m->rang; break;
        case SW_TAG_GAIT: slot = &m->gait; break;
        case SW_TAG_SIDE: {
            if (body < 4) return SW_ERROR_BAD_SECTION;
            uint32_t side = sw__rd_u32(b);
            if (side > 1) return SW_ERROR_INDEX_OUT_OF_RANGE;
            if (m->side_seen[side]) return SW_ERROR_BAD_SECTION;
            m->side_seen[side] = 1;
            slot = &m->side[side];
            break;
        }
        default: continue; /* unknown: skipped, for files that add sections */
        }
        if (slot->body) return SW_ERROR_BAD_SECTION;
        slot->body = b;
        slot->size = body;
    }
    if (pos != size) return SW_ERROR_BAD_SECTION; /* bytes after the last section */
    if (!m->meta.body || !m->skel.body || !m->refc.body || !m->wght.body || !m->mean.body ||
        !m->rang.body || (!m->side_seen[0] && !m->side_seen[1]))
        return SW_ERROR_MISSING_SECTION;
    return SW_OK;
}

static sw_result parse_meta(parsed *m) {
    const unsigned char *b = m->meta.body;
    if (m->meta.size < SW_META_FIXED_SIZE) return SW_ERROR_BAD_SECTION;
    m->channels = sw__rd_u32(b);
    m->frames = sw__rd_u32(b + 4);
    m->joints = sw__rd_u32(b + 8);
    m->people = sw__rd_u32(b + 12);
    m->samples = sw__rd_u32(b + 16);
    m->side_count = sw__rd_u32(b + 20);
    m->parameter_min = sw__rd_f64(b + 24);
    m->parameter_max = sw__rd_f64(b + 32);
    m->reference_duration = sw__rd_f64(b + 40);
    m->dtw_band = sw__rd_f64(b + 48);
    m->dtw_slope_factor = sw__rd_f64(b + 56);
    m->dtw_max_run = sw__rd_u32(b + 64);
    m->name_len = sw__rd_u32(b + 68);
    if (m->channels < 1 || m->channels > SW_MODEL_MAX_CHANNELS || m->frames < 4 ||
        m->frames > SW_MODEL_MAX_FRAMES || m->joints < 1 || m->joints > SW_MODEL_MAX_JOINTS ||
        m->name_len < 1 || m->name_len > SW_MODEL_NAME_MAX || m->samples > 1000000u ||
        m->people > m->samples || m->dtw_max_run > SW_MODEL_MAX_FRAMES)
        return SW_ERROR_LIMIT_EXCEEDED;
    if (m->side_count < 1 || m->side_count > 2) return SW_ERROR_INDEX_OUT_OF_RANGE;
    if ((uint64_t)m->meta.size != (uint64_t)SW_META_FIXED_SIZE + m->name_len) return SW_ERROR_BAD_SECTION;
    if (!isfinite(m->parameter_min) || !isfinite(m->parameter_max) || !isfinite(m->reference_duration) ||
        !isfinite(m->dtw_band) || !isfinite(m->dtw_slope_factor))
        return SW_ERROR_NON_FINITE;
    if (m->parameter_min > m->parameter_max || !(m->reference_duration > 0.0) || !(m->dtw_band > 0.0) ||
        m->dtw_band > 1.0 || !(m->dtw_slope_factor >= 1.0) || m->dtw_slope_factor > 1000.0)
        return SW_ERROR_BAD_SECTION;
    m->name = b + SW_META_FIXED_SIZE;
    for (uint32_t i = 0; i < m->name_len; i++)
        if (m->name[i] < 0x21 || m->name[i] > 0x7e) return SW_ERROR_BAD_SECTION;
    if ((uint32_t)(m->side_seen[0] + m->side_seen[1]) != m->side_count) return SW_ERROR_MISSING_SECTION;
    return SW_OK;
}

/* Walks SKEL once to validate it; `fill` (optional) receives the joints. */
static sw_result parse_skel(const parsed *m, sw_model *fill, char *names, unsigned char *types,
                            uint64_t *out_name_bytes) {
    const unsigned char *b = m->skel.body, *end = b + m->skel.size;
    uint32_t channels = 0;
    uint64_t name_bytes = 0;
    for (uint32_t j = 0; j < m->joints; j++) {
        if (end - b < 1) return SW_ERROR_BAD_SECTION;
        uint32_t len = *b++;
        if (len < 1 || len > SW_MODEL_NAME_MAX) return SW_ERROR_BAD_SECTION;
        if ((uint64_t)(end - b) < (uint64_t)len + 4 + 24 + 1) return SW_ERROR_BAD_SECTION;
        const unsigned char *name = b;
        for (uint32_t i = 0; i < len; i++)
            if (name[i] < 0x21 || name[i] > 0x7e) return SW_ERROR_BAD_SECTION;
        b += len;
        int32_t parent = (int32_t)sw__rd_u32(b);
        b += 4;
        if ((j == 0 && parent != -1) || (j > 0 && (parent < 0 || (uint32_t)parent >= j)))
            return SW_ERROR_INDEX_OUT_OF_RANGE;
        double offset[3];
        for (int k = 0; k < 3; k++) {
            offset[k] = sw__rd_f64(b + 8 * k);
            if (!isfinite(offset[k])) return SW_ERROR_NON_FINITE;
        }
        b += 24;
        uint32_t count = *b++;
        if (count > 6) return SW_ERROR_LIMIT_EXCEEDED;
        if ((uint64_t)(end - b) < (uint64_t)count + 1) return SW_ERROR_BAD_SECTION;
        const unsigned char *chan = b;
        for (uint32_t c = 0; c < count; c++)
            if (chan[c] > 5) return SW_ERROR_INDEX_OUT_OF_RANGE;
        b += count;
        uint32_t has_end = *b++;
        if (has_end > 1) return SW_ERROR_BAD_SECTION;
        double end_site[3] = {0, 0, 0};
        if (has_end) {
            if (end - b < 24) return SW_ERROR_BAD_SECTION;
            for (int k = 0; k < 3; k++) {
                end_site[k] = sw__rd_f64(b + 8 * k);
                if (!isfinite(end_site[k])) return SW_ERROR_NON_FINITE;
            }
            b += 24;
        }
        if (channels + count > m->channels) return SW_ERROR_BAD_SECTION;
        if (fill) {
            sw_model_joint *out = &fill->joints[j];
            memcpy(names + name_bytes, name, len);
            names[name_bytes + len] = '\0';
            out->name = names + name_bytes;
            out->parent = parent;
            memcpy(out->offset, offset, sizeof offset);
            memcpy(types + channels, chan, count);
            out->channels = types + channels;
            out->channel_count = (int)count;
            out->first_channel = (int)channels;
            out->has_end_site = (int)has_end;
            memcpy(out->end_site, end_site, sizeof end_site);
        }
        channels += count;
        name_bytes += len + 1;
    }
    if (b != end || channels != m->channels) return SW_ERROR_BAD_SECTION;
    if (out_name_bytes) *out_name_bytes = name_bytes;
    return SW_OK;
}

static sw_result parse_arrays(parsed *m) {
    uint64_t mc = (uint64_t)m->frames * m->channels; /* both capped: <= 2^23 */
    if (m->refc.size != 4 * mc || m->mean.size != 4 * mc || m->wght.size != 4ull * m->channels ||
        m->rang.size != 8ull * m->channels)
        return SW_ERROR_BAD_SECTION;
    if (!all_finite_f32(m->refc.body, mc) || !all_finite_f32(m->mean.body, mc) ||
        !all_finite_f32(m->wght.body, m->channels) || !all_finite_f32(m->rang.body, 2ull * m->channels))
        return SW_ERROR_NON_FINITE;
    int any_weight = 0;
    for (uint32_t c = 0; c < m->channels; c++) {
        float w = sw__rd_f32(m->wght.body + 4 * c);
        if (w < 0.0f) return SW_ERROR_BAD_SECTION;
        any_weight |= w > 0.0f;
        if (sw__rd_f32(m->rang.body + 8 * c) > sw__rd_f32(m->rang.body + 8 * c + 4)) return SW_ERROR_BAD_SECTION;
    }
    if (!any_weight) return SW_ERROR_BAD_SECTION;
    for (int s = 0; s < 2; s++) {
        if (!m->side_seen[s]) continue;
        const section *sec = &m->side[s];
        if (sec->size < SW_SIDE_FIXED_SIZE) return SW_ERROR_BAD_SECTION;
        uint32_t k = sw__rd_u32(sec->body + 4);
        if (k < 1 || k > SW_MODEL_MAX_COMPONENTS) return SW_ERROR_LIMIT_EXCEEDED;
        uint64_t expected = SW_SIDE_FIXED_SIZE + (uint64_t)k * SW_SIDE_PER_COMPONENT + (uint64_t)k * mc * 4;
        if (sec->size != expected) return SW_ERROR_BAD_SECTION;
        for (int f = 0; f < 2; f++)
            if (!isfinite(sw__rd_f64(sec->body + 8 + 8 * f))) return SW_ERROR_NON_FINITE;
        if (!(sw__rd_f64(sec->body + 8) > 0.0)) return SW_ERROR_BAD_SECTION; /* cycle time at 0 */
        const unsigned char *c = sec->body + SW_SIDE_FIXED_SIZE;
        for (uint32_t i = 0; i < k; i++, c += SW_SIDE_PER_COMPONENT) {
            if (sw__rd_u32(c) >= m->samples) return SW_ERROR_INDEX_OUT_OF_RANGE;
            for (int f = 0; f < 3; f++)
                if (!isfinite(sw__rd_f64(c + 4 + 8 * f))) return SW_ERROR_NON_FINITE;
            double r = sw__rd_f64(c + 4);
            if (r < -1.0 || r > 1.0) return SW_ERROR_BAD_SECTION;
        }
        if (!all_finite_f32(c, (uint64_t)k * mc)) return SW_ERROR_NON_FINITE;
        m->component_count[s] = k;
    }
    return SW_OK;
}

/* GAIT (optional): gait lines for sides the file has, each at most once. */
static sw_result parse_gait(const parsed *m) {
    if (!m->gait.body) return SW_OK;
    const unsigned char *b = m->gait.body;
    if (m->gait.size < 4) return SW_ERROR_BAD_SECTION;
    uint32_t count = sw__rd_u32(b);
    if (count < 1 || count > 2) return SW_ERROR_INDEX_OUT_OF_RANGE;
    if (m->gait.size != 4u + count * SW_GAIT_PER_SIDE) return SW_ERROR_BAD_SECTION;
    int seen[2] = {0, 0};
    for (uint32_t i = 0; i < count; i++) {
        const unsigned char *line = b + 4 + i * SW_GAIT_PER_SIDE;
        uint32_t side = sw__rd_u32(line);
        if (side > 1 || !m->side_seen[side]) return SW_ERROR_INDEX_OUT_OF_RANGE;
        if (seen[side]++) return SW_ERROR_BAD_SECTION;
        for (int k = 0; k < 4; k++)
            if (!isfinite(sw__rd_f64(line + 4 + 8 * k))) return SW_ERROR_NON_FINITE;
        if (!(sw__rd_f64(line + 4) > 0.0)) return SW_ERROR_BAD_SECTION; /* the stride at 0 */
    }
    return SW_OK;
}

/* Copies the validated gait lines into the model. */
static void read_gait(const parsed *m, sw_model *model) {
    if (!m->gait.body) return;
    uint32_t count = sw__rd_u32(m->gait.body);
    for (uint32_t i = 0; i < count; i++) {
        const unsigned char *line = m->gait.body + 4 + i * SW_GAIT_PER_SIDE;
        sw__gait_lines *out = &model->gait[sw__rd_u32(line)];
        out->known = 1;
        out->lines.stride_intercept = sw__rd_f64(line + 4);
        out->lines.stride_slope = sw__rd_f64(line + 12);
        out->lines.ground_linear = sw__rd_f64(line + 20);
        out->lines.ground_square = sw__rd_f64(line + 28);
    }
}

static sw_result validate(const unsigned char *p, size_t size, parsed *m) {
    if (size < SW_MODEL_HEADER_SIZE) return SW_ERROR_TRUNCATED;
    if (memcmp(p, sw__model_magic, sizeof sw__model_magic) != 0) return SW_ERROR_BAD_MAGIC;
    uint32_t version = sw__rd_u32(p + 8);
    if (version < SW_MODEL_FORMAT_VERSION) return SW_ERROR_VERSION_TOO_OLD;
    if (version > SW_MODEL_FORMAT_VERSION) return SW_ERROR_VERSION_TOO_NEW;
    uint32_t header_size = sw__rd_u32(p + 12), flags = sw__rd_u32(p + 16), sections = sw__rd_u32(p + 20);
    uint64_t payload = sw__rd_u64(p + 24);
    if (header_size != SW_MODEL_HEADER_SIZE || (flags & ~SW_MODEL_FLAG_DOWNHILL) || sw__rd_u32(p + 36) != 0 ||
        sections < 1 || sections > SW_MODEL_MAX_SECTIONS)
        return SW_ERROR_BAD_HEADER;
    if (payload > size - header_size) return SW_ERROR_TRUNCATED; /* subtraction: cannot overflow */
    if (payload < size - header_size) return SW_ERROR_BAD_HEADER;
    const unsigned char *body = p + header_size;
    if (sw__crc32(0, body, (size_t)payload) != sw__rd_u32(p + 32)) return SW_ERROR_CHECKSUM_MISMATCH;
    sw_result r = find_sections(body, payload, sections, m);
    if (r == SW_OK) r = parse_meta(m);
    if (r == SW_OK && ((flags & SW_MODEL_FLAG_DOWNHILL) != 0) != (m->side_seen[1] != 0)) r = SW_ERROR_BAD_HEADER;
    if (r == SW_OK) r = parse_skel(m, NULL, NULL, NULL, &m->name_bytes);
    if (r == SW_OK) r = parse_arrays(m);
    if (r == SW_OK) r = parse_gait(m);
    return r;
}


/* Where a loaded model's pieces stand in its one block. */
typedef struct model_pieces {
    sw_model *model;
    sw_model_joint *joints;
    char *names;
    unsigned char *types;
    float *reference, *mean, *weights, *ranges;
    int *pca_index;
    double *r, *intercept, *slope;
    float *components, *directions;
} model_pieces;

/* The model's block (sw__layout), from the validated counts: every count is capped and the file
 * (<= 1 GiB) bounds the arrays, so no size overflows. With memory NULL it only measures; else
 * *out gets where each piece stands. Returns the block's size. */
static size_t model_layout(const parsed *m, void *memory, model_pieces *out) {
    size_t mc = (size_t)m->frames * m->channels, k = (size_t)m->component_count[0] + m->component_count[1];
    sw__layout l = {memory, 0};
    out->model = sw__layout_take(&l, sizeof(sw_model));
    out->joints = sw__layout_take(&l, m->joints * sizeof(sw_model_joint));
    out->names = sw__layout_take(&l, (size_t)m->name_bytes);
    out->types = sw__layout_take(&l, m->channels);
    out->reference = sw__layout_take(&l, mc * sizeof(float));
    out->mean = sw__layout_take(&l, mc * sizeof(float));
    out->weights = sw__layout_take(&l, m->channels * sizeof(float));
    out->ranges = sw__layout_take(&l, 2 * (size_t)m->channels * sizeof(float));
    out->pca_index = sw__layout_take(&l, k * sizeof(int));
    out->r = sw__layout_take(&l, k * sizeof(double));
    out->intercept = sw__layout_take(&l, k * sizeof(double));
    out->slope = sw__layout_take(&l, k * sizeof(double));
    out->components = sw__layout_take(&l, k * mc * sizeof(float));
    out->directions = sw__layout_take(&l, 2 * (mc + 2 * (size_t)m->channels) * sizeof(float));
    return l.size;
}

/* The desc's allocator (malloc/free for no desc or a zeroed one). Returns 0 for a desc size
 * this library does not know or half an allocator. */
static int model_allocator(const sw_model_desc *desc, sw_allocator *out) {
    sw_model_desc d = {0};
    if (desc && !SW__DESC_READ(&d, desc)) return 0;
    if (!d.allocator.alloc != !d.allocator.free) return 0;
    *out = sw__allocator_or_default(d.allocator);
    return 1;
}

static void read_f32s(float *out, const unsigned char *p, uint64_t count) {
    for (uint64_t i = 0; i < count; i++) out[i] = sw__rd_f32(p + 4 * i);
}

sw_result sw_model_load_memory(const void *data, size_t size, const sw_model_desc *desc, sw_model **out) {
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    *out = NULL;
    if (!data) return SW_ERROR_INVALID_ARGUMENT;
    if (size > SW_MODEL_MAX_SIZE) return SW_ERROR_FILE_TOO_LARGE;
    sw_allocator a;
    if (!model_allocator(desc, &a)) return SW_ERROR_INVALID_ARGUMENT;
    parsed m;
    memset(&m, 0, sizeof m);
    sw_result r = validate(data, size, &m);
    if (r != SW_OK) return r;

    model_pieces pc;
    size_t total = model_layout(&m, NULL, &pc), mc = (size_t)m.frames * m.channels;
    void *block = a.alloc(total, a.user);
    if (!block) return SW_ERROR_OUT_OF_MEMORY;
    memset(block, 0, total);
    model_layout(&m, block, &pc);
    sw_model *model = pc.model;
    model->allocator = a;
    model->joints = pc.joints;
    char *names = pc.names;
    unsigned char *types = pc.types;
    model->reference = pc.reference;
    model->mean = pc.mean;
    model->weights = pc.weights;
    model->ranges = pc.ranges;
    int *pca_index = pc.pca_index;
    double *rs = pc.r, *intercepts = pc.intercept, *slopes = pc.slope;
    float *components = pc.components, *directions = pc.directions;

    parse_skel(&m, model, names, types, NULL); /* validated above: cannot fail */
    read_f32s(model->reference, m.refc.body, mc);
    read_f32s(model->mean, m.mean.body, mc);
    read_f32s(model->weights, m.wght.body, m.channels);
    read_f32s(model->ranges, m.rang.body, 2ull * m.channels);
    memcpy(model->parameter, m.name, m.name_len);
    model->parameter[m.name_len] = '\0';

    size_t k_at = 0;
    for (int s = 0; s < 2; s++) {
        if (!m.side_seen[s]) continue;
        const unsigned char *b = m.side[s].body;
        sw_model_side *side = &model->sides[model->side_count++];
        side->side = s;
        side->component_count = (int)m.component_count[s];
        side->cycle_intercept = sw__rd_f64(b + 8);
        side->cycle_slope = sw__rd_f64(b + 16);
        side->pca_index = pca_index + k_at;
        side->r = rs + k_at;
        side->intercept = intercepts + k_at;
        side->slope = slopes + k_at;
        side->components = components + k_at * mc;
        const unsigned char *c = b + SW_SIDE_FIXED_SIZE;
        for (uint32_t i = 0; i < m.component_count[s]; i++, c += SW_SIDE_PER_COMPONENT) {
            pca_index[k_at + i] = (int)sw__rd_u32(c);
            rs[k_at + i] = sw__rd_f64(c + 4);
            intercepts[k_at + i] = sw__rd_f64(c + 12);
            slopes[k_at + i] = sw__rd_f64(c + 20);
        }
        read_f32s(components + k_at * mc, c, (uint64_t)m.component_count[s] * mc);
        /* The difference vector per unit of the parameter, once, for every character. */
        const size_t padded = mc + 2 * (size_t)m.channels;
        float *d = model->direction[s] = directions + (size_t)s * padded + m.channels;
        model->direction_padded[s] = d - m.channels;
        for (size_t i = 0; i < mc; i++) {
            double sum = 0.0;
            for (int q = 0; q < side->component_count; q++) sum += side->slope[q] * (double)side->components[(size_t)q * mc + i];
            d[i] = (float)sum;
            if (!isfinite(d[i])) { /* finite lines and components can still overflow a float */
                a.free(block, a.user);
                return SW_ERROR_NON_FINITE;
            }
        }
        /* Closed at the seam like every own cycle, so that a walk at a slope loops without a
         * hitch too, and padded for the cubic. */
        sw__loop_close(d, (int)m.frames, (int)m.channels, m.channels, NULL);
        sw__loop_pad(d, (int)m.frames, (int)m.channels, model->direction_padded[s]);
        model->has_side[s] = 1;
        k_at += m.component_count[s];
    }

    read_gait(&m, model);
    model->root_height = -1;
    for (int k = 0; k < model->joints[0].channel_count; k++)
        if (model->joints[0].channels[k] == 1) model->root_height = k;
    sw_model_info *info = &model->info;
    info->format_version = SW_MODEL_FORMAT_VERSION;
    info->file_size = size;
    info->channel_count = (int)m.channels;
    info->frame_count = (int)m.frames;
    info->joint_count = (int)m.joints;
    info->people_count = (int)m.people;
    info->sample_count = (int)m.samples;
    info->side_count = (int)m.side_count;
    info->parameter = model->parameter;
    info->parameter_min = m.parameter_min;
    info->parameter_max = m.parameter_max;
    info->reference_duration = m.reference_duration;
    info->dtw_band = m.dtw_band;
    info->dtw_slope_factor = m.dtw_slope_factor;
    info->dtw_max_run = (int)m.dtw_max_run;
    *out = model;
    return SW_OK;
}

sw_result sw_model_load_file(const char *path, const sw_model_desc *desc, sw_model **out) {
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    *out = NULL;
    if (!path) return SW_ERROR_INVALID_ARGUMENT;
    FILE *f = fopen(path, "rb");
    if (!f) return SW_ERROR_IO;
    if (fseek(f, 0, SEEK_END) != 0) {
        fclose(f);
        return SW_ERROR_IO;
    }
    long length = ftell(f);
    if (length < 0 || fseek(f, 0, SEEK_SET) != 0) {
        fclose(f);
        return SW_ERROR_IO;
    }
    if ((unsigned long)length > SW_MODEL_MAX_SIZE) {
        fclose(f);
        return SW_ERROR_FILE_TOO_LARGE;
    }
    sw_allocator a;
    if (!model_allocator(desc, &a)) {
        fclose(f);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    size_t size = (size_t)length;
    unsigned char *buf = a.alloc(size ? size : 1, a.user);
    if (!buf) {
        fclose(f);
        return SW_ERROR_OUT_OF_MEMORY;
    }
    size_t got = fread(buf, 1, size, f);
    int failed = ferror(f) || got != size;
    fclose(f);
    sw_result r = failed ? SW_ERROR_IO : sw_model_load_memory(buf, size, desc, out);
    a.free(buf, a.user);
    return r;
}

void sw_model_destroy(sw_model *model) {
    if (!model) return;
    sw_allocator a = model->allocator;
    a.free(model, a.user);
}

sw_result sw_model_get_info(const sw_model *model, sw_model_info *out) {
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    if (!model) {
        memset(out, 0, sizeof *out);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    *out = model->info;
    return SW_OK;
}

sw_result sw_model_get_joint(const sw_model *model, int joint, sw_model_joint *out) {
    if (!model || !out) return SW_ERROR_INVALID_ARGUMENT;
    if (joint < 0 || joint >= model->info.joint_count) return SW_ERROR_INDEX_OUT_OF_RANGE;
    *out = model->joints[joint];
    return SW_OK;
}

sw_result sw_model_get_side(const sw_model *model, int side, sw_model_side *out) {
    if (!model || !out) return SW_ERROR_INVALID_ARGUMENT;
    for (int i = 0; i < model->side_count; i++) {
        if (model->sides[i].side == side) {
            *out = model->sides[i];
            return SW_OK;
        }
    }
    return SW_ERROR_INDEX_OUT_OF_RANGE;
}

sw_result sw_model_get_gait(const sw_model *model, int side, sw_model_gait *out) {
    if (!model || !out) return SW_ERROR_INVALID_ARGUMENT;
    if (side < 0 || side > 1 || !model->has_side[side]) return SW_ERROR_INDEX_OUT_OF_RANGE;
    if (!model->gait[side].known) return SW_ERROR_MISSING_SECTION;
    *out = model->gait[side].lines;
    return SW_OK;
}

const float *sw_model_reference(const sw_model *model) { return model ? model->reference : NULL; }
const float *sw_model_mean(const sw_model *model) { return model ? model->mean : NULL; }
const float *sw_model_weights(const sw_model *model) { return model ? model->weights : NULL; }
const float *sw_model_channel_ranges(const sw_model *model) { return model ? model->ranges : NULL; }
const float *sw_model_direction(const sw_model *model, int side) {
    return model && (side == 0 || side == 1) ? model->direction[side] : NULL;
}
