/* Private: each foot's stance and swing along the cycle, from the walk's contact phases
 * (docs/runtime.md, "Contacts"): the stance runs from the foot's heel strike to its toe-off,
 * across the seam where it has to. libc and libm only; no allocation. */
#ifndef SW_CONTACTS_H
#define SW_CONTACTS_H

#include "walk_internal.h"

/* Half the width of the blend of a stance weight around each contact event, as a phase: the
 * weight rises from 0 to 1 over [strike - w, strike + w] and falls over [toe_off - w, toe_off +
 * w] (a smoothstep, so it has no corner), w = 3 % of the cycle or a quarter of the stance or
 * of the swing when one of them is shorter than 12 %. */
#define SW__CONTACT_BLEND 0.03

/* Where a foot is at phase p (the walk must have contacts). */
typedef struct sw__foot_phase {
    int stance;           /* 1 from the heel strike to the toe-off */
    float progress;       /* [0, 1): the fraction of the stance (or the swing) gone */
    float weight;         /* the stance weight, blended around the events */
} sw__foot_phase;

void sw__foot_phase_at(const sw_walk *walk, int foot, double phase, sw__foot_phase *out);

#endif
