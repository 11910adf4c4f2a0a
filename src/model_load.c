/* Loading a model file: validate every byte first (docs/model-format.md), then copy what the
 * runtime keeps into one allocation. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "allocator.h"
#include "crc32.h"
#include "desc.h"
#include "loop.h"
#include "model_check.h"
#include "model_format.h"
#include "model_internal.h"
#include "registration.h"

/* A known section found in the payload: where its body is. */
typedef struct section {
    const unsigned char *body;
    uint32_t size;
} section;

typedef struct parsed {
    section meta, skel, refc, wght, mean, rang, side[2], algn, gait;
    int side_seen[2];
    uint32_t channels, frames, joints, people, samples, side_count;
    double parameter_min, parameter_max, reference_duration, dtw_band, dtw_slope_factor;
    uint32_t dtw_max_run, name_len;
    const unsigned char *name;
    uint32_t component_count[2];
    uint64_t name_bytes; /* all joint names with their NULs */
    uint32_t method, feet[2], smoothing;
    double events[SW__EVENT_COUNT], events_band;
    int no_events;       /* ALGN's events all 0: the reference has none */
    sw__chain chains[2]; /* ALGN's feet, root to toe tip */
    char *why;           /* sw__model_check's sentence, or NULL when loading */
    size_t why_size;
} parsed;

/* Returns r, and for sw__model_check says where and why: the section, the field and the value
 * ("SKEL, joint 3: parent 7 is not an earlier joint"). Loading passes no buffer: the runtime
 * has no message channel, only the code. */
static sw_result refuse(parsed *m, sw_result r, const char *format, ...) {
    if (m->why && m->why_size) {
        va_list args;
        va_start(args, format);
        vsnprintf(m->why, m->why_size, format, args);
        va_end(args);
    }
    return r;
}

/* The index of the first non-finite binary32 of count, or count when all are finite. */
static uint64_t first_non_finite(const unsigned char *p, uint64_t count) {
    for (uint64_t i = 0; i < count; i++)
        if (!isfinite(sw__rd_f32(p + 4 * i))) return i;
    return count;
}

/* The tag as text ("SKEL"), or its hex value when it is not four printable bytes. */
typedef struct tag_text {
    char s[16];
} tag_text;
static tag_text tag_name(uint32_t tag) {
    tag_text t;
    unsigned char c[4] = {(unsigned char)tag, (unsigned char)(tag >> 8), (unsigned char)(tag >> 16),
                          (unsigned char)(tag >> 24)};
    int printable = 1;
    for (int i = 0; i < 4; i++) printable &= c[i] >= 0x20 && c[i] < 0x7f;
    if (printable) snprintf(t.s, sizeof t.s, "%c%c%c%c", c[0], c[1], c[2], c[3]);
    else snprintf(t.s, sizeof t.s, "0x%08x", (unsigned)tag);
    return t;
}

/* Walks the payload's sections, remembering the known ones. */
static sw_result find_sections(const unsigned char *payload, uint64_t size, uint32_t count, parsed *m) {
    uint64_t pos = 0;
    for (uint32_t s = 0; s < count; s++) {
        if (size - pos < 8)
            return refuse(m, SW_ERROR_BAD_SECTION, "section %u of %u: its header would end past the payload at byte %llu",
                          s + 1, count, (unsigned long long)size);
        uint32_t tag = sw__rd_u32(payload + pos), body = sw__rd_u32(payload + pos + 4);
        tag_text name = tag_name(tag);
        pos += 8;
        if (body > size - pos)
            return refuse(m, SW_ERROR_BAD_SECTION, "section %u (%s): its size %u runs past the payload", s + 1, name.s,
                          body);
        const unsigned char *b = payload + pos;
        uint64_t padded = ((uint64_t)body + 3u) & ~(uint64_t)3u;
        if (padded > size - pos)
            return refuse(m, SW_ERROR_BAD_SECTION, "section %u (%s): its padding to 4 bytes runs past the payload", s + 1,
                          name.s);
        for (uint64_t k = body; k < padded; k++)
            if (payload[pos + k] != 0) /* keeps files canonical */
                return refuse(m, SW_ERROR_BAD_SECTION, "section %u (%s): a padding byte is not 0", s + 1, name.s);
        pos += padded;
        section *slot = NULL;
        switch (tag) {
        case SW_TAG_META: slot = &m->meta; break;
        case SW_TAG_SKEL: slot = &m->skel; break;
        case SW_TAG_REFC: slot = &m->refc; break;
        case SW_TAG_WGHT: slot = &m->wght; break;
        case SW_TAG_MEAN: slot = &m->mean; break;
        case SW_TAG_RANG: slot = &m->rang; break;
        case SW_TAG_ALGN: slot = &m->algn; break;
        case SW_TAG_GAIT: slot = &m->gait; break;
        case SW_TAG_SIDE: {
            if (body < 4) return refuse(m, SW_ERROR_BAD_SECTION, "SIDE: %u bytes, too short for its side field", body);
            uint32_t side = sw__rd_u32(b);
            if (side > 1) return refuse(m, SW_ERROR_INDEX_OUT_OF_RANGE, "SIDE, side: %u is neither 0 (uphill) nor 1 (downhill)", side);
            if (m->side_seen[side]) return refuse(m, SW_ERROR_BAD_SECTION, "SIDE: side %u appears twice", side);
            m->side_seen[side] = 1;
            slot = &m->side[side];
            break;
        }
        default: continue; /* unknown: skipped, for files that add sections */
        }
        if (slot->body) return refuse(m, SW_ERROR_BAD_SECTION, "%s: the section appears twice", name.s);
        slot->body = b;
        slot->size = body;
    }
    if (pos != size)
        return refuse(m, SW_ERROR_BAD_SECTION, "%llu bytes after the last of the %u sections",
                      (unsigned long long)(size - pos), count);
    const struct {
        const section *sec;
        const char *name;
    } required[] = {{&m->meta, "META"}, {&m->skel, "SKEL"}, {&m->refc, "REFC"},
                    {&m->wght, "WGHT"}, {&m->mean, "MEAN"}, {&m->rang, "RANG"}};
    for (size_t i = 0; i < sizeof required / sizeof required[0]; i++)
        if (!required[i].sec->body) return refuse(m, SW_ERROR_MISSING_SECTION, "%s: the required section is missing", required[i].name);
    if (!m->side_seen[0] && !m->side_seen[1]) return refuse(m, SW_ERROR_MISSING_SECTION, "SIDE: no side section");
    return SW_OK;
}

