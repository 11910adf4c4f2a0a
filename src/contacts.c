/* Each foot's stance and swing along the cycle (contacts.h). */
#include "contacts.h"

#include <math.h>

/* x - floor(x): the phase distance going forward, in [0, 1). */
static double forward(double x) { return x - floor(x); }

/* x brought into [-1/2, 1/2). */
static double nearest(double x) { return x - floor(x + 0.5); }

static float smoothstep(double u) {
    u = u < 0.0 ? 0.0 : u > 1.0 ? 1.0 : u;
    return (float)(u * u * (3.0 - 2.0 * u));
}

void sw__foot_phase_at(const sw_walk *walk, int foot, double phase, sw__foot_phase *out) {
    const double strike = walk->strike[foot], toe_off = walk->toe_off[foot];
    const double stance = forward(toe_off - strike), swing = 1.0 - stance, since = forward(phase - strike);
    double w = SW__CONTACT_BLEND;
    if (w > 0.25 * stance) w = 0.25 * stance;
    if (w > 0.25 * swing) w = 0.25 * swing;
    out->stance = since < stance;
    out->progress = (float)(out->stance ? since / stance : (since - stance) / swing);
    if (out->progress >= 1.0f) out->progress = nextafterf(1.0f, 0.0f);
    double to_strike = nearest(phase - strike), to_off = nearest(phase - toe_off);
    if (fabs(to_strike) < w) out->weight = smoothstep((to_strike + w) / (2.0 * w));
    else if (fabs(to_off) < w) out->weight = 1.0f - smoothstep((to_off + w) / (2.0 * w));
    else out->weight = out->stance ? 1.0f : 0.0f;
}

/* 1 when going from phase a by `step` (either way) passes phase e. */
static int crosses(double a, double step, double e) {
    if (step >= 1.0 || step <= -1.0) return 1;
    if (step > 0.0) return forward(e - a) > 0.0 && forward(e - a) <= step;
    if (step < 0.0) return forward(a - e) >= 0.0 && forward(a - e) < -step;
    return 0;
}

sw_result sw_character_contacts(const sw_character *ch, sw_foot_contact out[2]) {
    if (!ch || !out || !ch->walk->has_contacts) return SW_ERROR_INVALID_ARGUMENT;
    const sw_walk *w = ch->walk;
    const double before = forward(ch->phase - ch->last_step);
    for (int f = 0; f < 2; f++) {
        sw__foot_phase p;
        sw__foot_phase_at(w, f, ch->phase, &p);
        out[f].stance = p.stance;
        out[f].progress = p.progress;
        out[f].weight = p.weight;
        out[f].events = (crosses(before, ch->last_step, w->strike[f]) ? SW_CONTACT_HEEL_STRIKE : 0u) |
                        (crosses(before, ch->last_step, w->toe_off[f]) ? SW_CONTACT_TOE_OFF : 0u);
    }
    return SW_OK;
}
