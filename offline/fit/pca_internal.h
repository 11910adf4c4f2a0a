/* Private: the PCA's choice of eigenproblem, exposed so tests can force either one. */
#ifndef SW_OFFLINE_PCA_H
#define SW_OFFLINE_PCA_H

#include "slopewalk/offline/pca.h"

typedef enum sw__pca_path {
    SW__PCA_PATH_AUTO = 0,   /* the smaller of the two matrices (what sw_pca_fit does) */
    SW__PCA_PATH_GRAM,       /* rows x rows: G = X X^T */
    SW__PCA_PATH_COVARIANCE  /* cols x cols: C = X^T X */
} sw__pca_path;

/* sw_pca_fit with the eigenproblem chosen by the caller. Both paths give the same result up
 * to rounding; the forced path is still subject to SW_EIGEN_MAX_N. */
sw_result sw__pca_fit_path(const double *data, int rows, int cols, int max_components,
                           sw__pca_path path, sw_pca *out, sw_error *err);

#endif
