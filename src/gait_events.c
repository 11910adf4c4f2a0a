/* Gait events of a level cycle and the landmark time maps built on them (docs/alignment.md).
 * Shared by the runtime's binding and the offline fit; libc and libm only, no allocation. */
#include <math.h>

#include "gait_events.h"

#define PI 3.14159265358979323846

/* v = R v for the rotation about one axis (0 X, 1 Y, 2 Z) by `deg` degrees. */
static void rotate(int axis, double deg, double v[3]) {
    double a = deg * (PI / 180.0), c = cos(a), s = sin(a);
    int i = (axis + 1) % 3, j = (axis + 2) % 3;
    double vi = c * v[i] - s * v[j], vj = s * v[i] + c * v[j];
    v[i] = vi;
    v[j] = vj;
}

/* v = R v with R = R_first R_second R_third of a joint's rotation channels in listed order:
 * the last listed axis turns v first. */
static void apply_rotations(const sw__chain_joint *joint, const double *frame, double v[3]) {
    for (int k = joint->channel_count - 1; k >= 0; k--)
        if (joint->channels[k] >= 3) rotate(joint->channels[k] - 3, frame[joint->first_channel + k], v);
}

double sw__chain_forward(const sw__chain *chain, const double *frame, int entry) {
    double v[3] = {0.0, 0.0, 0.0};
    /* from the entry up: v is its position in joint j's parent frame */
    for (int j = entry; j >= 1; j--) {
        const sw__chain_joint *joint = &chain->joints[j];
        if (j < entry) apply_rotations(joint, frame, v);
        /* a position channel replaces its component of the offset, as the forward kinematics
         * of both sides reads BVH (docs/bvh.md) */
        double t[3] = {joint->offset[0], joint->offset[1], joint->offset[2]};
        for (int k = 0; k < joint->channel_count; k++)
            if (joint->channels[k] < 3) t[joint->channels[k]] = frame[joint->first_channel + k];
        for (int k = 0; k < 3; k++) v[k] += t[k];
    }
    apply_rotations(&chain->joints[0], frame, v); /* the root's orientation, not its position */
    return v[2];
}

static void chain_entry(const sw__skeleton_joint *joint, sw__chain_joint *out) {
    for (int a = 0; a < 3; a++) out->offset[a] = joint->offset[a];
    out->channel_count = joint->channel_count;
    for (int c = 0; c < joint->channel_count; c++) out->channels[c] = joint->channels[c];
    out->first_channel = joint->first_channel;
}

int sw__chain_build(const void *skeleton, sw__joint_reader read, int joint_count, int foot, sw__chain *out) {
    int path[SW__CHAIN_MAX], count = 0;
    sw__skeleton_joint joint, other;
    for (int j = foot; j >= 0; j = joint.parent) {
        if (count == SW__CHAIN_MAX) return 0;
        path[count++] = j;
        read(skeleton, j, &joint);
    }
    for (int k = 0; k < count; k++) {
        read(skeleton, path[count - 1 - k], &joint);
        chain_entry(&joint, &out->joints[k]);
    }
    out->foot = count - 1;
    /* on to the toe tip: the first child joint while there is one, then its End Site */
    for (int j = foot;;) {
        int child = -1;
        for (int k = j + 1; k < joint_count && child < 0; k++) {
            read(skeleton, k, &other);
            if (other.parent == j) child = k;
        }
        read(skeleton, j, &joint);
        if (child < 0) {
            if (joint.has_end_site) {
                if (count == SW__CHAIN_MAX) return 0;
                sw__chain_joint *tip = &out->joints[count++];
                for (int a = 0; a < 3; a++) tip->offset[a] = joint.end_site[a];
                tip->channel_count = 0;
                tip->first_channel = 0;
            }
            break;
        }
        if (count == SW__CHAIN_MAX) return 0;
        read(skeleton, child, &other);
        chain_entry(&other, &out->joints[count++]);
        j = child;
    }
    out->count = count;
    return 1;
}

/* The phase of the largest (sign = 1) or smallest (sign = -1) value of a periodic signal of P
 * samples (sample P would be sample 0 again), refined by a parabola through its neighbours. */
static double extreme_phase(const double *x, int P, double sign) {
    int best = 0;
    for (int i = 1; i < P; i++)
        if (sign * x[i] > sign * x[best]) best = i;
    double a = x[(best + P - 1) % P], b = x[best], c = x[(best + 1) % P];
    double curvature = a - 2.0 * b + c, offset = 0.0;
    if (sign * curvature < 0.0) offset = 0.5 * (a - c) / curvature;
    if (offset > 0.5) offset = 0.5;
    if (offset < -0.5) offset = -0.5;
    double phase = ((double)best + offset) / (double)P;
    return phase - floor(phase);
}

