/* The DTW core shared by the runtime's character binding and the offline fit, so both align
 * a walk the same way (docs/dtw.md). libc and libm only; no sw_error, no allocation: the
 * caller provides the work block. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "dtw_core.h"

/* The resolved problem: sizes, weighted channels, band rows and run limits. */
typedef struct dtw_plan {
    int M, N;
    int W;                /* channels with weight > 0 */
    const double *ref_w;  /* M x W: those channels of ref, each times sqrt(weight) */
    const double *smp_w;  /* N x W: the same of the sample */
    int run_sample;       /* longest run of steps advancing the sample only */
    int run_ref;          /* longest run of steps advancing the reference only */
    const int *lo, *hi;   /* admissible sample frames of reference row m: lo[m]..hi[m] */
} dtw_plan;

/* sum_i w_i (ref_i - s_i)^2 over packed, pre-scaled channels. Four sums break the chain of
 * dependent additions (the distance is most of the time of an alignment). */
static double pose_distance(const double *a, const double *b, int W) {
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    int k = 0;
    for (; k + 4 <= W; k += 4) {
        double e0 = a[k] - b[k], e1 = a[k + 1] - b[k + 1];
        double e2 = a[k + 2] - b[k + 2], e3 = a[k + 3] - b[k + 3];
        s0 += e0 * e0;
        s1 += e1 * e1;
        s2 += e2 * e2;
        s3 += e3 * e3;
    }
    for (; k < W; k++) {
        double e = a[k] - b[k];
        s0 += e * e;
    }
    return (s0 + s1) + (s2 + s3);
}

/* Packs the weighted channels, each times sqrt(w), so the distance needs no weights or
 * indices: w (a - b)^2 = (sqrt(w) a - sqrt(w) b)^2. */
static void pack_weighted(const double *x, int frames, int C, const int *idx, const double *root,
                          int W, double *out) {
    for (int f = 0; f < frames; f++) {
        const double *row = x + (size_t)f * (size_t)C;
        double *o = out + (size_t)f * (size_t)W;
        for (int k = 0; k < W; k++) o[k] = root[k] * row[idx[k]];
    }
}

/* Band rows: |n/(N-1) - m/(M-1)| <= band, widened by one frame of the coarser cycle (in
 * sample frames max(1, rho)) so that (0,0), (M-1,N-1) and a path along the diagonal fit; with a
 * centre curve, |n - center[m]| <= band (N-1) + max(1, rho) instead. */
static void band_rows(int M, int N, double band, const double *center, int *lo, int *hi) {
    double rho = (double)(N - 1) / (double)(M - 1);
    double half = band * (double)(N - 1) + (rho > 1.0 ? rho : 1.0);
    for (int m = 0; m < M; m++) {
        if (band >= 1.0) {
            lo[m] = 0;
            hi[m] = N - 1;
            continue;
        }
        double c = center ? center[m] : (double)m * rho;
        double a = ceil(c - half - 1e-9), b = floor(c + half + 1e-9);
        lo[m] = a < 0.0 ? 0 : (int)a;
        hi[m] = b > (double)(N - 1) ? N - 1 : (int)b;
    }
}

/*
 * The dynamic programme. A path is an optional first run from (0,0) along row 0 or column 0,
 * then composite steps, each a diagonal step followed by a run of k steps along the sample
 * (k <= run_sample) or along the reference (k <= run_ref). That grammar is exactly "no run
 * longer than the limit, and a sample step never next to a reference step" (such a pair is a
 * detour round a diagonal), and it needs only one cost per cell, because every composite
 * starts where another ended. Symmetric weights: a diagonal cell counts 2, a run cell 1, so
 * every path weighs M + N - 1 in total.
 * D: M*N costs; step: M*N codes (k > 0 sample run, -k reference run, 0 diagonal only);
 * ring: run_ref + 1 rows of local distances. Returns the cost at (M-1, N-1) (HUGE_VAL: none).
 */
