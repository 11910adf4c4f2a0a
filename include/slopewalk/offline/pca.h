/*
 * slopewalk/offline/pca.h - symmetric eigenproblems and principal component analysis in
 * double precision (offline/fit/pca.c; docs/pca.md).
 *
 * Part of the offline API; slopewalk_offline.h includes every part and states the conventions
 * on errors, threads and allocation that hold here too.
 */
#ifndef SLOPEWALK_OFFLINE_PCA_H
#define SLOPEWALK_OFFLINE_PCA_H

#include <stddef.h>

#include "../slopewalk.h"
#include "error.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SW_EIGEN_MAX_N 4096                  /* largest matrix sw_sym_eigen accepts */
#define SW_PCA_MAX_VALUES ((size_t)1 << 27)  /* rows x cols cap of sw_pca_fit: 1 GiB of doubles */
#define SW_PCA_DEFAULT_COMPONENTS 8          /* what max_components = 0 asks for (the paper's 8) */
#define SW_PCA_RANK_TOLERANCE 1e-10          /* eigenvalues <= this x the largest are dropped */

/*
 * All eigenvalues and eigenvectors of a real symmetric matrix (Householder tridiagonalisation,
 * then implicit QL with Wilkinson shifts; no LAPACK).
 * Inputs: n in 1..SW_EIGEN_MAX_N; a: n x n row-major, finite and symmetric to within 1e-10 of
 * its largest entry (the two triangles are averaged).
 * Outputs: out_values[n], the eigenvalues in descending order (ties keep the solver's order);
 * out_vectors[n x n], row-major, ROW k the unit eigenvector of out_values[k]; the rows are
 * orthonormal and each row's entry of largest magnitude (the first such) is positive, so the
 * output is unique for distinct eigenvalues. Neither output may overlap a. On failure both
 * outputs are zeroed (when n is in range).
 * Accuracy: eigenvalues to about 1e-15 x max|eigenvalue| absolute; an eigenvector to about
 * 1e-15 x max|eigenvalue| / (gap to the nearest other eigenvalue).
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, n < 1, a non-finite or non-symmetric entry, or no
 * convergence within 60 iterations per eigenvalue, which finite input does not reach in
 * practice), SW_ERROR_LIMIT_EXCEEDED (n over the cap), SW_ERROR_OUT_OF_MEMORY.
 * Deterministic (same input, bit-identical output); thread-safe; allocates n doubles of
 * workspace and frees them.
 */
sw_result sw_sym_eigen(int n, const double *a, double *out_values, double *out_vectors, sw_error *err);

/* A principal component analysis of rows x cols data (rows = samples). */
typedef struct sw_pca {
    int rows, cols;          /* of the data it was fitted on */
    int component_count;     /* components kept: <= max_components, rows - 1 and cols; fewer
                                when the data have lower rank (0 for constant data) */
    double *mean;            /* cols: the column means subtracted before the analysis */
    double *components;      /* component_count x cols, row-major: unit length, mutually
                                orthogonal, each one's entry of largest magnitude positive */
    double *variances;       /* component_count, descending: the variance of the data along
                                each component, i.e. the covariance eigenvalue, divisor rows - 1 */
    double total_variance;   /* sum of every column's variance (divisor rows - 1): the trace of
                                the covariance, whether or not all components are kept */
    double *scores;          /* rows x component_count, row-major: each data row projected,
                                bit-identical to sw_pca_project of that row */
} sw_pca;

/*
 * Fits a PCA. data: rows x cols, row-major, finite (rows in 2.., cols in 1.., rows x cols at
 * most SW_PCA_MAX_VALUES). max_components: 0 asks for SW_PCA_DEFAULT_COMPONENTS; the count is
 * clamped to rows - 1 (centring removes one degree of freedom) and cols, then components whose
 * eigenvalue is <= SW_PCA_RANK_TOLERANCE x the largest are dropped, and component_count says
 * how many remain.
 * Method, X the centred data, n = min(rows, cols):
 * - n <= 128, or many components asked for (count + 4 > n / 4): the dense eigenproblem of the
 *   smaller of the Gram matrix X X^T (rows <= cols: the usual case, e.g. 30 x 2640, which
 *   never forms a cols x cols matrix) and X^T X; n must then be at most SW_EIGEN_MAX_N.
 * - otherwise (many samples, few components: hundreds of samples and more): only the leading
 *   components, by block Krylov iteration with X^T X applied implicitly, in time linear in
 *   rows x cols; every kept component's residual |X^T X v - l v| is at most 1e-10 x the
 *   largest eigenvalue, so eigenvalues match the dense path's to about 1e-15 relative and
 *   components to about 1e-10 / (relative gap to the next eigenvalue).
 * Outputs: *out (free with sw_pca_free); zeroed on failure.
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, a count out of range, a non-finite value or values
 * whose squares overflow, no convergence), SW_ERROR_LIMIT_EXCEEDED (over the caps),
 * SW_ERROR_OUT_OF_MEMORY.
 * Deterministic; thread-safe; allocates the result plus a rows x cols copy and, as workspace
 * freed before returning, a min(rows, cols)^2 matrix (dense) or about 16 x (count + 4) x cols
 * + (count + 4) x rows doubles (Krylov).
 */
sw_result sw_pca_fit(const double *data, int rows, int cols, int max_components, sw_pca *out,
                     sw_error *err);

/* Releases what sw_pca_fit allocated and zeroes *pca; accepts NULL, a zeroed or freed PCA. */
void sw_pca_free(sw_pca *pca);

/* out_scores[k] = (row - mean) . components[k] for the component_count components. row: cols
 * values. Does nothing when an argument is NULL. Allocates nothing; thread-safe against a
 * shared PCA. */
void sw_pca_project(const sw_pca *pca, const double *row, double *out_scores);

/* out_row = mean + sum_k scores[k] components[k]: cols values from component_count scores.
 * Does nothing when an argument is NULL. Allocates nothing; thread-safe against a shared PCA. */
void sw_pca_reconstruct(const sw_pca *pca, const double *scores, double *out_row);

/* The cumulative contribution of the first `count` components: their variance over
 * total_variance, in [0, 1] (count clamped to 0..component_count; 0 when total_variance is 0
 * or pca is NULL). The report's Fig. 7 plots this for count = 1, 2, ... */
double sw_pca_cumulative_ratio(const sw_pca *pca, int count);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_PCA_H */
