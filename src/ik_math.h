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

/* out = a b, Hamilton's product (out may be a or b). */
static inline void sw__quat_mul(const float a[4], const float b[4], float out[4]) {
    float x = a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1];
    float y = a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0];
    float z = a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3];
    float w = a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2];
    out[0] = x;
    out[1] = y;
    out[2] = z;
    out[3] = w;
}

/* out = conj(a) b: b seen from a's frame (out may be a or b). */
static inline void sw__quat_conj_mul(const float a[4], const float b[4], float out[4]) {
    const float c[4] = {-a[0], -a[1], -a[2], a[3]};
    sw__quat_mul(c, b, out);
}

/* out = q v q^-1 for a unit q (out may be v): v + w t + q x t with t = 2 q x v. */
static inline void sw__quat_rotate(const float q[4], const float v[3], float out[3]) {
    float t[3], u[3];
    sw__cross3(q, v, t);
    t[0] *= 2.0f, t[1] *= 2.0f, t[2] *= 2.0f;
    sw__cross3(q, t, u);
    out[0] = v[0] + q[3] * t[0] + u[0];
    out[1] = v[1] + q[3] * t[1] + u[1];
    out[2] = v[2] + q[3] * t[2] + u[2];
}

/* The smallest rotation taking unit vector a onto unit vector b, `amount` (0..1) of the way:
 * the quaternion (a x b, 1 + a.b) made unit, taken that far from the identity along the chord
 * (an nlerp: the same rotation at 0 and 1, monotone and smooth in between; no trigonometry).
 * Opposite vectors turn about an axis normal to a. */
static inline void sw__quat_between(const float a[3], const float b[3], float amount, float q[4]) {
    sw__cross3(a, b, q);
    q[3] = 1.0f + sw__dot3(a, b);
    if (q[3] < 1e-6f) { /* opposite: a half turn about an axis normal to a */
        float other[3] = {fabsf(a[0]) < 0.9f ? 1.0f : 0.0f, fabsf(a[0]) < 0.9f ? 0.0f : 1.0f, 0.0f};
        sw__cross3(a, other, q);
        q[3] = 0.0f;
    }
    float n = sqrtf(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (amount < 1.0f) {
        for (int k = 0; k < 3; k++) q[k] *= amount;
        q[3] = (1.0f - amount) * n + amount * q[3];
        n = sqrtf(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    }
    n = 1.0f / n;
    for (int k = 0; k < 4; k++) q[k] *= n;
}

#endif
