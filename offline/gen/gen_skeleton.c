/* The standard character of the built-in generator: 21 joints, 66 channels, centimetres,
 * Y up, facing +Z, X to the character's left; zero angles = standing with the legs straight
 * down and the arms hanging at the sides. Every generated person uses these same OFFSETs, as
 * if retargeted onto one character (the paper's setting). */
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/gen.h"
#include "gen/gen_internal.h"

typedef struct joint_def {
    const char *name;
    int parent;
    double offset[3];
    int has_end;
    double end[3];
} joint_def;

/* Lengths: hip joint height 92 cm (thigh 43 + shin 42 + ankle 7), root 96 cm; pelvis to
 * neck 48 cm, head top at about 1.72 m; upper arm 29 cm, forearm 26 cm, hand 18 cm. */
#define H SW__GEN_HIP_HALF_WIDTH
#define D SW__GEN_HIP_DROP
static const joint_def defs[SW__J_COUNT] = {
    {"Hips", -1, {0, 0, 0}, 0, {0, 0, 0}},
    {"Spine", SW__J_HIPS, {0, 8, 0}, 0, {0, 0, 0}},
    {"Chest", SW__J_SPINE, {0, 18, 0}, 0, {0, 0, 0}},
    {"Neck", SW__J_CHEST, {0, 22, 0}, 0, {0, 0, 0}},
    {"Head", SW__J_NECK, {0, 10, 0}, 1, {0, 18, 0}},
    {"LeftShoulder", SW__J_CHEST, {3, 18, 0}, 0, {0, 0, 0}},
    {"LeftArm", SW__J_LSHOULDER, {15, 0, 0}, 0, {0, 0, 0}},
    {"LeftForeArm", SW__J_LARM, {0, -29, 0}, 0, {0, 0, 0}},
    {"LeftHand", SW__J_LFOREARM, {0, -26, 0}, 1, {0, -18, 0}},
    {"RightShoulder", SW__J_CHEST, {-3, 18, 0}, 0, {0, 0, 0}},
    {"RightArm", SW__J_RSHOULDER, {-15, 0, 0}, 0, {0, 0, 0}},
    {"RightForeArm", SW__J_RARM, {0, -29, 0}, 0, {0, 0, 0}},
    {"RightHand", SW__J_RFOREARM, {0, -26, 0}, 1, {0, -18, 0}},
    {"LeftUpLeg", SW__J_HIPS, {H, -D, 0}, 0, {0, 0, 0}},
    {"LeftLeg", SW__J_LUPLEG, {0, -SW__GEN_THIGH, 0}, 0, {0, 0, 0}},
    {"LeftFoot", SW__J_LLEG, {0, -SW__GEN_SHIN, 0}, 0, {0, 0, 0}},
    {"LeftToe", SW__J_LFOOT, {0, SW__GEN_TOE_UP - SW__GEN_ANKLE_HEIGHT, SW__GEN_TOE_FORWARD}, 1,
     {0, -SW__GEN_TOE_UP, SW__GEN_TOE_TIP}},
    {"RightUpLeg", SW__J_HIPS, {-H, -D, 0}, 0, {0, 0, 0}},
    {"RightLeg", SW__J_RUPLEG, {0, -SW__GEN_THIGH, 0}, 0, {0, 0, 0}},
    {"RightFoot", SW__J_RLEG, {0, -SW__GEN_SHIN, 0}, 0, {0, 0, 0}},
    {"RightToe", SW__J_RFOOT, {0, SW__GEN_TOE_UP - SW__GEN_ANKLE_HEIGHT, SW__GEN_TOE_FORWARD}, 1,
     {0, -SW__GEN_TOE_UP, SW__GEN_TOE_TIP}},
};
#undef H
#undef D

sw_result sw_gen_standard_skeleton(sw_skeleton *out) {
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    out->joints = calloc(SW__J_COUNT, sizeof *out->joints);
    if (!out->joints) return SW_ERROR_OUT_OF_MEMORY;
    int channel = 0;
    for (int i = 0; i < SW__J_COUNT; i++) {
        sw_joint *j = &out->joints[i];
        strcpy(j->name, defs[i].name); /* all names are far shorter than SW_NAME_MAX */
        j->parent = defs[i].parent;
        memcpy(j->offset, defs[i].offset, sizeof j->offset);
        j->has_end_site = defs[i].has_end;
        memcpy(j->end_site, defs[i].end, sizeof j->end_site);
        j->first_channel = channel;
        int n = 0;
        if (i == SW__J_HIPS) { /* the paper's layout: position first, then Z X Y */
            j->channels[n++] = SW_CHANNEL_XPOSITION;
            j->channels[n++] = SW_CHANNEL_YPOSITION;
            j->channels[n++] = SW_CHANNEL_ZPOSITION;
        }
        j->channels[n++] = SW_CHANNEL_ZROTATION;
        j->channels[n++] = SW_CHANNEL_XROTATION;
        j->channels[n++] = SW_CHANNEL_YROTATION;
        j->channel_count = n;
        channel += n;
    }
    out->joint_count = SW__J_COUNT;
    out->channel_count = channel; /* 6 + 20 * 3 = 66 */
    return SW_OK;
}
