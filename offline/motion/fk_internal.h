/* Private: the library's one forward kinematics, in double (fk.c). sw_fk_frame and sw_fk_bvh
 * round its result to plain floats; the cycle preparation reads a foot's position from it in
 * double. */
#ifndef SW_OFFLINE_FK_INTERNAL_H
#define SW_OFFLINE_FK_INTERNAL_H

#include "slopewalk/offline/bvh.h"
#include "motion/mat3.h"

/* A joint's placement in world space, in double. */
typedef struct sw__fk_state {
    m3 rotation;        /* the product of the local rotations from the root */
    double position[3];
} sw__fk_state;

/* Places one joint from its parent's placement (parent NULL for the root, placed from the
 * identity). The joint's local transform is a translation by OFFSET, each component that
 * has a position channel replaced by the channel's value, then its rotation channels in the listed order (R = R1 R2 R3, so the last listed
 * axis turns a vector first); world rotation = parent rotation x local rotation; world position
 * = parent position + parent rotation x translation. frame: the skeleton's channel values for
 * one frame. Allocates nothing. */
void sw__fk_place(const sw_joint *joint, const double *frame, const sw__fk_state *parent, sw__fk_state *out);

/* The skeleton's rest pose as a frame (channel_count values into frame): each position channel
 * at its component of OFFSET, every rotation 0, so that the placement is the OFFSET hierarchy
 * itself whatever channels the joints carry. Allocates nothing. */
void sw__fk_rest_frame(const sw_skeleton *skeleton, double *frame);

/* The placement of one joint of a valid skeleton, composed down its chain from the root.
 * Allocates nothing. */
void sw__fk_joint(const sw_skeleton *skeleton, const double *frame, int joint, sw__fk_state *out);

#endif
