/* Private: what the retarget area's files share (offline/retarget). The roles by name
 * (role_names.c), a skeleton's rest pose and anatomy (anatomy.c), and the pose transfer from
 * one anatomy to another (transfer.c), which the model retarget (retarget.c) runs. */
#ifndef SW_OFFLINE_RETARGET_INTERNAL_H
#define SW_OFFLINE_RETARGET_INTERNAL_H

#include "slopewalk/offline/retarget.h"
#include "motion/fk_internal.h"
#include "motion/mat3.h"

/* (role_names.c) A name's comparison key: after the last ':', without a "DEF-", "mixamorig",
 * "Bip01 " or "Bip001 " prefix, lower case, without the separators `_ - . space`. */
void sw__role_name_key(const char *name, char *out, size_t size);

/* (role_names.c) Fills the roles still undecided (source SW_ROLE_ABSENT) from the naming
 * convention that matches most roles; names the convention in roles->convention. Errors:
 * SW_ERROR_INVALID_ARGUMENT for two joints matching one spelling (*err names both),
 * SW_ERROR_OUT_OF_MEMORY. */
sw_result sw__roles_by_name(const sw_skeleton *s, sw_roles *roles, const char *skeleton_name, sw_error *err);

/* A skeleton's rest pose placed by the forward kinematics, in double. */
typedef struct sw__rest_pose {
    double (*position)[3]; /* world position per joint */
    double (*end)[3];      /* world position of the End Site (the joint's own when it has none) */
    m3 *world;             /* world rotation per joint */
    m3 *local;             /* local rotation per joint (its rotation channels at rest) */
} sw__rest_pose;

/* (anatomy.c) Places every joint at `rest` (channel_count values; NULL: the skeleton's own
 * rest, sw__fk_rest_frame: rotations 0, position channels at OFFSET). Errors:
 * SW_ERROR_INVALID_ARGUMENT (a non-finite rest value), SW_ERROR_OUT_OF_MEMORY. */
sw_result sw__rest_pose_make(const sw_skeleton *s, const double *rest, sw__rest_pose *out);
void sw__rest_pose_free(sw__rest_pose *p);

/* Slots: one per role (sw_role), then one per spine joint (SW_ROLE_COUNT + i). */
#define SW__SLOT_COUNT (SW_ROLE_COUNT + SW_ROLES_MAX_SPINE)

/* What the transfer needs of one skeleton: its roles, rest pose, body axes and each slot's
 * anatomical frame. Frames are rotation matrices whose columns are the frame's left, up and
 * forward axes in world coordinates (the built-in character's axes: X left, Y up, Z forward). */
typedef struct sw__anatomy {
    const sw_skeleton *skeleton;
    const char *name;
    sw_roles roles;
    sw__rest_pose rest;
    double *rest_values;           /* channel_count values: the rest pose's channels */
    m3 body;                       /* the body's left, up and forward at rest */
    int slot_joint[SW__SLOT_COUNT]; /* the joint of each slot, -1 when empty */
    m3 rest_frame[SW__SLOT_COUNT]; /* the slot's anatomical frame at rest, world */
    m3 in_joint[SW__SLOT_COUNT];   /* the same in the joint's local axes: world_rest^T rest_frame */
    double spine_u[SW_ROLES_MAX_SPINE]; /* each spine joint's place on the pelvis-chest path, 0..1 */
    double leg_length;             /* hip-knee-ankle at rest, mean of both legs */
    int *slot_of;                  /* per joint: its slot, or -1 */
} sw__anatomy;

/* (anatomy.c) The roles (sw_roles_find), the rest pose and every frame of a skeleton, checked:
 * zero-length bones on a role, a rest pose that is not standing, role joints without three
 * rotation channels. Errors name the skeleton (name) and the joint. */
sw_result sw__anatomy_make(const sw_skeleton *s, const double *rest, const sw_role_map *map, const char *name,
                           sw__anatomy *out, sw_error *err);
void sw__anatomy_free(sw__anatomy *a);

/* A pose transfer from one anatomy to another (transfer.c). */
typedef struct sw__transfer {
    const sw__anatomy *from, *to;
    double scale;                /* to's leg length / from's */
    sw__fk_state *from_state;    /* scratch: per source joint, its placement in one pose */
    m3 *to_world;                /* scratch: per target joint, its world rotation in the pose */
    m3 *to_frame;                /* scratch: per target slot, its frame for the pose */
} sw__transfer;

/* Errors: SW_ERROR_OUT_OF_MEMORY. Both anatomies must outlive the transfer. */
sw_result sw__transfer_make(const sw__anatomy *from, const sw__anatomy *to, sw__transfer *out);
void sw__transfer_free(sw__transfer *t);

/* One pose: from_pose (from's channel_count values) -> out (to's channel_count values). near:
 * to's channel values that each joint's Euler angles are chosen nearest to (NULL: to's rest).
 * Joints of `to` without a role get their rest values; the root's position channels get
 * from's root position times the scale. Allocates nothing. */
void sw__transfer_pose(const sw__transfer *t, const double *from_pose, const double *near, double *out);

#endif
