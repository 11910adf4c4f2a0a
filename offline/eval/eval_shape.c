/* The evaluation's comparisons on the cycle's own phase and of the change's shape
 * (docs/evaluation.md). */
#include "eval/eval_shape.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "angle.h"
#include "fit/fit_stats.h"

int sw__eval_leg_channels(const sw_skeleton *s, const double *leg_weights, int *channels,
                          char (*names)[SW_NAME_MAX + 4]) {
    static const char axes[3] = {'X', 'Y', 'Z'};
    int count = 0;
    for (int j = 0; j < s->joint_count; j++) {
        const sw_joint *joint = &s->joints[j];
        for (int k = 0; k < joint->channel_count && count < SW_EVAL_MAX_LEGS; k++) {
            int c = joint->first_channel + k;
            if (joint->channels[k] < SW_CHANNEL_XROTATION || !(leg_weights[c] > 0)) continue;
            if (names) snprintf(names[count], sizeof names[count], "%s.%c", joint->name, axes[joint->channels[k] - 3]);
            channels[count++] = c;
        }
    }
    return count;
}

void sw__eval_phase_sample(const sw_bvh *bvh, int first, int last, int phases, double *out) {
    const sw_skeleton *s = &bvh->skeleton;
    const int C = s->channel_count;
    for (int p = 0; p < phases; p++) {
        double x = first + (double)p / (double)(phases - 1) * (double)(last - first);
        int f = (int)floor(x);
        if (f > last - 1) f = last - 1;
        double t = x - f;
        const double *a = bvh->values + (size_t)f * (size_t)C, *b = a + C;
        double *o = out + (size_t)p * (size_t)C;
        for (int j = 0; j < s->joint_count; j++) {
            const sw_joint *joint = &s->joints[j];
            for (int k = 0; k < joint->channel_count; k++) {
                int c = joint->first_channel + k;
                if (joint->channels[k] < SW_CHANNEL_XROTATION) {
                    o[c] = a[c] + t * (b[c] - a[c]);
                    continue;
                }
                double v = a[c] + t * sw__angle_wrap(b[c] - a[c]);
                /* continuous with the phase before (the first keeps the first frame's branch) */
                o[c] = p == 0 ? v : o[c - (ptrdiff_t)C] + sw__angle_wrap(v - o[c - (ptrdiff_t)C]);
            }
        }
    }
}

double sw__eval_rms(const double *a, const double *b, int frames, int C, const int *channels, int count) {
    double sum = 0.0;
    for (int f = 0; f < frames; f++)
        for (int i = 0; i < count; i++) {
            size_t at = (size_t)f * (size_t)C + (size_t)channels[i];
            double d = sw__angle_wrap(a[at] - b[at]);
            sum += d * d;
        }
    return frames && count ? sqrt(sum / ((double)frames * count)) : 0.0;
}

/* The standard deviation of n values (divisor n). */
static double deviation(const double *x, int n) {
    double m = 0, v = 0;
    for (int i = 0; i < n; i++) m += x[i];
    m /= n;
    for (int i = 0; i < n; i++) v += (x[i] - m) * (x[i] - m);
    return sqrt(v / n);
}

void sw__eval_shape_series(const double *pred, const double *ref, int n, sw_eval_shape *out) {
    double sd_ref = deviation(ref, n), sd_pred = deviation(pred, n);
    out->count = sd_ref >= SW_EVAL_SHAPE_MIN_STD;
    out->r = out->count ? sw__pearson(pred, ref, n) : 0.0; /* 0 for a predicted change without variation */
    out->amplitude = out->count ? sd_pred / sd_ref : 0.0;
}

void sw__eval_shape(const double *pred, const double *pred_base, const double *ref, const double *ref_base,
                    int frames, int C, const int *channels, int count, sw_eval_shape *out) {
    double p[SW_EVAL_MAX_FRAMES], r[SW_EVAL_MAX_FRAMES];
    if (frames > SW_EVAL_MAX_FRAMES) frames = SW_EVAL_MAX_FRAMES;
    for (int i = 0; i < count; i++) {
        for (int f = 0; f < frames; f++) {
            size_t at = (size_t)f * (size_t)C + (size_t)channels[i];
            p[f] = sw__angle_wrap(pred[at] - pred_base[at]);
            r[f] = sw__angle_wrap(ref[at] - ref_base[at]);
        }
        sw__eval_shape_series(p, r, frames, &out[i]);
    }
}

/* ---- tables ------------------------------------------------------------------------------- */

static int any_truth(const sw_eval_table *t) {
    for (int i = 0; i < t->summary_count; i++)
        if (t->summary[i].truth_count) return 1;
    return 0;
}

static void truth_rows(const sw_eval_table *t, const char *note, int markdown, FILE *f) {
    for (int i = 0; i < t->summary_count; i++) {
        const sw_eval_row *row = &t->summary[i];
        if (!row->truth_count) continue;
        double u = row->truth_legs_deg[SW_EVAL_UNCHANGED];
        if (markdown) fprintf(f, "| %g%s |", row->value, note);
        else fprintf(f, "%8g%-3s", row->value, *note ? " x" : "");
        for (int k = 0; k < SW_EVAL_KIND_COUNT; k++) fprintf(f, markdown ? " %.2f |" : " | %8.2f", row->truth_legs_deg[k]);
        fprintf(f, markdown ? " %.2f |\n" : " | %8.2f\n", u > 0 ? row->truth_legs_deg[SW_EVAL_METHOD] / u : 0.0);
    }
}