static sw_result parse_meta(parsed *m) {
    const unsigned char *b = m->meta.body;
    if (m->meta.size < SW_META_FIXED_SIZE)
        return refuse(m, SW_ERROR_BAD_SECTION, "META: %u bytes, the fixed fields need %u", m->meta.size, SW_META_FIXED_SIZE);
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
    const struct {
        const char *field;
        uint32_t value, min, max;
    } counts[] = {{"channel_count", m->channels, 1, SW_MODEL_MAX_CHANNELS},
                  {"frame_count", m->frames, 4, SW_MODEL_MAX_FRAMES},
                  {"joint_count", m->joints, 1, SW_MODEL_MAX_JOINTS},
                  {"parameter name length", m->name_len, 1, SW_MODEL_NAME_MAX},
                  {"samples", m->samples, 0, SW_MODEL_MAX_SAMPLES},
                  {"people", m->people, 0, m->samples},
                  {"dtw_max_run", m->dtw_max_run, 0, SW_MODEL_MAX_FRAMES}};
    for (size_t i = 0; i < sizeof counts / sizeof counts[0]; i++)
        if (counts[i].value < counts[i].min || counts[i].value > counts[i].max)
            return refuse(m, SW_ERROR_LIMIT_EXCEEDED, "META, %s: %u is outside %u..%u", counts[i].field, counts[i].value,
                          counts[i].min, counts[i].max);
    if (m->side_count < 1 || m->side_count > 2)
        return refuse(m, SW_ERROR_INDEX_OUT_OF_RANGE, "META, side_count: %u is neither 1 nor 2", m->side_count);
    if ((uint64_t)m->meta.size != (uint64_t)SW_META_FIXED_SIZE + m->name_len)
        return refuse(m, SW_ERROR_BAD_SECTION, "META: %u bytes, the fixed fields and a %u-byte name make %u", m->meta.size,
                      m->name_len, SW_META_FIXED_SIZE + m->name_len);
    const struct {
        const char *field;
        double value;
    } reals[] = {{"parameter_min", m->parameter_min},       {"parameter_max", m->parameter_max},
                 {"reference_duration", m->reference_duration}, {"dtw_band", m->dtw_band},
                 {"dtw_slope_factor", m->dtw_slope_factor}};
    for (size_t i = 0; i < sizeof reals / sizeof reals[0]; i++)
        if (!isfinite(reals[i].value)) return refuse(m, SW_ERROR_NON_FINITE, "META, %s: %g is not finite", reals[i].field, reals[i].value);
    if (m->parameter_min > m->parameter_max)
        return refuse(m, SW_ERROR_BAD_SECTION, "META, parameter_min: %g is above parameter_max %g", m->parameter_min, m->parameter_max);
    if (!(m->reference_duration > 0.0))
        return refuse(m, SW_ERROR_BAD_SECTION, "META, reference_duration: %g is not above 0", m->reference_duration);
    if (!(m->dtw_band > 0.0) || m->dtw_band > 1.0)
        return refuse(m, SW_ERROR_BAD_SECTION, "META, dtw_band: %g is outside (0, 1]", m->dtw_band);
    if (!(m->dtw_slope_factor >= 1.0) || m->dtw_slope_factor > 1000.0)
        return refuse(m, SW_ERROR_BAD_SECTION, "META, dtw_slope_factor: %g is outside [1, 1000]", m->dtw_slope_factor);
    m->name = b + SW_META_FIXED_SIZE;
    for (uint32_t i = 0; i < m->name_len; i++)
        if (m->name[i] < 0x21 || m->name[i] > 0x7e)
            return refuse(m, SW_ERROR_BAD_SECTION, "META, parameter name: byte %u (0x%02x) is not a printable character", i,
                          m->name[i]);
    if ((uint32_t)(m->side_seen[0] + m->side_seen[1]) != m->side_count)
        return refuse(m, SW_ERROR_MISSING_SECTION, "META, side_count: %u, but the file has %d SIDE section%s", m->side_count,
                      m->side_seen[0] + m->side_seen[1], m->side_seen[0] + m->side_seen[1] == 1 ? "" : "s");
    return SW_OK;
}

/* One SKEL joint as the file holds it: the name and channel types point into the file. */
typedef struct skel_joint {
    const unsigned char *name, *chan;
    uint32_t len, count, has_end;
    int32_t parent;
    double offset[3], end_site[3];
} skel_joint;

