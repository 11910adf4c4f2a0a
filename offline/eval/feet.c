/* The feet table (slopewalk/offline/feet.h; docs/evaluation.md, "Feet on the ground"): walks
 * synthesized through the runtime, measured against the slope's plane with the offline forward
 * kinematics and the person's own captured level walk, not with anything the foot IK uses. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/feet.h"
#include "slopewalk/offline/manifest.h"
#include "slopewalk/offline/motion.h"
#include "slopewalk/offline/synth.h"
#include "io/error_internal.h"

#define PI 3.14159265358979323846
#define POINTS 3 /* per foot: ankle, toe joint, toe tip */

/* One person's level walk and what the measurement takes from it. */
typedef struct person {
    const char *name, *path;
    int outside;
    sw_bvh level;
    int *known, known_count;       /* the clip's known right heel strikes */
    int joint[2][POINTS];          /* the points' joints; the tip is that joint's End Site; -1: none */
    double floor[2][POINTS];       /* each point's lowest height in the level cycle */
    double strike[2], toe_off[2];  /* each foot's stance, phases of the level cycle */
    double *weights;               /* the leg channels (sw_leg_weights > 0) */
    int treadmill;
} person;

/* The point's world position: a joint's, or its End Site's for the tip. */
static const float *point_at(const sw_joint_world *w, const person *p, int foot, int k) {
    const sw_joint_world *j = &w[p->joint[foot][k]];
    return k == 2 ? j->end_site : j->position;
}

/* The foot's points: the ankle, its first child (the toe) and the tip (the toe's End Site, or
 * the ankle's when the foot has no toe joint). */
static void foot_points(const sw_skeleton *s, int ankle, int out[POINTS]) {
    out[0] = ankle;
    out[1] = -1;
    for (int j = ankle + 1; j < s->joint_count && out[1] < 0; j++)
        if (s->joints[j].parent == ankle) out[1] = j;
    int end = out[1] >= 0 ? out[1] : ankle;
    out[2] = s->joints[end].has_end_site ? end : -1;
}

/* The lowest of a foot's points over a plane of gradient `rise` (tan of the slope), less
 * each point's level floor. */
static double lowest(const sw_joint_world *w, const person *p, int foot, double rise) {
    double low = INFINITY;
    for (int k = 0; k < POINTS; k++) {
        if (p->joint[foot][k] < 0) continue;
        const float *x = point_at(w, p, foot, k);
        low = fmin(low, (double)x[1] - rise * (double)x[2] - p->floor[foot][k]);
    }
    return low;
}

static double wrap01(double x) { return x - floor(x); }

