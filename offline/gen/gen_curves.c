/* Walks of real people from their measured curves (slopewalk/offline/gen.h): each person's
 * own right-leg hip, knee and ankle curves drive both legs of the built-in character at the
 * person's stride duration; everything the curves do not give comes from one neutral body
 * style, the same for everyone (curve_walk.c), so every difference between the walks of two
 * people or two conditions is measured. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/gen.h"
#include "io/error_internal.h"
#include "io/fs.h"
#include "gen/curve_walk.h"
#include "gen/gen_internal.h"

#define DEFAULT_INCLINE_DEG 10.6 /* the plain mean of the ramps Camargo et al. pooled (docs/generator.md) */
#define START_PHASE 0.35         /* the right leg's phase at t = 0: mid-stance, so the first heel strike is in the clip */

typedef struct resolved {
    double slope[SW_RAMP_CONDITION_COUNT];
    double duration_s, fps;
    int write_contacts;
} resolved;

static sw_result resolve(const sw_curves_walk_desc *d, resolved *out, sw_error *err) {
    sw_curves_walk_desc z = {0};
    if (!d) d = &z;
    out->slope[SW_RAMP_LEVEL] = 0.0;
    out->slope[SW_RAMP_INCLINE] = d->incline_deg != 0.0 ? d->incline_deg : DEFAULT_INCLINE_DEG;
    out->slope[SW_RAMP_DECLINE] = d->decline_deg != 0.0 ? d->decline_deg : -out->slope[SW_RAMP_INCLINE];
    out->duration_s = d->duration_s != 0.0 ? d->duration_s : 10.0;
    out->fps = d->fps != 0.0 ? d->fps : 120.0;
    out->write_contacts = d->write_contacts != 0;
    const char *bad = NULL;
    double up = out->slope[SW_RAMP_INCLINE], down = out->slope[SW_RAMP_DECLINE];
    if (!isfinite(up) || up <= 0.0 || up > 30.0) bad = "incline_deg: not a slope in (0, 30] degrees";
    else if (!isfinite(down) || down >= 0.0 || down < -30.0) bad = "decline_deg: not a slope in [-30, 0) degrees";
    else if (!isfinite(out->duration_s) || out->duration_s < 1.0 || out->duration_s > 600.0)
        bad = "duration_s: outside 1..600 seconds";
    else if (!isfinite(out->fps) || out->fps < 10.0 || out->fps > 1000.0) bad = "fps: outside 10..1000 frames per second";
    if (bad) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "", 0, 0, "%s", bad);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    return SW_OK;
}

/* One person's curves in one condition, periodic (sw__periodic_from_closed). */
typedef struct person_curves {
    double *deg[SW_SAGITTAL_COUNT];
    int count;
} person_curves;

static void curves_angles(const void *user, double phase, double out[3]) {
    const person_curves *c = user;
    for (int j = 0; j < SW_SAGITTAL_COUNT; j++) out[j] = sw__periodic_curve_at(c->deg[j], c->count, phase);
}

static sw_result curves_walk(const sw_gait_curves *curves, int person, sw_ramp_condition condition, const resolved *rd,
                             sw_bvh *out, sw_gen_contacts *contacts) {
    const sw_person_curves *pc = &curves->people[person];
    double stride = pc->stride_s[condition];
    if (!(stride >= SW_CURVES_MIN_STRIDE_S && stride <= SW_CURVES_MAX_STRIDE_S)) return SW_ERROR_INVALID_ARGUMENT;
    person_curves user = {{NULL, NULL, NULL}, curves->sample_count - 1};
    double *block = malloc((size_t)SW_SAGITTAL_COUNT * (size_t)user.count * sizeof *block);
    if (!block) return SW_ERROR_OUT_OF_MEMORY;
    for (int j = 0; j < SW_SAGITTAL_COUNT; j++) {
        user.deg[j] = block + (size_t)j * (size_t)user.count;
        sw__periodic_from_closed(pc->deg[condition][j], curves->sample_count, user.deg[j]);
    }
    int frame_count = (int)floor(rd->duration_s * rd->fps + 0.5);
    /* heel strikes from before frame 0 to past the last frame; at most 600 s / 0.3 s + 3 */
    double contact_s[2004];
    int n = 0;
    for (double t = -START_PHASE * stride; n < 2004; t += stride) {
        contact_s[n++] = t;
        if (t >= (frame_count - 1) / rd->fps) break;
    }
    sw__body_style style;
    sw__body_style_neutral(&style);
    sw__curve_walk_desc wd = {curves_angles, &user, n, contact_s, rd->slope[condition], rd->fps, frame_count, &style, 0};
    sw_result r = sw__curve_walk(&wd, out, contacts);
    free(block);
    return r;
}

