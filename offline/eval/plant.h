/* Private: synthesis with the feet planted on the slope's plane (synth.c): each frame's pose
 * through the runtime's foot IK (sw_character_foot_ik) and its changed joints back into
 * channels. */
#ifndef SW_OFFLINE_PLANT_H
#define SW_OFFLINE_PLANT_H

#include "slopewalk/offline/bvh.h"
#include "slopewalk/offline/error.h"

/* What planting one walk needs: the leg joints the IK changes and their channel orders, the
 * root's position channels, and room for one pose of rotations. */
typedef struct sw__plant {
    const sw_skeleton *skeleton;
    int joints[6];               /* hip, knee, ankle of the right leg, then of the left */
    sw_rotation_order orders[6];
    int root_position[3];        /* the root's position channels (-1: none) */
    float *rotations;            /* joint_count x 4 */
} sw__plant;

/* The leg joints above two feet of a skeleton. Errors: SW_ERROR_INVALID_ARGUMENT (a foot whose
 * leg has no knee or hip below the root, a leg joint without three rotation channels; *err
 * says which), SW_ERROR_OUT_OF_MEMORY. */
sw_result sw__plant_init(const sw_skeleton *skeleton, int right_foot, int left_foot, const char *name, sw__plant *out,
                         sw_error *err);
void sw__plant_free(sw__plant *p);

/* One frame: row (the character's channels, as sw_character_pose wrote them, the root's
 * position in the character's frame) gets the IK's legs and root position, the character
 * standing at `origin` (the heading frame, facing +Z) on the plane of `slope_deg` through the
 * frame's origin. Returns what sw_character_foot_ik returns (nothing is changed on failure). */
sw_result sw__plant_frame(sw__plant *p, sw_character *ch, double slope_deg, const double origin[3], double *row);

#endif
