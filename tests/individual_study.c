/* Individual differences: predictors of a person's own ramp response from their level walk,
 * leave one person out, in curve space (individual_study.h). */
#include "individual_study.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/curves.h"

const char *sw_study_predictor_name(int k) {
    static const char *const names[SW_STUDY_PREDICTOR_COUNT] = {
        "mean difference (floor)", "level style carried over (beta per joint)", "scaled by range of motion",
        "regressed on the level walk's first component", "weighted by level-walk likeness"};
    return k >= 0 && k < SW_STUDY_PREDICTOR_COUNT ? names[k] : "?";
}

static int cmp_double(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The person's curves of one condition, flattened: 3 joints x n points. */
static const double *curve(const sw_gait_curves *c, int p, int cond, int j) { return c->people[p].deg[cond][j]; }

static double rms_error(const sw_gait_curves *c, int p, int cond, const double *pred) {
    const int n = c->sample_count;
    double s = 0;
    for (int j = 0; j < 3; j++)
        for (int k = 0; k < n; k++) {
            double e = pred[j * n + k] - curve(c, p, cond, j)[k];
            s += e * e;
        }
    return sqrt(s / (3 * n));
}

/* The first principal direction of the others' level curves (centred), into v (3n), by power
 * iteration on their small Gram matrix. */
static void first_direction(const sw_gait_curves *c, int left_out, const double *mean_level, double *v) {
    const int n = c->sample_count, P = c->person_count, D = 3 * n;
    double g[64][64] = {{0}}, u[64];
    int idx[64], m = 0;
    for (int q = 0; q < P && m < 64; q++)
        if (q != left_out) idx[m++] = q;
    for (int a = 0; a < m; a++)
        for (int b = 0; b < m; b++)
            for (int j = 0; j < 3; j++)
                for (int k = 0; k < n; k++)
                    g[a][b] += (curve(c, idx[a], SW_RAMP_LEVEL, j)[k] - mean_level[j * n + k]) *
                               (curve(c, idx[b], SW_RAMP_LEVEL, j)[k] - mean_level[j * n + k]);
    for (int a = 0; a < m; a++) u[a] = 1.0 + 0.01 * a;
    for (int it = 0; it < 500; it++) {
        double w[64] = {0}, norm = 0;
        for (int a = 0; a < m; a++)
            for (int b = 0; b < m; b++) w[a] += g[a][b] * u[b];
        for (int a = 0; a < m; a++) norm += w[a] * w[a];
        norm = sqrt(norm);
        for (int a = 0; a < m; a++) u[a] = norm > 0 ? w[a] / norm : 0;
    }
    double norm = 0;
    for (int e = 0; e < D; e++) {
        int j = e / n, k = e % n;
        v[e] = 0;
        for (int a = 0; a < m; a++) v[e] += u[a] * (curve(c, idx[a], SW_RAMP_LEVEL, j)[k] - mean_level[e]);
        norm += v[e] * v[e];
    }
    norm = sqrt(norm);
    for (int e = 0; e < D; e++) v[e] = norm > 0 ? v[e] / norm : 0;
}

static double score(const sw_gait_curves *c, int p, const double *mean_level, const double *v) {
    const int n = c->sample_count;
    double z = 0;
    for (int j = 0; j < 3; j++)
        for (int k = 0; k < n; k++) z += (curve(c, p, SW_RAMP_LEVEL, j)[k] - mean_level[j * n + k]) * v[j * n + k];
    return z;
}

static double range_of(const double *x, int n) {
    double lo = x[0], hi = x[0];
    for (int k = 1; k < n; k++) {
        lo = fmin(lo, x[k]);
        hi = fmax(hi, x[k]);
    }
    return hi - lo;
}

/* One fold: person p left out, condition cond; the others' mean level and slope curves (ml,
 * ms) and their mean difference (md), D = 3n values each. */
typedef struct fold {
    const sw_gait_curves *c;
    int p, cond, n, D, m; /* m: the others' count */
    double *ml, *ms, *md;
} fold;

static void others_means(const fold *f) {
    const sw_gait_curves *c = f->c;
    const int n = f->n;
    memset(f->ml, 0, 3 * (size_t)f->D * sizeof *f->ml); /* ml, ms and md */
    for (int q = 0; q < c->person_count; q++)
        if (q != f->p)
            for (int j = 0; j < 3; j++)
                for (int k = 0; k < n; k++) {
                    f->ml[j * n + k] += curve(c, q, SW_RAMP_LEVEL, j)[k] / f->m;
                    f->ms[j * n + k] += curve(c, q, f->cond, j)[k] / f->m;
                }
    for (int e = 0; e < f->D; e++) f->md[e] = f->ms[e] - f->ml[e];
}

/* The floor (pf), the range scaling (pr) and the persistence of the level style (pp). */
static void predict_floor_range_persistence(const fold *f, double *pf, double *pr, double *pp) {
    const sw_gait_curves *c = f->c;
    const int n = f->n, p = f->p, cond = f->cond;
    for (int j = 0; j < 3; j++) {
        double rom_mean = 0;
        for (int q = 0; q < c->person_count; q++)
            if (q != p) rom_mean += range_of(curve(c, q, SW_RAMP_LEVEL, j), n) / f->m;
        double scale = range_of(curve(c, p, SW_RAMP_LEVEL, j), n) / rom_mean;
        /* persistence: beta by least squares over the others */
        double sxy = 0, sxx = 0;
        for (int q = 0; q < c->person_count; q++)
            if (q != p)
                for (int k = 0; k < n; k++) {
                    double x = curve(c, q, SW_RAMP_LEVEL, j)[k] - f->ml[j * n + k];
                    sxy += x * (curve(c, q, cond, j)[k] - f->ms[j * n + k]);
                    sxx += x * x;
                }
        double beta = sxx > 0 ? sxy / sxx : 1.0;
        for (int k = 0; k < n; k++) {
            int e = j * n + k;
            double level = curve(c, p, SW_RAMP_LEVEL, j)[k];
            pf[e] = level + f->md[e];
            pr[e] = level + f->md[e] * scale;
            pp[e] = f->ms[e] + beta * (level - f->ml[e]);
        }
    }
}

/* The regression of the change's deviation on the first level component (ridge: the scores'
 * own sum of squares over 10), added to the floor pf; v and dev: D values of scratch. */
static void predict_regression(const fold *f, const double *pf, double *v, double *dev, double *pg) {
    const sw_gait_curves *c = f->c;
    const int n = f->n, p = f->p, cond = f->cond;
    first_direction(c, p, f->ml, v);
    double szz = 0, zp = score(c, p, f->ml, v);
    memset(dev, 0, (size_t)f->D * sizeof *dev);
    for (int q = 0; q < c->person_count; q++) {
        if (q == p) continue;
        double z = score(c, q, f->ml, v);
        szz += z * z;
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < n; k++)
                dev[j * n + k] += z * (curve(c, q, cond, j)[k] - curve(c, q, SW_RAMP_LEVEL, j)[k] - f->md[j * n + k]);
    }
    for (int e = 0; e < f->D; e++) pg[e] = pf[e] + zp * dev[e] / (1.1 * szz);
}