void sw__eval_print_truth(const sw_eval_report *r, int markdown, FILE *f) {
    if (!any_truth(&r->interpolation) && !any_truth(&r->extrapolation)) return;
    if (markdown) {
        fprintf(f, "\n| %s | method | unchanged | mean delta | all components | method / unchanged |\n"
                   "|---|---|---|---|---|---|\n", r->parameter);
    } else {
        fprintf(f, "\nAgainst the truth (the person's level walk changed exactly, compared at the same phase\n"
                   "of the level cycle): RMS over the legs in degrees, mean over the people.\n\n%11s", r->parameter);
        for (int k = 0; k < SW_EVAL_KIND_COUNT; k++) fprintf(f, " | %8.8s", sw_eval_kind_name((sw_eval_kind)k));
        fprintf(f, " | method/unchanged\n");
    }
    truth_rows(&r->interpolation, "", markdown, f);
    if (r->has_extrapolation) truth_rows(&r->extrapolation, ", extrapolated", markdown, f);
    if (markdown)
        fprintf(f, "\nRMS over the legs against the truth walk (degrees), mean over %d left-out people.\n", r->fold_count);
}

/* Channels that took part in some summary row of the interpolation. */
static int channel_used(const sw_eval_report *r, int c) {
    for (int i = 0; i < r->interpolation.summary_count; i++)
        if (r->interpolation.summary[i].shape[SW_EVAL_METHOD][c].count) return 1;
    return 0;
}

void sw__eval_print_shape(const sw_eval_report *r, int markdown, FILE *f) {
    const sw_eval_table *t = &r->interpolation;
    int truth = any_truth(t);
    if (markdown) {
        fprintf(f, "\n| channel |");
        for (int i = 0; i < t->summary_count; i++) fprintf(f, " %g |", t->summary[i].value);
        fprintf(f, "\n|---|");
        for (int i = 0; i < t->summary_count; i++) fprintf(f, "---|");
        fputc('\n', f);
    } else {
        fprintf(f, "\nShape of the method's predicted change through the cycle against the %s change,\n"
                   "per leg channel that changes (std >= %.1f deg): Pearson's r / amplitude ratio, mean over people.\n\n"
                   "%-16s",
                truth ? "true" : "captured", SW_EVAL_SHAPE_MIN_STD, "channel");
        for (int i = 0; i < t->summary_count; i++) fprintf(f, " | %9g", t->summary[i].value);
        fputc('\n', f);
    }
    for (int c = 0; c < r->leg_count; c++) {
        if (!channel_used(r, c)) continue;
        fprintf(f, markdown ? "| %s |" : "%-16.16s", r->leg_names[c]);
        for (int i = 0; i < t->summary_count; i++) {
            const sw_eval_shape *sh = &t->summary[i].shape[SW_EVAL_METHOD][c];
            if (!sh->count) fprintf(f, markdown ? " - |" : " | %9s", "-");
            else if (markdown) fprintf(f, " %.2f / %.2f |", sh->r, sh->amplitude);
            else fprintf(f, " | %4.2f/%4.2f", sh->r, sh->amplitude);
        }
        fputc('\n', f);
    }
    if (markdown)
        fprintf(f, "\nShape of the method's predicted change against the %s change: Pearson's r / amplitude "
                   "ratio per leg channel, mean over the left-out people.\n",
                truth ? "true" : "captured");
}

static void json_shape_rows(const sw_eval_report *r, const sw_eval_table *t, FILE *f) {
    fputc('[', f);
    for (int i = 0; i < t->summary_count; i++) {
        const sw_eval_row *row = &t->summary[i];
        fprintf(f, "%s\n    {\"slope\": %.17g, \"truth_count\": %d", i ? "," : "", row->value, row->truth_count);
        for (int k = 0; k < SW_EVAL_KIND_COUNT; k++) {
            fprintf(f, ", \"%s\": {", sw_eval_kind_name((sw_eval_kind)k));
            if (row->truth_count) fprintf(f, "\"truth_legs_deg\": %.6g, ", row->truth_legs_deg[k]);
            fprintf(f, "\"shape\": {");
            int first = 1;
            for (int c = 0; c < r->leg_count; c++) {
                const sw_eval_shape *sh = &row->shape[k][c];
                if (!sh->count) continue;
                fprintf(f, "%s\"%s\": {\"r\": %.6g, \"amplitude\": %.6g, \"count\": %d}", first ? "" : ", ",
                        r->leg_names[c], sh->r, sh->amplitude, sh->count);
                first = 0;
            }
            fprintf(f, "}}");
        }
        fputc('}', f);
    }
    fprintf(f, "%s]", t->summary_count ? "\n  " : "");
}

void sw__eval_json_truth_shape(const sw_eval_report *r, FILE *f) {
    fprintf(f, ",\n  \"shape_against\": \"%s\",\n  \"change\": ", any_truth(&r->interpolation) ? "truth" : "captured");
    json_shape_rows(r, &r->interpolation, f);
    fprintf(f, ",\n  \"extrapolation_change\": ");
    if (r->has_extrapolation) json_shape_rows(r, &r->extrapolation, f);
    else fprintf(f, "null");
}