int sw__gait_events_valid(const double events[SW__EVENT_COUNT]) {
    double previous = 0.0;
    for (int k = 0; k < SW__EVENT_COUNT; k++) {
        if (!(events[k] - previous >= SW__EVENT_MIN_GAP)) return 0; /* also false for NaN */
        previous = events[k];
    }
    return 1.0 - previous >= SW__EVENT_MIN_GAP;
}

int sw__gait_events_detect(const sw__chain *right, const sw__chain *left, const double *cycle, int N, int C,
                           double *signal, double out[SW__EVENT_COUNT]) {
    const int P = N - 1; /* the closing frame is the first one again */
    for (int f = 0; f < P; f++) signal[f] = sw__chain_forward(left, cycle + (size_t)f * (size_t)C, left->foot);
    out[SW__EVENT_LEFT_HEEL_STRIKE] = extreme_phase(signal, P, 1.0);
    for (int f = 0; f < P; f++) signal[f] = sw__chain_forward(left, cycle + (size_t)f * (size_t)C, left->count - 1);
    out[SW__EVENT_LEFT_TOE_OFF] = extreme_phase(signal, P, -1.0);
    for (int f = 0; f < P; f++) signal[f] = sw__chain_forward(right, cycle + (size_t)f * (size_t)C, right->count - 1);
    out[SW__EVENT_RIGHT_TOE_OFF] = extreme_phase(signal, P, -1.0);
    return sw__gait_events_valid(out);
}

/* Spreads any step of a pinned, non-decreasing map below min_step (M min_step far below the
 * map's range): forward from the start, then back from the end, both ends kept. */
static void rise_strictly(double *tau, int M, double min_step) {
    double last = tau[M - 1];
    for (int m = 1; m < M; m++)
        if (tau[m] < tau[m - 1] + min_step) tau[m] = tau[m - 1] + min_step;
    tau[M - 1] = last;
    for (int m = M - 2; m > 0; m--)
        if (tau[m] > tau[m + 1] - min_step) tau[m] = tau[m + 1] - min_step;
}

/* PCHIP's slope at a knot between secants d0 (over h0) and d1 (over h1), both > 0: a weighted
 * harmonic mean, which keeps the cubic monotone (Fritsch and Butland 1984). */
static double pchip_slope(double h0, double d0, double h1, double d1) {
    double w0 = 2.0 * h1 + h0, w1 = h1 + 2.0 * h0;
    return (w0 + w1) / (w0 / d0 + w1 / d1);
}

void sw__event_time_map(const double ref_events[SW__EVENT_COUNT], const double sample_events[SW__EVENT_COUNT], int M,
                        int N, double *tau) {
    enum { KNOTS = SW__EVENT_COUNT + 2 };
    double y[KNOTS], x[KNOTS], h[KNOTS - 1], d[KNOTS - 1], slope[KNOTS];
    y[0] = x[0] = 0.0;
    y[KNOTS - 1] = x[KNOTS - 1] = 1.0;
    for (int k = 0; k < SW__EVENT_COUNT; k++) {
        y[k + 1] = ref_events[k];
        x[k + 1] = sample_events[k];
    }
    for (int k = 0; k < KNOTS - 1; k++) {
        h[k] = y[k + 1] - y[k];
        d[k] = (x[k + 1] - x[k]) / h[k];
    }
    for (int k = 1; k < KNOTS - 1; k++) slope[k] = pchip_slope(h[k - 1], d[k - 1], h[k], d[k]);
    /* periodic: the cycle's end runs on into its start */
    slope[0] = slope[KNOTS - 1] = pchip_slope(h[KNOTS - 2], d[KNOTS - 2], h[0], d[0]);
    int k = 0;
    for (int m = 0; m < M; m++) {
        double u = (double)m / (double)(M - 1);
        while (k < KNOTS - 2 && u > y[k + 1]) k++;
        double t = (u - y[k]) / h[k], t2 = t * t, t3 = t2 * t;
        double g = (2.0 * t3 - 3.0 * t2 + 1.0) * x[k] + (t3 - 2.0 * t2 + t) * h[k] * slope[k] +
                   (-2.0 * t3 + 3.0 * t2) * x[k + 1] + (t3 - t2) * h[k] * slope[k + 1];
        tau[m] = g * (double)(N - 1);
    }
    tau[0] = 0.0;
    tau[M - 1] = (double)(N - 1);
    rise_strictly(tau, M, 1e-6 * (double)(N - 1));
}

void sw__time_map_smooth(double *tau, int M, int passes, double min_step, double *scratch) {
    for (int p = 0; p < passes; p++) {
        for (int m = 0; m < M; m++) scratch[m] = tau[m];
        for (int m = 1; m < M - 1; m++) tau[m] = 0.25 * (scratch[m - 1] + 2.0 * scratch[m] + scratch[m + 1]);
    }
    rise_strictly(tau, M, min_step);
}
