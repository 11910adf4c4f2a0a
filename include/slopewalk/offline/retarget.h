/*
 * slopewalk/offline/retarget.h - a model fitted on one skeleton turned into a model for another
 * (offline/retarget; docs/retarget.md).
 *
 * The runtime applies a model to cycles of the model's own skeleton. For a character on another
 * rig (Mixamo, the UE mannequin, CMU's, a 3ds Max biped, a Blender rig), the model is turned
 * once, offline, into a model of the same format for the character's skeleton: its joints,
 * channels, reference cycle, weights, ranges and difference vectors expressed in the
 * character's joint frames, rest rotations and channel orders. The runtime's per-frame path is
 * the same for both.
 *
 *     sw_skeleton character = bvh.skeleton;                 any humanoid BVH
 *     sw_retarget rt;
 *     if (sw_retarget_model(model, &character, NULL, &rt, &err) != SW_OK) sw_error_print(&err, stderr);
 *     sw_model_write_file(&rt.data, "character.swm", &err);  or sw_model_from_data(&rt.data, ...)
 *     sw_retarget_free(&rt);
 *
 * How: every joint that matters to a walk gets a role (pelvis, spine, chest, neck, head, each
 * shoulder, upper arm, forearm, hand, thigh, shin, foot and toe), found by name across the common
 * conventions, by topology where names fail, or from a map file. Each role gets an anatomical
 * frame from its skeleton's rest pose (its bone direction and the body's left, up and forward);
 * a pose moves from one skeleton to the other as the rotation of each role's frame, and is
 * written back in the other skeleton's local frames and Euler orders. Joints without a role keep
 * their rest rotation and get no change; the root's height and travel are scaled by the ratio of
 * leg lengths.
 *
 * Part of the offline API; slopewalk_offline.h includes every part and states the conventions
 * on errors, threads and allocation that hold here too.
 */
#ifndef SLOPEWALK_OFFLINE_RETARGET_H
#define SLOPEWALK_OFFLINE_RETARGET_H

#include <stddef.h>
#include <stdio.h>

#include "../slopewalk.h"
#include "bvh.h"
#include "error.h"
#include "model_write.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------------------------------
 * Roles
 * ------------------------------------------------------------------------------------- */

/* What a joint is to a walk. The spine joints between the pelvis and the chest form a chain of
 * their own (sw_roles.spine); every other role is one joint or none. */
typedef enum sw_role {
    SW_ROLE_PELVIS = 0,
    SW_ROLE_CHEST,          /* the spine joint the neck and the arms hang from */
    SW_ROLE_NECK,
    SW_ROLE_HEAD,
    SW_ROLE_LEFT_SHOULDER,  /* the clavicle (collar) */
    SW_ROLE_LEFT_UPPER_ARM,
    SW_ROLE_LEFT_FOREARM,
    SW_ROLE_LEFT_HAND,
    SW_ROLE_RIGHT_SHOULDER,
    SW_ROLE_RIGHT_UPPER_ARM,
    SW_ROLE_RIGHT_FOREARM,
    SW_ROLE_RIGHT_HAND,
    SW_ROLE_LEFT_THIGH,     /* the hip joint */
    SW_ROLE_LEFT_SHIN,      /* the knee */
    SW_ROLE_LEFT_FOOT,      /* the ankle */
    SW_ROLE_LEFT_TOE,
    SW_ROLE_RIGHT_THIGH,
    SW_ROLE_RIGHT_SHIN,
    SW_ROLE_RIGHT_FOOT,
    SW_ROLE_RIGHT_TOE,
    SW_ROLE_COUNT
} sw_role;

/* The role's name as a map file spells it ("pelvis", "left_upper_arm", ...); "spine" for
 * SW_ROLE_COUNT (the chain); "?" outside the enum. Pure. */
const char *sw_role_name(sw_role role);

/* The role of a map file's name (the spellings sw_role_name gives, "spine" included, which
 * yields SW_ROLE_COUNT). Returns 1 and fills *out, or 0 for an unknown name. Pure. */
int sw_role_from_name(const char *name, sw_role *out);

/* How a role's joint was found. */
typedef enum sw_role_source {
    SW_ROLE_ABSENT = 0,  /* the skeleton has no joint for it */
    SW_ROLE_BY_NAME,     /* a name of the convention in sw_roles.convention */
    SW_ROLE_BY_TOPOLOGY, /* the place in the hierarchy and the rest pose (docs/retarget.md) */
    SW_ROLE_BY_MAP       /* the map file */
} sw_role_source;

/* "absent", "name", "topology", "map". Pure. */
const char *sw_role_source_name(sw_role_source source);

#define SW_ROLES_MAX_SPINE 16

