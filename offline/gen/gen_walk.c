/*
 * The built-in walk generator: one synthetic walk of one made-up person at one slope (see
 * docs/generator.md for the model, every parameter and where each comes from).
 *
 * The legs come from the gait model fitted to real ramp walking (gen_calibration.h): a person
 * is a draw of its between-person parameters (an offset and a scaling of the level stride per
 * joint, a gain and an offset of the change per degree on each side of level, a stride
 * duration and its lengthening per degree), plus cycle-to-cycle variation. The rest of the
 * body (pelvis, trunk, head, arms, toes, the root on the slope) is made by the walk builder
 * shared with walks from measured curves (curve_walk.c), with a body style of the person's
 * own that follows the incline-walking literature on slopes.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/gen.h"
#include "gen/curve_walk.h"
#include "gen/gen_calibration.h"
#include "gen/gen_internal.h"
#include "gen/rng.h"

/* A normal draw with the given spread, clipped to two spreads so nobody walks absurdly. */
static double spread(sw__rng *rng, double sd) {
    double z = sw__rng_normal(rng);
    return sd * (z < -2.0 ? -2.0 : (z > 2.0 ? 2.0 : z));
}

/* ---- people: a style of their own, drawn once per (seed, person) ------------------------- */

typedef struct person {
    /* the legs: the calibrated model's person parameters (gen_calibration.h) */
    double offset[SW_SAGITTAL_COUNT], scale[SW_SAGITTAL_COUNT];
    double up_gain[SW_SAGITTAL_COUNT], up_offset[SW_SAGITTAL_COUNT];     /* g, u */
    double down_gain[SW_SAGITTAL_COUNT], down_offset[SW_SAGITTAL_COUNT]; /* h, w */
    double stride_s, stride_up, stride_down; /* T0 and its lengthening per degree */
    double cycle_var;                        /* cycle-to-cycle sd of the duration, relative */
    double angle_var;                        /* cycle-to-cycle sd of each joint's offset, degrees */
    /* the body */
    sw__body_style style;                    /* at level */
    double lean_up, lean_down;               /* trunk lean per degree of slope, each side */
} person;

/* The person's leg parameters: deviations from the calibrated population, each a clipped
 * normal draw times `sign`. */
static void legs_draw(sw__rng *rng, double sign, person *p) {
    const sw__gen_calibration *cal = &sw__gen_calibration_default;
    for (int j = 0; j < SW_SAGITTAL_COUNT; j++) {
        p->offset[j] = sign * spread(rng, cal->level_offset_sd[j]);
        p->scale[j] = sign * spread(rng, cal->level_scale_sd[j]);
        p->up_gain[j] = sign * spread(rng, cal->up_gain_sd[j]);
        p->up_offset[j] = sign * spread(rng, cal->up_offset_sd[j]);
        p->down_gain[j] = sign * spread(rng, cal->down_gain_sd[j]);
        p->down_offset[j] = sign * spread(rng, cal->down_offset_sd[j]);
    }
}

/* The person's stride: a level duration and its lengthening per degree on each side, drawn
 * with the real spreads between people (wide: at 10.6 deg real people's strides range from
 * 2 % shorter to 33 % longer than on the level), never shortening by more than the real
 * extreme. */
static void stride_draw(sw__rng *rng, person *p) {
    const sw__gen_calibration *cal = &sw__gen_calibration_default;
    p->stride_s = cal->stride_s + spread(rng, cal->stride_sd_s);
    p->stride_up = fmax(0.2 * cal->stride_up_per_deg, cal->stride_up_per_deg + spread(rng, cal->stride_up_sd));
    p->stride_down = fmax(0.2 * cal->stride_down_per_deg, cal->stride_down_per_deg + spread(rng, cal->stride_down_sd));
}

/* Ranges: see docs/generator.md ("People"). The people of a set come in pairs (0 and 1, 2 and
 * 3, ...) whose leg angles deviate from the population by opposite amounts, so that the set's
 * average walk is the calibrated population's at every seed (the angles are linear in the
 * deviations); each has a stride and a body style of their own. People outside the set
 * (index >= people) and the last of an odd set are drawn alone. */
