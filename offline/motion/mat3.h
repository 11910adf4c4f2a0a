/* Private: 3x3 rotation matrices in double for the offline modules (the generator's leg
 * solver, the cycle preparation); cglm's are float. Row-major, for column vectors. */
#ifndef SW_OFFLINE_MAT3_H
#define SW_OFFLINE_MAT3_H

#include <math.h>
#include <string.h>

/* A rotation matrix as a struct, so that const-correct pointers to it are plain C. */
typedef struct m3 {
    double a[3][3];
} m3;

static inline m3 m3_mul(const m3 *x, const m3 *y) {
    m3 r;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            r.a[i][j] = x->a[i][0] * y->a[0][j] + x->a[i][1] * y->a[1][j] + x->a[i][2] * y->a[2][j];
    return r;
}

/* x^T * y */
static inline m3 m3_tmul(const m3 *x, const m3 *y) {
    m3 r;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            r.a[i][j] = x->a[0][i] * y->a[0][j] + x->a[1][i] * y->a[1][j] + x->a[2][i] * y->a[2][j];
    return r;
}

/* out = m * v (or m^T * v when transpose) */
static inline void m3_apply(const m3 *m, int transpose, const double v[3], double out[3]) {
    double r[3];
    for (int i = 0; i < 3; i++)
        r[i] = transpose ? m->a[0][i] * v[0] + m->a[1][i] * v[1] + m->a[2][i] * v[2]
                         : m->a[i][0] * v[0] + m->a[i][1] * v[1] + m->a[i][2] * v[2];
    memcpy(out, r, sizeof r);
}

/* Right-handed rotation by `angle` radians about axis 0 (X), 1 (Y) or 2 (Z). */
static inline m3 m3_axis(int axis, double angle) {
    double c = cos(angle), s = sin(angle);
    m3 r;
    memset(&r, 0, sizeof r);
    int i = (axis + 1) % 3, j = (axis + 2) % 3;
    r.a[axis][axis] = 1.0;
    r.a[i][i] = c;
    r.a[i][j] = -s;
    r.a[j][i] = s;
    r.a[j][j] = c;
    return r;
}

/* A rotation matrix as a unit quaternion (x, y, z, w) with w >= 0 (Shepperd's method: the
 * largest of the four squares first, for accuracy). */
static inline void m3_to_quat(const m3 *m, double out[4]) {
    const double(*a)[3] = m->a;
    double tr = a[0][0] + a[1][1] + a[2][2], q[4];
    if (tr > 0.0) {
        double s = 2.0 * sqrt(tr + 1.0);
        q[3] = 0.25 * s;
        q[0] = (a[2][1] - a[1][2]) / s;
        q[1] = (a[0][2] - a[2][0]) / s;
        q[2] = (a[1][0] - a[0][1]) / s;
    } else if (a[0][0] > a[1][1] && a[0][0] > a[2][2]) {
        double s = 2.0 * sqrt(1.0 + a[0][0] - a[1][1] - a[2][2]);
        q[3] = (a[2][1] - a[1][2]) / s;
        q[0] = 0.25 * s;
        q[1] = (a[0][1] + a[1][0]) / s;
        q[2] = (a[0][2] + a[2][0]) / s;
    } else if (a[1][1] > a[2][2]) {
        double s = 2.0 * sqrt(1.0 + a[1][1] - a[0][0] - a[2][2]);
        q[3] = (a[0][2] - a[2][0]) / s;
        q[0] = (a[0][1] + a[1][0]) / s;
        q[1] = 0.25 * s;
        q[2] = (a[1][2] + a[2][1]) / s;
    } else {
        double s = 2.0 * sqrt(1.0 + a[2][2] - a[0][0] - a[1][1]);
        q[3] = (a[1][0] - a[0][1]) / s;
        q[0] = (a[0][2] + a[2][0]) / s;
        q[1] = (a[1][2] + a[2][1]) / s;
        q[2] = 0.25 * s;
    }
    double sign = q[3] < 0.0 ? -1.0 : 1.0;
    for (int k = 0; k < 4; k++) out[k] = sign * q[k];
}

/* The rotation matrix of a quaternion (x, y, z, w), normalised first. */
static inline m3 m3_from_quat(const double q_in[4]) {
    double n = sqrt(q_in[0] * q_in[0] + q_in[1] * q_in[1] + q_in[2] * q_in[2] + q_in[3] * q_in[3]);
    double x = q_in[0] / n, y = q_in[1] / n, z = q_in[2] / n, w = q_in[3] / n;
    m3 r;
    r.a[0][0] = 1 - 2 * (y * y + z * z);
    r.a[0][1] = 2 * (x * y - z * w);
    r.a[0][2] = 2 * (x * z + y * w);
    r.a[1][0] = 2 * (x * y + z * w);
    r.a[1][1] = 1 - 2 * (x * x + z * z);
    r.a[1][2] = 2 * (y * z - x * w);
    r.a[2][0] = 2 * (x * z - y * w);
    r.a[2][1] = 2 * (y * z + x * w);
    r.a[2][2] = 1 - 2 * (x * x + y * y);
    return r;
}

#endif
