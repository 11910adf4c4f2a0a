/* The eigen-solver against known decompositions and invariants; the PCA on planted
 * structure, both eigenproblem paths, rank deficiency and bad input.
 *
 * Tolerances. The solver is backward stable: each eigenvalue is off by at most a small
 * multiple of n eps ||A|| (eps = 2.2e-16), and an eigenvector by that over the gap to the
 * other eigenvalues. For n <= 60 and ||A|| ~ 10 that is ~1e-13 absolute, so 1e-9 relative
 * (plus 1e-13 ||A|| for eigenvalues near zero, where relative error means nothing) and 1e-9
 * on vectors whose eigenvalue is 1e-3 ||A|| away from the others leave a wide margin without
 * hiding a real error (a wrong sweep gives errors of order 1). */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fit/pca_internal.h"
#include "test_util.h"

Suite *sw_pca_suite(void);

/* ---------------------------------------------------------------------------------------
 * Helpers
 * ------------------------------------------------------------------------------------- */

/* Deterministic uniform numbers in [-1, 1) (xorshift64*). */
static double rnd(uint64_t *state) {
    *state ^= *state >> 12;
    *state ^= *state << 25;
    *state ^= *state >> 27;
    uint64_t r = *state * 0x2545F4914F6CDD1DULL;
    return (double)(r >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

static double *alloc_doubles(size_t n) {
    double *p = calloc(n ? n : 1, sizeof *p);
    ck_assert_ptr_nonnull(p);
    return p;
}

static double dot(const double *a, const double *b, size_t n) {
    double s = 0.0;
    for (size_t k = 0; k < n; k++) s += a[k] * b[k];
    return s;
}

static double frobenius(int n, const double *a) {
    return sqrt(dot(a, a, (size_t)n * (size_t)n));
}

/* Residual, orthonormality and sign convention of a decomposition (vectors as rows). */
static void check_decomposition(int n, const double *a, const double *values, const double *vectors) {
    double norm = frobenius(n, a);
    for (int k = 0; k < n; k++) {
        const double *v = vectors + (size_t)k * n;
        if (k > 0) ck_assert_double_le(values[k], values[k - 1]); /* descending */
        double residual = 0.0;
        for (int i = 0; i < n; i++) {
            double av = dot(a + (size_t)i * n, v, (size_t)n) - values[k] * v[i];
            residual += av * av;
        }
        ck_assert_msg(sqrt(residual) <= 1e-12 * (norm > 1.0 ? norm : 1.0) + 1e-300 * norm,
                      "vector %d: residual %g, ||A|| %g", k, sqrt(residual), norm);
        for (int l = 0; l <= k; l++) {
            double p = dot(v, vectors + (size_t)l * n, (size_t)n);
            ck_assert_double_eq_tol(p, l == k ? 1.0 : 0.0, 1e-12);
        }
        int big = 0;
        for (int i = 1; i < n; i++)
            if (fabs(v[i]) > fabs(v[big])) big = i;
        ck_assert_double_gt(v[big], 0.0);
    }
}

/* min(|a - b|, |a + b|) in the max norm: the distance of two unit vectors up to sign. */
static double distance_up_to_sign(const double *a, const double *b, size_t n) {
    double plus = 0.0, minus = 0.0;
    for (size_t k = 0; k < n; k++) {
        if (fabs(a[k] - b[k]) > minus) minus = fabs(a[k] - b[k]);
        if (fabs(a[k] + b[k]) > plus) plus = fabs(a[k] + b[k]);
    }
    return plus < minus ? plus : minus;
}

/* q = I - 2 w w^T / w^T w applied from the left to the n x n row-major m. */
static void reflect_left(int n, const double *w, double *m) {
    double ww = dot(w, w, (size_t)n);
    for (int j = 0; j < n; j++) {
        double s = 0.0;
        for (int i = 0; i < n; i++) s += w[i] * m[(size_t)i * n + j];
        for (int i = 0; i < n; i++) m[(size_t)i * n + j] -= 2.0 * w[i] * s / ww;
    }
}

/* An orthogonal Q (rows) from `reflections` Householder reflections of random vectors. */
static void random_orthogonal(int n, int reflections, uint64_t seed, double *q) {
    double *w = alloc_doubles((size_t)n);
    memset(q, 0, (size_t)n * n * sizeof *q);
    for (int i = 0; i < n; i++) q[(size_t)i * n + i] = 1.0;
    for (int r = 0; r < reflections; r++) {
        for (int i = 0; i < n; i++) w[i] = rnd(&seed);
        reflect_left(n, w, q);
    }
    free(w);
}

/* a = sum_k l_k q_k q_k^T with q_k the ROWS of q: eigenvector q_k for l_k. */
static void build_from_eigen(int n, const double *q, const double *l, double *a) {
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double s = 0.0;
            for (int k = 0; k < n; k++) s += l[k] * q[(size_t)k * n + i] * q[(size_t)k * n + j];
            a[(size_t)i * n + j] = s;
        }
    for (int i = 0; i < n; i++) /* exactly symmetric */
        for (int j = i + 1; j < n; j++) a[(size_t)j * n + i] = a[(size_t)i * n + j];
}

/* ---------------------------------------------------------------------------------------
 * The eigen-solver
 * ------------------------------------------------------------------------------------- */

START_TEST(eigen_diagonal) {
    const double a[25] = {3, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0, 0, 7, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2};
    const double want[5] = {7, 3, 2, 0, -1};
    const int where[5] = {2, 0, 4, 3, 1}; /* the unit vector of each sorted eigenvalue */
    double values[5], vectors[25];
    sw_error err;
    ck_assert_int_eq(sw_sym_eigen(5, a, values, vectors, &err), SW_OK);
    for (int k = 0; k < 5; k++) {
        ck_assert_double_eq(values[k], want[k]); /* nothing to rotate: exact */
        for (int i = 0; i < 5; i++) ck_assert_double_eq(vectors[k * 5 + i], i == where[k] ? 1.0 : 0.0);
    }
}
END_TEST

START_TEST(eigen_zero_and_one_by_one) {
    double zero[16] = {0}, values[4], vectors[16];
    ck_assert_int_eq(sw_sym_eigen(4, zero, values, vectors, NULL), SW_OK);
    for (int k = 0; k < 4; k++) {
        ck_assert_double_eq(values[k], 0.0);
        for (int i = 0; i < 4; i++) ck_assert_double_eq(vectors[k * 4 + i], i == k ? 1.0 : 0.0);
    }
    const double one = -2.5;
    ck_assert_int_eq(sw_sym_eigen(1, &one, values, vectors, NULL), SW_OK);
    ck_assert_double_eq(values[0], -2.5);
    ck_assert_double_eq(vectors[0], 1.0);
}
END_TEST

/* 2 x 2 [[a, b], [b, c]]: l = (a + c)/2 +- hypot((a - c)/2, b). */
static const double two_by_two[][3] = {
    {2, 1, 2}, {1, 0, -1}, {0, 1, 0}, {3, -2, 0}, {0.3, 0.7, -1.1}, {1e6, 1, 1}, {-4, 1e-3, -4.5},
    {1, 1e-20, 1}, {1e-150, 3e-150, -2e-150}, {5e150, -1e150, 2e150},
};

START_TEST(eigen_two_by_two) {
    double a = two_by_two[_i][0], b = two_by_two[_i][1], c = two_by_two[_i][2];
    const double m[4] = {a, b, b, c};
    /* The larger-magnitude root directly, the other from the determinant (no cancellation). */
    double mean = 0.5 * (a + c), h = hypot(0.5 * (a - c), b);
    double big = mean >= 0.0 ? mean + h : mean - h;
    double small = big != 0.0 ? (a * c - b * b) / big : 0.0;
    double l0 = big > small ? big : small, l1 = big > small ? small : big;
    double values[2], vectors[4];
    ck_assert_int_eq(sw_sym_eigen(2, m, values, vectors, NULL), SW_OK);
    double norm = frobenius(2, m);
    ck_assert_double_eq_tol(values[0], l0, 1e-9 * fabs(l0) + 1e-13 * norm);
    ck_assert_double_eq_tol(values[1], l1, 1e-9 * fabs(l1) + 1e-13 * norm);
    check_decomposition(2, m, values, vectors);
    if (l0 - l1 > 1e-3 * norm) {
        /* (b, l0 - a) or (l0 - c, b), whichever is longer, is the eigenvector of l0. */
        double v[2] = {b, l0 - a}, w[2] = {l0 - c, b};
        double *u = hypot(v[0], v[1]) >= hypot(w[0], w[1]) ? v : w;
        double len = hypot(u[0], u[1]);
        u[0] /= len;
        u[1] /= len;
        ck_assert_double_le(distance_up_to_sign(vectors, u, 2), 1e-9);
    }
}
END_TEST

/* Q diag(l) Q^T for a random orthogonal Q (three reflections), n = 6. */
static const double spectra[][6] = {
    {10, 4, 2, 1, 0.5, 0.25},                     /* distinct */
    {3, 1, 0, -2, -5, -7},                        /* a zero and negatives */
    {4, 4, 4, 1, 1, 0},                           /* repeated, and a zero */
    {5, 3, 3 + 3e-12, 1, 1 + 1e-9, -2},           /* near-repeated pairs */
    {2, 2, 2, 2, 2, 2},                           /* a multiple of I */
    {1e200, 3e199, 1e199, -5e199, 2e199, 7e199},  /* huge: scaling must keep it finite */
    {1e-200, 3e-201, 1e-201, -5e-201, 0, 7e-201}, /* tiny: scaling must keep it accurate */
};

START_TEST(eigen_known_spectrum) {
    enum { N = 6 };
    double q[N * N], a[N * N], values[N], vectors[N * N], l[N], ql[N * N];
    memcpy(l, spectra[_i], sizeof l);
    random_orthogonal(N, 3, 1000u + (uint64_t)_i, q);
    build_from_eigen(N, q, l, a);
    ck_assert_int_eq(sw_sym_eigen(N, a, values, vectors, NULL), SW_OK);
    check_decomposition(N, a, values, vectors);
    /* Sort the planted pairs descending (insertion sort keeps it obvious). */
    memcpy(ql, q, sizeof ql);
    for (int i = 1; i < N; i++)
        for (int j = i; j > 0 && l[j] > l[j - 1]; j--) {
            double t = l[j];
            l[j] = l[j - 1];
            l[j - 1] = t;
            for (int k = 0; k < N; k++) {
                t = ql[j * N + k];
                ql[j * N + k] = ql[(j - 1) * N + k];
                ql[(j - 1) * N + k] = t;
            }
        }
    double scale = 0.0;
    for (int k = 0; k < N; k++)
        if (fabs(l[k]) > scale) scale = fabs(l[k]);
    for (int k = 0; k < N; k++)
        ck_assert_msg(fabs(values[k] - l[k]) <= 1e-9 * fabs(l[k]) + 1e-13 * scale,
                      "eigenvalue %d: %.17g, want %.17g", k, values[k], l[k]);
    /* Clusters of eigenvalues closer than 1e-3 of the scale: compare vectors for singletons,
     * the projector onto the eigenspace for clusters (their vectors are not unique). */
    for (int start = 0; start < N;) {
        int end = start + 1;
        while (end < N && l[end - 1] - l[end] < 1e-3 * scale) end++;
        if (end - start == 1) {
            ck_assert_double_le(distance_up_to_sign(vectors + start * N, ql + start * N, N), 1e-9);
        } else {
            for (int i = 0; i < N; i++)
                for (int j = 0; j < N; j++) {
                    double got = 0.0, want = 0.0;
                    for (int k = start; k < end; k++) {
                        got += vectors[k * N + i] * vectors[k * N + j];
                        want += ql[k * N + i] * ql[k * N + j];
                    }
                    ck_assert_double_eq_tol(got, want, 1e-9);
                }
        }
        start = end;
    }
}
END_TEST

/* A bigger planted spectrum: n = 60, eigenvalues in triplets 20, 20, 20, 19, ... and zeros. */
START_TEST(eigen_planted_sixty) {
    enum { N = 60 };
    double *q = alloc_doubles(N * N), *a = alloc_doubles(N * N), *vectors = alloc_doubles(N * N);
    double l[N], values[N];
    for (int k = 0; k < N; k++) l[k] = k < 54 ? 20.0 - (double)(k / 3) : 0.0;
    random_orthogonal(N, 4, 77, q);
    build_from_eigen(N, q, l, a);
    ck_assert_int_eq(sw_sym_eigen(N, a, values, vectors, NULL), SW_OK);
    check_decomposition(N, a, values, vectors);
    for (int k = 0; k < N; k++) ck_assert_double_eq_tol(values[k], l[k], 1e-9 * l[k] + 1e-13 * 20.0);
    /* Each triplet's eigenspace (l is already descending). */
    for (int g = 0; g < 18; g++)
        for (int i = 0; i < N; i += 7)
            for (int j = 0; j < N; j += 5) {
                double got = 0.0, want = 0.0;
                for (int k = 3 * g; k < 3 * g + 3; k++) {
                    got += vectors[k * N + i] * vectors[k * N + j];
                    want += q[k * N + i] * q[k * N + j];
                }
                ck_assert_double_eq_tol(got, want, 1e-9);
            }
    free(q);
    free(a);
    free(vectors);
}
END_TEST

/* Invariants: trace = sum of eigenvalues, ||A||_F^2 = sum of their squares. */
static void check_invariants(int n, const double *a, const double *values) {
    double trace = 0.0, sum = 0.0, squares = 0.0, abs_trace = 0.0;
    for (int i = 0; i < n; i++) {
        trace += a[(size_t)i * n + i];
        abs_trace += fabs(a[(size_t)i * n + i]);
        sum += values[i];
        squares += values[i] * values[i];
    }
    double frob2 = dot(a, a, (size_t)n * (size_t)n);
    /* The sum's error is n x (each eigenvalue's error) ~ n^2 eps ||A||. */
    ck_assert_double_eq_tol(sum, trace, 1e-12 * (double)n * sqrt(frob2) + 1e-15 * abs_trace);
    ck_assert_double_eq_tol(squares, frob2, 1e-12 * frob2);
}

START_TEST(eigen_hilbert) {
    enum { N = 10 };
    double a[N * N], values[N], vectors[N * N];
    for (int i = 0; i < N; i++)
        for (int j = 0; j < N; j++) a[i * N + j] = 1.0 / (double)(i + j + 1);
    ck_assert_int_eq(sw_sym_eigen(N, a, values, vectors, NULL), SW_OK);
    check_decomposition(N, a, values, vectors);
    check_invariants(N, a, values);
    /* Known: largest 1.7519, condition number 1.6025e13. The smallest eigenvalue (1.09e-13)
     * carries an absolute error ~ n eps ||A|| ~ 4e-15, i.e. 4% at worst; assert 10%. */
    ck_assert_double_eq_tol(values[0], 1.7519196702651776, 1e-12);
    ck_assert_double_gt(values[N - 1], 0.0); /* positive definite */
    ck_assert_double_eq_tol(values[0] / values[N - 1], 1.6025e13, 0.1 * 1.6025e13);
}
END_TEST

START_TEST(eigen_random_and_deterministic) {
    enum { N = 120 };
    double *a = alloc_doubles(N * N), *v1 = alloc_doubles(N * N), *v2 = alloc_doubles(N * N);
    double d1[N], d2[N];
    uint64_t seed = 42;
    for (int i = 0; i < N; i++)
        for (int j = 0; j <= i; j++) a[i * N + j] = a[j * N + i] = rnd(&seed);
    ck_assert_int_eq(sw_sym_eigen(N, a, d1, v1, NULL), SW_OK);
    check_decomposition(N, a, d1, v1);
    check_invariants(N, a, d1);
    ck_assert_int_eq(sw_sym_eigen(N, a, d2, v2, NULL), SW_OK);
    ck_assert_int_eq(memcmp(d1, d2, sizeof d1), 0); /* bit-identical */
    ck_assert_int_eq(memcmp(v1, v2, N * N * sizeof *v1), 0);
    free(a);
    free(v1);
    free(v2);
}
END_TEST

/* Bad calls: each one fails with the listed code and leaves the outputs zeroed. */
enum { BAD_N0, BAD_NNEG, BAD_A_NULL, BAD_VALUES_NULL, BAD_VECTORS_NULL, BAD_NAN, BAD_INF,
       BAD_ASYMMETRIC, BAD_OVER_CAP, BAD_EIGEN_COUNT };

START_TEST(eigen_bad_input) {
    double a[9] = {1, 2, 3, 2, 5, 6, 3, 6, 9}, values[3], vectors[9];
    int n = 3;
    const double *pa = a;
    double *pv = values, *pw = vectors;
    sw_result expect = SW_ERROR_INVALID_ARGUMENT;
    switch (_i) {
    case BAD_N0: n = 0; break;
    case BAD_NNEG: n = -3; break;
    case BAD_A_NULL: pa = NULL; break;
    case BAD_VALUES_NULL: pv = NULL; break;
    case BAD_VECTORS_NULL: pw = NULL; break;
    case BAD_NAN: a[4] = NAN; break;
    case BAD_INF: a[2] = a[6] = -INFINITY; break;
    case BAD_ASYMMETRIC: a[1] = 2.001; break;
    case BAD_OVER_CAP: n = SW_EIGEN_MAX_N + 1; expect = SW_ERROR_LIMIT_EXCEEDED; break; /* never read */
    default: break;
    }
    memset(values, 0xff, sizeof values);
    memset(vectors, 0xff, sizeof vectors);
    sw_error err;
    ck_assert_int_eq(sw_sym_eigen(n, pa, pv, pw, &err), expect);
    ck_assert_int_eq(err.result, expect);
    ck_assert_int_gt((int)strlen(err.message), 10);
    if (_i >= BAD_NAN && _i <= BAD_ASYMMETRIC) {
        for (int k = 0; k < 3; k++) ck_assert_double_eq(values[k], 0.0);
        for (int k = 0; k < 9; k++) ck_assert_double_eq(vectors[k], 0.0);
    }
}
END_TEST

START_TEST(eigen_subnormal_scale) {
    /* s [[2, 1], [1, 2]] with s = 2^-1060 (subnormal): eigenvalues 3s and s, exactly
     * representable. Without the solver's power-of-two scaling the off-diagonal would fall
     * under the DBL_MIN convergence floor and be dropped, giving 2s twice. */
    double s = ldexp(1.0, -1060);
    const double a[4] = {2 * s, s, s, 2 * s};
    double values[2], vectors[4];
    ck_assert_int_eq(sw_sym_eigen(2, a, values, vectors, NULL), SW_OK);
    /* Scaled, the solve is accurate to ~1e-16; scaled back, the subnormal spacing (2^-14 of
     * s) rounds that away: the values come out exact. */
    ck_assert_double_eq(values[0], 3 * s);
    ck_assert_double_eq(values[1], s);
    const double u[2] = {M_SQRT1_2, M_SQRT1_2};
    ck_assert_double_le(distance_up_to_sign(vectors, u, 2), 1e-12);
}
END_TEST

START_TEST(eigen_tiny_asymmetry_is_averaged) {
    /* Rounding-level asymmetry is accepted: the triangles are averaged. */
    const double a[4] = {2.0, 1.0 + 1e-15, 1.0, 2.0};
    double values[2], vectors[4];
    ck_assert_int_eq(sw_sym_eigen(2, a, values, vectors, NULL), SW_OK);
    ck_assert_double_eq_tol(values[0], 3.0, 1e-14);
    ck_assert_double_eq_tol(values[1], 1.0, 1e-14);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * PCA
 * ------------------------------------------------------------------------------------- */

/* 6 "people" x 5 "slopes": row = base + P_p u + S_s v + noise, u and v orthonormal in R^2000.
 * P and S are centred and the design is crossed, so sum_p,s P_p S_s = 0 and the covariance
 * is exactly var_P u u^T + var_S v v^T plus the noise's: the first component is u with
 * variance 5 sum P^2 / 29 = 350 / 29, the second v with 6 sum S^2 / 29 = 60 / 29. */
enum { PEOPLE = 6, SLOPES = 5, PR = PEOPLE * SLOPES, PD = 2000 };
static const double person_level[PEOPLE] = {-5, -3, -1, 1, 3, 5};
static const double slope_level[SLOPES] = {-2, -1, 0, 1, 2};
#define NOISE 1e-3 /* standard deviation of the uniform noise on every entry */

static double *planted_data(double *u, double *v) {
    uint64_t seed = 2024;
    for (int j = 0; j < PD; j++) {
        u[j] = rnd(&seed);
        v[j] = rnd(&seed);
    }
    double uu = sqrt(dot(u, u, PD));
    for (int j = 0; j < PD; j++) u[j] /= uu;
    double uv = dot(u, v, PD);
    for (int j = 0; j < PD; j++) v[j] -= uv * u[j];
    double vv = sqrt(dot(v, v, PD));
    for (int j = 0; j < PD; j++) v[j] /= vv;
    double *data = alloc_doubles((size_t)PR * PD);
    for (int p = 0; p < PEOPLE; p++)
        for (int s = 0; s < SLOPES; s++) {
            double *row = data + (size_t)(p * SLOPES + s) * PD;
            for (int j = 0; j < PD; j++)
                row[j] = 0.5 * sin(0.01 * j) + person_level[p] * u[j] + slope_level[s] * v[j] +
                         NOISE * sqrt(3.0) * rnd(&seed);
        }
    return data;
}

START_TEST(pca_planted_structure) {
    double *u = alloc_doubles(PD), *v = alloc_doubles(PD);
    double *data = planted_data(u, v);
    sw_pca pca;
    sw_error err;
    ck_assert_int_eq(sw_pca_fit(data, PR, PD, 8, &pca, &err), SW_OK);
    ck_assert_int_eq(pca.rows, PR);
    ck_assert_int_eq(pca.cols, PD);
    ck_assert_int_eq(pca.component_count, 8); /* the noise has full rank */
    /* Noise moves a unit direction by ~||E|| / singular-value gap ~ 0.05 / 7.7 < 0.01 rad. */
    double cu = dot(pca.components, u, PD), cv = dot(pca.components + PD, v, PD);
    ck_assert_double_gt(fabs(cu), 0.999);
    ck_assert_double_gt(fabs(cv), 0.999);
    /* Variance: the signal-noise cross term has std ~2 x 18.7 x 1e-3 / 29 = 1.3e-3. */
    ck_assert_double_eq_tol(pca.variances[0], 350.0 / 29.0, 0.01);
    ck_assert_double_eq_tol(pca.variances[1], 60.0 / 29.0, 0.01);
    /* The rest is noise: (2000 x 1e-6 x (1 + sqrt(29/2000))^2) / 29 < 1e-4 each. */
    for (int k = 2; k < 8; k++) ck_assert_double_lt(pca.variances[k], 1e-4);
    for (int k = 0; k < 8; k++) {
        ck_assert_double_eq_tol(dot(pca.components + (size_t)k * PD, pca.components + (size_t)k * PD, PD), 1.0, 1e-12);
        if (k) ck_assert_double_le(pca.variances[k], pca.variances[k - 1]);
    }
    /* Scores are the planted levels, with the component's sign. */
    for (int p = 0; p < PEOPLE; p++)
        for (int s = 0; s < SLOPES; s++) {
            const double *sc = pca.scores + (size_t)(p * SLOPES + s) * 8;
            ck_assert_double_eq_tol(sc[0], (cu > 0 ? 1 : -1) * person_level[p], 0.01);
            ck_assert_double_eq_tol(sc[1], (cv > 0 ? 1 : -1) * slope_level[s], 0.01);
        }
    /* Total variance: signal 410/29 plus noise 2000 x 1e-6 x 30/29; two components hold
     * all but ~1.5e-4 of it. */
    ck_assert_double_eq_tol(pca.total_variance, 410.0 / 29.0 + 2000e-6 * 30.0 / 29.0, 0.01);
    double ratio2 = sw_pca_cumulative_ratio(&pca, 2);
    ck_assert_double_gt(ratio2, 0.999);
    ck_assert_double_lt(ratio2, 1.0);
    ck_assert_double_eq_tol(sw_pca_cumulative_ratio(&pca, 1), pca.variances[0] / pca.total_variance, 1e-15);
    ck_assert_double_eq(sw_pca_cumulative_ratio(&pca, 0), 0.0);
    ck_assert_double_eq(sw_pca_cumulative_ratio(&pca, 99), sw_pca_cumulative_ratio(&pca, 8));
    /* Two components reconstruct a row up to its noise: squared error ~ 2000 x 1e-6. */
    double *row = alloc_doubles(PD), scores[8];
    for (int i = 0; i < PR; i++) {
        sw_pca_project(&pca, data + (size_t)i * PD, scores);
        ck_assert_int_eq(memcmp(scores, pca.scores + (size_t)i * 8, sizeof scores), 0);
        sw_pca pca2 = pca;
        pca2.component_count = 2; /* the first two only (the arrays are row-major) */
        sw_pca_reconstruct(&pca2, scores, row);
        double e2 = 0.0;
        for (int j = 0; j < PD; j++) e2 += (row[j] - data[(size_t)i * PD + j]) * (row[j] - data[(size_t)i * PD + j]);
        ck_assert_double_gt(e2, 1.5e-3);
        ck_assert_double_lt(e2, 2.5e-3);
    }
    sw_pca_free(&pca);
    sw_pca_free(&pca); /* harmless */
    ck_assert_ptr_null(pca.mean);
    free(row);
    free(data);
    free(u);
    free(v);
}
END_TEST

START_TEST(pca_full_rank_reconstructs_and_is_deterministic) {
    double *u = alloc_doubles(PD), *v = alloc_doubles(PD);
    double *data = planted_data(u, v);
    sw_pca a, b;
    ck_assert_int_eq(sw_pca_fit(data, PR, PD, 1000, &a, NULL), SW_OK);
    ck_assert_int_eq(a.component_count, PR - 1); /* clamped: centring leaves rank 29 */
    ck_assert_double_eq_tol(sw_pca_cumulative_ratio(&a, PR - 1), 1.0, 1e-12);
    /* All 29 components span the centred rows: reconstruction is exact up to rounding. The
     * noise components' gaps are ~3e-5, so their directions carry ~eps x 350 / 3e-5 ~ 3e-9
     * of error on a noise part of norm ~0.045: ~1e-10, asserted at 1e-8. */
    double *row = alloc_doubles(PD);
    for (int i = 0; i < PR; i++) {
        sw_pca_reconstruct(&a, a.scores + (size_t)i * a.component_count, row);
        for (int j = 0; j < PD; j++) ck_assert_double_eq_tol(row[j], data[(size_t)i * PD + j], 1e-8);
    }
    ck_assert_int_eq(sw_pca_fit(data, PR, PD, 1000, &b, NULL), SW_OK);
    ck_assert_int_eq(memcmp(a.mean, b.mean, PD * sizeof *a.mean), 0);
    ck_assert_int_eq(memcmp(a.components, b.components, (size_t)a.component_count * PD * sizeof(double)), 0);
    ck_assert_int_eq(memcmp(a.variances, b.variances, (size_t)a.component_count * sizeof(double)), 0);
    ck_assert_int_eq(memcmp(a.scores, b.scores, (size_t)a.component_count * PR * sizeof(double)), 0);
    ck_assert_int_eq(memcmp(&a.total_variance, &b.total_variance, sizeof(double)), 0);
    sw_pca_free(&a);
    sw_pca_free(&b);
    free(row);
    free(data);
    free(u);
    free(v);
}
END_TEST

/* Gram and covariance paths on the same data, each forced; one shape has more rows than
 * columns, the other more columns than rows. */
static const int path_shapes[][2] = {{40, 30}, {30, 60}};

START_TEST(pca_paths_agree) {
    int rows = path_shapes[_i][0], cols = path_shapes[_i][1];
    double *data = alloc_doubles((size_t)rows * cols);
    uint64_t seed = 5u + (uint64_t)_i;
    /* Columns of different spread, so the spectrum is not flat. */
    for (int i = 0; i < rows; i++)
        for (int j = 0; j < cols; j++) data[i * cols + j] = 3.0 + (1.0 + 0.05 * j) * rnd(&seed);
    sw_pca g, c, a;
    ck_assert_int_eq(sw__pca_fit_path(data, rows, cols, 1000, SW__PCA_PATH_GRAM, &g, NULL), SW_OK);
    ck_assert_int_eq(sw__pca_fit_path(data, rows, cols, 1000, SW__PCA_PATH_COVARIANCE, &c, NULL), SW_OK);
    int rank = rows - 1 < cols ? rows - 1 : cols;
    ck_assert_int_eq(g.component_count, rank);
    ck_assert_int_eq(c.component_count, rank);
    ck_assert_int_eq(memcmp(g.mean, c.mean, (size_t)cols * sizeof(double)), 0); /* same code */
    ck_assert_double_eq(g.total_variance, c.total_variance);
    /* Random data of this shape has eigenvalue gaps >= ~1e-2 of the largest, so vectors agree
     * to ~eps x 100 ~ 1e-14; 1e-9 relative on values and 1e-8 on entries is a wide margin. */
    for (int k = 0; k < rank; k++) {
        ck_assert_double_eq_tol(g.variances[k], c.variances[k], 1e-9 * c.variances[k]);
        for (int j = 0; j < cols; j++)
            ck_assert_double_eq_tol(g.components[(size_t)k * cols + j], c.components[(size_t)k * cols + j], 1e-8);
        for (int l = 0; l <= k; l++)
            ck_assert_double_eq_tol(dot(g.components + (size_t)k * cols, g.components + (size_t)l * cols, (size_t)cols),
                                    l == k ? 1.0 : 0.0, 1e-10);
    }
    for (int i = 0; i < rows * rank; i++) ck_assert_double_eq_tol(g.scores[i], c.scores[i], 1e-8);
    /* The default path is the smaller matrix, and gives exactly that path's output. */
    ck_assert_int_eq(sw_pca_fit(data, rows, cols, 1000, &a, NULL), SW_OK);
    const sw_pca *same = rows <= cols ? &g : &c;
    ck_assert_int_eq(memcmp(a.components, same->components, (size_t)rank * cols * sizeof(double)), 0);
    ck_assert_int_eq(memcmp(a.variances, same->variances, (size_t)rank * sizeof(double)), 0);
    sw_pca_free(&g);
    sw_pca_free(&c);
    sw_pca_free(&a);
    free(data);
}
END_TEST

START_TEST(pca_rank_deficient_and_clamps) {
    /* 20 rows of rank 3 after centring in 50 columns: asking for 8 gives 3. */
    enum { R = 20, D = 50 };
    double *data = alloc_doubles(R * D), basis[3][D];
    uint64_t seed = 9;
    for (int b = 0; b < 3; b++)
        for (int j = 0; j < D; j++) basis[b][j] = rnd(&seed);
    for (int i = 0; i < R; i++) {
        double c0 = rnd(&seed), c1 = rnd(&seed), c2 = rnd(&seed);
        for (int j = 0; j < D; j++) data[i * D + j] = 1.0 + c0 * basis[0][j] + c1 * basis[1][j] + c2 * basis[2][j];
    }
    sw_pca pca;
    for (int p = 0; p < 2; p++) {
        sw__pca_path path = p ? SW__PCA_PATH_COVARIANCE : SW__PCA_PATH_GRAM;
        ck_assert_int_eq(sw__pca_fit_path(data, R, D, 8, path, &pca, NULL), SW_OK);
        ck_assert_int_eq(pca.component_count, 3);
        ck_assert_double_eq_tol(sw_pca_cumulative_ratio(&pca, 3), 1.0, 1e-12);
        sw_pca_free(&pca);
    }
    /* Default count (0 -> 8), and clamping to the columns. */
    ck_assert_int_eq(sw_pca_fit(data, R, D, 0, &pca, NULL), SW_OK);
    ck_assert_int_eq(pca.component_count, 3);
    sw_pca_free(&pca);
    uint64_t s2 = 11;
    for (int k = 0; k < R * D; k++) data[k] = rnd(&s2);
    ck_assert_int_eq(sw_pca_fit(data, R, D, 0, &pca, NULL), SW_OK);
    ck_assert_int_eq(pca.component_count, SW_PCA_DEFAULT_COMPONENTS);
    sw_pca_free(&pca);
    ck_assert_int_eq(sw_pca_fit(data, R, 3, 8, &pca, NULL), SW_OK); /* 20 x 3: 3 components */
    ck_assert_int_eq(pca.component_count, 3);
    sw_pca_free(&pca);
    ck_assert_int_eq(sw_pca_fit(data, 5, D, 8, &pca, NULL), SW_OK); /* 5 rows: 4 components */
    ck_assert_int_eq(pca.component_count, 4);
    sw_pca_free(&pca);
    free(data);
}
END_TEST

START_TEST(pca_two_rows_and_constant_data) {
    /* Two rows a, b: one component (a - b)/|a - b|, variance |a - b|^2 / 2. */
    const double two[6] = {1, 2, 3, 4, 0, 3};
    sw_pca pca;
    ck_assert_int_eq(sw_pca_fit(two, 2, 3, 8, &pca, NULL), SW_OK);
    ck_assert_int_eq(pca.component_count, 1);
    /* a - b = (-3, 2, 0); the entry of largest magnitude is made positive: (3, -2, 0). */
    double len = sqrt(13.0);
    ck_assert_double_eq_tol(pca.components[0], 3.0 / len, 1e-15);
    ck_assert_double_eq_tol(pca.components[1], -2.0 / len, 1e-15);
    ck_assert_double_eq_tol(pca.components[2], 0.0, 1e-15);
    ck_assert_double_eq_tol(pca.variances[0], 6.5, 1e-14);
    ck_assert_double_eq_tol(pca.total_variance, 6.5, 1e-14);
    ck_assert_double_eq_tol(pca.scores[0], -0.5 * len, 1e-14);
    ck_assert_double_eq_tol(pca.scores[1], 0.5 * len, 1e-14);
    for (int j = 0; j < 3; j++) ck_assert_double_eq(pca.mean[j], 0.5 * (two[j] + two[3 + j]));
    sw_pca_free(&pca);
    /* Constant data: no component at all, and that is not an error. */
    double constant[12];
    for (int k = 0; k < 12; k++) constant[k] = (double)(k % 3);
    ck_assert_int_eq(sw_pca_fit(constant, 4, 3, 8, &pca, NULL), SW_OK);
    ck_assert_int_eq(pca.component_count, 0);
    ck_assert_double_eq(pca.total_variance, 0.0);
    ck_assert_double_eq(sw_pca_cumulative_ratio(&pca, 8), 0.0);
    for (int j = 0; j < 3; j++) ck_assert_double_eq(pca.mean[j], (double)j);
    sw_pca_free(&pca);
}
END_TEST

enum { PB_DATA_NULL, PB_OUT_NULL, PB_ONE_ROW, PB_ZERO_COLS, PB_NEG_COMPONENTS, PB_NAN, PB_INF,
       PB_OVERFLOW, PB_OVER_EIGEN_CAP, PB_OVER_VALUE_CAP, PB_FORCED_OVER_CAP, PB_COUNT };

START_TEST(pca_bad_input) {
    double data[12] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 13};
    int rows = 4, cols = 3, maxc = 2;
    sw__pca_path path = SW__PCA_PATH_AUTO;
    sw_result expect = SW_ERROR_INVALID_ARGUMENT;
    const double *pd = data;
    sw_pca pca, *out = &pca;
    switch (_i) {
    case PB_DATA_NULL: pd = NULL; break;
    case PB_OUT_NULL: out = NULL; break;
    case PB_ONE_ROW: rows = 1; break;
    case PB_ZERO_COLS: cols = 0; break;
    case PB_NEG_COMPONENTS: maxc = -1; break;
    case PB_NAN: data[7] = NAN; break;
    case PB_INF: data[11] = INFINITY; break;
    case PB_OVERFLOW: data[0] = 1e200; data[3] = -1e200; break; /* finite, squares are not */
    /* The caps are checked before the data is read, so the small buffer is never overrun. */
    /* So many components that the Krylov path does not apply: the dense one is over its cap. */
    case PB_OVER_EIGEN_CAP: rows = cols = SW_EIGEN_MAX_N + 1; maxc = 2000; expect = SW_ERROR_LIMIT_EXCEEDED; break;
    case PB_OVER_VALUE_CAP: rows = 2; cols = (int)(SW_PCA_MAX_VALUES / 2) + 1; expect = SW_ERROR_LIMIT_EXCEEDED; break;
    case PB_FORCED_OVER_CAP: rows = 2; cols = SW_EIGEN_MAX_N + 1; path = SW__PCA_PATH_COVARIANCE;
        expect = SW_ERROR_LIMIT_EXCEEDED; break;
    default: break;
    }
    memset(&pca, 0xff, sizeof pca);
    sw_error err;
    ck_assert_int_eq(sw__pca_fit_path(pd, rows, cols, maxc, path, out, &err), expect);
    ck_assert_int_eq(err.result, expect);
    ck_assert_int_gt((int)strlen(err.message), 10);
    if (out) { /* zeroed: freeing is harmless */
        ck_assert_int_eq(pca.component_count, 0);
        ck_assert_ptr_null(pca.mean);
        ck_assert_ptr_null(pca.components);
        ck_assert_ptr_null(pca.scores);
        sw_pca_free(&pca);
    }
}
END_TEST

/* Rows of a planted structure: `rank` directions with spreads 100, 100 q, 100 q^2, ...
 * (distinct, so every component is well determined), plus uniform noise of amplitude noise,
 * on a common offset. */
static double *planted_rows(int rows, int cols, int rank, double q, double noise, uint64_t seed) {
    double *basis = alloc_doubles((size_t)rank * cols), *data = alloc_doubles((size_t)rows * cols);
    for (int i = 0; i < rank * cols; i++) basis[i] = rnd(&seed);
    for (int i = 0; i < rows; i++)
        for (int j = 0; j < cols; j++) data[(size_t)i * cols + j] = 5.0 + noise * rnd(&seed);
    double spread = 100.0;
    for (int k = 0; k < rank; k++, spread *= q)
        for (int i = 0; i < rows; i++) {
            double c = spread * rnd(&seed);
            for (int j = 0; j < cols; j++) data[(size_t)i * cols + j] += c * basis[(size_t)k * cols + j];
        }
    free(basis);
    return data;
}

/* The Krylov path against the dense one on data past SW__PCA_DENSE_MAX (400 x 300: what
 * sw_pca_fit takes for it), with a planted spectrum whose eight leading eigenvalues are at
 * least 20 % apart. The Krylov path stops when every residual |A y - theta y| is below 1e-10
 * of the largest eigenvalue, so eigenvalues agree to about residual^2 / gap, far below 1e-12
 * relative, and component entries to residual / (relative gap) ~ 1e-9 (tolerance 1e-8); the
 * scores (about 100 in size) to 1e-6. */
START_TEST(pca_krylov_agrees_with_dense) {
    enum { R = 400, D = 300 };
    double *data = planted_rows(R, D, 12, 0.7, 1.0, 21);
    sw_pca k, d, a;
    sw_error err;
    ck_assert_int_eq(sw__pca_fit_path(data, R, D, 8, SW__PCA_PATH_KRYLOV, &k, &err), SW_OK);
    ck_assert_int_eq(sw__pca_fit_path(data, R, D, 8, SW__PCA_PATH_COVARIANCE, &d, &err), SW_OK);
    ck_assert_int_eq(k.component_count, 8);
    ck_assert_int_eq(d.component_count, 8);
    ck_assert_double_eq(k.total_variance, d.total_variance); /* computed alike, from the data */
    for (int c = 0; c < 8; c++) {
        ck_assert_double_eq_tol(k.variances[c], d.variances[c], 1e-12 * d.variances[c]);
        for (int j = 0; j < D; j++)
            ck_assert_double_eq_tol(k.components[(size_t)c * D + j], d.components[(size_t)c * D + j], 1e-8);
        for (int l = 0; l <= c; l++)
            ck_assert_double_eq_tol(dot(k.components + (size_t)c * D, k.components + (size_t)l * D, D), l == c ? 1.0 : 0.0,
                                    1e-12);
    }
    for (int i = 0; i < R * 8; i++) ck_assert_double_eq_tol(k.scores[i], d.scores[i], 1e-6);
    /* sw_pca_fit takes the Krylov path here: the same output, bit for bit */
    ck_assert_int_eq(sw_pca_fit(data, R, D, 8, &a, &err), SW_OK);
    ck_assert_int_eq(memcmp(a.components, k.components, (size_t)8 * D * sizeof(double)), 0);
    ck_assert_int_eq(memcmp(a.variances, k.variances, 8 * sizeof(double)), 0);
    sw_pca_free(&k);
    sw_pca_free(&d);
    sw_pca_free(&a);
    free(data);
}
END_TEST

/* Below SW__PCA_DENSE_MAX rows (and with many components asked for) sw_pca_fit stays dense:
 * its output is the Gram path's, bit for bit (the fit's default set is 30 rows). */
START_TEST(pca_small_sets_stay_dense) {
    enum { R = SW__PCA_DENSE_MAX, D = 400 };
    double *data = planted_rows(R, D, 10, 0.7, 1.0, 22);
    sw_pca a, g;
    ck_assert_int_eq(sw_pca_fit(data, R, D, 8, &a, NULL), SW_OK);
    ck_assert_int_eq(sw__pca_fit_path(data, R, D, 8, SW__PCA_PATH_GRAM, &g, NULL), SW_OK);
    ck_assert_int_eq(a.component_count, g.component_count);
    ck_assert_int_eq(memcmp(a.components, g.components, (size_t)g.component_count * D * sizeof(double)), 0);
    ck_assert_int_eq(memcmp(a.scores, g.scores, (size_t)g.component_count * R * sizeof(double)), 0);
    sw_pca_free(&a);
    sw_pca_free(&g);
    free(data);
}
END_TEST

/* Data of rank 5 (no noise) on the Krylov path asking for 8: the start block already spans
 * every direction the data have, so the pairs are exact; 5 components are kept, as on the
 * dense path, and agree with it. Constant data: no component, SW_OK. */
START_TEST(pca_krylov_low_rank_and_constant) {
    enum { R = 300, D = 200 };
    double *data = planted_rows(R, D, 5, 0.5, 0.0, 23);
    sw_pca k, d;
    sw_error err;
    ck_assert_int_eq(sw__pca_fit_path(data, R, D, 8, SW__PCA_PATH_KRYLOV, &k, &err), SW_OK);
    ck_assert_int_eq(sw__pca_fit_path(data, R, D, 8, SW__PCA_PATH_COVARIANCE, &d, &err), SW_OK);
    ck_assert_int_eq(d.component_count, 5);
    ck_assert_int_eq(k.component_count, 5);
    for (int c = 0; c < 5; c++) {
        ck_assert_double_eq_tol(k.variances[c], d.variances[c], 1e-10 * d.variances[c]);
        for (int j = 0; j < D; j++)
            ck_assert_double_eq_tol(k.components[(size_t)c * D + j], d.components[(size_t)c * D + j], 1e-8);
    }
    sw_pca_free(&k);
    sw_pca_free(&d);
    for (int i = 0; i < R * D; i++) data[i] = (double)(i % D);
    ck_assert_int_eq(sw__pca_fit_path(data, R, D, 8, SW__PCA_PATH_KRYLOV, &k, &err), SW_OK);
    ck_assert_int_eq(k.component_count, 0);
    ck_assert_double_eq(k.total_variance, 0.0);
    sw_pca_free(&k);
    free(data);
}
END_TEST

START_TEST(pca_null_arguments_are_harmless) {
    sw_pca zero;
    memset(&zero, 0, sizeof zero);
    sw_pca_free(NULL);
    sw_pca_free(&zero);
    sw_pca_free(&zero);
    double x = 1.0, y = 2.0;
    sw_pca_project(NULL, &x, &y);
    sw_pca_project(&zero, NULL, &y);
    sw_pca_reconstruct(&zero, &x, NULL);
    ck_assert_double_eq(y, 2.0);
    ck_assert_double_eq(sw_pca_cumulative_ratio(NULL, 3), 0.0);
}
END_TEST

Suite *sw_pca_suite(void) {
    Suite *s = suite_create("pca");
    TCase *eigen = tcase_create("eigen");
    tcase_add_test(eigen, eigen_diagonal);
    tcase_add_test(eigen, eigen_zero_and_one_by_one);
    tcase_add_loop_test(eigen, eigen_two_by_two, 0, (int)(sizeof two_by_two / sizeof two_by_two[0]));
    tcase_add_loop_test(eigen, eigen_known_spectrum, 0, (int)(sizeof spectra / sizeof spectra[0]));
    tcase_add_test(eigen, eigen_planted_sixty);
    tcase_add_test(eigen, eigen_hilbert);
    tcase_add_test(eigen, eigen_random_and_deterministic);
    tcase_add_loop_test(eigen, eigen_bad_input, 0, BAD_EIGEN_COUNT);
    tcase_add_test(eigen, eigen_subnormal_scale);
    tcase_add_test(eigen, eigen_tiny_asymmetry_is_averaged);
    suite_add_tcase(s, eigen);
    TCase *pca = tcase_create("pca");
    tcase_add_test(pca, pca_planted_structure);
    tcase_add_test(pca, pca_full_rank_reconstructs_and_is_deterministic);
    tcase_add_loop_test(pca, pca_paths_agree, 0, (int)(sizeof path_shapes / sizeof path_shapes[0]));
    tcase_add_test(pca, pca_rank_deficient_and_clamps);
    tcase_add_test(pca, pca_two_rows_and_constant_data);
    tcase_add_loop_test(pca, pca_bad_input, 0, PB_COUNT);
    tcase_add_test(pca, pca_krylov_agrees_with_dense);
    tcase_add_test(pca, pca_small_sets_stay_dense);
    tcase_add_test(pca, pca_krylov_low_rank_and_constant);
    tcase_add_test(pca, pca_null_arguments_are_harmless);
    suite_add_tcase(s, pca);
    return s;
}
