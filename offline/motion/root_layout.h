/* Private: where a root joint's position and rotation channels stand (prepare.c), for the
 * cycle preparation, which removes the root's heading and travel, and for synthesis, which
 * puts them back. */
#ifndef SW_OFFLINE_ROOT_LAYOUT_H
#define SW_OFFLINE_ROOT_LAYOUT_H

#include "slopewalk/offline/bvh.h"

typedef struct sw__root_layout {
    int pos[3], rot[3];      /* frame indices of the x, y, z position and rotation channels */
    sw_rotation_order order; /* of the rotation channels */
} sw__root_layout;

/* 1 when root has exactly one position and one rotation channel of each axis (then *out is
 * filled), else 0. Pure. */
int sw__root_layout_of(const sw_joint *root, sw__root_layout *out);

#endif
