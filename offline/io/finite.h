/* Private: the first value of an array that is not finite, for the modules that refuse
 * non-finite input and say where it is (DTW, PCA, cycle preparation). */
#ifndef SW_OFFLINE_FINITE_H
#define SW_OFFLINE_FINITE_H

#include <stddef.h>

/* Index of the first NaN or infinity among x[0..count-1], or -1 when all are finite. One pass
 * of independent sums answers the common case (x * 0 is 0 for every finite x and NaN
 * otherwise); only a failure looks for the index. Allocates nothing. */
long sw__first_non_finite(const double *x, size_t count);

#endif
