/* Private: the model file's layout (docs/model-format.md), shared by the runtime's loader and
 * the offline writer, and little-endian byte access that never casts a buffer. */
#ifndef SW_MODEL_FORMAT_H
#define SW_MODEL_FORMAT_H

#include <stdint.h>
#include <string.h>

#define SW_MODEL_HEADER_SIZE 40u
/* The oldest format version this library reads; SW_MODEL_FORMAT_VERSION is the newest. */
#define SW_MODEL_FORMAT_MIN_VERSION 1u
#define SW_MODEL_FLAG_DOWNHILL 1u
#define SW_MODEL_NAME_MAX 63u
#define SW_MODEL_MAX_SAMPLES 1000000u /* samples (and people) a fit may have had */
/* A character asks for at most 100 (sw_character_desc.extrapolation's cap) x the largest fitted
 * |parameter|; a side whose difference vector times that slope passes SW_MODEL_MAX_DELTA is
 * refused, so that no pose can overflow a float. */
#define SW_MODEL_MAX_EXTRAPOLATION 100.0
#define SW_MODEL_MAX_DELTA 1e30

static const unsigned char sw__model_magic[8] = {0x53, 0x57, 0x4D, 0x44, 0x0D, 0x0A, 0x1A, 0x0A};

/* Section tags: four ASCII bytes in file order, read as a little-endian u32. */
#define SW_TAG(a, b, c, d) ((uint32_t)(a) | (uint32_t)(b) << 8 | (uint32_t)(c) << 16 | (uint32_t)(d) << 24)
#define SW_TAG_META SW_TAG('M', 'E', 'T', 'A')
#define SW_TAG_SKEL SW_TAG('S', 'K', 'E', 'L')
#define SW_TAG_REFC SW_TAG('R', 'E', 'F', 'C')
#define SW_TAG_WGHT SW_TAG('W', 'G', 'H', 'T')
#define SW_TAG_MEAN SW_TAG('M', 'E', 'A', 'N')
#define SW_TAG_RANG SW_TAG('R', 'A', 'N', 'G')
#define SW_TAG_SIDE SW_TAG('S', 'I', 'D', 'E')
#define SW_TAG_ALGN SW_TAG('A', 'L', 'G', 'N')
#define SW_TAG_GAIT SW_TAG('G', 'A', 'I', 'T')

/* Fixed part of META before the name bytes: 6 u32, 5 f64, 2 u32. */
#define SW_META_FIXED_SIZE (6u * 4u + 5u * 8u + 2u * 4u)
/* Fixed part of SIDE: 2 u32 + 2 f64; then per component u32 + 3 f64. */
#define SW_SIDE_FIXED_SIZE (2u * 4u + 2u * 8u)
#define SW_SIDE_PER_COMPONENT (4u + 3u * 8u)
/* ALGN: 3 u32 (method, right foot, left foot), 3 f64 events, f64 band, u32 smoothing. */
#define SW_ALGN_SIZE (3u * 4u + 4u * 8u + 4u)
#define SW_ALGN_MAX_SMOOTHING 64u
/* GAIT: u32 count (1 or 2), then per side u32 side + 4 f64 (stride intercept and slope, ground
 * linear and square terms). */
#define SW_GAIT_PER_SIDE (4u + 4u * 8u)

static inline uint32_t sw__rd_u32(const unsigned char *p) {
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}
static inline uint64_t sw__rd_u64(const unsigned char *p) {
    return (uint64_t)sw__rd_u32(p) | (uint64_t)sw__rd_u32(p + 4) << 32;
}
static inline float sw__rd_f32(const unsigned char *p) {
    uint32_t u = sw__rd_u32(p);
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}
static inline double sw__rd_f64(const unsigned char *p) {
    uint64_t u = sw__rd_u64(p);
    double d;
    memcpy(&d, &u, sizeof d);
    return d;
}
static inline void sw__wr_u32(unsigned char *p, uint32_t v) {
    p[0] = (unsigned char)v;
    p[1] = (unsigned char)(v >> 8);
    p[2] = (unsigned char)(v >> 16);
    p[3] = (unsigned char)(v >> 24);
}
static inline void sw__wr_u64(unsigned char *p, uint64_t v) {
    sw__wr_u32(p, (uint32_t)v);
    sw__wr_u32(p + 4, (uint32_t)(v >> 32));
}
static inline void sw__wr_f32(unsigned char *p, float f) {
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    sw__wr_u32(p, u);
}
static inline void sw__wr_f64(unsigned char *p, double d) {
    uint64_t u;
    memcpy(&u, &d, sizeof u);
    sw__wr_u64(p, u);
}

#endif
