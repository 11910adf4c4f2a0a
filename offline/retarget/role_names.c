/* Joint roles by name: the naming conventions of the common rigs, and the one that fits a
 * skeleton best (docs/retarget.md, "Roles"). */
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/retarget.h"
#include "io/error_internal.h"
#include "retarget/retarget_internal.h"

static const char *const role_names[SW_ROLE_COUNT + 1] = {
    "pelvis",         "chest",           "neck",          "head",           "left_shoulder",  "left_upper_arm",
    "left_forearm",   "left_hand",       "right_shoulder", "right_upper_arm", "right_forearm", "right_hand",
    "left_thigh",     "left_shin",       "left_foot",     "left_toe",       "right_thigh",    "right_shin",
    "right_foot",     "right_toe",       "spine"};

const char *sw_role_name(sw_role role) {
    return (unsigned)role <= SW_ROLE_COUNT ? role_names[role] : "?";
}

int sw_role_from_name(const char *name, sw_role *out) {
    for (int r = 0; name && r <= SW_ROLE_COUNT; r++)
        if (strcmp(name, role_names[r]) == 0) {
            if (out) *out = (sw_role)r;
            return 1;
        }
    return 0;
}

const char *sw_role_source_name(sw_role_source source) {
    static const char *const names[] = {"absent", "name", "topology", "map"};
    return (unsigned)source <= SW_ROLE_BY_MAP ? names[source] : "?";
}

/* ------------------------------------------------------------------------------------------
 * Normalised names: "mixamorig:LeftUpLeg" -> "leftupleg", "Bip01_L_Thigh" -> "lthigh",
 * "DEF-thigh.L" -> "thighl", "thigh_l" -> "thighl"
 * ---------------------------------------------------------------------------------------- */

static int prefix_is(const char *s, const char *prefix) {
    size_t n = strlen(prefix);
    for (size_t i = 0; i < n; i++)
        if (tolower((unsigned char)s[i]) != prefix[i]) return 0;
    return 1;
}

static int is_separator(char c) { return c == '_' || c == '-' || c == '.' || c == ' '; }

void sw__role_name_key(const char *name, char *out, size_t size) {
    const char *s = strrchr(name, ':');
    s = s ? s + 1 : name;
    if (prefix_is(s, "def-")) s += 4;
    if (prefix_is(s, "mixamorig")) {
        s += 9;
        while (isdigit((unsigned char)*s)) s++;
    }
    if (prefix_is(s, "bip001") && is_separator(s[6])) s += 7;
    else if (prefix_is(s, "bip01") && is_separator(s[5])) s += 6;
    size_t n = 0;
    for (; *s && n + 1 < size; s++)
        if (!is_separator(*s)) out[n++] = (char)tolower((unsigned char)*s);
    out[n] = '\0';
}

/* ------------------------------------------------------------------------------------------
 * The conventions: each role's spellings, most specific first. The chest and the spine are
 * found from the hierarchy (the joint the neck and the arms share), whatever the names.
 * ---------------------------------------------------------------------------------------- */

#define SPELLINGS 3
typedef struct convention {
    const char *name;
    const char *spellings[SW_ROLE_COUNT][SPELLINGS];
} convention;