/* Reads a person's level walk, its cycle, the floors of its feet's points and their stances. */
static sw_result person_load(const char *name, const char *path, int outside, person *p, sw_error *err) {
    memset(p, 0, sizeof *p);
    p->name = name;
    p->path = path;
    p->outside = outside;
    sw_result r = sw_bvh_read_file(path, NULL, &p->level, err);
    if (r == SW_OK) r = sw_gait_contacts_read(path, &p->known, &p->known_count, err);
    if (r != SW_OK) return r;
    const sw_skeleton *s = &p->level.skeleton;
    int feet[2] = {sw_skeleton_find_foot(s, 1), sw_skeleton_find_foot(s, 0)};
    if (feet[0] <= 0 || feet[1] <= 0) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, path, 0, 0, "no right and left foot joints found");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    for (int f = 0; f < 2; f++) foot_points(s, feet[f], p->joint[f]);
    p->weights = malloc((size_t)s->channel_count * sizeof *p->weights);
    if (!p->weights) return SW_ERROR_OUT_OF_MEMORY;
    r = sw_leg_weights(s, feet[0], feet[1], p->weights);
    sw_cycle_options co = {NULL, NULL, 0, path, p->known, p->known_count};
    sw_level_cycle cycle;
    if (r == SW_OK) r = sw_level_cycle_from_bvh(&p->level, &co, 1.0, &cycle, err);
    if (r != SW_OK) return r;
    p->treadmill = cycle.travel.treadmill;
    const int N = cycle.frame_count, C = s->channel_count;
    sw_joint_world *w = malloc((size_t)s->joint_count * sizeof *w);
    double *row = malloc((size_t)C * sizeof *row), *low = malloc(2 * (size_t)N * sizeof *low);
    if (!w || !row || !low) {
        free(w), free(row), free(low);
        sw_level_cycle_free(&cycle);
        return SW_ERROR_OUT_OF_MEMORY;
    }
    for (int pass = 0; pass < 2; pass++) /* the floors, then each frame's lowest point */
        for (int n = 0; n < N; n++) {
            for (int c = 0; c < C; c++) row[c] = cycle.values[(size_t)n * C + c];
            sw_fk_frame(s, row, w);
            for (int f = 0; f < 2; f++) {
                if (pass == 1) {
                    low[2 * n + f] = lowest(w, p, f, 0.0);
                    continue;
                }
                for (int k = 0; k < POINTS; k++) {
                    if (p->joint[f][k] < 0) continue;
                    double y = point_at(w, p, f, k)[1];
                    if (n == 0 || y < p->floor[f][k]) p->floor[f][k] = y;
                }
            }
        }
    double leg = sw_skeleton_leg_length(s, feet[0]), down = 0.005 * leg;
    for (int f = 0; f < 2; f++) {
        /* the longest run of frames down, the cycle taken as periodic (frame N-1 is frame 0) */
        int best = 0, best_start = 0;
        for (int start = 0; start < N - 1; start++) {
            int prev = (start + N - 2) % (N - 1);
            if (!(low[2 * start + f] < down) || low[2 * prev + f] < down) continue;
            int len = 0;
            while (len < N - 1 && low[2 * ((start + len) % (N - 1)) + f] < down) len++;
            if (len > best) best = len, best_start = start;
        }
        p->strike[f] = (double)best_start / (N - 1);
        p->toe_off[f] = wrap01((double)(best_start + best) / (N - 1));
    }
    free(w);
    free(row);
    free(low);
    sw_level_cycle_free(&cycle);
    return SW_OK;
}

static void person_free(person *p) {
    sw_bvh_free(&p->level);
    free(p->known);
    free(p->weights);
}

/* The leg angles of a walk: the rotation channels the leg weights pick, in degrees made
 * continuous in time; *out: frames x count, malloc'ed. */
static int leg_angles(const sw_bvh *b, const double *weights, double **out, int *out_count) {
    const sw_skeleton *s = &b->skeleton;
    int count = 0;
    for (int c = 0; c < s->channel_count; c++) count += weights[c] > 0.0;
    double *x = malloc((size_t)b->frame_count * (size_t)(count ? count : 1) * sizeof *x);
    if (!x) return 0;
    for (int f = 0; f < b->frame_count; f++)
        for (int c = 0, q = 0; c < s->channel_count; c++)
            if (weights[c] > 0.0) x[(size_t)f * count + q++] = b->values[(size_t)f * s->channel_count + c];
    for (int q = 0; q < count; q++) sw_angles_unwrap(x + q, b->frame_count, count);
    *out = x;
    *out_count = count;
    return 1;
}

/* The share of the leg angles' velocity power above 10 Hz, as numpy's rfft of the whole
 * series sees it: the power up to 10 Hz from the DFT's bins there, the total from Parseval. */
static double hf_share(const double *x, int frames, int count, double frame_time) {
    const int n = frames - 1;
    if (n < 4) return 0.0;
    double *v = malloc((size_t)n * sizeof *v), total = 0.0, low = 0.0;
    if (!v) return NAN;
    const int top = (int)floor(10.0 * n * frame_time); /* bins k with k / (n dt) <= 10 Hz */
    for (int q = 0; q < count; q++) {
        double mean = 0.0;
        for (int i = 0; i < n; i++) mean += v[i] = (x[(size_t)(i + 1) * count + q] - x[(size_t)i * count + q]) / frame_time;
        mean /= n;
        double squares = 0.0, nyquist = 0.0;
        for (int i = 0; i < n; i++) {
            v[i] -= mean;
            squares += v[i] * v[i];
            nyquist += (i & 1) ? -v[i] : v[i];
        }
        total += 0.5 * (n * squares + (n % 2 == 0 ? nyquist * nyquist : 0.0));
        for (int k = 1; k <= top && k <= n / 2; k++) {
            double re = 0.0, im = 0.0, step = 2.0 * PI * k / n;
            for (int i = 0; i < n; i++) {
                re += v[i] * cos(step * i);
                im -= v[i] * sin(step * i);
            }
            low += re * re + im * im;
        }
    }
    free(v);
    return total > 0.0 ? (total - low) / total : 0.0;
}

