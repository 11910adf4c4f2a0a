/* The generator's desc: its defaults and its validation, in one place for the walk generator
 * (gen_walk.c) and the set writer (gen_set.c), which both start from a resolved desc. */
#include <math.h>
#include <string.h>

#include "slopewalk/offline/gen.h"
#include "gen/gen_internal.h"
#include "io/error_internal.h"

static const double default_slopes[] = {-20.0, -15.0, -10.0, -5.0, 0.0, 5.0, 10.0, 15.0, 20.0};

sw_result sw__gen_resolve(const sw_gen_desc *desc, sw__gen_resolved *out, sw_error *err) {
    memset(out, 0, sizeof *out);
    if (!desc) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "", 0, 0, "desc: NULL");
        return SW_ERROR_INVALID_ARGUMENT;
    }
#define BAD(...)                                                                              \
    do {                                                                                      \
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "", 0, 0, __VA_ARGS__);                 \
        return SW_ERROR_INVALID_ARGUMENT;                                                     \
    } while (0)
    out->seed = desc->seed ? desc->seed : 1;
    out->people = desc->people ? desc->people : 6;
    if (out->people < 1 || out->people > SW_GEN_MAX_PEOPLE)
        BAD("people: %d is outside 1..%d", desc->people, SW_GEN_MAX_PEOPLE);
    if (desc->slope_count < 0 || desc->slope_count > SW_GEN_MAX_SLOPES)
        BAD("slope_count: %d is outside 0..%d", desc->slope_count, SW_GEN_MAX_SLOPES);
    if (desc->slope_count == 0) {
        out->slope_count = (int)(sizeof default_slopes / sizeof default_slopes[0]);
        out->slopes = default_slopes;
    } else {
        if (!desc->slopes_deg) BAD("slopes_deg: NULL with slope_count %d", desc->slope_count);
        out->slope_count = desc->slope_count;
        out->slopes = desc->slopes_deg;
    }
    for (int i = 0; i < out->slope_count; i++) {
        double s = out->slopes[i];
        if (!isfinite(s) || s < -30.0 || s > 30.0)
            BAD("slopes_deg[%d]: %g is not a slope in [-30, 30] degrees", i, s);
        for (int j = 0; j < i; j++)
            if (out->slopes[j] == s) BAD("slopes_deg[%d]: %g is listed twice", i, s);
    }
    out->duration_s = desc->duration_s != 0.0 ? desc->duration_s : 20.0;
    if (!isfinite(out->duration_s) || out->duration_s < 1.0 || out->duration_s > 600.0)
        BAD("duration_s: %g is outside 1..600 seconds", desc->duration_s);
    out->fps = desc->fps != 0.0 ? desc->fps : 120.0;
    if (!isfinite(out->fps) || out->fps < 10.0 || out->fps > 1000.0)
        BAD("fps: %g is outside 10..1000 frames per second", desc->fps);
    if (desc->extra_people < 0 || desc->extra_people > SW__GEN_MAX_EXTRA_PEOPLE)
        BAD("extra_people: %d is outside 0..%d", desc->extra_people, SW__GEN_MAX_EXTRA_PEOPLE);
    out->extra_people = desc->extra_people;
    out->write_contacts = desc->write_contacts != 0;
    out->variant = sw__gen_variant_index(desc->skeleton);
    if (out->variant < 0) BAD("skeleton: '%.64s' is not a layout the generator knows (builtin, cmu, mixamo, max)", desc->skeleton);
    out->frame_count = (int)floor(out->duration_s * out->fps + 0.5); /* <= 600000 */
#undef BAD
    return SW_OK;
}