static const convention conventions[] = {
    {"Mixamo / built-in",
     {[SW_ROLE_PELVIS] = {"Hips"},
      [SW_ROLE_NECK] = {"Neck"},
      [SW_ROLE_HEAD] = {"Head"},
      [SW_ROLE_LEFT_SHOULDER] = {"LeftShoulder"},
      [SW_ROLE_LEFT_UPPER_ARM] = {"LeftArm"},
      [SW_ROLE_LEFT_FOREARM] = {"LeftForeArm"},
      [SW_ROLE_LEFT_HAND] = {"LeftHand"},
      [SW_ROLE_RIGHT_SHOULDER] = {"RightShoulder"},
      [SW_ROLE_RIGHT_UPPER_ARM] = {"RightArm"},
      [SW_ROLE_RIGHT_FOREARM] = {"RightForeArm"},
      [SW_ROLE_RIGHT_HAND] = {"RightHand"},
      [SW_ROLE_LEFT_THIGH] = {"LeftUpLeg"},
      [SW_ROLE_LEFT_SHIN] = {"LeftLeg"},
      [SW_ROLE_LEFT_FOOT] = {"LeftFoot"},
      [SW_ROLE_LEFT_TOE] = {"LeftToeBase", "LeftToe"},
      [SW_ROLE_RIGHT_THIGH] = {"RightUpLeg"},
      [SW_ROLE_RIGHT_SHIN] = {"RightLeg"},
      [SW_ROLE_RIGHT_FOOT] = {"RightFoot"},
      [SW_ROLE_RIGHT_TOE] = {"RightToeBase", "RightToe"}}},
    {"CMU Daz",
     {[SW_ROLE_PELVIS] = {"hip"},
      [SW_ROLE_NECK] = {"neck"},
      [SW_ROLE_HEAD] = {"head"},
      [SW_ROLE_LEFT_SHOULDER] = {"lCollar"},
      [SW_ROLE_LEFT_UPPER_ARM] = {"lShldr"},
      [SW_ROLE_LEFT_FOREARM] = {"lForeArm"},
      [SW_ROLE_LEFT_HAND] = {"lHand"},
      [SW_ROLE_RIGHT_SHOULDER] = {"rCollar"},
      [SW_ROLE_RIGHT_UPPER_ARM] = {"rShldr"},
      [SW_ROLE_RIGHT_FOREARM] = {"rForeArm"},
      [SW_ROLE_RIGHT_HAND] = {"rHand"},
      [SW_ROLE_LEFT_THIGH] = {"lThigh"},
      [SW_ROLE_LEFT_SHIN] = {"lShin"},
      [SW_ROLE_LEFT_FOOT] = {"lFoot"},
      [SW_ROLE_LEFT_TOE] = {"lToe"},
      [SW_ROLE_RIGHT_THIGH] = {"rThigh"},
      [SW_ROLE_RIGHT_SHIN] = {"rShin"},
      [SW_ROLE_RIGHT_FOOT] = {"rFoot"},
      [SW_ROLE_RIGHT_TOE] = {"rToe"}}},
    {"3ds Max (CMU)",
     {[SW_ROLE_PELVIS] = {"Hips"},
      [SW_ROLE_NECK] = {"Neck"},
      [SW_ROLE_HEAD] = {"Head"},
      [SW_ROLE_LEFT_SHOULDER] = {"LeftCollar"},
      [SW_ROLE_LEFT_UPPER_ARM] = {"LeftShoulder"},
      [SW_ROLE_LEFT_FOREARM] = {"LeftElbow"},
      [SW_ROLE_LEFT_HAND] = {"LeftWrist"},
      [SW_ROLE_RIGHT_SHOULDER] = {"RightCollar"},
      [SW_ROLE_RIGHT_UPPER_ARM] = {"RightShoulder"},
      [SW_ROLE_RIGHT_FOREARM] = {"RightElbow"},
      [SW_ROLE_RIGHT_HAND] = {"RightWrist"},
      [SW_ROLE_LEFT_THIGH] = {"LeftHip"},
      [SW_ROLE_LEFT_SHIN] = {"LeftKnee"},
      [SW_ROLE_LEFT_FOOT] = {"LeftAnkle"},
      [SW_ROLE_LEFT_TOE] = {"LeftToe"},
      [SW_ROLE_RIGHT_THIGH] = {"RightHip"},
      [SW_ROLE_RIGHT_SHIN] = {"RightKnee"},
      [SW_ROLE_RIGHT_FOOT] = {"RightAnkle"},
      [SW_ROLE_RIGHT_TOE] = {"RightToe"}}},
    {"3ds Max biped",
     {[SW_ROLE_PELVIS] = {"Pelvis"},
      [SW_ROLE_NECK] = {"Neck"},
      [SW_ROLE_HEAD] = {"Head"},
      [SW_ROLE_LEFT_SHOULDER] = {"L_Clavicle"},
      [SW_ROLE_LEFT_UPPER_ARM] = {"L_UpperArm"},
      [SW_ROLE_LEFT_FOREARM] = {"L_Forearm"},
      [SW_ROLE_LEFT_HAND] = {"L_Hand"},
      [SW_ROLE_RIGHT_SHOULDER] = {"R_Clavicle"},
      [SW_ROLE_RIGHT_UPPER_ARM] = {"R_UpperArm"},
      [SW_ROLE_RIGHT_FOREARM] = {"R_Forearm"},
      [SW_ROLE_RIGHT_HAND] = {"R_Hand"},
      [SW_ROLE_LEFT_THIGH] = {"L_Thigh"},
      [SW_ROLE_LEFT_SHIN] = {"L_Calf"},
      [SW_ROLE_LEFT_FOOT] = {"L_Foot"},
      [SW_ROLE_LEFT_TOE] = {"L_Toe0"},
      [SW_ROLE_RIGHT_THIGH] = {"R_Thigh"},
      [SW_ROLE_RIGHT_SHIN] = {"R_Calf"},
      [SW_ROLE_RIGHT_FOOT] = {"R_Foot"},
      [SW_ROLE_RIGHT_TOE] = {"R_Toe0"}}},
    {"UE mannequin",
     {[SW_ROLE_PELVIS] = {"pelvis"},
      [SW_ROLE_NECK] = {"neck_01"},
      [SW_ROLE_HEAD] = {"head"},
      [SW_ROLE_LEFT_SHOULDER] = {"clavicle_l"},
      [SW_ROLE_LEFT_UPPER_ARM] = {"upperarm_l"},
      [SW_ROLE_LEFT_FOREARM] = {"lowerarm_l"},
      [SW_ROLE_LEFT_HAND] = {"hand_l"},
      [SW_ROLE_RIGHT_SHOULDER] = {"clavicle_r"},
      [SW_ROLE_RIGHT_UPPER_ARM] = {"upperarm_r"},
      [SW_ROLE_RIGHT_FOREARM] = {"lowerarm_r"},
      [SW_ROLE_RIGHT_HAND] = {"hand_r"},
      [SW_ROLE_LEFT_THIGH] = {"thigh_l"},
      [SW_ROLE_LEFT_SHIN] = {"calf_l"},
      [SW_ROLE_LEFT_FOOT] = {"foot_l"},
      [SW_ROLE_LEFT_TOE] = {"ball_l"},
      [SW_ROLE_RIGHT_THIGH] = {"thigh_r"},
      [SW_ROLE_RIGHT_SHIN] = {"calf_r"},
      [SW_ROLE_RIGHT_FOOT] = {"foot_r"},
      [SW_ROLE_RIGHT_TOE] = {"ball_r"}}},
    {"Blender Rigify",
     {[SW_ROLE_PELVIS] = {"spine", "hips"},
      [SW_ROLE_NECK] = {"spine.004", "neck"},
      [SW_ROLE_HEAD] = {"spine.006", "head"},
      [SW_ROLE_LEFT_SHOULDER] = {"shoulder.L"},
      [SW_ROLE_LEFT_UPPER_ARM] = {"upper_arm.L"},
      [SW_ROLE_LEFT_FOREARM] = {"forearm.L"},
      [SW_ROLE_LEFT_HAND] = {"hand.L"},
      [SW_ROLE_RIGHT_SHOULDER] = {"shoulder.R"},
      [SW_ROLE_RIGHT_UPPER_ARM] = {"upper_arm.R"},
      [SW_ROLE_RIGHT_FOREARM] = {"forearm.R"},
      [SW_ROLE_RIGHT_HAND] = {"hand.R"},
      [SW_ROLE_LEFT_THIGH] = {"thigh.L"},
      [SW_ROLE_LEFT_SHIN] = {"shin.L"},
      [SW_ROLE_LEFT_FOOT] = {"foot.L"},
      [SW_ROLE_LEFT_TOE] = {"toe.L"},
      [SW_ROLE_RIGHT_THIGH] = {"thigh.R"},
      [SW_ROLE_RIGHT_SHIN] = {"shin.R"},
      [SW_ROLE_RIGHT_FOOT] = {"foot.R"},
      [SW_ROLE_RIGHT_TOE] = {"toe.R"}}},
};
#define CONVENTION_COUNT ((int)(sizeof conventions / sizeof conventions[0]))

