/* PCA: a symmetric eigen-solver (Householder + implicit QL) and the fit over all samples,
 * through the Gram matrix when there are fewer samples than columns. See docs/pca.md. */
#include "slopewalk/offline/pca.h"
#include "fit/pca_internal.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "io/error_internal.h"
#include "io/finite.h"

/* QL sweeps allowed per eigenvalue; two or three are typical, LAPACK allows 30. */
#define MAX_SWEEPS 60

/* ---------------------------------------------------------------------------------------
 * The eigen-solver
 * ------------------------------------------------------------------------------------- */

/* Householder reduction of the symmetric z (n x n, row-major, lower triangle read) to
 * tridiagonal form: d the diagonal, e[1..n-1] the sub-diagonal (e[0] = 0). z is replaced by
 * the orthogonal Q with A = Q T Q^T (Q's columns are the basis). The classic tred2 scheme:
 * rows are reduced from the last one up, each scaled first so the squares cannot overflow. */
static void tridiagonalize(int n, double *z, double *d, double *e) {
#define Z(i, j) z[(size_t)(i) * (size_t)n + (size_t)(j)]
    for (int i = n - 1; i > 0; i--) {
        int l = i - 1;
        double h = 0.0;
        if (l > 0) {
            double scale = 0.0;
            for (int k = 0; k <= l; k++) scale += fabs(Z(i, k));
            if (scale == 0.0) {
                e[i] = Z(i, l); /* the row is already reduced */
            } else {
                for (int k = 0; k <= l; k++) {
                    Z(i, k) /= scale;
                    h += Z(i, k) * Z(i, k);
                }
                double f = Z(i, l);
                double g = f >= 0.0 ? -sqrt(h) : sqrt(h); /* sign chosen against cancellation */
                e[i] = scale * g;
                h -= f * g;
                Z(i, l) = f - g;
                f = 0.0;
                for (int j = 0; j <= l; j++) {
                    Z(j, i) = Z(i, j) / h; /* kept for the accumulation below */
                    g = 0.0;
                    for (int k = 0; k <= j; k++) g += Z(j, k) * Z(i, k);
                    for (int k = j + 1; k <= l; k++) g += Z(k, j) * Z(i, k);
                    e[j] = g / h;
                    f += e[j] * Z(i, j);
                }
                double hh = f / (h + h);
                for (int j = 0; j <= l; j++) {
                    f = Z(i, j);
                    e[j] = g = e[j] - hh * f;
                    for (int k = 0; k <= j; k++) Z(j, k) -= f * e[k] + g * Z(i, k);
                }
            }
        } else {
            e[i] = Z(i, l);
        }
        d[i] = h;
    }
    d[0] = 0.0;
    e[0] = 0.0;
    /* Accumulate the reflections into Q, in place. Row 0 carries no reflection (d[0] = 0, no
     * rows before it), so it is set before the loop, which starts at row 1: with row 0 in the
     * loop, GCC -O3's loop splitting leaves a never-run copy of the k loops for i = 0 and
     * warns (-Waggressive-loop-optimizations) that k++ overflows in it. */
    d[0] = Z(0, 0);
    Z(0, 0) = 1.0;
    for (int i = 1; i < n; i++) {
        if (d[i] != 0.0) {
            for (int j = 0; j < i; j++) {
                double g = 0.0;
                for (int k = 0; k < i; k++) g += Z(i, k) * Z(k, j);
                for (int k = 0; k < i; k++) Z(k, j) -= g * Z(k, i);
            }
        }
        d[i] = Z(i, i);
        Z(i, i) = 1.0;
        for (int j = 0; j < i; j++) Z(j, i) = Z(i, j) = 0.0;
    }
#undef Z
}

/* Implicit QL with Wilkinson shifts on the tridiagonal (d, e from tridiagonalize); v holds
 * the basis as ROWS (the transpose of tridiagonalize's Q), so each rotation touches two
 * contiguous rows. Returns 0 when some eigenvalue needs more than MAX_SWEEPS sweeps. */