static int by_value(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* The seam ratio and the largest frame-to-frame change of the leg angles. wrap[f]: the phase
 * wrapped between frames f - 1 and f. */
static void angle_figures(const double *x, int frames, int count, const char *wrap, sw_feet_figures *out) {
    double at = 0.0, elsewhere = 0.0, change = 0.0;
    for (int f = 1; f < frames; f++)
        for (int q = 0; q < count; q++) change = fmax(change, fabs(x[(size_t)f * count + q] - x[(size_t)(f - 1) * count + q]));
    for (int f = 1; f + 1 < frames; f++) {
        int near = wrap[f] || wrap[f + 1] || (f > 1 && wrap[f - 1]);
        for (int q = 0; q < count; q++) {
            double d2 = fabs(x[(size_t)(f + 1) * count + q] - 2.0 * x[(size_t)f * count + q] + x[(size_t)(f - 1) * count + q]);
            if (near) at = fmax(at, d2);
            else elsewhere = fmax(elsewhere, d2);
        }
    }
    out->seam = elsewhere > 0.0 ? at / elsewhere : 0.0;
    out->largest_change = change;
}

/* Where a foot is at phase p: 0 in the air, 1 standing, 2 in foot-flat; *mid: 1 in mid-swing. */
static int foot_state(const person *p, int foot, double phase, int *mid) {
    double stance = wrap01(p->toe_off[foot] - p->strike[foot]), since = wrap01(phase - p->strike[foot]);
    *mid = 0;
    if (since < stance) return since >= 0.25 * stance && since <= 0.6 * stance ? 2 : 1;
    double swing = (since - stance) / (1.0 - stance);
    *mid = swing >= 0.3 && swing <= 0.7;
    return 0;
}

/* Measures one synthesized walk. */
static sw_result measure(const person *p, const sw_bvh *walk, double slope, double period, double belt_speed,
                         sw_feet_figures *out) {
    memset(out, 0, sizeof *out);
    sw_joint_world *w = NULL;
    sw_result r = sw_fk_bvh(walk, &w);
    if (r != SW_OK) return r;
    const int F = walk->frame_count, J = walk->skeleton.joint_count;
    const double rise = tan(slope * PI / 180.0), cs = cos(slope * PI / 180.0), sn = sin(slope * PI / 180.0);
    double *acc = malloc((size_t)F * 4 * sizeof *acc), flat_lo[2] = {INFINITY, INFINITY}, flat_hi[2] = {-INFINITY, -INFINITY};
    char *wrap = calloc((size_t)F, 1);
    int was_flat[2] = {0, 0}, acc_count = 0;
    out->clearance = INFINITY;
    for (int f = 0; f < F && acc && wrap; f++) {
        const sw_joint_world *wf = w + (size_t)f * J;
        double t = f * walk->frame_time, phase = wrap01(t / period);
        wrap[f] = f > 0 && phase < wrap01((f - 1) * walk->frame_time / period);
        for (int foot = 0; foot < 2; foot++) {
            int mid, state = foot_state(p, foot, phase, &mid);
            double low = lowest(wf, p, foot, rise);
            if (state >= 1) out->penetration = fmax(out->penetration, -low);
            if (state == 2) out->hover = fmax(out->hover, low);
            if (mid) out->clearance = fmin(out->clearance, low);
            /* the toe (or the ankle) along the ground; a treadmill's belt carries it back */
            const float *toe = point_at(wf, p, foot, p->joint[foot][1] >= 0 ? 1 : 0);
            double along = (double)toe[2] * cs + (double)toe[1] * sn + (p->treadmill ? belt_speed * t : 0.0);
            if (state == 2) {
                if (!was_flat[foot]) flat_lo[foot] = flat_hi[foot] = along;
                flat_lo[foot] = fmin(flat_lo[foot], along);
                flat_hi[foot] = fmax(flat_hi[foot], along);
            } else if (was_flat[foot]) {
                out->slip = fmax(out->slip, flat_hi[foot] - flat_lo[foot]);
            }
            was_flat[foot] = state == 2;
            if (f > 0 && f + 1 < F)
                for (int k = 0; k < 2; k++) {
                    int e = k ? p->joint[foot][1] : p->joint[foot][0];
                    if (e < 0) continue;
                    const float *a = w[(size_t)(f - 1) * J + e].position, *b = wf[e].position, *c = w[(size_t)(f + 1) * J + e].position;
                    double d[3];
                    for (int q = 0; q < 3; q++) d[q] = (double)a[q] - 2.0 * (double)b[q] + (double)c[q];
                    acc[acc_count++] = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                }
        }
    }
    double *x = NULL;
    int count = 0;
    if (!acc || !wrap || !leg_angles(walk, p->weights, &x, &count)) {
        free(acc), free(wrap), free(w);
        return SW_ERROR_OUT_OF_MEMORY;
    }
    if (isinf(out->clearance)) out->clearance = 0.0;
    qsort(acc, (size_t)acc_count, sizeof *acc, by_value);
    out->foot_accel = acc_count ? acc[(int)floor(0.99 * (acc_count - 1))] : 0.0;
    angle_figures(x, F, count, wrap, out);
    out->hf_share = hf_share(x, F, count, walk->frame_time);
    free(x);
    free(acc);
    free(wrap);
    free(w);
    return SW_OK;
}

/* The captured walk's share above 10 Hz (its whole clip, as the synthesized ones), or 0. */
static double captured_share(const sw_manifest *m, const person *p, double slope) {
    for (int i = 0; i < m->row_count; i++) {
        if (strcmp(m->rows[i].subject, p->name) != 0 || m->rows[i].value != slope) continue;
        sw_bvh b;
        if (sw_bvh_read_file(m->rows[i].path, NULL, &b, NULL) != SW_OK) return 0.0;
        double *x = NULL, share = 0.0;
        int count = 0;
        if (leg_angles(&b, p->weights, &x, &count)) share = hf_share(x, b.frame_count, count, b.frame_time);
        free(x);
        sw_bvh_free(&b);
        return share;
    }
    return 0.0;
}

/* One person at one slope, without and with the IK. */
static sw_result measure_row(const sw_model *model, const person *p, double slope, int cycles, sw_feet_row *row,
                             sw_error *err) {
    memset(row, 0, sizeof *row);
    snprintf(row->person, sizeof row->person, "%s", p->name);
    row->outside = p->outside;
    row->slope = slope;
    for (int ik = 0; ik < 2; ik++) {
        sw_synth_options so = {0};
        so.slope = slope;
        so.cycles = cycles;
        so.extrapolation = 10.0; /* 30 degrees from a 0-20 set: measured, not clamped */
        so.name = p->path;
        so.right_contacts = p->known;
        so.right_contact_count = p->known_count;
        so.no_ik = !ik;
        sw_bvh walk;
        sw_synth_result res;
        sw_result r = sw_synth(model, &p->level, &so, &walk, &res, err);
        if (r == SW_OK) r = measure(p, &walk, res.slope_used, res.cycle_duration, res.ground_speed, ik ? &row->on : &row->off);
        sw_bvh_free(&walk);
        if (r != SW_OK) return r;
    }
    return SW_OK;
}

/* The level walks (value 0) of a manifest as people. */
static sw_result add_people(const sw_manifest *m, int outside, person **people, int *count, sw_error *err) {
    for (int i = 0; i < m->row_count; i++) {
        if (m->rows[i].value != 0.0) continue;
        person *grown = realloc(*people, (size_t)(*count + 1) * sizeof **people);
        if (!grown) return SW_ERROR_OUT_OF_MEMORY;
        *people = grown;
        sw_result r = person_load(m->rows[i].subject, m->rows[i].path, outside, &grown[*count], err);
        (*count)++;
        if (r != SW_OK) return r;
    }
    return SW_OK;
}

sw_result sw_feet_run(const sw_model *model, const char *manifest_path, const sw_feet_options *options, sw_feet *out,
                      sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    sw_feet_options o = options ? *options : (sw_feet_options){0};
    static const double standard[] = {0, 5, 10, 15, 20, 25, 30};
    if (!o.slopes) {
        o.slopes = standard;
        o.slope_count = 7;
    }
    if (!model || !manifest_path || o.slope_count < 1 || o.slope_count > SW_FEET_MAX_SLOPES || o.cycles < 0 ||
        o.cycles > 100) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, manifest_path ? manifest_path : "", 0, 0,
                      "a model, a manifest, 1 to %d slopes and 0 to 100 cycles", SW_FEET_MAX_SLOPES);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    for (int s = 0; s < o.slope_count; s++)
        if (!isfinite(o.slopes[s])) {
            sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, manifest_path, 0, 0, "slope %d is not finite", s + 1);
            return SW_ERROR_INVALID_ARGUMENT;
        }
    sw_manifest m = {0}, extra = {0};
    person *people = NULL;
    int count = 0;
    sw_result r = sw_manifest_read(manifest_path, &m, err);
    if (r == SW_OK) r = add_people(&m, 0, &people, &count, err);
    if (r == SW_OK && o.extra_manifest && (r = sw_manifest_read(o.extra_manifest, &extra, err)) == SW_OK)
        r = add_people(&extra, 1, &people, &count, err);
    if (r == SW_OK && count == 0) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, manifest_path, 0, 0, "the manifest has no level walk (value 0)");
        r = SW_ERROR_INVALID_ARGUMENT;
    }
    if (r == SW_OK && !(out->rows = calloc((size_t)count * (size_t)o.slope_count, sizeof *out->rows))) r = SW_ERROR_OUT_OF_MEMORY;
    for (int i = 0; i < count && r == SW_OK; i++)
        for (int s = 0; s < o.slope_count && r == SW_OK; s++) {
            sw_feet_row *row = &out->rows[out->row_count];
            r = measure_row(model, &people[i], o.slopes[s], o.cycles ? o.cycles : 4, row, err);
            if (r != SW_OK) break;
            row->captured_hf = captured_share(&m, &people[i], o.slopes[s]);
            out->row_count++;
            if (o.progress)
                fprintf(o.progress, "%s at %g: slip %.2f / %.2f, hover %.2f / %.2f\n", people[i].name, o.slopes[s],
                        row->off.slip, row->on.slip, row->off.hover, row->on.hover);
        }
    for (int i = 0; i < count; i++) person_free(&people[i]);
    free(people);
    sw_manifest_free(&m);
    sw_manifest_free(&extra);
    if (r != SW_OK) {
        sw_feet_free(out);
        return r;
    }
    out->slope_count = o.slope_count;
    memcpy(out->slopes, o.slopes, (size_t)o.slope_count * sizeof *o.slopes);
    return SW_OK;
}

