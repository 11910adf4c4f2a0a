/*
 * Private: angles in degrees brought onto one branch by whole turns, shared by the runtime's
 * binding (walk.c) and the offline side (cycle preparation, the fit, the representative
 * cycle, the derived walks, the evaluation), so that binding puts a character's cycle on the
 * branch the fit put the data on, by the same arithmetic.
 *
 * One rule everywhere: v moves to within a half turn of a reference value `near` by adding
 * the whole turns 360 x floor((near - v + 180) / 360). The result lies in (near - 180,
 * near + 180]: a tie, v exactly a half turn from near, ends at near + 180. Every result is v
 * plus an exact multiple of 360, so an angle already in that interval keeps its value (a -0
 * comes back as +0), and applying the rule twice gives what applying it once gave.
 */
#ifndef SW_ANGLE_H
#define SW_ANGLE_H

#include <math.h>
#include <stddef.h>

/* v shifted by whole turns into (near - 180, near + 180]. The common case, v already there,
 * skips the division and floor(), which otherwise make every step of an unwrap wait for the
 * one before: t in [0, 360) gives t / 360 < 1 (rounded: at most 1 - 2^-53), so the rule adds
 * 360 x 0 = +0, and v + 0.0 is that result bit for bit (a -0 becomes +0, as the rule has it;
 * t = near - v + 180 is never -0). */
static inline double sw__angle_near(double v, double near) {
    double t = near - v + 180.0;
    if (t >= 0.0 && t < 360.0) return v + 0.0;
    return v + 360.0 * floor(t / 360.0);
}

/* A difference d brought into (-180, 180]: sw__angle_near(d, 0). */
static inline double sw__angle_wrap(double d) { return sw__angle_near(d, 0.0); }

/* Makes a channel continuous in time, in place: x[f * stride] for f in 1..count-1 becomes
 * sw__angle_near(x[f * stride], x[(f - 1) * stride]), the previous value already moved.
 * Allocates nothing. */
void sw__angles_unwrap(double *x, int count, size_t stride);

/* Unwraps a channel (sw__angles_unwrap), then adds to all of it the whole turns that bring its
 * mean into (target - 180, target + 180]: 360 x floor((target - mean + 180) / 360), the mean
 * being the sum of the count values divided by count. Allocates nothing. */
void sw__angles_to_branch(double *x, int count, size_t stride, double target);

#endif
