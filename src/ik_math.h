/* Private: the small float vector, quaternion and matrix pieces the legs and the foot IK
 * need: plain float arrays (quaternions x, y, z, w; matrices 3x3 column-major
 * as 9 floats, m[3 column + row], for column vectors), float alignment only, no library. */
#ifndef SW_IK_MATH_H
#define SW_IK_MATH_H

#include <math.h>

static inline float sw__dot3(const float a[3], const float b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static inline void sw__cross3(const float a[3], const float b[3], float out[3]) {
    float x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2], z = a[0] * b[1] - a[1] * b[0];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

static inline void sw__sub3(const float a[3], const float b[3], float out[3]) {
    out[0] = a[0] - b[0];
    out[1] = a[1] - b[1];
    out[2] = a[2] - b[2];
}

/* out = a + s b */
static inline void sw__madd3(const float a[3], float s, const float b[3], float out[3]) {
    out[0] = a[0] + s * b[0];
    out[1] = a[1] + s * b[1];
    out[2] = a[2] + s * b[2];
}

/* Normalises v in place; returns its length before (0 leaves v as it was). */
static inline float sw__normalize3(float v[3]) {
    float n = sqrtf(sw__dot3(v, v));
    if (n > 0.0f) {
        float k = 1.0f / n;
        v[0] *= k;
        v[1] *= k;
        v[2] *= k;
    }
    return n;
}

/* out = m v */
static inline void sw__mat3_apply(const float m[9], const float v[3], float out[3]) {
    float x = m[0] * v[0] + m[3] * v[1] + m[6] * v[2];
    float y = m[1] * v[0] + m[4] * v[1] + m[7] * v[2];
    float z = m[2] * v[0] + m[5] * v[1] + m[8] * v[2];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

/* out = m^T v (the inverse of a rotation) */
static inline void sw__mat3_apply_t(const float m[9], const float v[3], float out[3]) {
    float x = sw__dot3(m, v), y = sw__dot3(m + 3, v), z = sw__dot3(m + 6, v);
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

/* out = a b (out may be a or b) */
static inline void sw__mat3_mul(const float a[9], const float b[9], float out[9]) {
    float r[9];
    for (int c = 0; c < 3; c++) sw__mat3_apply(a, b + 3 * c, r + 3 * c);
    for (int k = 0; k < 9; k++) out[k] = r[k];
}

/* out = a^T b (out may be a or b) */
static inline void sw__mat3_mul_t(const float a[9], const float b[9], float out[9]) {
    float r[9];
    for (int c = 0; c < 3; c++) sw__mat3_apply_t(a, b + 3 * c, r + 3 * c);
    for (int k = 0; k < 9; k++) out[k] = r[k];
}

/* The rotation matrix of a unit quaternion (x, y, z, w). */
static inline void sw__quat_to_mat3(const float q[4], float m[9]) {
    float x = q[0], y = q[1], z = q[2], w = q[3];
    m[0] = 1.0f - 2.0f * (y * y + z * z);
    m[1] = 2.0f * (x * y + z * w);
    m[2] = 2.0f * (x * z - y * w);
    m[3] = 2.0f * (x * y - z * w);
    m[4] = 1.0f - 2.0f * (x * x + z * z);
    m[5] = 2.0f * (y * z + x * w);
    m[6] = 2.0f * (x * z + y * w);
    m[7] = 2.0f * (y * z - x * w);
    m[8] = 1.0f - 2.0f * (x * x + y * y);
}

/* The unit quaternion (w >= 0) of a rotation matrix (Shepperd's method: the largest of the
 * four squares first, so no branch divides by a small number). */
static inline void sw__mat3_to_quat(const float m[9], float q[4]) {
    float t = m[0] + m[4] + m[8], x, y, z, w;
    if (t > 0.0f) {
        float s = sqrtf(t + 1.0f) * 2.0f;
        w = 0.25f * s;
        x = (m[5] - m[7]) / s;
        y = (m[6] - m[2]) / s;
        z = (m[1] - m[3]) / s;
    } else if (m[0] > m[4] && m[0] > m[8]) {
        float s = sqrtf(1.0f + m[0] - m[4] - m[8]) * 2.0f;
        w = (m[5] - m[7]) / s;
        x = 0.25f * s;
        y = (m[3] + m[1]) / s;
        z = (m[6] + m[2]) / s;
    } else if (m[4] > m[8]) {
        float s = sqrtf(1.0f + m[4] - m[0] - m[8]) * 2.0f;
        w = (m[6] - m[2]) / s;
        x = (m[3] + m[1]) / s;
        y = 0.25f * s;
        z = (m[7] + m[5]) / s;
    } else {
        float s = sqrtf(1.0f + m[8] - m[0] - m[4]) * 2.0f;
        w = (m[1] - m[3]) / s;
        x = (m[6] + m[2]) / s;
        y = (m[7] + m[5]) / s;
        z = 0.25f * s;
    }
    float sign = w < 0.0f ? -1.0f : 1.0f, n = sign / sqrtf(x * x + y * y + z * z + w * w);
    q[0] = x * n;
    q[1] = y * n;
    q[2] = z * n;
    q[3] = w * n;
}

/* The rotation about unit axis `axis` by the angle whose cosine and sine are c and s. */
static inline void sw__mat3_axis_angle(const float axis[3], float c, float s, float m[9]) {
    float t = 1.0f - c, x = axis[0], y = axis[1], z = axis[2];
    m[0] = c + t * x * x;
    m[1] = t * x * y + s * z;
    m[2] = t * x * z - s * y;
    m[3] = t * x * y - s * z;
    m[4] = c + t * y * y;
    m[5] = t * y * z + s * x;
    m[6] = t * x * z + s * y;
    m[7] = t * y * z - s * x;
    m[8] = c + t * z * z;
}

/* The smallest rotation taking unit vector a onto unit vector b, `amount` (0..1) of the way:
 * the quaternion (a x b, 1 + a.b) made unit, taken that far from the identity along the
 * chord (an nlerp: the same rotation at 0 and 1, monotone and smooth in between; no
 * trigonometry). Opposite vectors turn about an axis normal to a. */
static inline void sw__mat3_between(const float a[3], const float b[3], float amount, float m[9]) {
    float q[4];
    sw__cross3(a, b, q);
    q[3] = 1.0f + sw__dot3(a, b);
    if (q[3] < 1e-6f) { /* opposite: a half turn about an axis normal to a */
        float other[3] = {fabsf(a[0]) < 0.9f ? 1.0f : 0.0f, fabsf(a[0]) < 0.9f ? 0.0f : 1.0f, 0.0f};
        sw__cross3(a, other, q);
        q[3] = 0.0f;
    }
    float n = sqrtf(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (int k = 0; k < 3; k++) q[k] *= amount / n;
    q[3] = 1.0f - amount + amount * q[3] / n;
    n = 1.0f / sqrtf(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (int k = 0; k < 4; k++) q[k] *= n;
    sw__quat_to_mat3(q, m);
}

#endif
