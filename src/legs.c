/* A walk's legs: the chain above each foot, its bone lengths and the sole's contact points
 * (legs.h). */
#include "legs.h"

#include <string.h>

#include "ik_math.h"

int sw__leg_build(const sw_model *model, const float *offsets, int ankle, sw__leg *out) {
    memset(out, 0, sizeof *out);
    const int J = model->info.joint_count;
    if (ankle <= 0 || ankle >= J) return 0;
    int knee = model->joints[ankle].parent, hip = knee > 0 ? model->joints[knee].parent : -1;
    if (knee <= 0 || hip <= 0) return 0;
    int path[SW__LEG_CHAIN_MAX], count = 0;
    for (int j = ankle; j >= 0; j = model->joints[j].parent) {
        if (count == SW__LEG_CHAIN_MAX - 1) return 0; /* room for the toe below */
        path[count++] = j;
    }
    for (int k = 0; k < count; k++) out->joints[k] = path[count - 1 - k];
    out->count = count;
    out->ankle = count - 1;
    out->knee = count - 2;
    out->hip = count - 3;
    out->toe = -1;
    for (int j = ankle + 1; j < J; j++)
        if (model->joints[j].parent == ankle) {
            out->toe = out->count;
            out->joints[out->count++] = j;
            break;
        }
    const sw_model_joint *root = &model->joints[0];
    for (int k = 0; k < 3; k++) out->root_offset[k] = offsets[k];
    for (int c = 0; c < root->channel_count; c++)
        if (root->channels[c] < 3) out->root_offset[root->channels[c]] = 0.0f;
    const float *k3 = offsets + 3 * (size_t)knee, *a3 = offsets + 3 * (size_t)ankle;
    out->thigh = sqrtf(sw__dot3(k3, k3));
    out->shin = sqrtf(sw__dot3(a3, a3));
    return out->thigh > 0.0f && out->shin > 0.0f && isfinite(out->thigh) && isfinite(out->shin);
}

/* A joint's local rotation from its channel values (row = its first channel's value), the
 * rotation channels composed in listed order (R = R1 R2 R3), and its translation: the offset
 * with each component a position channel has replaced by the channel (as the offline FK reads
 * BVH, Blender's and assimp's way). */
static void joint_local(const sw_model_joint *joint, const float *offset, const float *row, float m[9],
                        float position[3]) {
    static const float identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    memcpy(m, identity, sizeof identity);
    memcpy(position, offset, 3 * sizeof *position);
    for (int k = 0; k < joint->channel_count; k++) {
        int type = joint->channels[k];
        float v = row[joint->first_channel + k];
        if (type < 3) {
            position[type] = v;
            continue;
        }
        float a = v * 0.017453292519943295f, axis[3] = {0.0f, 0.0f, 0.0f}, r[9];
        axis[type - 3] = 1.0f;
        sw__mat3_axis_angle(axis, cosf(a), sinf(a), r);
        sw__mat3_mul(m, r, m);
    }
}

/* A leg in the level cycle's frame, with rotation matrices (binding only). */
typedef struct leg_frame {
    float rotation[SW__LEG_CHAIN_MAX][9]; /* 3x3 column-major */
    float position[SW__LEG_CHAIN_MAX][3];
} leg_frame;

/* The chain of a leg in the level cycle's frame at one frame of channel values. */
static void pose_frame(const sw_model *model, const float *offsets, const sw__leg *leg, const float *row,
                       leg_frame *out) {
    for (int k = 0; k < leg->count; k++) {
        int j = leg->joints[k];
        float local[9], t[3];
        joint_local(&model->joints[j], offsets + 3 * (size_t)j, row, local, t);
        if (k == 0) {
            memcpy(out->rotation[0], local, sizeof local);
            memcpy(out->position[0], t, sizeof t);
            continue;
        }
        float step[3];
        sw__mat3_apply(out->rotation[k - 1], t, step);
        sw__madd3(out->position[k - 1], 1.0f, step, out->position[k]);
        sw__mat3_mul(out->rotation[k - 1], local, out->rotation[k]);
    }
}