static int ql_implicit(int n, double *d, double *e, double *v) {
    for (int i = 1; i < n; i++) e[i - 1] = e[i];
    e[n - 1] = 0.0;
    for (int l = 0; l < n; l++) {
        int sweeps = 0, m;
        do {
            /* Find the first negligible off-diagonal at or after l: it splits the matrix.
             * The input is scaled to max |entry| ~ 1, so DBL_MIN is an absolute floor. */
            for (m = l; m < n - 1; m++) {
                double dd = fabs(d[m]) + fabs(d[m + 1]);
                if (fabs(e[m]) <= DBL_EPSILON * dd || fabs(e[m]) <= DBL_MIN) break;
            }
            if (m == l) break;
            if (sweeps++ == MAX_SWEEPS) return 0;
            /* Wilkinson shift: the eigenvalue of the leading 2 x 2 closer to d[l]. */
            double g = (d[l + 1] - d[l]) / (2.0 * e[l]);
            double r = hypot(g, 1.0);
            g = d[m] - d[l] + e[l] / (g + (g >= 0.0 ? r : -r));
            double s = 1.0, c = 1.0, p = 0.0;
            int i;
            for (i = m - 1; i >= l; i--) {
                double f = s * e[i], b = c * e[i];
                e[i + 1] = r = hypot(f, g);
                if (r == 0.0) { /* underflow: the matrix split; restart on the pieces */
                    d[i + 1] -= p;
                    e[m] = 0.0;
                    break;
                }
                s = f / r;
                c = g / r;
                g = d[i + 1] - p;
                r = (d[i] - g) * s + 2.0 * c * b;
                p = s * r;
                d[i + 1] = g + p;
                g = c * r - b;
                double *vi = v + (size_t)i * (size_t)n, *vi1 = vi + n;
                for (int k = 0; k < n; k++) {
                    double t = vi1[k];
                    vi1[k] = s * vi[k] + c * t;
                    vi[k] = c * vi[k] - s * t;
                }
            }
            if (r == 0.0 && i >= l) continue;
            d[l] -= p;
            e[l] = g;
            e[m] = 0.0;
        } while (m != l);
    }
    return 1;
}

static void swap_rows(double *v, int n, int a, int b) {
    double *ra = v + (size_t)a * (size_t)n, *rb = v + (size_t)b * (size_t)n;
    for (int k = 0; k < n; k++) {
        double t = ra[k];
        ra[k] = rb[k];
        rb[k] = t;
    }
}

/* Flips v (length n) so its first entry of largest magnitude is positive. */
static void fix_sign(double *v, size_t n) {
    size_t best = 0;
    for (size_t k = 1; k < n; k++)
        if (fabs(v[k]) > fabs(v[best])) best = k;
    if (v[best] < 0.0)
        for (size_t k = 0; k < n; k++) v[k] = -v[k];
}

/* The solver proper. z: in, a finite symmetric matrix (both triangles equal); out, the
 * eigenvectors as rows. d: out, the eigenvalues, descending. e: n doubles of workspace. */
static sw_result eigen_in_place(int n, double *z, double *d, double *e, sw_error *err) {
    size_t nn = (size_t)n * (size_t)n;
    double big = 0.0;
    for (size_t k = 0; k < nn; k++)
        if (fabs(z[k]) > big) big = fabs(z[k]);
    /* Scale by a power of two (exact) so the largest entry is in [0.5, 1): the convergence
     * floor above is then relative to the matrix, and nothing overflows. */
    int exponent = 0;
    if (big > 0.0) {
        (void)frexp(big, &exponent);
        for (size_t k = 0; k < nn; k++) z[k] = ldexp(z[k], -exponent);
    }
    tridiagonalize(n, z, d, e);
    for (int i = 0; i < n; i++) /* columns to rows */
        for (int j = i + 1; j < n; j++) {
            double t = z[(size_t)i * n + j];
            z[(size_t)i * n + j] = z[(size_t)j * n + i];
            z[(size_t)j * n + i] = t;
        }
    if (!ql_implicit(n, d, e, z)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, NULL, 0, 0,
                      "the symmetric eigen-solver did not converge within %d sweeps per "
                      "eigenvalue (n = %d); the matrix is probably not what it should be",
                      MAX_SWEEPS, n);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    /* Selection sort, descending; the first of equal values stays first (deterministic). */
    for (int i = 0; i < n - 1; i++) {
        int best = i;
        for (int j = i + 1; j < n; j++)
            if (d[j] > d[best]) best = j;
        if (best != i) {
            double t = d[i];
            d[i] = d[best];
            d[best] = t;
            swap_rows(z, n, i, best);
        }
    }
    for (int i = 0; i < n; i++) {
        d[i] = ldexp(d[i], exponent);
        fix_sign(z + (size_t)i * (size_t)n, (size_t)n);
    }
    return SW_OK;
}

