/* Synthesis with the feet planted on the slope's plane (plant.h). */
#include "eval/plant.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/motion.h"
#include "io/error_internal.h"

sw_result sw__plant_init(const sw_skeleton *s, int right_foot, int left_foot, const char *name, sw__plant *out,
                         sw_error *err) {
    memset(out, 0, sizeof *out);
    out->skeleton = s;
    const int feet[2] = {right_foot, left_foot};
    for (int f = 0; f < 2; f++) {
        int ankle = feet[f], knee = ankle > 0 ? s->joints[ankle].parent : -1, hip = knee > 0 ? s->joints[knee].parent : -1;
        const int leg[3] = {hip, knee, ankle};
        for (int k = 0; k < 3; k++) {
            int j = leg[k];
            if (j <= 0 || !sw_joint_rotation_order(&s->joints[j], &out->orders[3 * f + k])) {
                sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, name, 0, 0,
                              "the %s foot's leg needs a hip, a knee and an ankle below the root, each with three "
                              "rotation channels",
                              f ? "left" : "right");
                return SW_ERROR_INVALID_ARGUMENT;
            }
            out->joints[3 * f + k] = j;
        }
    }
    for (int k = 0; k < 3; k++) out->root_position[k] = -1;
    const sw_joint *root = &s->joints[0];
    for (int c = 0; c < root->channel_count; c++)
        if (root->channels[c] <= SW_CHANNEL_ZPOSITION) out->root_position[root->channels[c]] = root->first_channel + c;
    out->rotations = malloc((size_t)s->joint_count * 4 * sizeof *out->rotations);
    if (!out->rotations) {
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, name, 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    return SW_OK;
}

void sw__plant_free(sw__plant *p) {
    free(p->rotations);
    p->rotations = NULL;
}

/* Joint j's rotation channels in row from a unit quaternion, the angle set nearest to the
 * row's own values (so a channel keeps its branch from frame to frame). */
static void quat_to_channels(const sw_joint *joint, sw_rotation_order order, const float q[4], double *row) {
    double x = q[0], y = q[1], z = q[2], w = q[3], m[3][3] = {
        {1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
        {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
        {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
    double near[3] = {0, 0, 0}, out[3];
    for (int c = 0; c < joint->channel_count; c++)
        if (joint->channels[c] >= SW_CHANNEL_XROTATION) near[joint->channels[c] - SW_CHANNEL_XROTATION] = row[joint->first_channel + c];
    sw_rotation_to_euler((const double(*)[3])m, order, near, out);
    for (int c = 0; c < joint->channel_count; c++)
        if (joint->channels[c] >= SW_CHANNEL_XROTATION) row[joint->first_channel + c] = out[joint->channels[c] - SW_CHANNEL_XROTATION];
}

sw_result sw__plant_frame(sw__plant *p, sw_character *ch, double slope_deg, const double origin[3], double *row) {
    const sw_skeleton *s = p->skeleton;
    float root[3];
    sw_result r = sw_character_pose_quat(ch, p->rotations, 4 * (size_t)s->joint_count, root);
    if (r != SW_OK) return r;
    const double a = slope_deg * (3.14159265358979323846 / 180.0);
    sw_foot_ik_input in = {0};
    in.size = sizeof in;
    for (int k = 0; k < 3; k++) in.root_position[k] = (float)origin[k];
    for (int f = 0; f < 2; f++) {
        in.ground[f].normal[1] = (float)cos(a);
        in.ground[f].normal[2] = (float)-sin(a);
    }
    in.weight = 1.0f;
    r = sw_character_foot_ik(ch, &in, p->rotations, 4 * (size_t)s->joint_count, root, NULL);
    if (r != SW_OK) return r;
    for (int k = 0; k < 6; k++) {
        const int j = p->joints[k];
        quat_to_channels(&s->joints[j], p->orders[k], p->rotations + 4 * (size_t)j, row);
    }
    for (int k = 0; k < 3; k++)
        if (p->root_position[k] >= 0) row[p->root_position[k]] = root[k];
    return SW_OK;
}