/* The others' changes weighted by how alike their level walks are to the person's. */
static void predict_neighbours(const fold *f, double *pn) {
    const sw_gait_curves *c = f->c;
    const int n = f->n, p = f->p, cond = f->cond, P = c->person_count;
    double dist[64], sorted[64], w[64], wsum = 0;
    for (int q = 0; q < P; q++) {
        double s = 0;
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < n; k++) {
                double e = curve(c, q, SW_RAMP_LEVEL, j)[k] - curve(c, p, SW_RAMP_LEVEL, j)[k];
                s += e * e;
            }
        dist[q] = sqrt(s / f->D);
    }
    int ns = 0;
    for (int q = 0; q < P; q++)
        if (q != p) sorted[ns++] = dist[q];
    qsort(sorted, (size_t)ns, sizeof *sorted, cmp_double);
    double scale = 2.0 * (ns % 2 ? sorted[ns / 2] : 0.5 * (sorted[ns / 2 - 1] + sorted[ns / 2]));
    for (int q = 0; q < P; q++) {
        w[q] = q == p ? 0 : exp(-(dist[q] / scale) * (dist[q] / scale));
        wsum += w[q];
    }
    for (int j = 0; j < 3; j++)
        for (int k = 0; k < n; k++) {
            double d = 0;
            for (int q = 0; q < P; q++)
                if (q != p) d += w[q] / wsum * (curve(c, q, cond, j)[k] - curve(c, q, SW_RAMP_LEVEL, j)[k]);
            pn[j * n + k] = curve(c, p, SW_RAMP_LEVEL, j)[k] + d;
        }
}