/* Checks a (finite, symmetric within tolerance) and copies its symmetrised form into z. */
static sw_result load_symmetric(int n, const double *a, double *z, sw_error *err) {
    size_t nn = (size_t)n * (size_t)n;
    double big = 0.0;
    for (size_t k = 0; k < nn; k++) {
        if (!isfinite(a[k])) {
            sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, NULL, 0, 0,
                          "matrix entry (%zu, %zu) is not finite", k / (size_t)n, k % (size_t)n);
            return SW_ERROR_INVALID_ARGUMENT;
        }
        if (fabs(a[k]) > big) big = fabs(a[k]);
    }
    for (size_t i = 0; i < (size_t)n; i++) {
        z[i * n + i] = a[i * n + i];
        for (size_t j = i + 1; j < (size_t)n; j++) {
            double x = a[i * n + j], y = a[j * n + i];
            /* Rounding in a product like Q D Q^T leaves ~1e-16 asymmetry; 1e-10 catches a
             * matrix that is simply not symmetric. */
            if (fabs(x - y) > 1e-10 * big) {
                sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, NULL, 0, 0,
                              "the matrix is not symmetric: entry (%zu, %zu) = %.17g but "
                              "(%zu, %zu) = %.17g",
                              i, j, x, j, i, y);
                return SW_ERROR_INVALID_ARGUMENT;
            }
            z[i * n + j] = z[j * n + i] = 0.5 * (x + y);
        }
    }
    return SW_OK;
}

sw_result sw_sym_eigen(int n, const double *a, double *out_values, double *out_vectors, sw_error *err) {
    sw__error_clear(err);
    if (n < 1 || !a || !out_values || !out_vectors) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, NULL, 0, 0,
                      "sw_sym_eigen needs n >= 1 (got %d) and non-NULL matrix and outputs", n);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    if (n > SW_EIGEN_MAX_N) {
        sw__error_set(err, SW_ERROR_LIMIT_EXCEEDED, NULL, 0, 0,
                      "a %d x %d matrix is over the eigen-solver's cap of %d", n, n, SW_EIGEN_MAX_N);
        return SW_ERROR_LIMIT_EXCEEDED;
    }
    size_t nn = (size_t)n * (size_t)n;
    sw_result r = load_symmetric(n, a, out_vectors, err);
    if (r == SW_OK) {
        double *e = malloc((size_t)n * sizeof *e);
        if (e) {
            r = eigen_in_place(n, out_vectors, out_values, e, err);
            free(e);
        } else {
            r = SW_ERROR_OUT_OF_MEMORY;
            sw__error_set(err, r, NULL, 0, 0, "out of memory for a %d x %d eigenproblem", n, n);
        }
    }
    if (r != SW_OK) {
        memset(out_values, 0, (size_t)n * sizeof *out_values);
        memset(out_vectors, 0, nn * sizeof *out_vectors);
    }
    return r;
}

/* ---------------------------------------------------------------------------------------
 * PCA
 * ------------------------------------------------------------------------------------- */

void sw_pca_free(sw_pca *pca) {
    if (!pca) return;
    free(pca->mean);
    free(pca->components);
    free(pca->variances);
    free(pca->scores);
    memset(pca, 0, sizeof *pca);
}

void sw_pca_project(const sw_pca *pca, const double *row, double *out_scores) {
    if (!pca || !row || !out_scores) return;
    size_t cols = (size_t)pca->cols;
    for (int k = 0; k < pca->component_count; k++) {
        const double *c = pca->components + (size_t)k * cols;
        double s = 0.0;
        for (size_t j = 0; j < cols; j++) s += (row[j] - pca->mean[j]) * c[j];
        out_scores[k] = s;
    }
}

void sw_pca_reconstruct(const sw_pca *pca, const double *scores, double *out_row) {
    if (!pca || !scores || !out_row) return;
    size_t cols = (size_t)pca->cols;
    memcpy(out_row, pca->mean, cols * sizeof *out_row);
    for (int k = 0; k < pca->component_count; k++) {
        const double *c = pca->components + (size_t)k * cols;
        for (size_t j = 0; j < cols; j++) out_row[j] += scores[k] * c[j];
    }
}