/* The roles of one skeleton. */
typedef struct sw_roles {
    int joint[SW_ROLE_COUNT];             /* joint index per role, -1 when absent */
    sw_role_source source[SW_ROLE_COUNT];
    int spine_count;                      /* joints strictly between the pelvis and the chest */
    int spine[SW_ROLES_MAX_SPINE];        /* bottom first */
    sw_role_source spine_source;
    char convention[32];                  /* the naming convention that matched most names, or "" */
} sw_roles;

/* A map file: explicit roles that override what names and topology find (docs/retarget.md has
 * the format). One line per role: `ROLE JOINT`, or `spine JOINT...` for the chain bottom first,
 * or `ROLE -` for "no joint has this role"; `#` starts a comment. */
#define SW_ROLE_MAP_MAX_ENTRIES 64
typedef struct sw_role_map_entry {
    int role;                              /* an sw_role, or SW_ROLE_COUNT for the spine */
    int joint_count;                       /* 0 for "-"; 1, or up to SW_ROLES_MAX_SPINE for the spine */
    char joints[SW_ROLES_MAX_SPINE][SW_NAME_MAX];
    int line;                              /* in the file, for messages */
} sw_role_map_entry;

typedef struct sw_role_map {
    char name[SW_ERROR_FILE_MAX];          /* the file, for messages */
    int entry_count;
    sw_role_map_entry *entries;
} sw_role_map;

/* Reads a map file (at most 64 KiB of text). Errors, with file, line and column in *err:
 * SW_ERROR_IO, SW_ERROR_FILE_TOO_LARGE, SW_ERROR_BINARY_DATA (a NUL or control byte),
 * SW_ERROR_SYNTAX (an unknown role, a role without a joint, a role given twice, more joints than
 * the role takes, a name longer than SW_NAME_MAX - 1), SW_ERROR_LIMIT_EXCEEDED (more than
 * SW_ROLE_MAP_MAX_ENTRIES lines with a role), SW_ERROR_OUT_OF_MEMORY. Whether the joints exist is
 * checked against a skeleton by sw_roles_find. Allocates out->entries (sw_role_map_free). */
sw_result sw_role_map_read_file(const char *path, sw_role_map *out, sw_error *err);
/* The same from memory; name (NULL: "<map>") is used in messages. */
sw_result sw_role_map_read_memory(const void *data, size_t size, const char *name, sw_role_map *out, sw_error *err);
void sw_role_map_free(sw_role_map *map);

/*
 * Finds the roles of a skeleton: the map's entries first, then names (compared without case and
 * without the separators `_ - . space`, after any `namespace:` prefix and a `Bip01`/`Bip001` or
 * `DEF-` prefix, in the convention that matches most names: Mixamo and the built-in character,
 * CMU Daz, 3ds Max as CMU's 131_01_max, 3ds Max biped, UE mannequin, Blender Rigify), then
 * topology for what is still missing (docs/retarget.md), then the chest (the joint the neck and
 * the arms share) and the spine chain between it and the pelvis.
 * rest: the rest pose the topology reads positions from (channel_count values; NULL: the BVH's
 * own rest, every rotation 0 and every position channel at its OFFSET component);
 * name: the skeleton's name (its file) for messages (NULL: "<skeleton>").
 * Errors, each naming the joint or role in *err: SW_ERROR_INVALID_ARGUMENT for a malformed
 * skeleton, a map entry naming a joint the skeleton lacks, a joint given two roles, two
 * candidates for one role, roles out of order (a shin that does not hang below its thigh, ...),
 * or no legs (both thighs, shins and feet are required); SW_ERROR_LIMIT_EXCEEDED for more than
 * SW_ROLES_MAX_SPINE spine joints; SW_ERROR_OUT_OF_MEMORY. Allocates only scratch memory.
 */
sw_result sw_roles_find(const sw_skeleton *skeleton, const double *rest, const sw_role_map *map, const char *name,
                        sw_roles *out, sw_error *err);

/* Prints one line per role (role, joint, how found), then the joints without a role. Returns
 * 1, or 0 when the stream reports an error. */
int sw_roles_print(const sw_roles *roles, const sw_skeleton *skeleton, FILE *out);

/* ---------------------------------------------------------------------------------------
 * Retargeting a model
 * ------------------------------------------------------------------------------------- */