void sw__leg_calibrate(const sw_model *model, const float *offsets, const float *cycle, int N, sw__leg *leg) {
    const size_t C = (size_t)model->info.channel_count;
    const sw_model_joint *ankle = &model->joints[leg->joints[leg->ankle]];
    leg_frame w;
    float low_ankle = INFINITY, low_ball = INFINITY, bend = 0.0f;
    memset(leg->hinge, 0, sizeof leg->hinge);
    for (int n = 0; n < N; n++) {
        pose_frame(model, offsets, leg, cycle + (size_t)n * C, &w);
        float thigh[3], shin[3], normal[3];
        sw__sub3(w.position[leg->knee], w.position[leg->hip], thigh);
        sw__sub3(w.position[leg->ankle], w.position[leg->knee], shin);
        sw__cross3(shin, thigh, normal);
        float s = sw__normalize3(normal) / (leg->thigh * leg->shin); /* the sine of the bend */
        if (s > bend && s > 0.02f) {
            bend = s;
            sw__mat3_apply_t(w.rotation[leg->hip], normal, leg->hinge);
        }
        const float *a = w.position[leg->ankle];
        const float *ra = w.rotation[leg->ankle];
        if (a[1] < low_ankle) {
            low_ankle = a[1];
            sw__mat3_apply_t(ra, (const float[3]){0.0f, -a[1], 0.0f}, leg->heel);
        }
        if (leg->toe >= 0) {
            const float *t = w.position[leg->toe];
            if (t[1] < low_ball) {
                low_ball = t[1];
                sw__mat3_apply_t(w.rotation[leg->toe], (const float[3]){0.0f, -t[1], 0.0f}, leg->ball);
            }
        } else if (ankle->has_end_site) {
            float tip[3], end[3] = {(float)ankle->end_site[0], (float)ankle->end_site[1], (float)ankle->end_site[2]};
            sw__mat3_apply(ra, end, tip);
            if (a[1] + tip[1] < low_ball) {
                low_ball = a[1] + tip[1];
                float down[3];
                sw__mat3_apply_t(ra, (const float[3]){0.0f, -(a[1] + tip[1]), 0.0f}, down);
                sw__madd3(end, 1.0f, down, leg->ball);
            }
        }
    }
    if (leg->toe < 0 && !ankle->has_end_site) memcpy(leg->ball, leg->heel, sizeof leg->ball); /* one point */
}

/* The height of the leg's lower contact point over the level floor at one frame. */
static float lowest_point(const sw_model *model, const float *offsets, const sw__leg *leg, const float *row) {
    leg_frame w;
    pose_frame(model, offsets, leg, row, &w);
    int b = leg->toe >= 0 ? leg->toe : leg->ankle;
    float heel[3], ball[3];
    sw__mat3_apply(w.rotation[leg->ankle], leg->heel, heel);
    sw__mat3_apply(w.rotation[b], leg->ball, ball);
    float h = w.position[leg->ankle][1] + heel[1], t = w.position[b][1] + ball[1];
    return h < t ? h : t;
}

int sw__leg_stance(const sw_model *model, const float *offsets, const float *cycle, int N, const sw__leg *leg,
                   double *out_strike, double *out_toe_off) {
    const size_t C = (size_t)model->info.channel_count;
    const int F = N - 1; /* distinct frames: the last is the first again */
    const float near = SW__STANCE_NEAR * (leg->thigh + leg->shin);
    if (F < 2) return 0;
    /* the longest run of frames down, round the seam: two passes over the cycle */
    int run = 0, best = 0, best_end = 0, down_count = 0;
    for (int i = 0; i < 2 * F; i++) {
        int down = lowest_point(model, offsets, leg, cycle + (size_t)(i % F) * C) < near;
        down_count += down && i < F;
        run = down ? run + 1 : 0;
        if (run > best && run < F) {
            best = run;
            best_end = i;
        }
    }
    if (best == 0 || down_count == F) return 0; /* never down, or never up */
    const int start = (best_end - best + 1) % F;
    *out_strike = (double)start / F;
    *out_toe_off = (double)((start + best) % F) / F;
    return 1;
}

void sw__leg_pose(const sw__leg *leg, const float *offsets, const float *rotations, const float root_position[3],
                  const float place[4], const float at[3], sw__leg_world *out) {
    for (int k = 0; k < leg->count; k++) {
        const float *local = rotations + 4 * (size_t)leg->joints[k], *offset = offsets + 3 * (size_t)leg->joints[k];
        float step[3];
        if (k == 0) {
            float t[3];
            sw__madd3(leg->root_offset, 1.0f, root_position, t);
            sw__quat_rotate(place, t, step);
            sw__madd3(at, 1.0f, step, out->position[0]);
            sw__quat_mul(place, local, out->rotation[0]);
            continue;
        }
        sw__quat_rotate(out->rotation[k - 1], offset, step);
        sw__madd3(out->position[k - 1], 1.0f, step, out->position[k]);
        sw__quat_mul(out->rotation[k - 1], local, out->rotation[k]);
    }
    float step[3];
    sw__quat_rotate(out->rotation[leg->ankle], leg->heel, step);
    sw__madd3(out->position[leg->ankle], 1.0f, step, out->heel);
    int b = leg->toe >= 0 ? leg->toe : leg->ankle;
    sw__quat_rotate(out->rotation[b], leg->ball, step);
    sw__madd3(out->position[b], 1.0f, step, out->ball);
}
