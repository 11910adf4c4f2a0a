/* Euler angles (any of the six BVH orders) to quaternions and matrices. */
#include <math.h>

#include <cglm/cglm.h>

#include "slopewalk/slopewalk.h"

/* Axis indices of each order, first listed first: the table is the definition of the enum. */
static const int order_axes[SW_ORDER_COUNT_][3] = {
    {0, 1, 2}, /* XYZ */
    {0, 2, 1}, /* XZY */
    {1, 0, 2}, /* YXZ */
    {1, 2, 0}, /* YZX */
    {2, 0, 1}, /* ZXY */
    {2, 1, 0}, /* ZYX */
};

sw_result sw_rotation_order_axes(sw_rotation_order order, int out_axes[3]) {
    if ((unsigned)order >= SW_ORDER_COUNT_ || !out_axes) return SW_ERROR_INVALID_ARGUMENT;
    for (int i = 0; i < 3; i++) out_axes[i] = order_axes[order][i];
    return SW_OK;
}

const char *sw_rotation_order_name(sw_rotation_order order) {
    static const char *const names[SW_ORDER_COUNT_] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
    if ((unsigned)order >= SW_ORDER_COUNT_) return "?";
    return names[order];
}

/* cglm's versor is 16-byte aligned and its SIMD paths load it so: the work is done in locals
 * and copied out element by element, so out needs float alignment only. */
static void euler_to_versor(const float xyz_deg[3], sw_rotation_order order, versor out) {
    glm_quat_identity(out);
    if (!isfinite(xyz_deg[0]) || !isfinite(xyz_deg[1]) || !isfinite(xyz_deg[2])) return;
    if ((unsigned)order >= SW_ORDER_COUNT_) order = SW_ORDER_ZXY;
    /* R = R_first * R_second * R_third; a half-angle quaternion per axis keeps it exact for
     * single-axis rotations and avoids building three matrices. */
    for (int i = 0; i < 3; i++) {
        int axis = order_axes[order][i];
        float half = glm_rad(xyz_deg[axis]) * 0.5f;
        versor q = {0.0f, 0.0f, 0.0f, cosf(half)};
        q[axis] = sinf(half);
        glm_quat_mul(out, q, out);
    }
}

void sw_euler_to_quat(const float xyz_deg[3], sw_rotation_order order, float out[4]) {
    versor q;
    euler_to_versor(xyz_deg, order, q);
    for (int k = 0; k < 4; k++) out[k] = q[k];
}

void sw_euler_to_mat3(const float xyz_deg[3], sw_rotation_order order, float out[3][3]) {
    versor q;
    mat3 m;
    euler_to_versor(xyz_deg, order, q);
    glm_quat_mat3(q, m);
    for (int c = 0; c < 3; c++)
        for (int r = 0; r < 3; r++) out[c][r] = m[c][r];
}