void sw_feet_free(sw_feet *feet) {
    if (!feet) return;
    free(feet->rows);
    memset(feet, 0, sizeof *feet);
}

/* The worst figures over the rows of one group at one slope (the least clearance, the largest
 * of the rest); the high-frequency share as a ratio to the captured walk's where there is one
 * (else the share itself, marked by *ratio 0). Returns the rows it saw. */
static int worst(const sw_feet *feet, double slope, int outside, sw_feet_figures out[2], int *ratio) {
    int seen = 0, with_capture = 1;
    for (int i = 0; i < feet->row_count; i++) {
        const sw_feet_row *r = &feet->rows[i];
        if (r->slope != slope || r->outside != outside) continue;
        with_capture &= r->captured_hf > 0.0;
    }
    for (int i = 0; i < feet->row_count; i++) {
        const sw_feet_row *r = &feet->rows[i];
        if (r->slope != slope || r->outside != outside) continue;
        for (int k = 0; k < 2; k++) {
            const sw_feet_figures *g = k ? &r->on : &r->off;
            sw_feet_figures *w = &out[k];
            double hf = with_capture ? g->hf_share / r->captured_hf : g->hf_share;
            if (!seen) {
                *w = *g;
                w->hf_share = hf;
                continue;
            }
            w->penetration = fmax(w->penetration, g->penetration);
            w->hover = fmax(w->hover, g->hover);
            w->slip = fmax(w->slip, g->slip);
            w->clearance = fmin(w->clearance, g->clearance);
            w->seam = fmax(w->seam, g->seam);
            w->hf_share = fmax(w->hf_share, hf);
            w->largest_change = fmax(w->largest_change, g->largest_change);
            w->foot_accel = fmax(w->foot_accel, g->foot_accel);
        }
        seen++;
    }
    *ratio = with_capture;
    return seen;
}

