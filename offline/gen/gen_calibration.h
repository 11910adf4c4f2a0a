/* Private: the built-in generator's gait model, fitted to real ramp walking
 * (docs/generator.md, "Calibration"). The legs of a generated person are
 *
 *   angle_j(phase, s) = L_j + o_j + a_j (L_j - mean L_j)                   level
 *                     + s (U_j + g_j (U_j - mean U_j) + u_j)    s > 0 (uphill, degrees)
 *                     + |s| (D_j + h_j (D_j - mean D_j) + w_j)  s < 0 (downhill)
 *
 * for hip flexion, knee flexion and ankle dorsiflexion (j), where L, U and D are smooth
 * periodic curves (a mean level stride, its change per degree uphill and per degree downhill)
 * and o, a, g, u, h, w are the person's own: a scaling (a, g, h) of each curve's swing about
 * its mean and an offset (o, u, w), uncorrelated by construction, drawn from normal
 * distributions with the fitted spreads around 0. The stride lasts T0 (1 + k s) with the
 * person's T0 and k on each side. */
#ifndef SW_OFFLINE_GEN_CALIBRATION_H
#define SW_OFFLINE_GEN_CALIBRATION_H

#include <stdio.h>

#include "slopewalk/offline/curves.h"

#define SW__GEN_HARMONICS 6
#define SW__GEN_COEFFS (2 * SW__GEN_HARMONICS + 1) /* a0, then a_h, b_h for h = 1..H */

typedef struct sw__gen_calibration {
    double incline_deg, decline_deg;   /* the slopes the ramp conditions were taken to be */
    int people;                        /* people behind the spreads */
    /* Fourier coefficients, degrees: c(p) = a0 + sum_h a_h cos(2 pi h p) + b_h sin(2 pi h p) */
    double level[SW_SAGITTAL_COUNT][SW__GEN_COEFFS];
    double up[SW_SAGITTAL_COUNT][SW__GEN_COEFFS];   /* per degree of uphill slope */
    double down[SW_SAGITTAL_COUNT][SW__GEN_COEFFS]; /* per degree of downhill slope */
    /* between-person spreads (standard deviations) */
    double level_offset_sd[SW_SAGITTAL_COUNT];      /* o, degrees */
    double level_scale_sd[SW_SAGITTAL_COUNT];       /* a, a fraction of the swing about the mean */
    double up_gain_sd[SW_SAGITTAL_COUNT];           /* g, a fraction of the change's swing */
    double up_offset_sd[SW_SAGITTAL_COUNT];         /* u, degrees per degree */
    double down_gain_sd[SW_SAGITTAL_COUNT];         /* h, likewise */
    double down_offset_sd[SW_SAGITTAL_COUNT];       /* w, degrees per degree */
    /* stride duration */
    double stride_s, stride_sd_s;                   /* level T0 */
    double stride_up_per_deg, stride_up_sd;         /* k uphill: mean and spread, per degree */
    double stride_down_per_deg, stride_down_sd;     /* k downhill, per degree of |slope| */
} sw__gen_calibration;

/* The calibration the generator uses (offline/gen_calibration.c, written by
 * sw__gen_calibration_print from the data; scripts/calibrate-generator.sh). */
extern const sw__gen_calibration sw__gen_calibration_default;

/*
 * Fits the model: the mean curves L, U, D from the pooled reference (its level, incline and
 * decline means, the ramps taken at incline_deg and decline_deg), truncated to
 * SW__GEN_HARMONICS harmonics; the spreads and the stride model from the people's own curves
 * (least squares per person: level - L on [1, L - mean L]; the change per degree minus U on
 * [U - mean U, 1]; the sample SD over the people). Errors: SW_ERROR_INVALID_ARGUMENT (a reference
 * without all three conditions, fewer than 2 people, slopes of the wrong sign).
 */
sw_result sw__gen_calibrate(const sw_reference_curves *reference, const sw_gait_curves *people, double incline_deg,
                            double decline_deg, sw__gen_calibration *out);

/* Writes the calibration as the C source of offline/gen_calibration.c (every number with 17
 * significant digits, so it reads back exactly). source names the data in its comment. */
int sw__gen_calibration_print(const sw__gen_calibration *c, const char *source, FILE *out);

/* The value at phase p (cycles) of a curve in the form above. */
double sw__gen_fourier_at(const double coeffs[SW__GEN_COEFFS], double phase);

/* Coefficients of the curve sampled at count points (sample k at phase k / count). */
void sw__gen_fourier_fit(const double *samples, int count, double out[SW__GEN_COEFFS]);

#endif
