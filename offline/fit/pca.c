/* PCA: a symmetric eigen-solver (Householder + implicit QL) and the fit over all samples,
 * through the Gram matrix when there are fewer samples than columns, or, for many samples, by
 * block Krylov iteration for the leading components only. See docs/pca.md. */
#include "slopewalk/offline/pca.h"
#include "fit/pca_internal.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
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

/* The components asked for: max_components (0: the default), at most rows - 1 and cols. */
static int want_of(int rows, int cols, int max_components) {
    int want = max_components == 0 ? SW_PCA_DEFAULT_COMPONENTS : max_components;
    if (want > rows - 1) want = rows - 1;
    if (want > cols) want = cols;
    return want;
}

/* ---------------------------------------------------------------------------------------
 * The leading components by block Krylov iteration (many samples)
 *
 * A dense eigenproblem costs the cube of the smaller side of the data and its Gram or
 * covariance matrix the square, so for many samples the time would grow with their square.
 * Only the leading `want` eigenpairs of A = X^T X are needed: they are found with A applied
 * to blocks of vectors, A V = X^T (X V), 2 x rows x cols multiply-adds per vector, linear in
 * the samples. Each round builds an orthonormal basis Q of the block Krylov space
 * [V, A V, ..., A^(s-1) V] (b = want + KRYLOV_EXTRA vectors per block, s = KRYLOV_BLOCKS
 * blocks, every new vector orthogonalised twice against all earlier ones), solves the small
 * projected problem Q^T A Q with the dense solver above (Rayleigh-Ritz), and restarts from the
 * b leading Ritz vectors until each of the `want` leading ones has a residual
 * |A y - theta y| <= KRYLOV_TOLERANCE x theta_0. Then a Ritz value is exact to about
 * residual^2 / gap and a Ritz vector to residual / gap. The start block is X^T of a fixed
 * pseudo-random +-1 matrix, so results are deterministic.
 * ------------------------------------------------------------------------------------- */

#define KRYLOV_EXTRA 4          /* vectors per block beyond the components asked for */
#define KRYLOV_BLOCKS 7         /* blocks per round: the basis holds 7 b vectors */
#define KRYLOV_TOLERANCE 1e-10  /* residual bound, relative to the largest eigenvalue */
#define KRYLOV_ROUNDS 200       /* rounds before giving up (a few are typical) */

/* Columns per tile in apply_gram: a tile of a block's vectors (b x 256 doubles, 2 KB each)
 * stays in the first-level cache while every data row passes over it. */
#define KRYLOV_TILE 256

/* a . b with four partial sums, which the compiler can keep in vector registers. */
static double dot_n(const double *a, const double *b, size_t n) {
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    size_t k = 0;
    for (; k + 4 <= n; k += 4) {
        s0 += a[k] * b[k];
        s1 += a[k + 1] * b[k + 1];
        s2 += a[k + 2] * b[k + 2];
        s3 += a[k + 3] * b[k + 3];
    }
    for (; k < n; k++) s0 += a[k] * b[k];
    return (s0 + s1) + (s2 + s3);
}

/* w = A v = X^T (X v) for the b vectors of v (rows, C each) into w (b x C), through y = X v
 * (R x b of workspace); x: R x C. Tiled over columns, so each data value is read once per
 * product and the tile of the vectors stays cached. */
static void apply_gram(const double *x, size_t R, size_t C, const double *v, size_t b, double *y, double *w) {
    memset(y, 0, R * b * sizeof *y);
    for (size_t c0 = 0; c0 < C; c0 += KRYLOV_TILE) {
        size_t n = C - c0 < KRYLOV_TILE ? C - c0 : KRYLOV_TILE;
        for (size_t i = 0; i < R; i++) {
            const double *xi = x + i * C + c0;
            for (size_t j = 0; j < b; j++) y[i * b + j] += dot_n(xi, v + j * C + c0, n);
        }
    }
    memset(w, 0, b * C * sizeof *w);
    for (size_t c0 = 0; c0 < C; c0 += KRYLOV_TILE) {
        size_t n = C - c0 < KRYLOV_TILE ? C - c0 : KRYLOV_TILE;
        for (size_t i = 0; i < R; i++) {
            const double *xi = x + i * C + c0;
            for (size_t j = 0; j < b; j++) {
                const double f = y[i * b + j];
                double *wj = w + j * C + c0;
                for (size_t k = 0; k < n; k++) wj[k] += f * xi[k];
            }
        }
    }
}

/* Makes v orthogonal to the `count` orthonormal rows of basis (C each), twice (classical
 * Gram-Schmidt run twice keeps orthogonality to rounding), and normalises it. Returns 0 when
 * little of v is left (its norm fell below 1e-10 of what it was): v is then in the span. */