/* Joint j's name: its length byte and printable bytes. Advances *b past it. */
static sw_result parse_joint_name(parsed *m, const unsigned char **b, const unsigned char *end, uint32_t j, skel_joint *o) {
    if (end - *b < 1) return refuse(m, SW_ERROR_BAD_SECTION, "SKEL: ends before joint %u of %u", j, m->joints);
    uint32_t len = *(*b)++;
    if (len < 1 || len > SW_MODEL_NAME_MAX)
        return refuse(m, SW_ERROR_BAD_SECTION, "SKEL, joint %u: a name of %u bytes, outside 1..%u", j, len, SW_MODEL_NAME_MAX);
    if ((uint64_t)(end - *b) < (uint64_t)len + 4 + 24 + 1)
        return refuse(m, SW_ERROR_BAD_SECTION, "SKEL, joint %u: ends inside the joint", j);
    const unsigned char *name = *b;
    for (uint32_t i = 0; i < len; i++)
        if (name[i] < 0x21 || name[i] > 0x7e)
            return refuse(m, SW_ERROR_BAD_SECTION, "SKEL, joint %u name: byte %u (0x%02x) is not a printable character", j, i,
                          name[i]);
    o->name = name;
    o->len = len;
    *b += len;
    return SW_OK;
}

/* Joint j's end site flag and, when set, its finite offset. Advances *b past them. */
static sw_result parse_joint_end_site(parsed *m, const unsigned char **b, const unsigned char *end, uint32_t j,
                                      skel_joint *o) {
    int len = (int)o->len;
    uint32_t has_end = *(*b)++;
    if (has_end > 1)
        return refuse(m, SW_ERROR_BAD_SECTION, "SKEL, joint %u (%.*s) has_end_site: %u is neither 0 nor 1", j, len, o->name,
                      has_end);
    o->has_end = has_end;
    o->end_site[0] = o->end_site[1] = o->end_site[2] = 0;
    if (!has_end) return SW_OK;
    if (end - *b < 24) return refuse(m, SW_ERROR_BAD_SECTION, "SKEL, joint %u: ends inside the end site", j);
    for (int k = 0; k < 3; k++) {
        o->end_site[k] = sw__rd_f64(*b + 8 * k);
        if (!isfinite(o->end_site[k]))
            return refuse(m, SW_ERROR_NON_FINITE, "SKEL, joint %u (%.*s) end_site[%d]: %g is not finite", j, len, o->name, k,
                          o->end_site[k]);
    }
    *b += 24;
    return SW_OK;
}

/* Joint j of SKEL at *b: name, parent, offset, channels, end site, each checked. Advances *b
 * past the joint. */
static sw_result parse_joint(parsed *m, const unsigned char **b, const unsigned char *end, uint32_t j, skel_joint *o) {
    sw_result r = parse_joint_name(m, b, end, j, o);
    if (r != SW_OK) return r;
    int len = (int)o->len;
    o->parent = (int32_t)sw__rd_u32(*b);
    *b += 4;
    if ((j == 0 && o->parent != -1) || (j > 0 && (o->parent < 0 || (uint32_t)o->parent >= j)))
        return refuse(m, SW_ERROR_INDEX_OUT_OF_RANGE, "SKEL, joint %u (%.*s) parent: %d is not %s", j, len, o->name,
                      (int)o->parent, j == 0 ? "-1 (the root)" : "an earlier joint");
    for (int k = 0; k < 3; k++) {
        o->offset[k] = sw__rd_f64(*b + 8 * k);
        if (!isfinite(o->offset[k]))
            return refuse(m, SW_ERROR_NON_FINITE, "SKEL, joint %u (%.*s) offset[%d]: %g is not finite", j, len, o->name, k,
                          o->offset[k]);
    }
    *b += 24;
    uint32_t count = *(*b)++;
    if (count > 6)
        return refuse(m, SW_ERROR_LIMIT_EXCEEDED, "SKEL, joint %u (%.*s) channel count: %u is more than 6", j, len, o->name,
                      count);
    if ((uint64_t)(end - *b) < (uint64_t)count + 1)
        return refuse(m, SW_ERROR_BAD_SECTION, "SKEL, joint %u: ends inside the joint's channels", j);
    const unsigned char *chan = *b;
    for (uint32_t c = 0; c < count; c++)
        if (chan[c] > 5)
            return refuse(m, SW_ERROR_INDEX_OUT_OF_RANGE, "SKEL, joint %u (%.*s) channel %u type: %u is not 0..5", j, len,
                          o->name, c, chan[c]);
    o->chan = chan;
    o->count = count;
    *b += count;
    return parse_joint_end_site(m, b, end, j, o);
}

/* Copies a validated joint into the model: its name and channel types at the running offsets
 * into the model's names and types. */
static void fill_joint(const skel_joint *in, sw_model_joint *out, char *names, uint64_t name_bytes, unsigned char *types,
                       uint32_t channels) {
    memcpy(names + name_bytes, in->name, in->len);
    names[name_bytes + in->len] = '\0';
    out->name = names + name_bytes;
    out->parent = in->parent;
    memcpy(out->offset, in->offset, sizeof in->offset);
    memcpy(types + channels, in->chan, in->count);
    out->channels = types + channels;
    out->channel_count = (int)in->count;
    out->first_channel = (int)channels;
    out->has_end_site = (int)in->has_end;
    memcpy(out->end_site, in->end_site, sizeof in->end_site);
}

/* Walks SKEL once to validate it; `fill` (optional) receives the joints. */
static sw_result parse_skel(parsed *m, sw_model *fill, char *names, unsigned char *types, uint64_t *out_name_bytes) {
    const unsigned char *b = m->skel.body, *end = b + m->skel.size;
    uint32_t channels = 0;
    uint64_t name_bytes = 0;
    for (uint32_t j = 0; j < m->joints; j++) {
        skel_joint joint = {0}; /* zeroed: GCC -O3 cannot see that refuse never returns SW_OK */
        sw_result r = parse_joint(m, &b, end, j, &joint);
        if (r != SW_OK) return r;
        if (channels + joint.count > m->channels)
            return refuse(m, SW_ERROR_BAD_SECTION, "SKEL, joint %u: the joints' channels pass META's channel_count %u", j,
                          m->channels);
        if (fill) fill_joint(&joint, &fill->joints[j], names, name_bytes, types, channels);
        channels += joint.count;
        name_bytes += joint.len + 1;
    }
    if (b != end) return refuse(m, SW_ERROR_BAD_SECTION, "SKEL: %lld bytes after joint %u", (long long)(end - b), m->joints - 1);
    if (channels != m->channels)
        return refuse(m, SW_ERROR_BAD_SECTION, "SKEL: the joints have %u channels, META's channel_count says %u", channels,
                      m->channels);
    if (out_name_bytes) *out_name_bytes = name_bytes;
    return SW_OK;
}