static void person_draw(uint64_t seed, int index, int people, person *p) {
    sw__rng rng;
    memset(p, 0, sizeof *p);
    int paired = index < people && (index ^ 1) < people;
    uint64_t legs_key = paired ? (uint64_t)(index & ~1) : (uint64_t)index;
    sw__rng_seed(&rng, sw__rng_mix(sw__rng_mix(seed, 0x6c656773u /* "legs" */), legs_key));
    legs_draw(&rng, paired && (index & 1) ? -1.0 : 1.0, p);
    sw__rng_seed(&rng, sw__rng_mix(sw__rng_mix(seed, 0x70657273u /* "pers" */), (uint64_t)index));
    stride_draw(&rng, p);
    p->cycle_var = sw__rng_range(&rng, 0.008, 0.018);
    p->angle_var = sw__rng_range(&rng, 0.6, 1.2);

    sw__body_style *s = &p->style;
    s->tilt_rock_deg = sw__rng_range(&rng, 0.5, 2.0);
    s->list_deg = sw__rng_range(&rng, 0.5, 2.5);
    s->yaw_deg = sw__rng_range(&rng, 2.0, 6.0);
    s->sway_cm = sw__rng_range(&rng, 1.5, 3.5);
    s->trunk_deg = sw__rng_range(&rng, 0.0, 8.0);
    s->head_deg = sw__rng_range(&rng, -8.0, 8.0);
    s->head_side_deg = sw__rng_range(&rng, -5.0, 5.0);
    s->head_turn_deg = sw__rng_range(&rng, -5.0, 5.0);
    s->spine_side_deg = sw__rng_range(&rng, -3.0, 3.0);
    s->arm_swing_deg = sw__rng_range(&rng, 8.0, 24.0);
    s->arm_lr = sw__rng_range(&rng, -0.25, 0.25);
    s->arm_fwd_deg = sw__rng_range(&rng, -10.0, 10.0);
    s->arm_abd_deg = sw__rng_range(&rng, 3.0, 15.0);
    s->elbow_deg = sw__rng_range(&rng, 5.0, 40.0);
    s->elbow_swing_deg = sw__rng_range(&rng, 3.0, 12.0);
    s->shrug_deg = sw__rng_range(&rng, -6.0, 6.0);
    s->hand_deg = sw__rng_range(&rng, -15.0, 5.0);
    s->forearm_twist_deg = sw__rng_range(&rng, -20.0, 20.0);
    s->foot_x_cm = sw__rng_range(&rng, 5.0, 9.0);
    s->toe_out_deg[0] = sw__rng_range(&rng, 0.0, 15.0);
    s->toe_out_deg[1] = s->toe_out_deg[0] + sw__rng_range(&rng, -3.0, 3.0);
    p->lean_up = sw__rng_range(&rng, 0.35, 0.65);
    p->lean_down = sw__rng_range(&rng, 0.05, 0.25);
}

/* ---- a person at a slope ------------------------------------------------------------------ */

typedef struct walk {
    const person *p;
    double slope;                                /* degrees */
    double curve[SW_SAGITTAL_COUNT][SW__GEN_COEFFS]; /* the person's mean stride at this slope */
    int n_cycles;
    double *offsets;                             /* n_cycles x 3: each cycle's joint offsets */
} walk;

/* The person's mean stride at slope s, as Fourier coefficients (linear in the model's). */
static void stride_curves(const person *p, double s, double out[SW_SAGITTAL_COUNT][SW__GEN_COEFFS]) {
    const sw__gen_calibration *cal = &sw__gen_calibration_default;
    double u = s > 0.0 ? s : 0.0, w = s < 0.0 ? -s : 0.0;
    for (int j = 0; j < SW_SAGITTAL_COUNT; j++) {
        for (int i = 0; i < SW__GEN_COEFFS; i++) { /* i > 0: the swing about the mean, scaled */
            double level = cal->level[j][i] * (i ? 1.0 + p->scale[j] : 1.0);
            double up = cal->up[j][i] * (i ? 1.0 + p->up_gain[j] : 1.0);
            double down = cal->down[j][i] * (i ? 1.0 + p->down_gain[j] : 1.0);
            out[j][i] = level + u * up + w * down;
        }
        out[j][0] += p->offset[j] + u * p->up_offset[j] + w * p->down_offset[j];
    }
}

/* The right leg's angles at phase: the stride curve plus the cycle's own offsets, blended
 * from one cycle to the next so that nothing jumps at a heel strike. */