/* One table line per slope and group: each figure "without / with". */
static int print_lines(const sw_feet *feet, FILE *out, int markdown) {
    static const char *const group[2] = {"set", "outside"};
    int ok = 1;
    if (markdown) {
        ok &= fprintf(out, "| slope_deg | people | penetration | hover | slip | clearance | seam kink | >10 Hz | "
                           "largest change |\n|---|---|---|---|---|---|---|---|---|\n") > 0;
    } else {
        ok &= fprintf(out, "%-6s %-10s %-13s %-13s %-13s %-13s %-11s %-15s %-11s\n", "slope", "people", "penetration",
                      "hover", "slip", "clearance", "seam kink", ">10 Hz", "change") > 0;
    }
    for (int s = 0; s < feet->slope_count; s++)
        for (int g = 0; g < 2; g++) {
            sw_feet_figures w[2];
            int ratio = 0, seen = worst(feet, feet->slopes[s], g, w, &ratio);
            if (!seen) continue;
            char hf[32];
            if (ratio) snprintf(hf, sizeof hf, "%.2fx / %.2fx", w[0].hf_share, w[1].hf_share);
            else snprintf(hf, sizeof hf, "%.1f%% / %.1f%%", 100.0 * w[0].hf_share, 100.0 * w[1].hf_share);
            if (markdown)
                ok &= fprintf(out, "| %g | %s (%d) | %.2f / %.2f | %.2f / %.2f | %.2f / %.2f | %.2f / %.2f | %.2f / %.2f | %s | %.1f / %.1f |\n",
                              feet->slopes[s], group[g], seen, w[0].penetration, w[1].penetration, w[0].hover, w[1].hover,
                              w[0].slip, w[1].slip, w[0].clearance, w[1].clearance, w[0].seam, w[1].seam, hf,
                              w[0].largest_change, w[1].largest_change) > 0;
            else
                ok &= fprintf(out, "%-6g %-7s %-2d %5.2f / %-5.2f %5.2f / %-5.2f %5.2f / %-5.2f %5.2f / %-5.2f %4.2f / %-4.2f %-15s %5.1f / %-5.1f\n",
                              feet->slopes[s], group[g], seen, w[0].penetration, w[1].penetration, w[0].hover, w[1].hover,
                              w[0].slip, w[1].slip, w[0].clearance, w[1].clearance, w[0].seam, w[1].seam, hf,
                              w[0].largest_change, w[1].largest_change) > 0;
        }
    return ok;
}