/* One binary32 array section's size, and then (finite = 1) its values. */
static sw_result check_array(parsed *m, const section *sec, const char *name, uint64_t count, const char *shape,
                             int finite) {
    if (!finite) {
        if ((uint64_t)sec->size == 4 * count) return SW_OK;
        return refuse(m, SW_ERROR_BAD_SECTION, "%s: %u bytes, %s binary32 make %llu", name, sec->size, shape,
                      (unsigned long long)(4 * count));
    }
    uint64_t bad = first_non_finite(sec->body, count);
    if (bad == count) return SW_OK;
    return refuse(m, SW_ERROR_NON_FINITE, "%s, value %llu: %g is not finite", name, (unsigned long long)bad,
                  (double)sw__rd_f32(sec->body + 4 * bad));
}

/* The side's difference vector D = sum_k slope_k e_k, as the loader computes it for every
 * character: finite lines and components can still overflow a float; and D times the largest
 * slope a character may ask for must stay within SW_MODEL_MAX_DELTA. */
static sw_result check_direction(parsed *m, int s, uint64_t mc) {
    const unsigned char *b = m->side[s].body, *comp = b + SW_SIDE_FIXED_SIZE + (size_t)m->component_count[s] * SW_SIDE_PER_COMPONENT;
    double largest = 0.0;
    uint64_t at = 0;
    for (uint64_t i = 0; i < mc; i++) {
        double sum = 0.0;
        for (uint32_t q = 0; q < m->component_count[s]; q++)
            sum += sw__rd_f64(b + SW_SIDE_FIXED_SIZE + (size_t)q * SW_SIDE_PER_COMPONENT + 20) *
                   (double)sw__rd_f32(comp + 4 * ((uint64_t)q * mc + i));
        if (!isfinite((float)sum))
            return refuse(m, SW_ERROR_NON_FINITE, "SIDE %d, difference vector value %llu: the components times their slopes "
                          "overflow a float (%g)", s, (unsigned long long)i, sum);
        if (fabs((double)(float)sum) > largest) {
            largest = fabs((double)(float)sum);
            at = i;
        }
    }
    double reach = SW_MODEL_MAX_EXTRAPOLATION * fmax(fabs(m->parameter_min), fabs(m->parameter_max));
    if (largest * reach > SW_MODEL_MAX_DELTA)
        return refuse(m, SW_ERROR_LIMIT_EXCEEDED, "SIDE %d, difference vector value %llu: %g per unit times the largest "
                      "slope a character may ask for (%g) passes %g", s, (unsigned long long)at, largest, reach,
                      SW_MODEL_MAX_DELTA);
    return SW_OK;
}

