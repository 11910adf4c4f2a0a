/* Angle channels brought onto one branch (shared/angle.h): one rule for the runtime and the
 * offline side. */
#include "angle.h"

void sw__angles_unwrap(double *x, int count, size_t stride) {
    for (int f = 1; f < count; f++) x[(size_t)f * stride] = sw__angle_near(x[(size_t)f * stride], x[(size_t)(f - 1) * stride]);
}

void sw__angles_to_branch(double *x, int count, size_t stride, double target) {
    if (count < 1) return;
    sw__angles_unwrap(x, count, stride);
    double mean = 0.0;
    for (int f = 0; f < count; f++) mean += x[(size_t)f * stride];
    mean /= count;
    double shift = 360.0 * floor((target - mean + 180.0) / 360.0);
    if (shift != 0.0)
        for (int f = 0; f < count; f++) x[(size_t)f * stride] += shift;
}