static void walk_angles(const void *user, double phase, double out[3]) {
    const walk *wk = user;
    double k = floor(phase), f = phase - k;
    int a = (int)k + 1, b = a + 1; /* offsets[0] is cycle -1: the left leg starts half a cycle behind */
    if (a < 0) a = 0;
    if (b > wk->n_cycles - 1) b = wk->n_cycles - 1;
    if (a > b) a = b;
    double blend = 0.5 - 0.5 * cos(3.14159265358979323846 * f);
    for (int j = 0; j < SW_SAGITTAL_COUNT; j++) {
        double oa = wk->offsets[3 * a + j], ob = wk->offsets[3 * b + j];
        out[j] = sw__gen_fourier_at(wk->curve[j], f) + oa + (ob - oa) * blend;
    }
}

void sw_gen_contacts_free(sw_gen_contacts *contacts) {
    if (!contacts) return;
    free(contacts->frames);
    memset(contacts, 0, sizeof *contacts);
}

/* See slopewalk/offline/gen.h. Validates everything before allocating; on failure out and
 * contacts are left zeroed. */
sw_result sw_gen_walk(const sw_gen_desc *desc, int person_index, double slope_deg, sw_bvh *out,
                      sw_gen_contacts *contacts) {
    if (contacts) memset(contacts, 0, sizeof *contacts);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    sw__gen_resolved rd;
    if (sw__gen_resolve(desc, &rd, NULL) != SW_OK) return SW_ERROR_INVALID_ARGUMENT; /* also NULL */
    if (person_index < 0 || person_index >= rd.people + SW__GEN_MAX_EXTRA_PEOPLE ||
        !isfinite(slope_deg) || slope_deg < -30.0 || slope_deg > 30.0)
        return SW_ERROR_INVALID_ARGUMENT;

    person p;
    person_draw(rd.seed, person_index, rd.people, &p);
    walk wk;
    memset(&wk, 0, sizeof wk);
    wk.p = &p;
    wk.slope = slope_deg;
    stride_curves(&p, slope_deg, wk.curve);
    double u = slope_deg > 0.0 ? slope_deg : 0.0, w = slope_deg < 0.0 ? -slope_deg : 0.0;
    double cycle = p.stride_s * (1.0 + p.stride_up * u + p.stride_down * w);

    /* the cycles: each its own duration (clipped normal, so 0.9 cycle bounds them from below)
     * and joint offsets, from a stream of this person and slope */
    uint64_t sbits;
    memcpy(&sbits, &slope_deg, sizeof sbits);
    sw__rng rng;
    sw__rng_seed(&rng, sw__rng_mix(sw__rng_mix(sw__rng_mix(rd.seed, 0x77616c6bu /* "walk" */),
                                               (uint64_t)person_index), sbits));
    double last = (rd.frame_count - 1) / rd.fps;
    wk.n_cycles = (int)ceil((last + 2.0 * cycle) / (0.9 * cycle)) + 3;
    double *contact_s = malloc((size_t)wk.n_cycles * sizeof *contact_s);
    wk.offsets = malloc((size_t)wk.n_cycles * 3 * sizeof *wk.offsets);
    sw_result r = contact_s && wk.offsets ? SW_OK : SW_ERROR_OUT_OF_MEMORY;
    int count = 0;
    if (r == SW_OK) {
        double t = -(1.0 + sw__rng_unit(&rng)) * cycle; /* start at a random phase */
        for (int k = 0; k < wk.n_cycles; k++) {
            for (int j = 0; j < SW_SAGITTAL_COUNT; j++) wk.offsets[3 * k + j] = p.angle_var * sw__rng_normal(&rng);
            if (count == 0 || contact_s[count - 1] < last) contact_s[count++] = t; /* through the first past the end */
            t += cycle * (1.0 + p.cycle_var * sw__rng_normal(&rng));
        }
    }
    sw__body_style style = p.style;
    style.trunk_deg += p.lean_up * u - p.lean_down * w;
    style.arm_fwd_deg -= 0.3 * u;
    style.elbow_deg += 0.4 * u + 0.2 * w;
    sw__curve_walk_desc wd = {walk_angles, &wk, count, contact_s, slope_deg, rd.fps, rd.frame_count, &style, 1};
    if (r == SW_OK) r = sw__curve_walk(&wd, out, contacts);
    free(contact_s);
    free(wk.offsets);
    if (r == SW_OK && rd.variant > 0) { /* the same motion on another layout */
        sw_bvh standard = *out;
        int first = 0;
        r = sw__gen_on_variant(rd.variant, &standard, out, &first);
        sw_bvh_free(&standard);
        for (int i = 0; r == SW_OK && contacts && i < contacts->count; i++) contacts->frames[i] += first;
        if (r != SW_OK) sw_gen_contacts_free(contacts);
    }
    return r;
}