static sw_result parse_arrays(parsed *m) {
    uint64_t mc = (uint64_t)m->frames * m->channels; /* both capped: <= 2^23 */
    sw_result r = SW_OK;
    for (int finite = 0; finite < 2 && r == SW_OK; finite++) { /* every size, then every value */
        r = check_array(m, &m->refc, "REFC", mc, "M x C", finite);
        if (r == SW_OK) r = check_array(m, &m->mean, "MEAN", mc, "M x C", finite);
        if (r == SW_OK) r = check_array(m, &m->wght, "WGHT", m->channels, "C", finite);
        if (r == SW_OK) r = check_array(m, &m->rang, "RANG", 2ull * m->channels, "2 x C", finite);
    }
    if (r != SW_OK) return r;
    int any_weight = 0;
    for (uint32_t c = 0; c < m->channels; c++) {
        float w = sw__rd_f32(m->wght.body + 4 * c);
        if (w < 0.0f) return refuse(m, SW_ERROR_BAD_SECTION, "WGHT, channel %u: the weight %g is negative", c, (double)w);
        any_weight |= w > 0.0f;
        float lo = sw__rd_f32(m->rang.body + 8 * c), hi = sw__rd_f32(m->rang.body + 8 * c + 4);
        if (lo > hi) return refuse(m, SW_ERROR_BAD_SECTION, "RANG, channel %u: min %g is above max %g", c, (double)lo, (double)hi);
    }
    if (!any_weight) return refuse(m, SW_ERROR_BAD_SECTION, "WGHT: every weight is 0");
    for (int s = 0; s < 2; s++) {
        if (!m->side_seen[s]) continue;
        const section *sec = &m->side[s];
        if (sec->size < SW_SIDE_FIXED_SIZE)
            return refuse(m, SW_ERROR_BAD_SECTION, "SIDE %d: %u bytes, the fixed fields need %u", s, sec->size, SW_SIDE_FIXED_SIZE);
        uint32_t k = sw__rd_u32(sec->body + 4);
        if (k < 1 || k > SW_MODEL_MAX_COMPONENTS)
            return refuse(m, SW_ERROR_LIMIT_EXCEEDED, "SIDE %d, component count: %u is outside 1..%d", s, k, SW_MODEL_MAX_COMPONENTS);
        uint64_t expected = SW_SIDE_FIXED_SIZE + (uint64_t)k * SW_SIDE_PER_COMPONENT + (uint64_t)k * mc * 4;
        if (sec->size != expected)
            return refuse(m, SW_ERROR_BAD_SECTION, "SIDE %d: %u bytes, %u components of %u x %u make %llu", s, sec->size, k,
                          m->frames, m->channels, (unsigned long long)expected);
        static const char *const line[2] = {"cycle_intercept", "cycle_slope"};
        for (int f = 0; f < 2; f++) {
            double v = sw__rd_f64(sec->body + 8 + 8 * f);
            if (!isfinite(v)) return refuse(m, SW_ERROR_NON_FINITE, "SIDE %d, %s: %g is not finite", s, line[f], v);
        }
        double at_zero = sw__rd_f64(sec->body + 8);
        if (!(at_zero > 0.0))
            return refuse(m, SW_ERROR_BAD_SECTION, "SIDE %d, cycle_intercept: %g seconds is not above 0", s, at_zero);
        const unsigned char *c = sec->body + SW_SIDE_FIXED_SIZE;
        static const char *const fields[3] = {"r", "intercept", "slope"};
        for (uint32_t i = 0; i < k; i++, c += SW_SIDE_PER_COMPONENT) {
            uint32_t index = sw__rd_u32(c);
            if (index >= m->samples)
                return refuse(m, SW_ERROR_INDEX_OUT_OF_RANGE, "SIDE %d, component %u pca_index: %u is not below the %u samples", s,
                              i, index, m->samples);
            for (int f = 0; f < 3; f++) {
                double v = sw__rd_f64(c + 4 + 8 * f);
                if (!isfinite(v))
                    return refuse(m, SW_ERROR_NON_FINITE, "SIDE %d, component %u %s: %g is not finite", s, i, fields[f], v);
            }
            double corr = sw__rd_f64(c + 4);
            if (corr < -1.0 || corr > 1.0)
                return refuse(m, SW_ERROR_BAD_SECTION, "SIDE %d, component %u r: %g is outside [-1, 1]", s, i, corr);
        }
        uint64_t bad = first_non_finite(c, (uint64_t)k * mc);
        if (bad < (uint64_t)k * mc)
            return refuse(m, SW_ERROR_NON_FINITE, "SIDE %d, component %llu, value %llu: %g is not finite", s,
                          (unsigned long long)(bad / mc), (unsigned long long)(bad % mc), (double)sw__rd_f32(c + 4 * bad));
        m->component_count[s] = k;
        r = check_direction(m, s, mc);
        if (r != SW_OK) return r;
    }
    return SW_OK;
}

/* Where each joint of a validated SKEL starts, and its first channel: sw__chain_build reads
 * joints out of order. */
typedef struct skel_index {
    const unsigned char *skel;
    uint32_t at[SW_MODEL_MAX_JOINTS];
    uint32_t first_channel[SW_MODEL_MAX_JOINTS];
} skel_index;

static void index_skel(const parsed *m, skel_index *ix) {
    const unsigned char *b = m->skel.body;
    uint32_t at = 0, channels = 0;
    ix->skel = b;
    for (uint32_t j = 0; j < m->joints; j++) {
        ix->at[j] = at;
        ix->first_channel[j] = channels;
        uint32_t len = b[at], count = b[at + 1 + len + 4 + 24];
        at += 1 + len + 4 + 24 + 1 + count;
        at += 1 + (b[at] ? 24u : 0u);
        channels += count;
    }
}

/* Joint j of a validated SKEL (sw__joint_reader over a skel_index). */
static void read_skel_joint(const void *index, int j, sw__skeleton_joint *out) {
    const skel_index *ix = index;
    const unsigned char *b = ix->skel + ix->at[j];
    uint32_t len = *b++;
    b += len;
    out->parent = (int32_t)sw__rd_u32(b);
    b += 4;
    for (int k = 0; k < 3; k++) out->offset[k] = sw__rd_f64(b + 8 * k);
    b += 24;
    out->channel_count = *b++;
    /* validated: at most 6; the bound keeps the copy inside regardless */
    for (int c = 0; c < out->channel_count && c < 6; c++) out->channels[c] = b[c];
    b += out->channel_count;
    out->first_channel = (int)ix->first_channel[j];
    out->has_end_site = *b++;
    for (int k = 0; k < 3; k++) out->end_site[k] = out->has_end_site ? sw__rd_f64(b + 8 * k) : 0.0;
}

/* ALGN's feet: each one's chain from the root down to its toe tip (the runtime's event
 * detection), at most SW__CHAIN_MAX joints. */
static sw_result build_chains(parsed *m) {
    static const char *const foot_names[2] = {"right foot", "left foot"};
    skel_index ix;
    index_skel(m, &ix);
    for (int f = 0; f < 2; f++)
        if (!sw__chain_build(&ix, read_skel_joint, (int)m->joints, (int)m->feet[f], &m->chains[f]))
            return refuse(m, SW_ERROR_LIMIT_EXCEEDED,
                          "ALGN, %s: the chain from the root to joint %u and on to its toe tip is longer than %d joints",
                          foot_names[f], m->feet[f], SW__CHAIN_MAX);
    return SW_OK;
}