/* The joints whose key equals the key of `spelling`: the first in *first (-1 if none), the
 * second, if any, in *second. */
static void matches(const sw_skeleton *s, char (*keys)[SW_NAME_MAX], const char *spelling, int *first, int *second) {
    char key[SW_NAME_MAX];
    sw__role_name_key(spelling, key, sizeof key);
    *first = *second = -1;
    for (int j = 0; j < s->joint_count; j++) {
        if (strcmp(keys[j], key) != 0) continue;
        if (*first < 0) *first = j;
        else if (*second < 0) *second = j;
    }
}

/* How many roles of convention c some joint's name matches. */
static int score(const sw_skeleton *s, char (*keys)[SW_NAME_MAX], const convention *c) {
    int n = 0;
    for (int r = 0; r < SW_ROLE_COUNT; r++)
        for (int k = 0; k < SPELLINGS && c->spellings[r][k]; k++) {
            int a, b;
            matches(s, keys, c->spellings[r][k], &a, &b);
            if (a >= 0) {
                n++;
                break;
            }
        }
    return n;
}

static int has_role(const sw_roles *roles, int joint) {
    for (int r = 0; r < SW_ROLE_COUNT; r++)
        if (roles->joint[r] == joint) return 1;
    return 0;
}

/* Role r from convention c, if a spelling matches: SW_OK (assigned or not found), or
 * SW_ERROR_INVALID_ARGUMENT for two joints that match one spelling. */
