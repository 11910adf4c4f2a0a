/* Private: a walk's two legs as the foot IK sees them (docs/runtime.md, "Feet on the ground").
 *
 * A leg is the chain of joints from the root down to the hip (the knee's parent), the knee
 * (the ankle's parent), the ankle (the foot joint) and the toe (the foot's first child joint,
 * if it has one), with the character's own bone lengths, and two contact points on the sole
 * found at binding from the level cycle: the heel, in the ankle's frame, and the ball, in the
 * toe's frame. The level cycle's floor is y = 0 (the character stands on its origin); at the
 * frame where the ankle is lowest the heel point lies straight below it on that floor, at the
 * frame where the toe is lowest the ball point lies straight below the toe. So in the level
 * walk both points touch the floor when the foot is flat, and each is the one that touches
 * while the foot rolls over it. libc and libm only; no allocation. */
#ifndef SW_LEGS_H
#define SW_LEGS_H

#include "model_internal.h"

#define SW__LEG_CHAIN_MAX 16

typedef struct sw__leg {
    int joints[SW__LEG_CHAIN_MAX]; /* from the root down to the toe (or the ankle) */
    int count;                     /* entries in joints */
    int hip, knee, ankle, toe;     /* their entries in joints; toe -1 when the foot has no child joint */
    float thigh, shin;             /* bone lengths: hip to knee, knee to ankle */
    float root_offset[3];          /* the root's offset, 0 in each axis a position channel of the
                                      root replaces (as the offline FK reads BVH) */
    float heel[3];                 /* the heel's contact point in the ankle's frame */
    float ball[3];                 /* the ball's contact point in the toe's frame (the ankle's without a toe) */
    float hinge[3];                /* the knee's bend: the normal of the plane of thigh and shin, in
                                      the hip's frame, turned as (shin x thigh) at the level cycle's
                                      most bent knee; 0 when the knee never bends there */
} sw__leg;

/* One leg posed in the world: each chain entry's rotation and position. */
typedef struct sw__leg_world {
    float rotation[SW__LEG_CHAIN_MAX][4]; /* unit quaternions x y z w */
    float position[SW__LEG_CHAIN_MAX][3];
    float heel[3], ball[3]; /* the contact points */
} sw__leg_world;

/* The leg above `ankle` in the model's skeleton with the given joint offsets (J x 3). Returns
 * 0 when it is not a leg: the ankle, the knee or the hip is the root, a bone has no length, or
 * the chain is longer than SW__LEG_CHAIN_MAX. The contact points are left 0. */
int sw__leg_build(const sw_model *model, const float *offsets, int ankle, sw__leg *out);

/* Finds the contact points from a level cycle (N x C, frame-major) as the header says. */
void sw__leg_calibrate(const sw_model *model, const float *offsets, const float *cycle, int N, sw__leg *leg);

/* How near the level floor a contact point counts as down, of the leg's length. */
#define SW__STANCE_NEAR 0.005f

/* The foot's stance along a level cycle (N x C, frame-major, closed: frame N - 1 is frame 0),
 * the leg calibrated: the longest run of frames, round the seam, where the lower contact point
 * is within SW__STANCE_NEAR of the floor y = 0. *out_strike is the run's first frame and
 * *out_toe_off the frame after its last, as phases (frame / (N - 1)). Returns 0, writing
 * nothing, when the foot is never down or never up. */
int sw__leg_stance(const sw_model *model, const float *offsets, const float *cycle, int N, const sw__leg *leg,
                   double *out_strike, double *out_toe_off);

/* The leg's chain and contact points in the world for a pose of local rotations (J x 4, x y z
 * w, unit) and the root's position (the character's frame), the character placed by `place`
 * (a unit quaternion) and `at` (position). Only the chain's joints are read. */
void sw__leg_pose(const sw__leg *leg, const float *offsets, const float *rotations, const float root_position[3],
                  const float place[4], const float at[3], sw__leg_world *out);

#endif
