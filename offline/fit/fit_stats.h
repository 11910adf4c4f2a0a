/* Private: the statistics of the fit's last steps (selection, lines). */
#ifndef SW_FIT_STATS_H
#define SW_FIT_STATS_H

#include "slopewalk/offline/fit.h"

/* Pearson's r of y against x (n >= 2); 0 when either has no variance. */
double sw__pearson(const double *x, const double *y, int n);

/* Least-squares line y = a + b x (n >= 2); b = 0, a = mean(y) when x has no variance. */
void sw__line_fit(const double *x, const double *y, int n, double *out_a, double *out_b);

/* Steps 5-6 on one side (sign +1: samples with value >= 0, -1: value <= 0): people-averaged
 * scores per value, r and lines per component, the selection, the packed components and the
 * cycle-duration line. Fills *side (fit owns it). Errors: SW_ERROR_INVALID_ARGUMENT when no
 * component reaches |r| >= fit->min_corr (the best r is in *err), SW_ERROR_OUT_OF_MEMORY. */
sw_result sw__fit_side(const sw_fit *fit, sw_fit_side *side, int sign, sw_error *err);

#endif