static sw_result take(const sw_skeleton *s, char (*keys)[SW_NAME_MAX], const convention *c, sw_role r,
                      sw_roles *roles, const char *skeleton_name, sw_error *err) {
    for (int k = 0; k < SPELLINGS && c->spellings[r][k]; k++) {
        int a, b;
        matches(s, keys, c->spellings[r][k], &a, &b);
        if (a < 0) continue;
        if (b >= 0) {
            sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, skeleton_name, 0, 0,
                          "two candidates for the role %s: joints %d '%s' and %d '%s' (name one in a map file)",
                          sw_role_name(r), a, s->joints[a].name, b, s->joints[b].name);
            return SW_ERROR_INVALID_ARGUMENT;
        }
        if (has_role(roles, a)) continue; /* taken by a more specific role of this convention */
        roles->joint[r] = a;
        roles->source[r] = SW_ROLE_BY_NAME;
        return SW_OK;
    }
    return SW_OK;
}

sw_result sw__roles_by_name(const sw_skeleton *s, sw_roles *roles, const char *skeleton_name, sw_error *err) {
    char(*keys)[SW_NAME_MAX] = malloc((size_t)s->joint_count * sizeof *keys);
    if (!keys) {
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, skeleton_name, 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    for (int j = 0; j < s->joint_count; j++) sw__role_name_key(s->joints[j].name, keys[j], SW_NAME_MAX);
    int best = -1, best_score = 0;
    for (int c = 0; c < CONVENTION_COUNT; c++) {
        int n = score(s, keys, &conventions[c]);
        if (n > best_score) {
            best = c;
            best_score = n;
        }
    }
    sw_result res = SW_OK;
    if (best >= 0) {
        snprintf(roles->convention, sizeof roles->convention, "%s", conventions[best].name);
        for (int r = 0; res == SW_OK && r < SW_ROLE_COUNT; r++)
            if (roles->source[r] == SW_ROLE_ABSENT && roles->joint[r] < 0)
                res = take(s, keys, &conventions[best], (sw_role)r, roles, skeleton_name, err);
    }
    free(keys);
    return res;
}
