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