/* Options; NULL or a zeroed struct asks for the defaults. */
typedef struct sw_retarget_options {
    const sw_role_map *model_map;     /* overrides for the model's skeleton; NULL: found */
    const sw_role_map *character_map; /* overrides for the character's skeleton; NULL: found */
    /* Rest poses, each channel_count values of its skeleton (a frame of a clip, as a T-pose
     * frame 0 often is); NULL: the BVH's own rest, every rotation 0 and every position channel
     * at its OFFSET component (position channels replace OFFSET, docs/bvh.md). It must be a
     * standing pose (T-, A- or arms-down): its bone directions define the frames. */
    const double *model_rest;
    const double *character_rest;
    const char *character_name;       /* for messages; NULL: "<character>" */
} sw_retarget_options;

/* A retargeted model: the model file's content for the character's skeleton (data, whose
 * arrays and skeleton live here: data points into this struct, so use it in place, not a copy
 * of the struct) and what was found on the way. */
typedef struct sw_retarget {
    sw_model_data data;     /* points into this struct's arrays and skeleton */
    sw_skeleton skeleton;   /* the character's, copied */
    sw_roles model_roles, character_roles;
    double leg_scale;       /* character leg length / model leg length (hip-knee-ankle, rest) */
    int transferred_joints; /* character joints with a role that the model's change reaches */
    char parameter[SW_NAME_MAX]; /* the model's parameter name, which data.parameter points to */
    /* the owned arrays data points to */
    double *reference, *mean, *weights, *ranges, *components[2];
    int *pca_index[2];
    double *r[2], *intercept[2], *slope[2];
} sw_retarget;

/*
 * Retargets a loaded model onto a character's skeleton (docs/retarget.md): the roles of both,
 * the anatomical frames of both rest poses, then the model's reference cycle and mean moved
 * pose by pose, each component as the change it makes at the largest fitted slope of its side
 * (the runtime's line stays exact at 0 and there), weights and ranges per role, the root's
 * translation scaled by leg_scale. Every result is checked as the model writer checks it.
 * The character's skeleton needs a root with the six channels (as every cycle does) and three
 * rotation channels of distinct axes on every joint that has a role.
 * Errors, each naming the skeleton and the joint in *err: those of sw_roles_find;
 * SW_ERROR_INVALID_ARGUMENT for a zero-length bone on a role, a rest pose that is not standing
 * (a thigh not pointing down, ...), a non-finite rest value, a role joint without three rotation
 * channels, a root without the six channels, or no weighted channel left for the DTW;
 * SW_ERROR_OUT_OF_MEMORY. Allocates *out (sw_retarget_free); on failure *out is zeroed.
 */
sw_result sw_retarget_model(const sw_model *model, const sw_skeleton *character, const sw_retarget_options *options,
                            sw_retarget *out, sw_error *err);
void sw_retarget_free(sw_retarget *retarget);

/* ---------------------------------------------------------------------------------------
 * Retargeting a clip
 * ------------------------------------------------------------------------------------- */

/* Options; NULL or a zeroed struct asks for the defaults. */
typedef struct sw_retarget_clip_options {
    const sw_role_map *clip_map;   /* overrides for the clip's skeleton; NULL: found */
    const sw_role_map *target_map; /* overrides for the target skeleton; NULL: found */
    const double *clip_rest;       /* rest poses as in sw_retarget_options; NULL: the BVH's own */
    const double *target_rest;
    const char *clip_name;         /* for messages; NULL: "<clip>" */
} sw_retarget_clip_options;

/*
 * Moves a clip onto another skeleton, frame by frame, by the pose transfer sw_retarget_model
 * runs on the model's cycles: each role's anatomical frame in the world is taken by the target's
 * joint of the same role and written in the target's local frames and Euler orders, each
 * frame's angles nearest the previous frame's; target joints without a role keep their rest
 * values; the root's translation is scaled by the ratio of leg lengths. With roles on both
 * sides, a clip moved onto a skeleton and back has its pelvis and leg rotations again (the
 * tools read a walk on another skeleton in the model's own joint frames this way).
 * out: a clip on a copy of target, with the clip's frame count and frame time.
 * Errors, naming the skeleton and the joint in *err: those of sw_roles_find and the rest-pose
 * and channel checks of sw_retarget_model, for either skeleton; SW_ERROR_INVALID_ARGUMENT (NULL,
 * a malformed clip or skeleton); SW_ERROR_OUT_OF_MEMORY. Allocates *out (sw_bvh_free); on
 * failure *out is zeroed.
 */
sw_result sw_retarget_clip(const sw_bvh *clip, const sw_skeleton *target, const sw_retarget_clip_options *options,
                           sw_bvh *out, sw_error *err);

/* The model's skeleton as an sw_skeleton (sw_skeleton_free). Errors: SW_ERROR_INVALID_ARGUMENT
 * (NULL), SW_ERROR_OUT_OF_MEMORY. */
sw_result sw_model_skeleton(const sw_model *model, sw_skeleton *out);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_RETARGET_H */