sw_result sw_gen_curves_walk(const sw_gait_curves *curves, int person, sw_ramp_condition condition,
                             const sw_curves_walk_desc *desc, sw_bvh *out, sw_gen_contacts *contacts) {
    if (contacts) memset(contacts, 0, sizeof *contacts);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    resolved rd;
    if (!curves || !curves->people || person < 0 || person >= curves->person_count || condition < 0 ||
        condition >= SW_RAMP_CONDITION_COUNT || curves->sample_count < SW_CURVES_MIN_SAMPLES ||
        resolve(desc, &rd, NULL) != SW_OK)
        return SW_ERROR_INVALID_ARGUMENT;
    return curves_walk(curves, person, condition, &rd, out, contacts);
}

/* The context sw__gen_write_walk hands back: which condition a slope value stands for. */
typedef struct set_context {
    const sw_gait_curves *curves;
    const resolved *rd;
} set_context;

static sw_result make_from_curves(const void *context, int person, double slope, sw_bvh *out, sw_gen_contacts *contacts) {
    const set_context *sc = context;
    sw_ramp_condition c = slope == 0.0 ? SW_RAMP_LEVEL : slope > 0.0 ? SW_RAMP_INCLINE : SW_RAMP_DECLINE;
    return curves_walk(sc->curves, person, c, sc->rd, out, contacts);
}

sw_result sw_gen_write_curves_set(const sw_gait_curves *curves, const sw_curves_walk_desc *desc, const char *source,
                                  const char *out_dir, FILE *progress, sw_error *err) {
    sw__error_clear(err);
    resolved rd;
    sw_result r = resolve(desc, &rd, err);
    if (r != SW_OK) return r;
    if (!curves || !curves->people || curves->person_count < 1 || curves->sample_count < SW_CURVES_MIN_SAMPLES) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "", 0, 0, "curves: no people's curves given");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    if (!out_dir || !*out_dir) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "", 0, 0, "out_dir: no output directory given");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    r = sw__mkdir_p(out_dir, err);
    if (r != SW_OK) return r;
    char comment[1024];
    snprintf(comment, sizeof comment,
             "real people's sagittal hip, knee and ankle curves%s%s on slopewalk %s's built-in character, incline at "
             "%g deg, decline at %g deg; pelvis, trunk, arms, toes and root filled in the same for everyone "
             "(docs/generator.md)",
             source ? " from " : "", source ? source : "", sw_version_string(), rd.slope[SW_RAMP_INCLINE],
             rd.slope[SW_RAMP_DECLINE]);
    for (char *c = comment; *c; c++)
        if (*c == '\n' || *c == '\r') *c = ' ';
    sw__gen_manifest m;
    if (!sw__gen_manifest_open(&m, out_dir, "manifest.tsv", comment, err)) return err ? err->result : SW_ERROR_IO;
    set_context sc = {curves, &rd};
    for (int p = 0; r == SW_OK && p < curves->person_count; p++)
        for (int c = 0; r == SW_OK && c < SW_RAMP_CONDITION_COUNT; c++)
            r = sw__gen_write_walk(make_from_curves, &sc, p, curves->people[p].person, rd.slope[c], rd.fps,
                                   rd.write_contacts, out_dir, m.text.f, progress, err);
    return sw__gen_manifest_close(&m, r, err);
}
