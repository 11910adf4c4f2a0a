/* Private: cycles that loop without a hitch (docs/runtime.md, "Seamless loops").
 *
 * A sampled cycle runs from one instant to the same instant a cycle later: rows 0 and F-1 are
 * the same moment of the gait. A captured cycle does not quite close (one cycle is never the
 * exact repeat of the last), so played in a loop it jumps at the seam and kinks there. Closing
 * it moves the rows near both ends, by a correction that fades to nothing over a window of a
 * tenth of the cycle (at least 2 rows), so that the last row meets the first (to whole turns
 * on angle channels) and the second difference across the seam is the mean of its
 * neighbours'. A cycle that closes already is left as it is. The window is a balance: a
 * quarter cycle moved the difference vector's ends far enough to cost the evaluation 0.2
 * degrees on the legs at 20 degrees; two or three rows put the whole correction's curvature
 * into a few frames. libc and libm only; no allocation. */
#ifndef SW_LOOP_H
#define SW_LOOP_H

#include <stddef.h>

/* Closes a cycle of `frames` rows (>= 4), row f of channel c at x[f * stride + c], for
 * channels 0..channels-1. angle: one flag per channel (1: degrees, the closing difference is
 * taken to the nearest whole turn, which stays as the cycle's wrap), or NULL for none. */
void sw__loop_close(float *x, int frames, int channels, size_t stride, const unsigned char *angle);

/* Pads a closed cycle for periodic cubic interpolation: padded has frames + 2 rows of
 * `channels` floats, row 0 the frame before frame 0 (frame F-2 less the wrap), rows 1..F the
 * cycle, row F+1 the frame after F-1 (frame 1 plus the wrap), the wrap being x[F-1] - x[0]. */
void sw__loop_pad(const float *x, int frames, int channels, float *padded);

/* The weights of the uniform Catmull-Rom spline at fraction f in [0, 1] of the interval
 * between samples 1 and 2 of four consecutive samples: C1 across samples, exact at them
 * (f = 0 gives sample 1, f = 1 sample 2), reproducing straight lines. */
static inline void sw__catmull_rom(float f, float w[4]) {
    float f2 = f * f, f3 = f2 * f;
    w[0] = 0.5f * (-f3 + 2.0f * f2 - f);
    w[1] = 0.5f * (3.0f * f3 - 5.0f * f2 + 2.0f);
    w[2] = 0.5f * (-3.0f * f3 + 4.0f * f2 + f);
    w[3] = 0.5f * (f3 - f2);
}

#endif