/* ALGN (optional): the alignment method, the feet and the reference's gait events. */
static sw_result parse_algn(parsed *m) {
    static const char *const event_names[SW__EVENT_COUNT] = {"left toe-off", "left heel strike", "right toe-off"};
    static const char *const foot_names[2] = {"right foot", "left foot"};
    const unsigned char *b = m->algn.body;
    if (!b) return SW_OK;
    if (m->algn.size != SW_ALGN_SIZE)
        return refuse(m, SW_ERROR_BAD_SECTION, "ALGN: %u bytes, not %u", m->algn.size, SW_ALGN_SIZE);
    m->method = sw__rd_u32(b);
    m->feet[0] = sw__rd_u32(b + 4);
    m->feet[1] = sw__rd_u32(b + 8);
    for (int k = 0; k < SW__EVENT_COUNT; k++) m->events[k] = sw__rd_f64(b + 12 + 8 * k);
    m->events_band = sw__rd_f64(b + 12 + 8 * SW__EVENT_COUNT);
    m->smoothing = sw__rd_u32(b + 20 + 8 * SW__EVENT_COUNT);
    if (m->method >= SW__ALIGN_COUNT)
        return refuse(m, SW_ERROR_INDEX_OUT_OF_RANGE, "ALGN, method: %u is not 0..%d", m->method, SW__ALIGN_COUNT - 1);
    for (int f = 0; f < 2; f++)
        if (m->feet[f] < 1 || m->feet[f] >= m->joints)
            return refuse(m, SW_ERROR_INDEX_OUT_OF_RANGE, "ALGN, %s: joint %u is outside 1..%u", foot_names[f], m->feet[f],
                          m->joints - 1);
    if (m->feet[0] == m->feet[1])
        return refuse(m, SW_ERROR_BAD_SECTION, "ALGN, left foot: joint %u is the right foot too", m->feet[1]);
    for (int k = 0; k < SW__EVENT_COUNT; k++)
        if (!isfinite(m->events[k]))
            return refuse(m, SW_ERROR_NON_FINITE, "ALGN, %s: %g is not finite", event_names[k], m->events[k]);
    if (!isfinite(m->events_band))
        return refuse(m, SW_ERROR_NON_FINITE, "ALGN, band: %g is not finite", m->events_band);
    /* all zeros: the reference has no events, allowed where the method does not align on them */
    m->no_events = m->events[0] == 0.0 && m->events[1] == 0.0 && m->events[2] == 0.0;
    if (m->no_events && (m->method == SW__ALIGN_EVENTS || m->method == SW__ALIGN_EVENTS_DTW))
        return refuse(m, SW_ERROR_BAD_SECTION, "ALGN, events: all 0 (none), and method %u aligns on them", m->method);
    if (!m->no_events && !sw__gait_events_valid(m->events))
        return refuse(m, SW_ERROR_BAD_SECTION,
                      "ALGN, events: left toe-off %g, left heel strike %g, right toe-off %g are not in walking order "
                      "within (0, 1), %g apart",
                      m->events[0], m->events[1], m->events[2], SW__EVENT_MIN_GAP);
    if (!(m->events_band > 0.0 && m->events_band <= 1.0))
        return refuse(m, SW_ERROR_BAD_SECTION, "ALGN, band: %g is outside (0, 1]", m->events_band);
    if (m->smoothing > SW_ALGN_MAX_SMOOTHING)
        return refuse(m, SW_ERROR_BAD_SECTION, "ALGN, smoothing: %u passes, more than %u", m->smoothing,
                      SW_ALGN_MAX_SMOOTHING);
    return SW_OK;
}

/* GAIT (optional): gait lines for sides the file has, each at most once; the ground curve
 * at the largest slope a character may ask for within SW_MODEL_MAX_DELTA, as the difference
 * vector is (the runtime lifts the pose by it). */