/* The stride's errors of this fold, each over the people, added into *out's side. */
static void stride_errors(const fold *f, int side, sw_study_result *out) {
    const sw_gait_curves *c = f->c;
    const int p = f->p, cond = f->cond, P = c->person_count, m = f->m;
    double mean_ratio = 0, st = 0, sr = 0, stt = 0, str = 0;
    for (int q = 0; q < P; q++) {
        if (q == p) continue;
        const double *t = c->people[q].stride_s;
        double ratio = t[cond] / t[SW_RAMP_LEVEL];
        mean_ratio += ratio / m;
        st += t[SW_RAMP_LEVEL];
        sr += ratio;
        stt += t[SW_RAMP_LEVEL] * t[SW_RAMP_LEVEL];
        str += t[SW_RAMP_LEVEL] * ratio;
    }
    double b = (str - st * sr / m) / (stt - st * st / m), a = (sr - b * st) / m;
    const double *t = c->people[p].stride_s;
    out->cycle_floor_pct[side] += 100 * fabs(t[SW_RAMP_LEVEL] * mean_ratio - t[cond]) / t[cond] / P;
    out->cycle_line_pct[side] += 100 * fabs(t[SW_RAMP_LEVEL] * (a + b * t[SW_RAMP_LEVEL]) - t[cond]) / t[cond] / P;
}

int sw_study_run(const sw_gait_curves *c, sw_study_result *out) {
    memset(out, 0, sizeof *out);
    if (!c || c->person_count < 4 || c->person_count > 64 || c->sample_count < 4) return 0;
    const int n = c->sample_count, P = c->person_count, D = 3 * n;
    double *buf = malloc((size_t)D * (5 + SW_STUDY_PREDICTOR_COUNT) * sizeof *buf);
    if (!buf) return 0;
    double *ml = buf, *ms = ml + D, *md = ms + D, *v = md + D, *dev = v + D, *pred = dev + D;
    out->people = P;
    for (int side = 0; side < 2; side++) {
        const int cond = side ? SW_RAMP_DECLINE : SW_RAMP_INCLINE;
        for (int p = 0; p < P; p++) {
            fold f = {c, p, cond, n, D, P - 1, ml, ms, md};
            others_means(&f);
            double *pf = pred, *pp = pred + D, *pr = pred + 2 * D, *pg = pred + 3 * D, *pn = pred + 4 * D;
            predict_floor_range_persistence(&f, pf, pr, pp);
            predict_regression(&f, pf, v, dev, pg);
            predict_neighbours(&f, pn);
            for (int k = 0; k < SW_STUDY_PREDICTOR_COUNT; k++) out->rms[side][k] += rms_error(c, p, cond, pred + k * D) / P;
            stride_errors(&f, side, out);
        }
    }
    free(buf);
    return 1;
}
