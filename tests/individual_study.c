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
            const int m = P - 1;
            memset(ml, 0, 3 * (size_t)D * sizeof *ml);
            for (int q = 0; q < P; q++)
                if (q != p)
                    for (int j = 0; j < 3; j++)
                        for (int k = 0; k < n; k++) {
                            ml[j * n + k] += curve(c, q, SW_RAMP_LEVEL, j)[k] / m;
                            ms[j * n + k] += curve(c, q, cond, j)[k] / m;
                        }
            for (int e = 0; e < D; e++) md[e] = ms[e] - ml[e];
            double *pf = pred, *pp = pred + D, *pr = pred + 2 * D, *pg = pred + 3 * D, *pn = pred + 4 * D;
            /* the floor, and the range scaling */
            for (int j = 0; j < 3; j++) {
                double rom_mean = 0;
                for (int q = 0; q < P; q++)
                    if (q != p) rom_mean += range_of(curve(c, q, SW_RAMP_LEVEL, j), n) / m;
                double f = range_of(curve(c, p, SW_RAMP_LEVEL, j), n) / rom_mean;
                /* persistence: beta by least squares over the others */
                double sxy = 0, sxx = 0;
                for (int q = 0; q < P; q++)
                    if (q != p)
                        for (int k = 0; k < n; k++) {
                            double x = curve(c, q, SW_RAMP_LEVEL, j)[k] - ml[j * n + k];
                            sxy += x * (curve(c, q, cond, j)[k] - ms[j * n + k]);
                            sxx += x * x;
                        }
                double beta = sxx > 0 ? sxy / sxx : 1.0;
                for (int k = 0; k < n; k++) {
                    int e = j * n + k;
                    double level = curve(c, p, SW_RAMP_LEVEL, j)[k];
                    pf[e] = level + md[e];
                    pr[e] = level + md[e] * f;
                    pp[e] = ms[e] + beta * (level - ml[e]);
                }
            }
            /* regression of the change's deviation on the first level component (ridge: the
             * scores' own sum of squares over 10) */
            first_direction(c, p, ml, v);
            double szz = 0, zp = score(c, p, ml, v);
            memset(dev, 0, (size_t)D * sizeof *dev);
            for (int q = 0; q < P; q++) {
                if (q == p) continue;
                double z = score(c, q, ml, v);
                szz += z * z;
                for (int j = 0; j < 3; j++)
                    for (int k = 0; k < n; k++)
                        dev[j * n + k] += z * (curve(c, q, cond, j)[k] - curve(c, q, SW_RAMP_LEVEL, j)[k] - md[j * n + k]);
            }
            for (int e = 0; e < D; e++) pg[e] = pf[e] + zp * dev[e] / (1.1 * szz);
            /* neighbours */
            double dist[64], sorted[64], w[64], wsum = 0;
            for (int q = 0; q < P; q++) {
                double s = 0;
                for (int j = 0; j < 3; j++)
                    for (int k = 0; k < n; k++) {
                        double e = curve(c, q, SW_RAMP_LEVEL, j)[k] - curve(c, p, SW_RAMP_LEVEL, j)[k];
                        s += e * e;
                    }
                dist[q] = sqrt(s / D);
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
            for (int k = 0; k < SW_STUDY_PREDICTOR_COUNT; k++) out->rms[side][k] += rms_error(c, p, cond, pred + k * D) / P;
            /* the stride */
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
    }
    free(buf);
    return 1;
}