double sw_pca_cumulative_ratio(const sw_pca *pca, int count) {
    if (!pca || !(pca->total_variance > 0.0)) return 0.0;
    if (count > pca->component_count) count = pca->component_count;
    double sum = 0.0;
    for (int k = 0; k < count; k++) sum += pca->variances[k];
    double ratio = sum / pca->total_variance;
    return ratio > 1.0 ? 1.0 : ratio; /* rounding can push the full sum a hair over */
}

static sw_result fit_fail(sw_pca *out, sw_error *err, sw_result r, const char *message) {
    sw__error_set(err, r, NULL, 0, 0, "%s", message);
    sw_pca_free(out);
    return r;
}

/* The arguments checked (counts, caps, finite data) and the eigenproblem chosen (*path). */
static sw_result check_input(const double *data, int rows, int cols, int max_components, sw__pca_path *path,
                             sw_error *err) {
    if (!data || rows < 2 || cols < 1 || max_components < 0) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, NULL, 0, 0,
                      "sw_pca_fit needs data, at least 2 rows and 1 column and max_components >= 0 "
                      "(got %d rows, %d columns, max_components %d)", rows, cols, max_components);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    if ((size_t)rows > SW_PCA_MAX_VALUES / (size_t)cols) {
        sw__error_set(err, SW_ERROR_LIMIT_EXCEEDED, NULL, 0, 0,
                      "%d x %d values are over the PCA's cap of %zu", rows, cols,
                      (size_t)SW_PCA_MAX_VALUES);
        return SW_ERROR_LIMIT_EXCEEDED;
    }
    if (*path == SW__PCA_PATH_AUTO) *path = rows <= cols ? SW__PCA_PATH_GRAM : SW__PCA_PATH_COVARIANCE;
    int n = *path == SW__PCA_PATH_GRAM ? rows : cols;
    if (n > SW_EIGEN_MAX_N) {
        sw__error_set(err, SW_ERROR_LIMIT_EXCEEDED, NULL, 0, 0,
                      "a %d x %d PCA needs a %d x %d eigenproblem, over the cap of %d",
                      rows, cols, n, n, SW_EIGEN_MAX_N);
        return SW_ERROR_LIMIT_EXCEEDED;
    }
    long at = sw__first_non_finite(data, (size_t)rows * (size_t)cols);
    if (at >= 0) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, NULL, 0, 0, "data value at row %ld, column %ld is not finite",
                      at / cols, at % cols);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    return SW_OK;
}

/* The column means into mean (zeroed), the centred data into x; returns the sum of the
 * squared deviations. Two passes (mean, then deviations) keep the centring accurate. */
static double centre(const double *data, size_t R, size_t C, double *mean, double *x) {
    for (size_t i = 0; i < R; i++)
        for (size_t j = 0; j < C; j++) mean[j] += data[i * C + j];
    for (size_t j = 0; j < C; j++) mean[j] /= (double)R;
    double sum_squares = 0.0;
    for (size_t i = 0; i < R; i++)
        for (size_t j = 0; j < C; j++) {
            double v = data[i * C + j] - mean[j];
            x[i * C + j] = v;
            sum_squares += v * v;
        }
    return sum_squares;
}

/* m (N x N) = X X^T (Gram, N = R) or X^T X (covariance, N = C) of the centred data x. */
static void scatter_matrix(const double *x, size_t R, size_t C, sw__pca_path path, double *m) {
    if (path == SW__PCA_PATH_GRAM) {
        /* G = X X^T: rows^2 / 2 dot products of contiguous rows; no cols x cols matrix. */
        for (size_t i = 0; i < R; i++)
            for (size_t j = i; j < R; j++) {
                const double *xi = x + i * C, *xj = x + j * C;
                double s = 0.0;
                for (size_t k = 0; k < C; k++) s += xi[k] * xj[k];
                m[i * R + j] = m[j * R + i] = s;
            }
        return;
    }
    /* C = X^T X as a sum of outer products of the rows (contiguous access). */
    memset(m, 0, C * C * sizeof *m);
    for (size_t i = 0; i < R; i++) {
        const double *xi = x + i * C;
        for (size_t j = 0; j < C; j++) {
            double f = xi[j];
            double *mj = m + j * C;
            for (size_t k = j; k < C; k++) mj[k] += f * xi[k];
        }
    }
    for (size_t j = 0; j < C; j++)
        for (size_t k = j + 1; k < C; k++) m[k * C + j] = m[j * C + k];
}

