/* The up axis of a clip: detected from where the legs hang and how the root moves, and the
 * clip turned into the project's Y up when it is Z up (docs/bvh.md, "Up axis"). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/convert.h"
#include "slopewalk/offline/motion.h"
#include "io/error_internal.h"
#include "motion/fk_internal.h"

/* Frames the detection samples, spread evenly over the clip: enough for a stable mean over
 * several gait cycles, cheap for any length. */
#define SAMPLED_FRAMES 64
/* The legs hang within acos(0.9) = 25.8 degrees of the axis: a walk's mean foot direction is
 * within a few degrees of straight down, a Z-up file's is 90 degrees off. */
#define MIN_ALIGNMENT 0.9

const char *sw_up_axis_name(sw_up_axis axis) {
    switch (axis) {
    case SW_UP_Y: return "y";
    case SW_UP_Z: return "z";
    default: return "unknown";
    }
}

/* Sums over the sampled frames: root-to-feet vectors, and the root's range per axis. */
static void gather(const sw_bvh *bvh, int right, int left, double *rest, sw_joint_world *w, sw_up_detection *out,
                   double sum[3], int *samples) {
    const sw_skeleton *s = &bvh->skeleton;
    int n = bvh->frame_count < SAMPLED_FRAMES ? bvh->frame_count : SAMPLED_FRAMES;
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    if (n == 0) {
        sw__fk_rest_frame(s, rest);
        n = 1;
    }
    for (int i = 0; i < n; i++) {
        const double *frame = rest;
        if (bvh->frame_count > 0) {
            long long f = bvh->frame_count == 1 ? 0 : (long long)i * (bvh->frame_count - 1) / (n > 1 ? n - 1 : 1);
            frame = bvh->values + (size_t)f * (size_t)s->channel_count;
        }
        sw_fk_frame(s, frame, w);
        for (int k = 0; k < 3; k++) {
            double root = w[0].position[k];
            sum[k] += 0.5 * ((double)w[right].position[k] + (double)w[left].position[k]) - root;
            if (root < lo[k]) lo[k] = root;
            if (root > hi[k]) hi[k] = root;
        }
    }
    for (int k = 0; k < 3; k++) out->root_range[k] = hi[k] - lo[k];
    *samples = n;
}

sw_result sw_bvh_detect_up(const sw_bvh *bvh, sw_up_detection *out) {
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    if (!bvh || !sw_skeleton_valid(&bvh->skeleton) || bvh->frame_count < 0 || (bvh->frame_count > 0 && !bvh->values))
        return SW_ERROR_INVALID_ARGUMENT;
    const sw_skeleton *s = &bvh->skeleton;
    int right = sw_skeleton_find_foot(s, 1), left = sw_skeleton_find_foot(s, 0);
    if (right <= 0 || left <= 0) return SW_OK; /* no legs to hang: undecided */
    out->feet_found = 1;
    sw_joint_world *w = malloc((size_t)s->joint_count * sizeof *w);
    double *rest = malloc(((size_t)s->channel_count + 1) * sizeof *rest);
    if (!w || !rest) {
        free(w);
        free(rest);
        return SW_ERROR_OUT_OF_MEMORY;
    }
    double sum[3] = {0, 0, 0};
    int samples = 0;
    gather(bvh, right, left, rest, w, out, sum, &samples);
    free(w);
    free(rest);
    double length = sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]);
    if (!(length > 0.0) || !isfinite(length)) return SW_OK;
    int axis = 0;
    for (int k = 0; k < 3; k++) {
        out->hang[k] = sum[k] / length;
        if (fabs(out->hang[k]) > fabs(out->hang[axis])) axis = k;
    }
    out->alignment = fabs(out->hang[axis]);
    out->hang_length = length / samples;
    int hangs_down = out->hang[axis] < 0.0 && out->alignment >= MIN_ALIGNMENT;
    int root_steady = out->root_range[axis] < out->hang_length;
    if (hangs_down && root_steady && axis > 0) out->axis = axis == 1 ? SW_UP_Y : SW_UP_Z;
    return SW_OK;
}

sw_result sw_bvh_orient(sw_bvh *bvh, sw_up_axis file_up, sw_up_detection *out, sw_error *err) {
    sw__error_clear(err);
    sw_up_detection d;
    memset(&d, 0, sizeof d);
    sw_up_axis from = file_up;
    if (file_up == SW_UP_UNKNOWN) {
        sw_result r = sw_bvh_detect_up(bvh, &d);
        if (r != SW_OK) {
            sw__error_set(err, r, "<bvh>", 0, 0, "detecting the up axis: %s", sw_result_string(r));
            return r;
        }
        from = d.axis;
    } else if (file_up != SW_UP_Y && file_up != SW_UP_Z) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "<bvh>", 0, 0, "the file's up axis: y, z, or unknown to detect it");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    if (from == SW_UP_Z) {
        sw_result r = sw_bvh_change_up(bvh, SW_UP_Z, SW_UP_Y, err);
        if (r != SW_OK) return r;
        d.converted = 1;
    }
    if (out) *out = d;
    return SW_OK;
}

sw_result sw_bvh_read_file_oriented(const char *path, const sw_bvh_read_options *options, sw_up_axis file_up,
                                    sw_bvh *out, sw_up_detection *out_detection, sw_error *err) {
    sw_result r = sw_bvh_read_file(path, options, out, err);
    if (r != SW_OK) return r;
    sw_error why;
    r = sw_bvh_orient(out, file_up, out_detection, &why);
    if (r != SW_OK) {
        sw__error_set(err, r, path, 0, 0, "%s", why.message);
        sw_bvh_free(out);
    }
    return r;
}
