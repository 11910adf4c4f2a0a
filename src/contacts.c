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

/* The events a move of `step` cycles crosses, from `before` to `after` (both as the phase gone
 * since the heel strike, in [0, 1)), the stance ending at `stance`: read from the same values
 * that say stance or swing, so an event comes exactly with the flag's change. Going forward
 * the strike is crossed when the phase since it wraps round, the toe-off when `stance` lies in
 * (before, after] (round the wrap where there is one); backward the other way round. A step of
 * a whole cycle or more crosses both. */
static unsigned events_crossed(double before, double after, double stance, double step) {
    if (step >= 1.0 || step <= -1.0) return SW_CONTACT_HEEL_STRIKE | SW_CONTACT_TOE_OFF;
    if (step == 0.0) return 0u;
    const double from = step > 0.0 ? before : after, to = step > 0.0 ? after : before; /* forward */
    const int wraps = to < from;
    const int off = wraps ? (stance > from || stance <= to) : (from < stance && stance <= to);
    return (wraps ? SW_CONTACT_HEEL_STRIKE : 0u) | (off ? SW_CONTACT_TOE_OFF : 0u);
}

sw_result sw_character_contacts(const sw_character *ch, sw_foot_contact out[2]) {
    if (!ch || !out || !ch->walk->has_contacts) return SW_ERROR_INVALID_ARGUMENT;
    const sw_walk *w = ch->walk;
    for (int f = 0; f < 2; f++) {
        sw__foot_phase p;
        sw__foot_phase_at(w, f, ch->phase, &p);
        out[f].stance = p.stance;
        out[f].progress = p.progress;
        out[f].weight = p.weight;
        const double strike = w->strike[f], stance = forward(w->toe_off[f] - strike);
        out[f].events = events_crossed(forward(ch->phase_before - strike), forward(ch->phase - strike), stance,
                                       ch->last_step);
    }
    return SW_OK;
}
