/* Private: the PCA's choice of eigenproblem, exposed so tests can force either one. */
#ifndef SW_OFFLINE_PCA_H
#define SW_OFFLINE_PCA_H

#include "slopewalk/offline/pca.h"

/* The largest smaller side of the data (min(rows, cols)) that sw_pca_fit solves densely; past
 * it, when the components asked for are few (want + 4 <= min(rows, cols) / 4), it takes the
 * Krylov path, whose time grows linearly with the rows. 128 keeps the default set (30 rows)
 * and anything up to a few dozen people on the dense path. */
#define SW__PCA_DENSE_MAX 128

typedef enum sw__pca_path {
    SW__PCA_PATH_AUTO = 0,   /* what sw_pca_fit does: see SW__PCA_DENSE_MAX */
    SW__PCA_PATH_GRAM,       /* rows x rows: G = X X^T */
    SW__PCA_PATH_COVARIANCE, /* cols x cols: C = X^T X */
    SW__PCA_PATH_KRYLOV      /* the leading components of X^T X by block Krylov iteration */
} sw__pca_path;

/* sw_pca_fit with the eigenproblem chosen by the caller. The paths give the same result up
 * to rounding (the Krylov one to its tolerance); the dense ones are still subject to
 * SW_EIGEN_MAX_N. The Krylov path needs data that span more directions than the components
 * asked for plus 4 (else SW_ERROR_INVALID_ARGUMENT). */
sw_result sw__pca_fit_path(const double *data, int rows, int cols, int max_components,
                           sw__pca_path path, sw_pca *out, sw_error *err);

#endif