static double dtw_fill(const dtw_plan *p, double *D, int *step, double *ring) {
    const int M = p->M, N = p->N, W = p->W;
    const int rows = p->run_ref + 1;
    for (size_t i = 0; i < (size_t)M * (size_t)N; i++) D[i] = HUGE_VAL;
    for (int m = 0; m < M; m++) {
        double *d = ring + (size_t)(m % rows) * (size_t)N;
        double *Dm = D + (size_t)m * (size_t)N;
        int *Sm = step + (size_t)m * (size_t)N;
        const double *Dp = Dm - N; /* row m-1; only read when m >= 1 */
        const int lo = p->lo[m], hi = p->hi[m];
        for (int n = lo; n <= hi; n++)
            d[n] = pose_distance(p->ref_w + (size_t)m * (size_t)W, p->smp_w + (size_t)n * (size_t)W, W);
        for (int n = lo; n <= hi; n++) {
            Sm[n] = 0;
            if (m == 0) { /* (0,0), then the first run along the sample */
                if (n == 0) Dm[0] = d[0];
                else if (n <= p->run_sample) Dm[n] = Dm[n - 1] + d[n];
                continue;
            }
            if (n == 0) { /* the first run along the reference */
                if (m <= p->run_ref) Dm[0] = Dp[0] + d[0];
                continue;
            }
            double best = HUGE_VAL;
            int code = 0;
            /* diagonal into (m, j), then (m, j+1..n) */
            double run = 0.0;
            int kmax = p->run_sample < n - 1 ? p->run_sample : n - 1;
            for (int k = 0; k <= kmax; k++) {
                int j = n - k;
                if (j < lo) break;
                double c = Dp[j - 1] + 2.0 * d[j] + run;
                if (c < best) { /* strict: ties keep the shorter run */
                    best = c;
                    code = k;
                }
                run += d[j];
            }
            /* diagonal into (i, n), then (i+1..m, n) */
            run = d[n];
            kmax = p->run_ref < m - 1 ? p->run_ref : m - 1;
            for (int k = 1; k <= kmax; k++) {
                int i = m - k;
                if (n < p->lo[i] || n > p->hi[i]) break;
                double di = ring[(size_t)(i % rows) * (size_t)N + (size_t)n];
                double c = D[(size_t)(i - 1) * (size_t)N + (size_t)(n - 1)] + 2.0 * di + run;
                if (c < best) {
                    best = c;
                    code = -k;
                }
                run += di;
            }
            Dm[n] = best;
            Sm[n] = code;
        }
    }
    return D[(size_t)M * (size_t)N - 1];
}

/* Walks the codes back from (M-1, N-1); writes the cells into path in forward order and
 * returns their count. path holds M + N - 1 pairs. */
static int dtw_backtrack(const int *step, int M, int N, int *path) {
    int m = M - 1, n = N - 1, len = 0;
#define PUSH()                                                                                 \
    do {                                                                                       \
        path[2 * len] = m;                                                                     \
        path[2 * len + 1] = n;                                                                 \
        len++;                                                                                 \
    } while (0)
    PUSH();
    while (m > 0 || n > 0) {
        if (m == 0) {
            n--;
        } else if (n == 0) {
            m--;
        } else {
            int code = step[(size_t)m * (size_t)N + (size_t)n];
            for (int k = 0; k < code; k++) {
                n--;
                PUSH();
            }
            for (int k = 0; k < -code; k++) {
                m--;
                PUSH();
            }
            m--;
            n--;
        }
        PUSH();
    }
#undef PUSH
    for (int a = 0, b = len - 1; a < b; a++, b--) {
        int tm = path[2 * a], tn = path[2 * a + 1];
        path[2 * a] = path[2 * b];
        path[2 * a + 1] = path[2 * b + 1];
        path[2 * b] = tm;
        path[2 * b + 1] = tn;
    }
    return len;
}

/*
 * tau from the path. A reference row matched to sample frames lo..hi stands for their centre
 * (lo + hi) / 2. Rows that share one sample frame v (a reference run) split the frame's span
 * [v - 1/2, v + 1/2] evenly, each taking the middle of its share, so tau rises strictly; at the
 * ends the span is clipped and the end row keeps the contact exactly. Finally tau(0) = 0 and
 * tau(M-1) = N-1 (the pinned contacts), which only moves a row whose sample run starts or
 * ends the cycle. lo_n/hi_n: M ints of scratch, filled here.
 */
static void dtw_time_map(const int *path, int len, int M, int N, int *lo_n, int *hi_n, double *tau) {
    for (int k = len - 1; k >= 0; k--) lo_n[path[2 * k]] = path[2 * k + 1];
    for (int k = 0; k < len; k++) hi_n[path[2 * k]] = path[2 * k + 1];
    for (int m = 0; m < M; m++) tau[m] = 0.5 * (double)(lo_n[m] + hi_n[m]);
    for (int a = 0; a < M;) {
        int b = a;
        if (lo_n[a] == hi_n[a])
            while (b + 1 < M && lo_n[b + 1] == lo_n[a] && hi_n[b + 1] == lo_n[a]) b++;
        int L = b - a + 1;
        if (L > 1) {
            double v = (double)lo_n[a], share = 1.0 / (double)L;
            for (int k = 0; k < L; k++) {
                if (a == 0) tau[k] = 0.5 * share * (double)k;
                else if (b == M - 1) tau[b - k] = v - 0.5 * share * (double)k;
                else tau[a + k] = v - 0.5 + share * ((double)k + 0.5);
            }
        }
        a = b + 1;
    }
    tau[0] = 0.0;
    tau[M - 1] = (double)(N - 1);
}

