/* The first non-finite value of an array (finite.h). */
#include <math.h>

#include "io/finite.h"

long sw__first_non_finite(const double *x, size_t count) {
    double s0 = 0.0, s1 = 0.0;
    size_t i = 0;
    for (; i + 2 <= count; i += 2) {
        s0 += x[i] * 0.0;
        s1 += x[i + 1] * 0.0;
    }
    if (i < count) s0 += x[i] * 0.0;
    if (s0 + s1 == 0.0) return -1;
    for (i = 0; i < count; i++)
        if (!isfinite(x[i])) return (long)i;
    return -1;
}