/* Keeps up to `want` leading eigenpairs (values d, vectors the rows of m, N x N) above the rank
 * tolerance, the rest being rounding noise: their variances and unit components in data space
 * (on the Gram path e = X^T u / |X^T u|). */
static void keep_components(sw_pca *out, const double *m, const double *d, const double *x, size_t R, size_t C,
                            size_t N, int want, sw__pca_path path) {
    int kept = 0;
    while (kept < want && d[kept] > 0.0 && d[kept] > SW_PCA_RANK_TOLERANCE * d[0]) kept++;
    out->component_count = kept;
    for (int k = 0; k < kept; k++) {
        double *comp = out->components + (size_t)k * C;
        out->variances[k] = d[k] / (double)(R - 1);
        if (path != SW__PCA_PATH_GRAM) {
            memcpy(comp, m + (size_t)k * N, C * sizeof *comp); /* already unit, sign fixed */
            continue;
        }
        /* |X^T u| = sqrt(l) in exact arithmetic, but dividing by the computed norm keeps the
         * component unit length to rounding. */
        const double *u = m + (size_t)k * N;
        memset(comp, 0, C * sizeof *comp);
        for (size_t i = 0; i < R; i++) {
            const double *xi = x + i * C;
            for (size_t j = 0; j < C; j++) comp[j] += u[i] * xi[j];
        }
        double norm = 0.0;
        for (size_t j = 0; j < C; j++) norm += comp[j] * comp[j];
        norm = sqrt(norm);
        for (size_t j = 0; j < C; j++) comp[j] /= norm;
        fix_sign(comp, C);
    }
}

sw_result sw__pca_fit_path(const double *data, int rows, int cols, int max_components,
                           sw__pca_path path, sw_pca *out, sw_error *err) {
    sw__error_clear(err);
    if (!out) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, NULL, 0, 0, "sw_pca_fit needs an output");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    memset(out, 0, sizeof *out);
    sw_result r = check_input(data, rows, cols, max_components, &path, err);
    if (r != SW_OK) return r;
    int n = path == SW__PCA_PATH_GRAM ? rows : cols;
    size_t R = (size_t)rows, C = (size_t)cols, N = (size_t)n;
    int want = max_components == 0 ? SW_PCA_DEFAULT_COMPONENTS : max_components;
    if (want > rows - 1) want = rows - 1;
    if (want > cols) want = cols;

    out->rows = rows;
    out->cols = cols;
    out->mean = calloc(C, sizeof *out->mean);
    double *x = malloc(R * C * sizeof *x);   /* the centred data */
    double *m = malloc(N * N * sizeof *m);   /* Gram or covariance, then its eigenvectors */
    double *d = malloc(N * sizeof *d);
    double *e = malloc(N * sizeof *e);
    out->components = malloc((size_t)want * C * sizeof *out->components); /* want >= 1 */
    out->variances = malloc((size_t)want * sizeof *out->variances);
    out->scores = malloc(R * (size_t)want * sizeof *out->scores);
    if (!out->mean || !x || !m || !d || !e || !out->components || !out->variances || !out->scores) {
        r = fit_fail(out, err, SW_ERROR_OUT_OF_MEMORY, "out of memory for the PCA");
        goto done;
    }
    double sum_squares = centre(data, R, C, out->mean, x);
    if (!isfinite(sum_squares)) {
        r = fit_fail(out, err, SW_ERROR_INVALID_ARGUMENT,
                     "the data are too large: their squared deviations overflow a double");
        goto done;
    }
    out->total_variance = sum_squares / (double)(rows - 1);
    scatter_matrix(x, R, C, path, m);
    r = eigen_in_place(n, m, d, e, err);
    if (r != SW_OK) {
        sw_pca_free(out);
        goto done;
    }
    keep_components(out, m, d, x, R, C, N, want, path);
    /* Scores by projection, so they equal sw_pca_project of the same rows bit for bit. */
    for (size_t i = 0; i < R; i++) sw_pca_project(out, data + i * C, out->scores + i * (size_t)out->component_count);

done:
    free(x);
    free(m);
    free(d);
    free(e);
    return r;
}

sw_result sw_pca_fit(const double *data, int rows, int cols, int max_components, sw_pca *out,
                     sw_error *err) {
    return sw__pca_fit_path(data, rows, cols, max_components, SW__PCA_PATH_AUTO, out, err);
}