int sw_feet_print_text(const sw_feet *feet, FILE *out) {
    int ok = print_lines(feet, out, 0);
    ok &= fprintf(out, "each figure: without / with the foot IK, the worst over the people; lengths in the data's units;\n"
                       "penetration, hover, slip <= 0.3, 0.5, 0.5 and clearance >= 1 are the goals (issue 9); >10 Hz as a\n"
                       "ratio to the captured walk where there is one, else the share itself\n") > 0;
    return ok;
}

int sw_feet_print_markdown(const sw_feet *feet, FILE *out) { return print_lines(feet, out, 1); }

static int print_figures(FILE *out, const char *name, const sw_feet_figures *g) {
    return fprintf(out,
                   "\"%s\": {\"penetration\": %.4f, \"hover\": %.4f, \"slip\": %.4f, \"clearance\": %.4f, \"seam\": %.4f, "
                   "\"hf_share\": %.5f, \"largest_change\": %.4f, \"foot_accel\": %.4f}",
                   name, g->penetration, g->hover, g->slip, g->clearance, g->seam, g->hf_share, g->largest_change,
                   g->foot_accel) > 0;
}

int sw_feet_print_json(const sw_feet *feet, FILE *out) {
    int ok = fprintf(out, "{\"slopes\": [") > 0;
    for (int s = 0; s < feet->slope_count; s++) ok &= fprintf(out, "%s%g", s ? ", " : "", feet->slopes[s]) > 0;
    ok &= fprintf(out, "],\n \"rows\": [") > 0;
    for (int i = 0; i < feet->row_count; i++) {
        const sw_feet_row *r = &feet->rows[i];
        ok &= fprintf(out, "%s\n  {\"person\": \"%s\", \"outside\": %d, \"slope\": %g, \"captured_hf\": %.5f, ", i ? "," : "",
                      r->person, r->outside, r->slope, r->captured_hf) > 0;
        ok &= print_figures(out, "off", &r->off);
        ok &= fprintf(out, ", ") > 0;
        ok &= print_figures(out, "on", &r->on);
        ok &= fprintf(out, "}") > 0;
    }
    ok &= fprintf(out, "\n ]}\n") > 0;
    return ok;
}
