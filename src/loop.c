/* Closing a sampled cycle at its seam (loop.h). */
#include "loop.h"

#include <string.h>

#include "angle.h"

/* Cubic Hermite bases on u in [0, 1]: h0 falls from 1 to 0, h1 rises from 0 with slope 1 and
 * returns to 0; both are flat at u = 1, so a correction built on them fades out smoothly. */
static double h0(double u) { return 1.0 - u * u * (3.0 - 2.0 * u); }
static double h1(double u) { return u * (1.0 - u) * (1.0 - u); }

/* The seam's second difference less the mean of its neighbours' once rows 0..2 (x) and F-1,
 * F-2, F-3 (e) have moved by the correction of value a and slope b (see sw__loop_close). */
static double seam_excess(const double x[3], const double e[3], double a, double b, int W) {
    double y[3], z[3];
    for (int n = 0; n < 3; n++) {
        double u = (double)n / W, shape = u <= 1.0 ? (double)W * h1(u) : 0.0, fall = u <= 1.0 ? h0(u) : 0.0;
        y[n] = x[n] + a * fall + b * shape;
        z[n] = e[n] - a * fall + b * shape;
    }
    double seam = (y[1] - y[0]) - (z[0] - z[1]);
    return seam - 0.5 * ((y[2] - 2.0 * y[1] + y[0]) + (z[0] - 2.0 * z[1] + z[2]));
}

void sw__loop_close(float *x, int frames, int channels, size_t stride, const unsigned char *angle) {
    if (frames < 4) return;
    const int F = frames, W = (F - 1 + 5) / 10 > 2 ? (F - 1 + 5) / 10 : 2;
    /* The excess per unit of b, from no data at all (the excess is linear in the rows, a and
     * b): taken from a channel's own rows it would cancel to 0 for values near the caps. */
    static const double none[3] = {0.0, 0.0, 0.0};
    const double per_b = seam_excess(none, none, 0.0, 1.0, W);
    for (int c = 0; c < channels; c++) {
        float *v = x + c;
        const double start[3] = {v[0], v[stride], v[2 * stride]};
        const double end[3] = {v[(size_t)(F - 1) * stride], v[(size_t)(F - 2) * stride], v[(size_t)(F - 3) * stride]};
        double e0 = end[0] - start[0];
        if (angle && angle[c]) e0 = sw__angle_wrap(e0); /* whole turns stay as the cycle's wrap */
        /* Half of the gap at each end (the start rises by e0 / 2, the end falls by as much),
         * and the slope term b, the same at both ends, that leaves the seam's second
         * difference at the mean of its neighbours': the excess is linear in b. */
        const double a = 0.5 * e0, base = seam_excess(start, end, a, 0.0, W);
        const double b = -base / per_b;
        if (a == 0.0 && b == 0.0) continue;
        for (int n = 0; n <= W && n < F; n++) {
            double u = (double)n / W, shape = (double)W * h1(u);
            size_t s = (size_t)n * stride, e = (size_t)(F - 1 - n) * stride;
            v[s] = (float)((double)v[s] + a * h0(u) + b * shape);
            v[e] = (float)((double)v[e] - a * h0(u) + b * shape);
        }
    }
}

void sw__loop_pad(const float *x, int frames, int channels, float *padded) {
    const size_t C = (size_t)channels, F = (size_t)frames;
    if (padded + C != x) memmove(padded + C, x, F * C * sizeof *x);
    for (size_t c = 0; c < C; c++) {
        float wrap = x[(F - 1) * C + c] - x[c];
        padded[c] = x[(F - 2) * C + c] - wrap;
        padded[(F + 1) * C + c] = x[C + c] + wrap;
    }
}