static int orthonormalise(const double *basis, size_t count, size_t C, double *v) {
    double before = sqrt(dot_n(v, v, C));
    for (int pass = 0; pass < 2; pass++)
        for (size_t q = 0; q < count; q++) {
            const double *bq = basis + q * C;
            double h = dot_n(bq, v, C);
            for (size_t c = 0; c < C; c++) v[c] -= h * bq[c];
        }
    double after = sqrt(dot_n(v, v, C));
    if (!(after > 1e-10 * before) || after == 0.0) return 0;
    for (size_t c = 0; c < C; c++) v[c] /= after;
    return 1;
}

/* The work of krylov_components, one allocation's worth of pointers. */
typedef struct krylov_work {
    size_t b, m;      /* vectors per block, basis capacity (KRYLOV_BLOCKS x b) */
    double *basis;    /* m x C: the orthonormal basis Q, one vector per row */
    double *applied;  /* m x C: A q for each basis vector */
    double *result;   /* b x C: the start block */
    double *y;        /* R x b */
    double *t;        /* m x m: Q^T A Q, then its eigenvectors */
    double *theta;    /* m */
    double *e;        /* m */
    double *ritz;     /* b x C: Ritz vectors */
    double *vec;      /* C */
} krylov_work;

/* One round: the basis grown from the b orthonormal start vectors in w->ritz, the
 * projected problem solved, the leading b Ritz vectors left in w->ritz and their values in
 * w->theta. *out_residual: the largest residual of the first `want`, relative to theta_0.
 * Returns the basis size (0 on a solver failure, with *err set). */
static size_t krylov_round(const double *x, size_t R, size_t C, size_t want, krylov_work *w, double *out_residual,
                           sw_error *err) {
    const size_t b = w->b;
    size_t count = 0;
    for (size_t j = 0; j < b; j++) memcpy(w->basis + j * C, w->ritz + j * C, C * sizeof *w->basis);
    count = b;
    size_t first = 0; /* the first vector of the block being applied */
    while (first < count) {
        size_t n = count - first < b ? count - first : b;
        apply_gram(x, R, C, w->basis + first * C, n, w->y, w->applied + first * C);
        size_t next = count;
        if (count + n <= w->m) /* the applied block, orthonormalised, is the next block */
            for (size_t j = 0; j < n; j++) {
                memcpy(w->vec, w->applied + (first + j) * C, C * sizeof *w->vec);
                if (orthonormalise(w->basis, next, C, w->vec)) memcpy(w->basis + next++ * C, w->vec, C * sizeof *w->vec);
            }
        first += n;
        count = next;
    }
    /* Rayleigh-Ritz: T = Q^T (A Q), symmetric up to rounding (averaged by the solver). */
    const size_t m = count;
    for (size_t i = 0; i < m; i++)
        for (size_t j = 0; j < m; j++) w->t[i * m + j] = dot_n(w->basis + i * C, w->applied + j * C, C);
    for (size_t i = 0; i < m; i++)
        for (size_t j = i + 1; j < m; j++) w->t[i * m + j] = w->t[j * m + i] = 0.5 * (w->t[i * m + j] + w->t[j * m + i]);
    if (eigen_in_place((int)m, w->t, w->theta, w->e, err) != SW_OK) return 0;
    /* The leading b Ritz vectors y = Q s and their residuals |A Q s - theta y|. */
    double worst = 0.0;
    for (size_t k = 0; k < b && k < m; k++) {
        const double *sk = w->t + k * m;
        double *yk = w->ritz + k * C;
        memset(yk, 0, C * sizeof *yk);
        memset(w->vec, 0, C * sizeof *w->vec);
        for (size_t i = 0; i < m; i++) {
            const double *qi = w->basis + i * C, *ai = w->applied + i * C;
            for (size_t c = 0; c < C; c++) {
                yk[c] += sk[i] * qi[c];
                w->vec[c] += sk[i] * ai[c];
            }
        }
        if (k < want) {
            double r2 = 0.0;
            for (size_t c = 0; c < C; c++) {
                double d = w->vec[c] - w->theta[k] * yk[c];
                r2 += d * d;
            }
            double relative = w->theta[0] > 0.0 ? sqrt(r2) / w->theta[0] : 0.0;
            if (relative > worst) worst = relative;
        }
    }
    *out_residual = worst;
    return m;
}

/* The leading `want` eigenvalues of X^T X (descending, into d) and unit eigenvectors (rows
 * of `components`, want x C, sign fixed as the dense paths fix it). x: the centred data. */