static sw_result parse_gait(parsed *m) {
    if (!m->gait.body) return SW_OK;
    const unsigned char *b = m->gait.body;
    if (m->gait.size < 4)
        return refuse(m, SW_ERROR_BAD_SECTION, "GAIT: %u bytes, too short for its count field", m->gait.size);
    uint32_t count = sw__rd_u32(b);
    if (count < 1 || count > 2)
        return refuse(m, SW_ERROR_INDEX_OUT_OF_RANGE, "GAIT, count: %u, a file has gait lines for 1 or 2 sides", count);
    if (m->gait.size != 4u + count * SW_GAIT_PER_SIDE)
        return refuse(m, SW_ERROR_BAD_SECTION, "GAIT: %u bytes, %u line%s take%s %u", m->gait.size, count,
                      count == 1 ? "" : "s", count == 1 ? "s" : "", 4u + count * SW_GAIT_PER_SIDE);
    static const char *const field[4] = {"stride_intercept", "stride_slope", "ground_linear", "ground_square"};
    const double reach = SW_MODEL_MAX_EXTRAPOLATION * fmax(fabs(m->parameter_min), fabs(m->parameter_max));
    int seen[2] = {0, 0};
    for (uint32_t i = 0; i < count; i++) {
        const unsigned char *line = b + 4 + i * SW_GAIT_PER_SIDE;
        uint32_t side = sw__rd_u32(line);
        if (side > 1)
            return refuse(m, SW_ERROR_INDEX_OUT_OF_RANGE, "GAIT, line %u side: %u is neither 0 (uphill) nor 1 (downhill)",
                          i, side);
        if (!m->side_seen[side])
            return refuse(m, SW_ERROR_INDEX_OUT_OF_RANGE, "GAIT, line %u side: %u, and the file has no SIDE %u", i, side,
                          side);
        if (seen[side]++) return refuse(m, SW_ERROR_BAD_SECTION, "GAIT, line %u side: side %u appears twice", i, side);
        double v[4];
        for (int k = 0; k < 4; k++)
            if (!isfinite(v[k] = sw__rd_f64(line + 4 + 8 * k)))
                return refuse(m, SW_ERROR_NON_FINITE, "GAIT, side %u %s: %g", side, field[k], v[k]);
        if (!(v[0] > 0.0))
            return refuse(m, SW_ERROR_BAD_SECTION, "GAIT, side %u stride_intercept: %g, a stride must be > 0 at slope 0",
                          side, v[0]);
        double ground = fabs(v[2]) * reach + fabs(v[3]) * reach * reach;
        if (!(ground <= SW_MODEL_MAX_DELTA))
            return refuse(m, SW_ERROR_LIMIT_EXCEEDED, "GAIT, side %u ground: %g at the largest slope a character may ask "
                          "for (%g) passes %g", side, ground, reach, SW_MODEL_MAX_DELTA);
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
    if (size < SW_MODEL_HEADER_SIZE)
        return refuse(m, SW_ERROR_TRUNCATED, "header: %zu bytes, shorter than the %u-byte header", size, SW_MODEL_HEADER_SIZE);
    if (memcmp(p, sw__model_magic, sizeof sw__model_magic) != 0)
        return refuse(m, SW_ERROR_BAD_MAGIC, "header, magic: not a slopewalk model file");
    uint32_t version = sw__rd_u32(p + 8);
    if (version < SW_MODEL_FORMAT_MIN_VERSION)
        return refuse(m, SW_ERROR_VERSION_TOO_OLD, "header, format_version: %u, older than %u", version,
                      SW_MODEL_FORMAT_MIN_VERSION);
    if (version > SW_MODEL_FORMAT_VERSION)
        return refuse(m, SW_ERROR_VERSION_TOO_NEW, "header, format_version: %u, newer than this library's %u", version,
                      SW_MODEL_FORMAT_VERSION);
    uint32_t header_size = sw__rd_u32(p + 12), flags = sw__rd_u32(p + 16), sections = sw__rd_u32(p + 20);
    uint64_t payload = sw__rd_u64(p + 24);
    if (header_size != SW_MODEL_HEADER_SIZE)
        return refuse(m, SW_ERROR_BAD_HEADER, "header, header_size: %u, not %u", header_size, SW_MODEL_HEADER_SIZE);
    if (flags & ~SW_MODEL_FLAG_DOWNHILL) return refuse(m, SW_ERROR_BAD_HEADER, "header, flags: unknown bits 0x%x", flags);
    if (sw__rd_u32(p + 36) != 0) return refuse(m, SW_ERROR_BAD_HEADER, "header, reserved: not 0");
    if (sections < 1 || sections > SW_MODEL_MAX_SECTIONS)
        return refuse(m, SW_ERROR_BAD_HEADER, "header, section_count: %u is outside 1..%d", sections, SW_MODEL_MAX_SECTIONS);
    if (payload > size - header_size) /* subtraction: cannot overflow */
        return refuse(m, SW_ERROR_TRUNCATED, "header, payload_size: %llu bytes, the file holds %zu after the header",
                      (unsigned long long)payload, size - header_size);
    if (payload < size - header_size)
        return refuse(m, SW_ERROR_BAD_HEADER, "header, payload_size: %llu bytes, and %llu more follow it",
                      (unsigned long long)payload, (unsigned long long)(size - header_size - payload));
    const unsigned char *body = p + header_size;
    uint32_t crc = sw__crc32(0, body, (size_t)payload), stored = sw__rd_u32(p + 32);
    if (crc != stored)
        return refuse(m, SW_ERROR_CHECKSUM_MISMATCH, "header, payload_crc32: 0x%08x, the payload's is 0x%08x", stored, crc);
    sw_result r = find_sections(body, payload, sections, m);
    if (r == SW_OK) r = parse_meta(m);
    if (r == SW_OK && ((flags & SW_MODEL_FLAG_DOWNHILL) != 0) != (m->side_seen[1] != 0))
        r = refuse(m, SW_ERROR_BAD_HEADER, "header, flags: the downhill bit is %s, and the file has %s downhill SIDE",
                   (flags & SW_MODEL_FLAG_DOWNHILL) ? "set" : "clear", m->side_seen[1] ? "a" : "no");
    if (r == SW_OK) r = parse_skel(m, NULL, NULL, NULL, &m->name_bytes);
    if (r == SW_OK) r = parse_arrays(m);
    if (r == SW_OK) r = parse_algn(m);
    if (r == SW_OK && m->algn.body) r = build_chains(m);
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

sw_result sw__model_check(const void *data, size_t size, char *why, size_t why_size) {
    if (why && why_size) why[0] = '\0';
    parsed m;
    memset(&m, 0, sizeof m);
    m.why = why;
    m.why_size = why_size;
    if (!data) return refuse(&m, SW_ERROR_INVALID_ARGUMENT, "no data");
    if (size > SW_MODEL_MAX_SIZE)
        return refuse(&m, SW_ERROR_FILE_TOO_LARGE, "%zu bytes, over the cap of %zu (SW_MODEL_MAX_SIZE)", size, SW_MODEL_MAX_SIZE);
    return validate(data, size, &m);
}

static void read_f32s(float *out, const unsigned char *p, uint64_t count) {
    for (uint64_t i = 0; i < count; i++) out[i] = sw__rd_f32(p + 4 * i);
}

/* Side s's fitted components into the model, at component k_at of the pieces' arrays. */
static void read_side(const parsed *m, int s, const model_pieces *pc, size_t k_at, sw_model_side *side) {
    const size_t mc = (size_t)m->frames * m->channels;
    const unsigned char *b = m->side[s].body;
    side->side = s;
    side->component_count = (int)m->component_count[s];
    side->cycle_intercept = sw__rd_f64(b + 8);
    side->cycle_slope = sw__rd_f64(b + 16);
    side->pca_index = pc->pca_index + k_at;
    side->r = pc->r + k_at;
    side->intercept = pc->intercept + k_at;
    side->slope = pc->slope + k_at;
    side->components = pc->components + k_at * mc;
    const unsigned char *c = b + SW_SIDE_FIXED_SIZE;
    for (uint32_t i = 0; i < m->component_count[s]; i++, c += SW_SIDE_PER_COMPONENT) {
        pc->pca_index[k_at + i] = (int)sw__rd_u32(c);
        pc->r[k_at + i] = sw__rd_f64(c + 4);
        pc->intercept[k_at + i] = sw__rd_f64(c + 12);
        pc->slope[k_at + i] = sw__rd_f64(c + 20);
    }
    read_f32s(pc->components + k_at * mc, c, (uint64_t)m->component_count[s] * mc);
}

/* The difference vector per unit of the parameter of side s, once, for every character. */
static void build_direction(const parsed *m, int s, const sw_model_side *side, const model_pieces *pc, sw_model *model) {
    const size_t mc = (size_t)m->frames * m->channels;
    const size_t padded = mc + 2 * (size_t)m->channels;
    float *d = model->direction[s] = pc->directions + (size_t)s * padded + m->channels;
    model->direction_padded[s] = d - m->channels;
    for (size_t i = 0; i < mc; i++) {
        double sum = 0.0;
        for (int q = 0; q < side->component_count; q++) sum += side->slope[q] * (double)side->components[(size_t)q * mc + i];
        d[i] = (float)sum; /* finite: check_direction computed the same sums */
    }
    /* Padded for the cubic, its values as the fit made them: both ends are the reference's
     * right heel strike, so D nearly closes by itself, and closing it moved the change's
     * shape near the seam (docs/runtime.md, "Seamless loops"). */
    sw__loop_pad(d, (int)m->frames, (int)m->channels, model->direction_padded[s]);
}

/* Points the model at its pieces and copies the validated file into them. */
static void fill_model(parsed *m, const model_pieces *pc, sw_allocator a, sw_model *model) {
    const size_t mc = (size_t)m->frames * m->channels;
    model->allocator = a;
    model->joints = pc->joints;
    model->reference = pc->reference;
    model->mean = pc->mean;
    model->weights = pc->weights;
    model->ranges = pc->ranges;
    parse_skel(m, model, pc->names, pc->types, NULL); /* validated by sw_model_load_memory: cannot fail */
    if (m->algn.body) {
        memcpy(model->chains, m->chains, sizeof m->chains);
        for (int k = 0; k < SW__EVENT_COUNT; k++) model->reference_events[k] = m->events[k];
    }
    read_f32s(model->reference, m->refc.body, mc);
    read_f32s(model->mean, m->mean.body, mc);
    read_f32s(model->weights, m->wght.body, m->channels);
    read_f32s(model->ranges, m->rang.body, 2ull * m->channels);
    memcpy(model->parameter, m->name, m->name_len);
    model->parameter[m->name_len] = '\0';
    size_t k_at = 0;
    for (int s = 0; s < 2; s++) {
        if (!m->side_seen[s]) continue;
        sw_model_side *side = &model->sides[model->side_count++];
        read_side(m, s, pc, k_at, side);
        build_direction(m, s, side, pc, model);
        model->has_side[s] = 1;
        k_at += m->component_count[s];
    }
    read_gait(m, model);
    model->root_height = -1;
    for (int k = 0; k < model->joints[0].channel_count; k++)
        if (model->joints[0].channels[k] == 1) model->root_height = k;
}

/* What sw_model_get_info and sw_model_get_alignment report. */
static void fill_info(const parsed *m, const void *data, size_t size, sw_model *model) {
    sw_model_info *info = &model->info;
    info->format_version = (int)sw__rd_u32((const unsigned char *)data + 8);
    info->file_size = size;
    info->channel_count = (int)m->channels;
    info->frame_count = (int)m->frames;
    info->joint_count = (int)m->joints;
    info->people_count = (int)m->people;
    info->sample_count = (int)m->samples;
    info->side_count = (int)m->side_count;
    info->parameter = model->parameter;
    info->parameter_min = m->parameter_min;
    info->parameter_max = m->parameter_max;
    info->reference_duration = m->reference_duration;
    info->dtw_band = m->dtw_band;
    info->dtw_slope_factor = m->dtw_slope_factor;
    info->dtw_max_run = (int)m->dtw_max_run;
    sw_model_alignment *al = &model->alignment;
    al->method = m->algn.body ? (int)m->method : SW__ALIGN_DTW;
    al->has_gait_events = m->algn.body != NULL && !m->no_events;
    al->right_foot = m->algn.body ? (int)m->feet[0] : -1;
    al->left_foot = m->algn.body ? (int)m->feet[1] : -1;
    al->events_band = m->algn.body ? m->events_band : SW__EVENTS_DTW_BAND;
    al->events_smoothing = m->algn.body ? (int)m->smoothing : SW__EVENTS_DTW_SMOOTHING;
    if (al->has_gait_events)
        al->reference_events = (sw_gait_events){0.0f, (float)m->events[SW__EVENT_LEFT_TOE_OFF],
                                                (float)m->events[SW__EVENT_LEFT_HEEL_STRIKE],
                                                (float)m->events[SW__EVENT_RIGHT_TOE_OFF]};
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
    size_t total = model_layout(&m, NULL, &pc);
    void *block = a.alloc(total, a.user);
    if (!block) return SW_ERROR_OUT_OF_MEMORY;
    memset(block, 0, total);
    model_layout(&m, block, &pc);
    fill_model(&m, &pc, a, pc.model);
    fill_info(&m, data, size, pc.model);
    *out = pc.model;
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

sw_result sw_model_get_alignment(const sw_model *model, sw_model_alignment *out) {
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    if (!model) {
        *out = (sw_model_alignment){0};
        return SW_ERROR_INVALID_ARGUMENT;
    }
    *out = model->alignment;
    return SW_OK;
}