/* The longest run a limit from slope_factor allows: ceil(x) - 1, x the ratio of the runs'
 * slope bound to one; rounding outward so that the mean slope itself is always reachable. */
static int run_from_ratio(double x, int cap) {
    double r = ceil(x - 1e-9) - 1.0;
    if (r < 0.0) r = 0.0;
    return r > (double)cap ? cap : (int)r;
}


size_t sw__dtw_work_size(int M, int N, int W, const sw__dtw_limits *limits) {
    size_t cells = (size_t)M * (size_t)N;
    size_t ring = (size_t)(limits->run_ref + 1) * (size_t)N;
    size_t packed = ((size_t)M + (size_t)N) * (size_t)W;
    size_t doubles = cells + ring + packed + (size_t)W;
    size_t ints = cells + 4 * (size_t)M + (size_t)W;
    return doubles * sizeof(double) + ints * sizeof(int);
}

int sw__dtw_limits_resolve(int M, int N, double band, double slope_factor, int max_run, sw__dtw_limits *out) {
    double rho = (double)(N - 1) / (double)(M - 1);
    out->band = band == 0.0 ? SW__DTW_DEFAULT_BAND : band;
    out->center = NULL;
    double factor = slope_factor == 0.0 ? SW__DTW_DEFAULT_SLOPE_FACTOR : slope_factor;
    if (max_run > 0) {
        out->run_sample = max_run < N - 1 ? max_run : N - 1;
        out->run_ref = max_run < M - 1 ? max_run : M - 1;
    } else {
        out->run_sample = run_from_ratio(factor * rho, N - 1);
        out->run_ref = run_from_ratio(factor / rho, M - 1);
    }
    /* Can the runs span the cycles at all? First run plus one composite per row/column. */
    return !((double)out->run_sample + (double)(M - 1) * (double)(out->run_sample + 1) < (double)(N - 1) ||
             (double)out->run_ref + (double)(N - 1) * (double)(out->run_ref + 1) < (double)(M - 1));
}

int sw__dtw_core(const double *ref, int M, const double *sample, int N, int C, const double *weights,
                 const sw__dtw_limits *limits, void *work, int *path, int *out_path_length, double *tau,
                 int *lo_n, int *hi_n, double *out_total) {
    int W = 0;
    for (int c = 0; c < C; c++) W += weights[c] > 0.0;
    size_t cells = (size_t)M * (size_t)N;
    size_t ring = (size_t)(limits->run_ref + 1) * (size_t)N;
    double *D = (double *)work;
    double *dring = D + cells;
    double *ref_w = dring + ring, *smp_w = ref_w + (size_t)M * (size_t)W;
    double *root = smp_w + (size_t)N * (size_t)W;
    int *step = (int *)(void *)(root + W);
    int *lo = step + cells, *hi = lo + M, *idx = hi + 2 * M;
    for (int c = 0, k = 0; c < C; c++) {
        if (weights[c] > 0.0) {
            idx[k] = c;
            root[k++] = sqrt(weights[c]);
        }
    }
    pack_weighted(ref, M, C, idx, root, W, ref_w);
    pack_weighted(sample, N, C, idx, root, W, smp_w);
    /* HUGE_VAL marks unreachable cells, so no real cost may overflow: every path cost is at
     * most (M + N) * 2 * W * (2 A)^2 with A the largest packed magnitude. */
    double A = 0.0;
    size_t packed = ((size_t)M + (size_t)N) * (size_t)W;
    for (size_t i = 0; i < packed; i++) A = fmax(A, fabs(ref_w[i])); /* ref_w, smp_w contiguous */
    if (A > 1e100 || 8.0 * (double)(M + N) * (double)W * A * A > 1e300) return SW__DTW_OVERFLOW;
    dtw_plan p = {M, N, W, ref_w, smp_w, limits->run_sample, limits->run_ref, lo, hi};
    band_rows(M, N, limits->band, limits->center, lo, hi);
    double total = dtw_fill(&p, D, step, dring);
    if (!isfinite(total)) return SW__DTW_NO_PATH;
    *out_path_length = dtw_backtrack(step, M, N, path);
    dtw_time_map(path, *out_path_length, M, N, lo_n, hi_n, tau);
    *out_total = total;
    return SW__DTW_OK;
}