static sw_result krylov_components(const double *x, size_t R, size_t C, size_t want, double *d, double *components,
                                   sw_error *err) {
    krylov_work w;
    w.b = want + KRYLOV_EXTRA;
    if (w.b > C) w.b = C;
    w.m = KRYLOV_BLOCKS * w.b;
    const size_t b = w.b, m = w.m;
    double *all = malloc((2 * m * C + C * b + R * b + m * m + 2 * m + b * C + C) * sizeof *all);
    if (!all) {
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, NULL, 0, 0, "out of memory for the PCA's Krylov basis");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    w.basis = all;
    w.applied = w.basis + m * C;
    w.result = w.applied + m * C;
    w.y = w.result + C * b;
    w.t = w.y + R * b;
    w.theta = w.t + m * m;
    w.e = w.theta + m;
    w.ritz = w.e + m;
    w.vec = w.ritz + b * C;
    /* The start block: X^T times a fixed +-1 matrix (R x b), orthonormalised. */
    uint64_t state = 0x9e3779b97f4a7c15u;
    for (size_t i = 0; i < R * b; i++) {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        w.y[i] = (state >> 63) ? 1.0 : -1.0;
    }
    memset(w.result, 0, C * b * sizeof *w.result);
    for (size_t i = 0; i < R; i++) {
        const double *xi = x + i * C;
        for (size_t j = 0; j < b; j++) {
            const double f = w.y[i * b + j];
            double *rj = w.result + j * C;
            for (size_t c = 0; c < C; c++) rj[c] += f * xi[c];
        }
    }
    size_t start = 0;
    for (size_t j = 0; j < b; j++) {
        memcpy(w.vec, w.result + j * C, C * sizeof *w.vec);
        if (orthonormalise(w.ritz, start, C, w.vec)) memcpy(w.ritz + start++ * C, w.vec, C * sizeof *w.vec);
    }
    /* Data of rank < b: the start block already spans every direction the data have, the
     * space does not grow, and the first round's Ritz pairs are exact. */
    w.b = start;
    sw_result r = SW_OK;
    size_t found = 0; /* eigenpairs of the last round */
    int exact = start == 0;
    double residual = INFINITY;
    for (int round = 0; !exact && round < KRYLOV_ROUNDS && !(residual <= KRYLOV_TOLERANCE); round++) {
        size_t got = krylov_round(x, R, C, want, &w, &residual, err);
        if (got == 0) {
            r = SW_ERROR_INVALID_ARGUMENT;
            break;
        }
        found = w.b;
        exact = got == w.b; /* nothing grew: the space is invariant, the pairs exact */
    }
    if (r == SW_OK && !exact && !(residual <= KRYLOV_TOLERANCE)) {
        r = SW_ERROR_INVALID_ARGUMENT;
        sw__error_set(err, r, NULL, 0, 0,
                      "the Krylov PCA did not converge within %d rounds (residual %.3g of the largest eigenvalue)",
                      KRYLOV_ROUNDS, residual);
    }
    if (r == SW_OK)
        for (size_t k = 0; k < want; k++) { /* past the pairs found: eigenvalue 0, dropped later */
            d[k] = k < found ? w.theta[k] : 0.0;
            if (k < found) memcpy(components + k * C, w.ritz + k * C, C * sizeof *components);
            else memset(components + k * C, 0, C * sizeof *components);
            fix_sign(components + k * C, C);
        }
    free(all);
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
    if (*path == SW__PCA_PATH_AUTO) {
        int n = rows <= cols ? rows : cols;
        if (n > SW__PCA_DENSE_MAX && want_of(rows, cols, max_components) + KRYLOV_EXTRA <= n / 4)
            *path = SW__PCA_PATH_KRYLOV;
        else
            *path = rows <= cols ? SW__PCA_PATH_GRAM : SW__PCA_PATH_COVARIANCE;
    }
    int n = *path == SW__PCA_PATH_GRAM ? rows : cols;
    if (*path != SW__PCA_PATH_KRYLOV && n > SW_EIGEN_MAX_N) {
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
        if (path == SW__PCA_PATH_KRYLOV) continue; /* written in place, unit, sign fixed */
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
    int krylov = path == SW__PCA_PATH_KRYLOV;
    int n = krylov ? 1 : path == SW__PCA_PATH_GRAM ? rows : cols; /* the dense matrix's side */
    size_t R = (size_t)rows, C = (size_t)cols, N = (size_t)n;
    int want = want_of(rows, cols, max_components);
    if (krylov) N = (size_t)want; /* d holds the eigenvalues found */

    out->rows = rows;
    out->cols = cols;
    out->mean = calloc(C, sizeof *out->mean);
    double *x = malloc(R * C * sizeof *x);   /* the centred data */
    double *m = malloc(N * N * sizeof *m);   /* Gram or covariance, then its eigenvectors (unused by Krylov) */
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
    if (krylov) {
        r = krylov_components(x, R, C, (size_t)want, d, out->components, err);
    } else {
        scatter_matrix(x, R, C, path, m);
        r = eigen_in_place(n, m, d, e, err);
    }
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
