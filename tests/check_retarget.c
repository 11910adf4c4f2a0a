/* The retarget (offline/retarget, docs/retarget.md): roles by name in every convention, by
 * topology and from map files; the bad inputs, each refused with the joint named; a model
 * retargeted onto its own skeleton is the model; the retargeted reference agrees with the
 * generator's own writer of its layouts (code that shares nothing with the retarget); the
 * measured transfer on every layout; synthesis of the real CMU files and of a walk whose joints
 * carry position channels; the tool. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "gen/gen_internal.h"

Suite *sw_retarget_suite(void);

static const double PI = 3.14159265358979323846;

/* ------------------------------------------------------------------------------------------
 * Helpers
 * ---------------------------------------------------------------------------------------- */

/* The standard skeleton with its joints renamed: names[j] for joint j (NULL keeps it). */
static void renamed_standard(const char *const names[SW__J_COUNT], sw_skeleton *out) {
    ck_assert_int_eq(sw_gen_standard_skeleton(out), SW_OK);
    for (int j = 0; j < SW__J_COUNT; j++)
        if (names[j]) snprintf(out->joints[j].name, SW_NAME_MAX, "%s", names[j]);
}

/* Every role but the chest and spine (found from the hierarchy) at the standard joint. */
static const int standard_joint_of_role[SW_ROLE_COUNT] = {
    SW__J_HIPS,      SW__J_CHEST,    SW__J_NECK,      SW__J_HEAD,  SW__J_LSHOULDER, SW__J_LARM,  SW__J_LFOREARM,
    SW__J_LHAND,     SW__J_RSHOULDER, SW__J_RARM,     SW__J_RFOREARM, SW__J_RHAND,  SW__J_LUPLEG, SW__J_LLEG,
    SW__J_LFOOT,     SW__J_LTOE,     SW__J_RUPLEG,    SW__J_RLEG,  SW__J_RFOOT,     SW__J_RTOE};

static void expect_standard_roles(const sw_roles *roles, sw_role_source how) {
    for (int r = 0; r < SW_ROLE_COUNT; r++) {
        ck_assert_msg(roles->joint[r] == standard_joint_of_role[r], "%s: joint %d, expected %d", sw_role_name((sw_role)r),
                      roles->joint[r], standard_joint_of_role[r]);
        if (r != SW_ROLE_CHEST && r != SW_ROLE_PELVIS)
            ck_assert_msg(roles->source[r] == how, "%s found by %s", sw_role_name((sw_role)r), sw_role_source_name(roles->source[r]));
    }
    ck_assert_int_eq(roles->spine_count, 1);
    ck_assert_int_eq(roles->spine[0], SW__J_SPINE);
}

/* The angle in degrees between the rotations of two Euler triples (X, Y, Z angles) of one order. */
static double rotation_angle(const double a_xyz[3], const double b_xyz[3], sw_rotation_order order) {
    double ma[3][3], mb[3][3], trace = 0;
    sw_euler_to_rotation(a_xyz, order, ma);
    sw_euler_to_rotation(b_xyz, order, mb);
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 3; k++) trace += ma[i][k] * mb[i][k];
    return acos(fmax(-1.0, fmin(1.0, (trace - 1.0) / 2.0))) * 180.0 / PI;
}

/* A joint's rotation (X, Y, Z angles) in a frame of channel values. */
static void joint_xyz(const sw_joint *j, const double *row, double out[3]) {
    out[0] = out[1] = out[2] = 0;
    for (int c = 0; c < j->channel_count; c++)
        if (j->channels[c] >= SW_CHANNEL_XROTATION) out[j->channels[c] - SW_CHANNEL_XROTATION] = row[j->first_channel + c];
}

/* Fits the set `gen` describes and writes its model file to path, for the tool. */
static void write_model_file(const sw_gen_desc *gen, const char *path) {
    sw_fit fit;
    sw_model *unused;
    sw_test_fit_model(gen, &fit, &unused);
    sw_model_destroy(unused);
    sw_model_data data;
    sw_fit_model_data(&fit, &data);
    sw_error err;
    ck_assert_msg(sw_model_write_file(&data, path, &err) == SW_OK, "%s", err.message);
    sw_fit_free(&fit);
}

static sw_model *g_model; /* fitted on the standard character: 2 people, 0 and 10 degrees */

static void setup_model(void) {
    sw_gen_desc gen = sw_test_small_set(5);
    sw_test_fit_model(&gen, NULL, &g_model);
}

static void teardown_model(void) { sw_model_destroy(g_model); }

/* ------------------------------------------------------------------------------------------
 * Roles by name, by topology, from a map
 * ---------------------------------------------------------------------------------------- */

START_TEST(roles_of_the_standard_character) {
    sw_skeleton s;
    ck_assert_int_eq(sw_gen_standard_skeleton(&s), SW_OK);
    sw_roles roles;
    sw_error err;
    ck_assert_int_eq(sw_roles_find(&s, NULL, NULL, "standard", &roles, &err), SW_OK);
    expect_standard_roles(&roles, SW_ROLE_BY_NAME);
    ck_assert_str_eq(roles.convention, "Mixamo / built-in");
    sw_skeleton_free(&s);
}
END_TEST

/* The conventions, each as the standard skeleton renamed: every role lands on the same joint. */
static const struct {
    const char *convention;
    const char *names[SW__J_COUNT];
} renamings[] = {
    {"Mixamo / built-in",
     {"mixamorig:Hips", "mixamorig:Spine", "mixamorig:Spine2", "mixamorig:Neck", "mixamorig:Head", "mixamorig:LeftShoulder",
      "mixamorig:LeftArm", "mixamorig:LeftForeArm", "mixamorig:LeftHand", "mixamorig:RightShoulder", "mixamorig:RightArm",
      "mixamorig:RightForeArm", "mixamorig:RightHand", "mixamorig:LeftUpLeg", "mixamorig:LeftLeg", "mixamorig:LeftFoot",
      "mixamorig:LeftToeBase", "mixamorig:RightUpLeg", "mixamorig:RightLeg", "mixamorig:RightFoot", "mixamorig:RightToeBase"}},
    {"CMU Daz",
     {"hip", "abdomen", "chest", "neck", "head", "lCollar", "lShldr", "lForeArm", "lHand", "rCollar", "rShldr", "rForeArm",
      "rHand", "lThigh", "lShin", "lFoot", "lToe", "rThigh", "rShin", "rFoot", "rToe"}},
    {"3ds Max (CMU)",
     {"Hips", "lowerback", "Chest2", "Neck", "Head", "LeftCollar", "LeftShoulder", "LeftElbow", "LeftWrist", "RightCollar",
      "RightShoulder", "RightElbow", "RightWrist", "LeftHip", "LeftKnee", "LeftAnkle", "LeftToe", "RightHip", "RightKnee",
      "RightAnkle", "RightToe"}},
    {"3ds Max biped",
     {"Bip01_Pelvis", "Bip01_Spine", "Bip01_Spine1", "Bip01_Neck", "Bip01_Head", "Bip01_L_Clavicle", "Bip01_L_UpperArm",
      "Bip01_L_Forearm", "Bip01_L_Hand", "Bip01_R_Clavicle", "Bip01_R_UpperArm", "Bip01_R_Forearm", "Bip01_R_Hand",
      "Bip01_L_Thigh", "Bip01_L_Calf", "Bip01_L_Foot", "Bip01_L_Toe0", "Bip01_R_Thigh", "Bip01_R_Calf", "Bip01_R_Foot",
      "Bip01_R_Toe0"}},
    {"UE mannequin",
     {"pelvis", "spine_01", "spine_03", "neck_01", "head", "clavicle_l", "upperarm_l", "lowerarm_l", "hand_l", "clavicle_r",
      "upperarm_r", "lowerarm_r", "hand_r", "thigh_l", "calf_l", "foot_l", "ball_l", "thigh_r", "calf_r", "foot_r", "ball_r"}},
    {"Blender Rigify",
     {"DEF-spine", "DEF-spine.001", "DEF-spine.003", "DEF-spine.004", "DEF-spine.006", "DEF-shoulder.L", "DEF-upper_arm.L",
      "DEF-forearm.L", "DEF-hand.L", "DEF-shoulder.R", "DEF-upper_arm.R", "DEF-forearm.R", "DEF-hand.R", "DEF-thigh.L",
      "DEF-shin.L", "DEF-foot.L", "DEF-toe.L", "DEF-thigh.R", "DEF-shin.R", "DEF-foot.R", "DEF-toe.R"}},
};

START_TEST(roles_by_name_in_every_convention) {
    sw_skeleton s;
    renamed_standard(renamings[_i].names, &s);
    sw_roles roles;
    sw_error err;
    ck_assert_msg(sw_roles_find(&s, NULL, NULL, renamings[_i].convention, &roles, &err) == SW_OK, "%s", err.message);
    ck_assert_str_eq(roles.convention, renamings[_i].convention);
    expect_standard_roles(&roles, SW_ROLE_BY_NAME);
    sw_skeleton_free(&s);
}
END_TEST

/* Names that say nothing: the legs, the head and the arms come from the hierarchy and the rest
 * pose alone, on the same joints. */
START_TEST(roles_by_topology) {
    const char *names[SW__J_COUNT];
    char text[SW__J_COUNT][8];
    for (int j = 0; j < SW__J_COUNT; j++) {
        snprintf(text[j], sizeof text[j], "j%d", j);
        names[j] = text[j];
    }
    sw_skeleton s;
    renamed_standard(names, &s);
    sw_roles roles;
    sw_error err;
    ck_assert_msg(sw_roles_find(&s, NULL, NULL, "anonymous", &roles, &err) == SW_OK, "%s", err.message);
    expect_standard_roles(&roles, SW_ROLE_BY_TOPOLOGY);
    ck_assert_str_eq(roles.convention, "");
    /* the same roles from the map file that names them (the fuzz target's seed too), but the
     * right toe, which it says has none */
    sw_role_map map;
    ck_assert_int_eq(sw_role_map_read_file(SW_TEST_DATA_DIR "/roles/anonymous.map", &map, &err), SW_OK);
    ck_assert_int_eq(map.entry_count, SW_ROLE_COUNT + 1);
    ck_assert_int_eq(sw_roles_find(&s, NULL, &map, "anonymous", &roles, &err), SW_OK);
    for (int r = 0; r < SW_ROLE_COUNT; r++) {
        ck_assert_int_eq(roles.source[r], SW_ROLE_BY_MAP);
        ck_assert_int_eq(roles.joint[r], r == SW_ROLE_RIGHT_TOE ? -1 : standard_joint_of_role[r]);
    }
    ck_assert_int_eq(roles.spine_source, SW_ROLE_BY_MAP);
    sw_role_map_free(&map);
    sw_skeleton_free(&s);
}
END_TEST

/* The real files: 35_01 (CMU Daz, no toes, buttock joints between hip and thighs) and
 * 131_01_max (its LeftShoulder is the upper arm, zero-length hip, back, neck and hand joints). */
START_TEST(roles_of_the_cmu_files) {
    static const struct {
        const char *file;
        const char *joint[SW_ROLE_COUNT];
        const char *spine[3];
    } cases[] = {
        {"35_01",
         {"hip", "chest", "neck", "head", "lCollar", "lShldr", "lForeArm", "lHand", "rCollar", "rShldr", "rForeArm", "rHand",
          "lThigh", "lShin", "lFoot", NULL, "rThigh", "rShin", "rFoot", NULL},
         {"abdomen"}},
        {"131_01_max",
         {"Hips", "Chest2", "Neck", "Head", "LeftCollar", "LeftShoulder", "LeftElbow", "LeftWrist", "RightCollar",
          "RightShoulder", "RightElbow", "RightWrist", "LeftHip", "LeftKnee", "LeftAnkle", "LeftToe", "RightHip", "RightKnee",
          "RightAnkle", "RightToe"},
         {"lowerback", "Chest"}},
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        char path[1024];
        if (!sw_test_cmu_path(cases[c].file, path, sizeof path)) {
            sw_test_skip("roles of the CMU files", "../shared/data/cmu is absent");
            return;
        }
        sw_bvh bvh;
        sw_error err;
        ck_assert_int_eq(sw_bvh_read_file(path, NULL, &bvh, &err), SW_OK);
        sw_roles roles;
        ck_assert_msg(sw_roles_find(&bvh.skeleton, NULL, NULL, path, &roles, &err) == SW_OK, "%s", err.message);
        for (int r = 0; r < SW_ROLE_COUNT; r++) {
            const char *want = cases[c].joint[r];
            int j = roles.joint[r];
            if (!want) ck_assert_msg(j < 0, "%s: %s should be absent", cases[c].file, sw_role_name((sw_role)r));
            else ck_assert_msg(j >= 0 && strcmp(bvh.skeleton.joints[j].name, want) == 0, "%s: %s is '%s', expected '%s'",
                               cases[c].file, sw_role_name((sw_role)r), j >= 0 ? bvh.skeleton.joints[j].name : "-", want);
        }
        int n = 0;
        while (n < 3 && cases[c].spine[n]) n++;
        ck_assert_int_eq(roles.spine_count, n);
        for (int i = 0; i < n; i++) ck_assert_str_eq(bvh.skeleton.joints[roles.spine[i]].name, cases[c].spine[i]);
        sw_bvh_free(&bvh);
    }
}
END_TEST

static sw_result map_from(const char *text, sw_role_map *map, sw_error *err) {
    return sw_role_map_read_memory(text, strlen(text), "roles.map", map, err);
}

START_TEST(map_file_overrides_and_says_none) {
    sw_role_map map;
    sw_error err;
    const char *text = "# my rig\r\nleft_toe -\r\n\tright_toe  RightToe # the same\nspine Spine\n\n";
    ck_assert_int_eq(map_from(text, &map, &err), SW_OK);
    ck_assert_int_eq(map.entry_count, 3);
    ck_assert_int_eq(map.entries[0].role, SW_ROLE_LEFT_TOE);
    ck_assert_int_eq(map.entries[0].joint_count, 0);
    ck_assert_int_eq(map.entries[1].line, 3);
    ck_assert_str_eq(map.entries[1].joints[0], "RightToe");
    ck_assert_int_eq(map.entries[2].role, SW_ROLE_COUNT);
    sw_skeleton s;
    ck_assert_int_eq(sw_gen_standard_skeleton(&s), SW_OK);
    sw_roles roles;
    ck_assert_int_eq(sw_roles_find(&s, NULL, &map, "standard", &roles, &err), SW_OK);
    ck_assert_int_eq(roles.joint[SW_ROLE_LEFT_TOE], -1);
    ck_assert_int_eq(roles.source[SW_ROLE_LEFT_TOE], SW_ROLE_BY_MAP);
    ck_assert_int_eq(roles.joint[SW_ROLE_RIGHT_TOE], SW__J_RTOE);
    ck_assert_int_eq(roles.source[SW_ROLE_RIGHT_TOE], SW_ROLE_BY_MAP);
    ck_assert_int_eq(roles.spine_source, SW_ROLE_BY_MAP);
    sw_role_map_free(&map);
    /* a map that names a joint the skeleton lacks: the joint, the file and the line */
    ck_assert_int_eq(map_from("pelvis Hips\nleft_foot LeftAnkle\n", &map, &err), SW_OK);
    ck_assert_int_eq(sw_roles_find(&s, NULL, &map, "standard", &roles, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_str_eq(err.file, "roles.map");
    ck_assert_int_eq(err.line, 2);
    ck_assert_msg(strstr(err.message, "no joint named 'LeftAnkle' in standard (the role left_foot)"), "%s", err.message);
    sw_role_map_free(&map);
    /* a map that gives one joint two roles */
    ck_assert_int_eq(map_from("left_toe LeftFoot\n", &map, &err), SW_OK);
    ck_assert_int_eq(sw_roles_find(&s, NULL, &map, "standard", &roles, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_msg(strstr(err.message, "the joint 'LeftFoot' has two roles"), "%s", err.message);
    sw_role_map_free(&map);
    sw_skeleton_free(&s);
}
END_TEST

/* Every malformed line kind: its code, line and column. */
static const struct {
    const char *text;
    sw_result result;
    int line, column;
    const char *message;
} bad_maps[] = {
    {"pelvis Hips\nelbow LeftForeArm\n", SW_ERROR_SYNTAX, 2, 1, "unknown role 'elbow'"},
    {"pelvis Hips\n  pelvis Hips\n", SW_ERROR_SYNTAX, 2, 3, "the role pelvis is given twice (first on line 1)"},
    {"head\n", SW_ERROR_SYNTAX, 1, 5, "the role head has no joint"},
    {"head Head Neck\n", SW_ERROR_SYNTAX, 1, 11, "too many joints for the role head"},
    {"head - Head\n", SW_ERROR_SYNTAX, 1, 8, "too many joints for the role head"},
    {"spine a b c d e f g h i j k l m n o p q\n", SW_ERROR_SYNTAX, 1, 39, "too many joints for the role spine"},
    {"head aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\n", SW_ERROR_SYNTAX, 1, 6, "a name of 64 characters"},
    {"head Head\x01\n", SW_ERROR_BINARY_DATA, 1, 10, "byte 0x01 is not text"},
    {"pelvis Hips\n\0", SW_ERROR_BINARY_DATA, 2, 1, "byte 0x00 is not text"},
};

START_TEST(bad_map_files) {
    sw_role_map map;
    sw_error err;
    size_t size = strlen(bad_maps[_i].text);
    if (bad_maps[_i].result == SW_ERROR_BINARY_DATA && strstr(bad_maps[_i].message, "0x00")) size += 1;
    ck_assert_int_eq(sw_role_map_read_memory(bad_maps[_i].text, size, "bad.map", &map, &err), bad_maps[_i].result);
    ck_assert_int_eq(err.line, bad_maps[_i].line);
    ck_assert_int_eq(err.column, bad_maps[_i].column);
    ck_assert_msg(strstr(err.message, bad_maps[_i].message), "%s", err.message);
    ck_assert_ptr_null(map.entries);
    sw_role_map_free(&map);
}
END_TEST

START_TEST(map_file_too_large_and_missing) {
    size_t size = 64 * 1024 + 1;
    char *text = malloc(size);
    ck_assert_ptr_nonnull(text);
    memset(text, '#', size);
    sw_role_map map;
    sw_error err;
    ck_assert_int_eq(sw_role_map_read_memory(text, size, "big.map", &map, &err), SW_ERROR_FILE_TOO_LARGE);
    free(text);
    ck_assert_int_eq(sw_role_map_read_file("/nonexistent/roles.map", &map, &err), SW_ERROR_IO);
    ck_assert_str_eq(err.file, "/nonexistent/roles.map");
}
END_TEST

/* ------------------------------------------------------------------------------------------
 * Bad skeletons and rest poses: refused, the joint named, never a crash
 * ---------------------------------------------------------------------------------------- */

static sw_result retarget_onto(const sw_skeleton *s, const double *rest, sw_error *err) {
    sw_retarget rt;
    sw_retarget_options o = {0};
    o.character_rest = rest;
    o.character_name = "character";
    sw_result r = sw_retarget_model(g_model, s, &o, &rt, err);
    if (r == SW_OK) sw_retarget_free(&rt);
    else ck_assert_ptr_null(rt.reference);
    return r;
}

START_TEST(no_legs) {
    /* the standard character's upper body alone */
    sw_skeleton s;
    ck_assert_int_eq(sw_gen_standard_skeleton(&s), SW_OK);
    s.joint_count = SW__J_LUPLEG;
    s.channel_count = s.joints[SW__J_LUPLEG].first_channel;
    sw_error err;
    ck_assert_int_eq(retarget_onto(&s, NULL, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_str_eq(err.file, "character");
    ck_assert_msg(strstr(err.message, "no legs found: the skeleton has no left_thigh"), "%s", err.message);
    s.joint_count = SW__J_COUNT;
    sw_skeleton_free(&s);
}
END_TEST

START_TEST(two_candidates_for_a_role) {
    /* by name: the toe renamed to another spelling of the foot */
    sw_skeleton s;
    ck_assert_int_eq(sw_gen_standard_skeleton(&s), SW_OK);
    snprintf(s.joints[SW__J_LTOE].name, SW_NAME_MAX, "rig:leftfoot");
    sw_error err;
    ck_assert_int_eq(retarget_onto(&s, NULL, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_msg(strstr(err.message, "two candidates for the role left_foot: joints 15 'LeftFoot' and 16 'rig:leftfoot'"), "%s",
                  err.message);
    sw_skeleton_free(&s);
    /* by topology: nameless, with a third leg copied under the pelvis */
    const char *names[SW__J_COUNT];
    char text[SW__J_COUNT][8];
    for (int j = 0; j < SW__J_COUNT; j++) {
        snprintf(text[j], sizeof text[j], "j%d", j);
        names[j] = text[j];
    }
    sw_skeleton base;
    renamed_standard(names, &base);
    sw_skeleton three = {0};
    three.joint_count = SW__J_COUNT + 4;
    three.joints = calloc((size_t)three.joint_count, sizeof *three.joints);
    ck_assert_ptr_nonnull(three.joints);
    memcpy(three.joints, base.joints, SW__J_COUNT * sizeof *base.joints);
    for (int k = 0; k < 4; k++) {
        sw_joint *j = &three.joints[SW__J_COUNT + k];
        *j = base.joints[SW__J_LUPLEG + k];
        snprintf(j->name, SW_NAME_MAX, "extra%d", k);
        j->parent = k == 0 ? SW__J_HIPS : SW__J_COUNT + k - 1;
        if (k == 0) j->offset[2] = -12; /* behind the pelvis */
        j->first_channel = base.channel_count + 3 * k;
    }
    three.channel_count = base.channel_count + 12;
    ck_assert_int_eq(retarget_onto(&three, NULL, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_msg(strstr(err.message, "more than two leg chains hang below 'j0' ('j13', 'j17', 'extra0')"), "%s", err.message);
    sw_skeleton_free(&three);
    sw_skeleton_free(&base);
}
END_TEST

START_TEST(zero_length_bone) {
    sw_skeleton s;
    ck_assert_int_eq(sw_gen_standard_skeleton(&s), SW_OK);
    memset(s.joints[SW__J_RLEG].offset, 0, sizeof s.joints[SW__J_RLEG].offset); /* the knee on the hip */
    sw_error err;
    ck_assert_int_eq(retarget_onto(&s, NULL, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_msg(strstr(err.message, "zero-length bone in the rest pose: the right_thigh 'RightUpLeg'"), "%s", err.message);
    sw_skeleton_free(&s);
}
END_TEST

/* The Mixamo-like layout's zero pose is no posture (every local Y along its bone): its rest
 * pose is frame 0. Without it the thigh points up and the retarget says so; with it, it works. */
START_TEST(rest_pose_must_stand) {
    sw_gen_desc gen = sw_test_small_set(7);
    gen.skeleton = "mixamo";
    gen.duration_s = 2;
    sw_bvh walk;
    ck_assert_int_eq(sw_gen_walk(&gen, 0, 0.0, &walk, NULL), SW_OK);
    sw_error err;
    ck_assert_int_eq(retarget_onto(&walk.skeleton, NULL, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_msg(strstr(err.message, "the rest pose is not a standing pose: the left_shoulder 'mixamorig:LeftShoulder'"), "%s",
                  err.message);
    ck_assert_msg(strstr(err.message, "(--rest-frame)"), "%s", err.message);
    ck_assert_int_eq(retarget_onto(&walk.skeleton, walk.values, &err), SW_OK);
    /* a rest pose with a value that is not finite */
    double *rest = malloc((size_t)walk.skeleton.channel_count * sizeof *rest);
    ck_assert_ptr_nonnull(rest);
    memcpy(rest, walk.values, (size_t)walk.skeleton.channel_count * sizeof *rest);
    rest[7] = NAN;
    ck_assert_int_eq(retarget_onto(&walk.skeleton, rest, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_msg(strstr(err.message, "not finite"), "%s", err.message);
    free(rest);
    sw_bvh_free(&walk);
}
END_TEST

START_TEST(role_joint_needs_three_rotations) {
    sw_skeleton s;
    ck_assert_int_eq(sw_gen_standard_skeleton(&s), SW_OK);
    /* the left knee with an X rotation only: every later channel moves down by two */
    sw_joint *knee = &s.joints[SW__J_LLEG];
    knee->channels[0] = SW_CHANNEL_XROTATION;
    knee->channel_count = 1;
    for (int j = SW__J_LLEG + 1; j < s.joint_count; j++) s.joints[j].first_channel -= 2;
    s.channel_count -= 2;
    ck_assert(sw_skeleton_valid(&s));
    sw_error err;
    ck_assert_int_eq(retarget_onto(&s, NULL, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_msg(strstr(err.message, "the left_shin 'LeftLeg' needs three rotation channels"), "%s", err.message);
    sw_skeleton_free(&s);
}
END_TEST

START_TEST(left_and_right_exchanged) {
    static const char *const names[SW__J_COUNT] = {
        [SW__J_LSHOULDER] = "RightShoulder", [SW__J_LARM] = "RightArm",     [SW__J_LFOREARM] = "RightForeArm",
        [SW__J_LHAND] = "RightHand",         [SW__J_RSHOULDER] = "LeftShoulder", [SW__J_RARM] = "LeftArm",
        [SW__J_RFOREARM] = "LeftForeArm",    [SW__J_RHAND] = "LeftHand",     [SW__J_LUPLEG] = "RightUpLeg",
        [SW__J_LLEG] = "RightLeg",           [SW__J_LFOOT] = "RightFoot",    [SW__J_LTOE] = "RightToe",
        [SW__J_RUPLEG] = "LeftUpLeg",        [SW__J_RLEG] = "LeftLeg",       [SW__J_RFOOT] = "LeftFoot",
        [SW__J_RTOE] = "LeftToe"};
    sw_skeleton s;
    renamed_standard(names, &s);
    sw_error err;
    ck_assert_int_eq(retarget_onto(&s, NULL, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_msg(strstr(err.message, "the left_foot 'LeftFoot' points backward in the rest pose (are left and right exchanged?)"),
                  "%s", err.message);
    sw_skeleton_free(&s);
}
END_TEST

START_TEST(root_needs_six_channels) {
    sw_skeleton s;
    ck_assert_int_eq(sw_gen_standard_skeleton(&s), SW_OK);
    s.joints[0].channels[0] = SW_CHANNEL_ZPOSITION; /* two Z positions, no X */
    sw_error err;
    ck_assert_int_eq(retarget_onto(&s, NULL, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_msg(strstr(err.message, "the root 'Hips' needs one position and one rotation channel of each axis"), "%s", err.message);
    sw_skeleton_free(&s);
    sw_retarget rt;
    ck_assert_int_eq(sw_retarget_model(NULL, &s, NULL, &rt, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_retarget_model(g_model, NULL, NULL, &rt, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_retarget_model(g_model, &s, NULL, NULL, &err), SW_ERROR_INVALID_ARGUMENT);
}
END_TEST

/* ------------------------------------------------------------------------------------------
 * What the retarget makes
 * ---------------------------------------------------------------------------------------- */

/* Onto its own skeleton a model comes back as itself: the same reference and difference vector
 * (to the float rounding of the file the model was loaded from, plus the Euler round trip, far
 * below 1e-4 degree; the difference vector as both models' loaders close it at its seam), the
 * same weights, and ranges that hold the model's own. */
START_TEST(onto_its_own_skeleton_the_model_is_itself) {
    sw_skeleton s;
    ck_assert_int_eq(sw_model_skeleton(g_model, &s), SW_OK);
    sw_retarget rt;
    sw_error err;
    ck_assert_int_eq(sw_retarget_model(g_model, &s, NULL, &rt, &err), SW_OK);
    ck_assert_double_eq_tol(rt.leg_scale, 1.0, 1e-12);
    sw_model_info info;
    sw_model_get_info(g_model, &info);
    const int M = info.frame_count, C = info.channel_count;
    const float *ref = sw_model_reference(g_model), *D = sw_model_direction(g_model, 0), *w = sw_model_weights(g_model);
    const float *ranges = sw_model_channel_ranges(g_model);
    sw_model *looped;
    ck_assert_int_eq(sw_model_from_data(&rt.data, NULL, &looped, &err), SW_OK);
    const float *D_back = sw_model_direction(looped, 0);
    for (int i = 0; i < M * C; i++) {
        ck_assert_double_eq_tol(rt.reference[i], ref[i], 1e-9);
        ck_assert_double_eq_tol(D_back[i], D[i], 1e-4);
    }
    sw_model_destroy(looped);
    for (int c = 0; c < C; c++) {
        ck_assert_double_eq(rt.weights[c], w[c]);
        ck_assert(rt.ranges[2 * c] <= ranges[2 * c] + 1e-4 && rt.ranges[2 * c + 1] >= ranges[2 * c + 1] - 1e-4);
    }
    sw_retarget_free(&rt);
    sw_skeleton_free(&s);
}
END_TEST

/* The generator writes its layouts with code of its own (segment correspondences and the
 * layouts' stated rest turns, gen_variant.c). The model's reference cycle written that way
 * and the retargeted reference agree on the pelvis and every leg joint to rounding: two
 * computations that share nothing but the forward kinematics and the Euler decomposition. */
START_TEST(retarget_agrees_with_the_generators_layouts) {
    static const sw_role legs[] = {SW_ROLE_PELVIS,     SW_ROLE_LEFT_THIGH,  SW_ROLE_LEFT_SHIN,  SW_ROLE_LEFT_FOOT,
                                   SW_ROLE_LEFT_TOE,   SW_ROLE_RIGHT_THIGH, SW_ROLE_RIGHT_SHIN, SW_ROLE_RIGHT_FOOT,
                                   SW_ROLE_RIGHT_TOE};
    sw_model_info info;
    sw_model_get_info(g_model, &info);
    const int M = info.frame_count, C = info.channel_count;
    sw_skeleton standard;
    ck_assert_int_eq(sw_gen_standard_skeleton(&standard), SW_OK);
    sw_bvh reference;
    ck_assert_int_eq(sw_bvh_create(&standard, M, 1.0 / 120, &reference), SW_OK);
    const float *ref = sw_model_reference(g_model);
    for (int i = 0; i < M * C; i++) reference.values[i] = ref[i];
    for (int v = 1; sw_gen_skeleton_name(v); v++) {
        sw_bvh layout;
        int first = 0;
        ck_assert_int_eq(sw__gen_on_variant(v, &reference, &layout, &first), SW_OK);
        sw_retarget_options o = {0};
        o.character_rest = first ? layout.values : NULL; /* frame 0: the rest pose */
        sw_retarget rt;
        sw_error err;
        ck_assert_msg(sw_retarget_model(g_model, &layout.skeleton, &o, &rt, &err) == SW_OK, "%s", err.message);
        const sw_skeleton *s = &layout.skeleton;
        const int C2 = s->channel_count;
        int compared = 0;
        for (size_t k = 0; k < sizeof legs / sizeof legs[0]; k++) {
            int j = rt.character_roles.joint[legs[k]];
            if (j < 0) continue;
            sw_rotation_order order;
            ck_assert(sw_joint_rotation_order(&s->joints[j], &order));
            for (int m = 0; m < M; m++) {
                double a[3], b[3];
                joint_xyz(&s->joints[j], rt.reference + (size_t)m * (size_t)C2, a);
                joint_xyz(&s->joints[j], layout.values + (size_t)(m + first) * (size_t)C2, b);
                double angle = rotation_angle(a, b, order);
                ck_assert_msg(angle < 1e-5, "%s: %s frame %d differs by %g degrees", sw_gen_skeleton_name(v),
                              sw_role_name(legs[k]), m, angle);
            }
            compared++;
        }
        ck_assert_int_ge(compared, 7); /* CMU's layout has no toes */
        /* the fit's alignment goes along, on the layout's feet: binding repeats the fit there */
        sw_model_alignment own, moved;
        ck_assert_int_eq(sw_model_get_alignment(g_model, &own), SW_OK);
        ck_assert_int_gt(own.right_foot, 0);
        sw_model *back;
        ck_assert_msg(sw_model_from_data(&rt.data, NULL, &back, &err) == SW_OK, "%s", err.message);
        ck_assert_int_eq(sw_model_get_alignment(back, &moved), SW_OK);
        ck_assert_int_eq(moved.method, own.method);
        ck_assert_int_eq(moved.has_gait_events, own.has_gait_events);
        ck_assert_int_eq(moved.right_foot, rt.character_roles.joint[SW_ROLE_RIGHT_FOOT]);
        ck_assert_int_eq(moved.left_foot, rt.character_roles.joint[SW_ROLE_LEFT_FOOT]);
        ck_assert_float_eq(moved.reference_events.left_heel_strike, own.reference_events.left_heel_strike);
        ck_assert_float_eq(moved.reference_events.right_toe_off, own.reference_events.right_toe_off);
        ck_assert_double_eq(moved.events_band, own.events_band);
        sw_model_destroy(back);
        sw_retarget_free(&rt);
        sw_bvh_free(&layout);
    }
    sw_bvh_free(&reference);
    sw_skeleton_free(&standard);
}
END_TEST

static const char *const gen_layouts[] = {"cmu", "mixamo", "max"};

/* A walk on each of the generator's layouts moved back onto the standard skeleton
 * (sw_retarget_clip) is the standard walk it was written from: the pelvis and every leg joint
 * the layout has to rounding in every frame (the same two computations as above, the other way
 * round; CMU's layout has no toes, whose standard joints then stay at rest), the root's
 * translation scaled back by the ratio of leg lengths. */
START_TEST(clip_onto_the_standard_skeleton) {
    static const sw_role legs[] = {SW_ROLE_PELVIS,     SW_ROLE_LEFT_THIGH,  SW_ROLE_LEFT_SHIN,  SW_ROLE_LEFT_FOOT,
                                   SW_ROLE_LEFT_TOE,   SW_ROLE_RIGHT_THIGH, SW_ROLE_RIGHT_SHIN, SW_ROLE_RIGHT_FOOT,
                                   SW_ROLE_RIGHT_TOE};
    sw_gen_desc desc = {0};
    desc.duration_s = 2;
    sw_bvh standard;
    ck_assert_int_eq(sw_gen_walk(&desc, 1, -10.0, &standard, NULL), SW_OK);
    const sw_skeleton *ss = &standard.skeleton;
    const int C = ss->channel_count;
    for (int v = 0; v < 3; v++) {
        desc.skeleton = gen_layouts[v];
        sw_bvh layout, back;
        ck_assert_int_eq(sw_gen_walk(&desc, 1, -10.0, &layout, NULL), SW_OK);
        const int first = layout.frame_count - standard.frame_count; /* mixamo's rest frame */
        sw_retarget_clip_options o = {0};
        o.clip_rest = first ? layout.values : NULL;
        o.clip_name = gen_layouts[v];
        sw_error err;
        ck_assert_msg(sw_retarget_clip(&layout, ss, &o, &back, &err) == SW_OK, "%s", err.message);
        ck_assert_int_eq(back.skeleton.joint_count, SW__J_COUNT);
        ck_assert_int_eq(back.frame_count, layout.frame_count);
        ck_assert_double_eq(back.frame_time, layout.frame_time);
        sw_roles roles;
        ck_assert_int_eq(sw_roles_find(&layout.skeleton, o.clip_rest, NULL, gen_layouts[v], &roles, &err), SW_OK);
        double worst = 0, root = 0;
        int compared = 0;
        for (int f = 0; f < standard.frame_count; f++) {
            const double *a = standard.values + (size_t)f * (size_t)C, *b = back.values + (size_t)(f + first) * (size_t)C;
            for (size_t k = 0; k < sizeof legs / sizeof legs[0]; k++) {
                if (roles.joint[legs[k]] < 0) continue;
                const sw_joint *j = &ss->joints[standard_joint_of_role[legs[k]]];
                double x[3], y[3];
                joint_xyz(j, a, x);
                joint_xyz(j, b, y);
                worst = fmax(worst, rotation_angle(x, y, SW_ORDER_ZXY));
                compared += f == 0;
            }
            for (int k = 0; k < 3; k++) root = fmax(root, fabs(a[k] - b[k]));
        }
        /* measured 1.7e-6 degree, the resolution of the angle's acos near 1; a frame written
         * wrongly anywhere is off by degrees */
        ck_assert_int_ge(compared, 7);
        ck_assert_msg(worst < 1e-5, "%s: a leg joint differs by %g degrees", gen_layouts[v], worst);
        /* scaled by the leg ratio there and back: double rounding (measured 1.4e-14 cm) */
        ck_assert_msg(root < 1e-6, "%s: the root differs by %g cm", gen_layouts[v], root);
        sw_bvh_free(&back);
        sw_bvh_free(&layout);
    }
    /* bad input: a target without legs is refused with the reason, nothing kept */
    sw_skeleton upper;
    ck_assert_int_eq(sw_gen_standard_skeleton(&upper), SW_OK);
    upper.joint_count = SW__J_LUPLEG;
    upper.channel_count = upper.joints[SW__J_LUPLEG].first_channel;
    sw_bvh none;
    sw_error err;
    ck_assert_int_eq(sw_retarget_clip(&standard, &upper, NULL, &none, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_str_eq(err.file, "the target skeleton");
    ck_assert_msg(strstr(err.message, "no legs found"), "%s", err.message);
    ck_assert_ptr_null(none.values);
    upper.joint_count = SW__J_COUNT;
    sw_skeleton_free(&upper);
    ck_assert_int_eq(sw_retarget_clip(NULL, ss, NULL, &none, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_retarget_clip(&standard, NULL, NULL, &none, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_retarget_clip(&standard, ss, NULL, NULL, &err), SW_ERROR_INVALID_ARGUMENT);
    sw_bvh_free(&standard);
}
END_TEST

/* The measured transfer on every layout, at a small scale: people 1-4 fit on the standard
 * character (the source model) and natively on the layout; people 5 and 6 are held out; slopes
 * on both sides of level, every walk with its known heel strikes. The retargeted model's leg
 * error must stay within 1.25 times the native fit's (the bar docs/retarget.md sets; the full-size tables in
 * the README show 0.90-1.04 over all slopes), and far below the unchanged walk's. */
START_TEST(measured_transfer_on_every_layout) {
    static const double slopes[] = {-10, 0, 10, 20};
    char dir[256], path[512], train[512], test[512];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    sw_gen_desc gen = {0};
    gen.seed = 3;
    gen.people = 6;
    gen.slope_count = 4;
    gen.slopes_deg = slopes;
    gen.duration_s = 6;
    gen.write_contacts = 1;
    gen.skeleton = gen_layouts[_i];
    sw_error err;
    snprintf(path, sizeof path, "%s/layout", dir);
    ck_assert_msg(sw_gen_write_set(&gen, path, NULL, &err) == SW_OK, "%s", err.message);
    /* the source: the same people 1-4 on the standard character */
    gen.skeleton = NULL;
    gen.people = 4;
    snprintf(path, sizeof path, "%s/standard", dir);
    ck_assert_msg(sw_gen_write_set(&gen, path, NULL, &err) == SW_OK, "%s", err.message);
    snprintf(path, sizeof path, "%s/standard/manifest.tsv", dir);
    sw_fit fit;
    ck_assert_msg(sw_fit_run(path, NULL, &fit, &err) == SW_OK, "%s", err.message);
    sw_model_data data;
    sw_fit_model_data(&fit, &data);
    sw_model *source;
    ck_assert_int_eq(sw_model_from_data(&data, NULL, &source, &err), SW_OK);
    sw_fit_free(&fit);
    /* split the layout's manifest: p1-p4 train, p5-p6 held out */
    snprintf(path, sizeof path, "%s/layout/manifest.tsv", dir);
    snprintf(train, sizeof train, "%s/layout/train.tsv", dir);
    snprintf(test, sizeof test, "%s/layout/test.tsv", dir);
    FILE *in = fopen(path, "r"), *a = fopen(train, "w"), *b = fopen(test, "w");
    ck_assert(in && a && b);
    char line[1024];
    for (int n = 0; fgets(line, sizeof line, in); n++) {
        if (n < 2 || line[0] != 'p' || line[1] < '5') fputs(line, a);
        if (n < 2 || (line[0] == 'p' && line[1] >= '5')) fputs(line, b);
    }
    fclose(in);
    fclose(a);
    fclose(b);
    sw_transfer_options o = {0};
    o.has_rest_frame = strcmp(gen_layouts[_i], "mixamo") == 0;
    o.rest_frame = 0;
    sw_transfer_report report;
    ck_assert_msg(sw_transfer_eval_run(train, test, source, &o, &report, &err) == SW_OK, "%s: %s", err.file, err.message);
    ck_assert_int_eq(report.person_count, 2);
    ck_assert_int_eq(report.row_count, 6);
    const sw_transfer_row *all = &report.overall;
    double ratio = all->retargeted.rms_legs_deg / all->native.rms_legs_deg;
    fprintf(stderr, "transfer onto %s: legs native %.3f, retargeted %.3f (ratio %.3f), unchanged %.3f deg\n",
            gen_layouts[_i], all->native.rms_legs_deg, all->retargeted.rms_legs_deg, ratio, all->unchanged.rms_legs_deg);
    ck_assert_msg(ratio <= 1.25, "%s: the retargeted model's leg error is %.2f x the native fit's", gen_layouts[_i], ratio);
    ck_assert(all->retargeted.rms_legs_deg < 0.5 * all->unchanged.rms_legs_deg);
    sw_transfer_report_free(&report);
    sw_model_destroy(source);
    sw_test_remove_dir(dir);
}
END_TEST

/* ------------------------------------------------------------------------------------------
 * Synthesis on other skeletons
 * ---------------------------------------------------------------------------------------- */

/* Mean knee flexion over a clip, degrees, as the angle between the thigh and shin bones. */
static double mean_knee(const sw_bvh *bvh, int thigh, int shin, int foot) {
    sw_joint_world *w;
    ck_assert_int_eq(sw_fk_bvh(bvh, &w), SW_OK);
    double sum = 0;
    const int J = bvh->skeleton.joint_count;
    for (int f = 0; f < bvh->frame_count; f++) {
        const sw_joint_world *p = w + (size_t)f * (size_t)J;
        double u[3], v[3], uu = 0, vv = 0, uv = 0;
        for (int k = 0; k < 3; k++) {
            u[k] = p[shin].position[k] - p[thigh].position[k];
            v[k] = p[foot].position[k] - p[shin].position[k];
            uu += u[k] * u[k];
            vv += v[k] * v[k];
            uv += u[k] * v[k];
        }
        sum += acos(fmax(-1.0, fmin(1.0, uv / sqrt(uu * vv)))) * 180.0 / PI;
    }
    free(w);
    return sum / bvh->frame_count;
}

/* 35_01 and 131_01_max synthesize with a model of the standard character: on their own
 * skeletons, their own frames at slope 0 (the mid-cycle frame, away from the seam's closing
 * window), and at 10 degrees the knee bends more on average, by about as much as the standard
 * character's does (within a factor of 2 either way). The method's pose, without the foot IK:
 * the test is of the transferred change. */
START_TEST(cmu_files_synthesize_with_the_standard_model) {
    static const char *const files[] = {"35_01", "131_01_max"};
    static const char *const knees[][3] = {{"rThigh", "rShin", "rFoot"}, {"RightHip", "RightKnee", "RightAnkle"}};
    /* the standard character's own change, from a level walk of the fixture's first person */
    sw_gen_desc gen = sw_test_small_set(5);
    sw_bvh standard, s0, s10;
    ck_assert_int_eq(sw_gen_walk(&gen, 0, 0.0, &standard, NULL), SW_OK);
    sw_synth_options o = {0};
    o.no_ik = 1;
    sw_synth_result res;
    sw_error err;
    ck_assert_int_eq(sw_synth(g_model, &standard, &o, &s0, &res, &err), SW_OK);
    o.slope = 10;
    ck_assert_int_eq(sw_synth(g_model, &standard, &o, &s10, &res, &err), SW_OK);
    ck_assert_int_eq(res.retargeted, 0);
    double own = mean_knee(&s10, SW__J_RUPLEG, SW__J_RLEG, SW__J_RFOOT) - mean_knee(&s0, SW__J_RUPLEG, SW__J_RLEG, SW__J_RFOOT);
    ck_assert_double_gt(own, 1.0);
    sw_bvh_free(&s0);
    sw_bvh_free(&s10);
    sw_bvh_free(&standard);
    for (int i = 0; i < 2; i++) {
        char path[1024];
        if (!sw_test_cmu_path(files[i], path, sizeof path)) {
            sw_test_skip("synthesis of the CMU files", "../shared/data/cmu is absent");
            return;
        }
        sw_bvh level, out0, out10;
        ck_assert_int_eq(sw_bvh_read_file(path, NULL, &level, &err), SW_OK);
        sw_synth_options so = {0};
        so.name = path;
        so.no_ik = 1;
        ck_assert_msg(sw_synth(g_model, &level, &so, &out0, &res, &err) == SW_OK, "%s", err.message);
        ck_assert_int_eq(res.retargeted, 1);
        ck_assert_int_ge(res.roles, 19);
        ck_assert_int_eq(out0.skeleton.joint_count, level.skeleton.joint_count);
        ck_assert_int_eq(out0.skeleton.channel_count, level.skeleton.channel_count);
        /* slope 0: the input cycle's own frames (rotations to float rounding) */
        sw_cycle_options co = {0};
        co.name = path;
        sw_level_cycle lc;
        ck_assert_int_eq(sw_level_cycle_from_bvh(&level, &co, 1.0, &lc, &err), SW_OK);
        const sw_skeleton *s = &level.skeleton;
        const size_t mid = (size_t)(lc.frame_count - 1) / 2, C = (size_t)s->channel_count;
        for (int j = 1; j < s->joint_count; j++)
            for (int c = 0; c < s->joints[j].channel_count; c++) {
                int ch = s->joints[j].first_channel + c;
                double a = out0.values[mid * C + (size_t)ch], b = level.values[((size_t)lc.first_frame + mid) * C + (size_t)ch];
                ck_assert_msg(fabs(remainder(a - b, 360.0)) < 1e-3, "%s: channel %d %g vs %g", files[i], ch, a, b);
            }
        sw_level_cycle_free(&lc);
        so.slope = 10;
        ck_assert_int_eq(sw_synth(g_model, &level, &so, &out10, &res, &err), SW_OK);
        int t = sw_skeleton_find_joint(s, knees[i][0]), k = sw_skeleton_find_joint(s, knees[i][1]),
            f = sw_skeleton_find_joint(s, knees[i][2]);
        double change = mean_knee(&out10, t, k, f) - mean_knee(&out0, t, k, f);
        ck_assert_msg(change > 0.5 * own && change < 2.0 * own, "%s: knee %+.2f deg, the standard character's %+.2f", files[i],
                      change, own);
        sw_bvh_free(&out0);
        sw_bvh_free(&out10);
        sw_bvh_free(&level);
    }
}
END_TEST

/* A walk whose every joint carries position channels besides its rotations (a difference in
 * the channels alone must not read "differs in name, parent or channels"), written as Blender
 * exports it: each position channel holds its OFFSET component, which it replaces (docs/bvh.md).
 * It synthesizes, its rotations equal the 66-channel walk's (to the float rounding of the two
 * models; the method's pose, without the foot IK, which check_feet measures: with it the two
 * differ by up to 0.03 degree, its thresholds on the sole's height meeting that rounding) and
 * its joints' position
 * channels stay at their OFFSETs (the runtime's floats: the own cycle's cubic through four
 * frames rounds up to seven times and its weights sum to 1 to a few 2^-24, so bones under
 * 50 cm stay within 2e-5 cm). */
START_TEST(joints_with_position_channels) {
    sw_gen_desc gen = sw_test_small_set(5);
    sw_bvh plain;
    ck_assert_int_eq(sw_gen_walk(&gen, 0, 0.0, &plain, NULL), SW_OK);
    sw_skeleton s;
    ck_assert_int_eq(sw_skeleton_copy(&plain.skeleton, &s), SW_OK);
    int channel = 0;
    for (int j = 0; j < s.joint_count; j++) {
        sw_joint *joint = &s.joints[j];
        if (j > 0) {
            memmove(joint->channels + 3, joint->channels, 3 * sizeof joint->channels[0]);
            for (int k = 0; k < 3; k++) joint->channels[k] = (sw_channel_type)(SW_CHANNEL_XPOSITION + k);
            joint->channel_count = 6;
        }
        joint->first_channel = channel;
        channel += joint->channel_count;
    }
    s.channel_count = channel; /* 21 x 6 */
    ck_assert_int_eq(channel, 126);
    sw_bvh six;
    ck_assert_int_eq(sw_bvh_create(&s, plain.frame_count, plain.frame_time, &six), SW_OK);
    for (int f = 0; f < plain.frame_count; f++)
        for (int j = 0; j < s.joint_count; j++) {
            const sw_joint *a = &plain.skeleton.joints[j], *b = &s.joints[j];
            for (int c = 0; c < a->channel_count; c++)
                six.values[(size_t)f * 126 + (size_t)(b->first_channel + b->channel_count - a->channel_count + c)] =
                    plain.values[(size_t)f * 66 + (size_t)(a->first_channel + c)];
            for (int k = 0; j > 0 && k < 3; k++) six.values[(size_t)f * 126 + (size_t)(b->first_channel + k)] = b->offset[k];
        }
    sw_synth_options o = {0};
    o.no_ik = 1;
    o.slope = 10;
    sw_synth_result res;
    sw_error err;
    sw_bvh out_plain, out_six;
    ck_assert_int_eq(sw_synth(g_model, &plain, &o, &out_plain, &res, &err), SW_OK);
    ck_assert_msg(sw_synth(g_model, &six, &o, &out_six, &res, &err) == SW_OK, "%s", err.message);
    ck_assert_int_eq(res.retargeted, 1);
    ck_assert_int_eq(out_six.frame_count, out_plain.frame_count);
    for (int f = 0; f < out_plain.frame_count; f++)
        for (int j = 1; j < s.joint_count; j++) {
            const sw_joint *a = &plain.skeleton.joints[j], *b = &s.joints[j];
            for (int c = 0; c < 3; c++) {
                double x = out_plain.values[(size_t)f * 66 + (size_t)(a->first_channel + c)];
                double y = out_six.values[(size_t)f * 126 + (size_t)(b->first_channel + 3 + c)];
                ck_assert_msg(fabs(remainder(x - y, 360.0)) < 2e-3, "frame %d joint %d: %g vs %g", f, j, x, y);
                double at = out_six.values[(size_t)f * 126 + (size_t)(b->first_channel + c)];
                ck_assert_msg(fabs(at - b->offset[c]) < 2e-5, "frame %d joint %d: position %.9g, OFFSET %.9g", f, j, at,
                              b->offset[c]);
            }
        }
    sw_bvh_free(&out_plain);
    sw_bvh_free(&out_six);
    sw_bvh_free(&six);
    sw_skeleton_free(&s);
    sw_bvh_free(&plain);
}
END_TEST

/* ------------------------------------------------------------------------------------------
 * A two-sided model (uphill and downhill) through the retarget
 * ---------------------------------------------------------------------------------------- */

static sw_model *g_two_sided; /* the standard character: 2 people at -10, 0 and 10 degrees, known contacts */

static sw_gen_desc two_sided_set(void) {
    static const double slopes[] = {-10.0, 0.0, 10.0};
    sw_gen_desc gen = sw_test_small_set(5);
    gen.slope_count = 3;
    gen.slopes_deg = slopes;
    gen.write_contacts = 1;
    return gen;
}

static void setup_two_sided(void) {
    sw_gen_desc gen = two_sided_set();
    sw_test_fit_model(&gen, NULL, &g_two_sided);
}

static void teardown_two_sided(void) { sw_model_destroy(g_two_sided); }

/* The mean knee change from slope 0 to `slope` of a level walk synthesized with the two-sided
 * model (rest: its rest pose, NULL for the BVH's own). */
static double knee_change(const sw_bvh *level, const char *name, double slope, const char *const joints[3]) {
    sw_synth_options o = {0};
    o.name = name;
    sw_synth_result res;
    sw_error err;
    sw_bvh at0, at;
    ck_assert_msg(sw_synth(g_two_sided, level, &o, &at0, &res, &err) == SW_OK, "%s", err.message);
    o.slope = slope;
    ck_assert_msg(sw_synth(g_two_sided, level, &o, &at, &res, &err) == SW_OK, "%s", err.message);
    const sw_skeleton *s = &level->skeleton;
    int t = sw_skeleton_find_joint(s, joints[0]), k = sw_skeleton_find_joint(s, joints[1]),
        f = sw_skeleton_find_joint(s, joints[2]);
    ck_assert(t >= 0 && k >= 0 && f >= 0);
    double change = mean_knee(&at, t, k, f) - mean_knee(&at0, t, k, f);
    sw_bvh_free(&at);
    sw_bvh_free(&at0);
    return change;
}

/* 35_01 and 131_01_max with a model fitted on both sides of level: uphill and downhill the
 * knee bends more on average, by about as much as on the standard character (within a factor
 * of 2 either way; the CMU people walk their own way, the calibrated model's change at +-10
 * degrees is 5-8 degrees of mean knee flexion, so a factor of 2 tells a transferred change
 * from none or a reversed one). */
START_TEST(cmu_files_uphill_and_downhill) {
    static const char *const files[] = {"35_01", "131_01_max"};
    static const char *const knees[][3] = {{"rThigh", "rShin", "rFoot"}, {"RightHip", "RightKnee", "RightAnkle"}};
    static const char *const standard_knee[3] = {"RightUpLeg", "RightLeg", "RightFoot"};
    sw_gen_desc gen = two_sided_set();
    sw_bvh standard;
    ck_assert_int_eq(sw_gen_walk(&gen, 0, 0.0, &standard, NULL), SW_OK);
    double own[2] = {knee_change(&standard, "standard", 10.0, standard_knee),
                     knee_change(&standard, "standard", -10.0, standard_knee)};
    sw_bvh_free(&standard);
    ck_assert_msg(own[0] > 1.0 && own[1] > 1.0, "the standard character's own change: %+.2f up, %+.2f down", own[0], own[1]);
    for (int i = 0; i < 2; i++) {
        char path[1024];
        if (!sw_test_cmu_path(files[i], path, sizeof path)) {
            sw_test_skip("synthesis of the CMU files uphill and downhill", "../shared/data/cmu is absent");
            return;
        }
        sw_bvh level;
        sw_error err;
        ck_assert_int_eq(sw_bvh_read_file_oriented(path, NULL, SW_UP_UNKNOWN, &level, NULL, &err), SW_OK);
        for (int side = 0; side < 2; side++) {
            double slope = side ? -10.0 : 10.0, change = knee_change(&level, path, slope, knees[i]);
            fprintf(stderr, "%s at %+g: knee %+.2f deg, the standard character's %+.2f\n", files[i], slope, change, own[side]);
            ck_assert_msg(change > 0.5 * own[side] && change < 2.0 * own[side], "%s at %+g: knee %+.2f deg, the standard "
                          "character's %+.2f", files[i], slope, change, own[side]);
        }
        sw_bvh_free(&level);
    }
}
END_TEST

/* The realism table's model curves on every layout: the same people (the generator's, with
 * their known contacts) written on the standard character and on the cmu, mixamo and max
 * layouts, played by the two-sided model (retargeted onto each layout) at 0 and +-10.6 degrees
 * and read on the model's skeleton, give the standard character's people-averaged hip, knee and
 * ankle curves within 2 degrees RMS. Not to rounding: a layout may take another of a person's
 * cycles as the medoid (its distances are summed over the layout's own Euler channels), and a
 * generated person's cycles differ by offsets of 0.6-1.2 degrees SD per joint (two cycles by up
 * to 1.7) and by 1-2 % in duration; and each layout binds by DTW on its own channels. Reading
 * the layout's channels as they stand instead would add the layouts' rest offsets (the cmu
 * knee's 6 degrees at every phase point) and fail. */
START_TEST(realism_through_the_retarget) {
    static const double level_only[] = {0.0};
    static const char *const layouts[] = {NULL, "cmu", "mixamo", "max"};
    char dir[256], set[512], manifest[600], ref[512];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    /* any reference serves: the model's curves do not depend on it */
    snprintf(ref, sizeof ref, "%s/ref.csv", dir);
    FILE *f = fopen(ref, "w");
    ck_assert_ptr_nonnull(f);
    fprintf(f, "condition,phase_pct,hip_flexion_mean_deg,hip_flexion_sd_deg,knee_flexion_mean_deg,knee_flexion_sd_deg,"
               "ankle_dorsiflexion_mean_deg,ankle_dorsiflexion_sd_deg\n");
    for (int c = 0; c < SW_RAMP_CONDITION_COUNT; c++)
        for (int k = 0; k <= 50; k++) fprintf(f, "%s,%d,0,5,0,5,0,5\n", sw_ramp_condition_name((sw_ramp_condition)c), 2 * k);
    ck_assert_int_eq(fclose(f), 0);
    sw_reference_curves reference;
    sw_error err;
    ck_assert_msg(sw_reference_curves_read_file(ref, &reference, &err) == SW_OK, "%s", err.message);
    sw_realism tables[4];
    for (int v = 0; v < 4; v++) {
        sw_gen_desc gen = two_sided_set();
        gen.slope_count = 1;
        gen.slopes_deg = level_only;
        gen.skeleton = layouts[v];
        snprintf(set, sizeof set, "%s/%s", dir, layouts[v] ? layouts[v] : "builtin");
        ck_assert_msg(sw_gen_write_set(&gen, set, NULL, &err) == SW_OK, "%s", err.message);
        snprintf(manifest, sizeof manifest, "%s/manifest.tsv", set);
        sw_realism_options o = {0};
        o.has_rest_frame = layouts[v] && strcmp(layouts[v], "mixamo") == 0;
        ck_assert_msg(sw_realism_run(g_two_sided, manifest, &reference, &o, &tables[v], &err) == SW_OK, "%s: %s",
                      err.file, err.message);
        ck_assert_int_eq(tables[v].people, 2);
    }
    for (int v = 1; v < 4; v++) {
        double worst = 0;
        for (int c = 0; c < SW_RAMP_CONDITION_COUNT; c++)
            for (int j = 0; j < SW_SAGITTAL_COUNT; j++) {
                double sum = 0;
                for (int k = 0; k < tables[0].sample_count; k++) {
                    double d = tables[v].model[c][j][k] - tables[0].model[c][j][k];
                    sum += d * d;
                }
                worst = fmax(worst, sqrt(sum / tables[0].sample_count));
            }
        fprintf(stderr, "realism on %s: the model's curves within %.2f deg RMS of the standard character's\n", layouts[v],
                worst);
        ck_assert_msg(worst < 2.0, "%s: a curve differs by %.2f degrees RMS from the standard character's", layouts[v],
                      worst);
    }
    /* a rest frame past the walk is refused with the file named */
    sw_realism none;
    sw_realism_options o = {0};
    o.has_rest_frame = 1;
    o.rest_frame = 1000000;
    ck_assert_int_eq(sw_realism_run(g_two_sided, manifest, &reference, &o, &none, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_msg(strstr(err.message, "the rest frame 1000000 is past the walk's"), "%s", err.message);
    /* the tool: a Mixamo-like set needs its rest frame, and says so */
    char model[600], args[2048], out[8192];
    snprintf(model, sizeof model, "%s/two.swm", dir);
    sw_gen_desc gen = two_sided_set();
    write_model_file(&gen, model);
    snprintf(args, sizeof args, "compare --quiet '%s' '%s/mixamo/manifest.tsv' '%s'", model, dir, ref);
    ck_assert_int_eq(sw_test_run_cli(args, out, sizeof out), 1);
    ck_assert_msg(strstr(out, "give a standing frame as the rest pose (--rest-frame)"), "%s", out);
    snprintf(args, sizeof args, "compare --quiet --rest-frame 0 --markdown '%s' '%s/mixamo/manifest.tsv' '%s'", model, dir,
             ref);
    ck_assert_int_eq(sw_test_run_cli(args, out, sizeof out), 0);
    ck_assert_msg(strstr(out, "| decline (-10.6 deg) | ankle |"), "%s", out);
    snprintf(args, sizeof args, "compare --rest-frame -1 '%s' '%s/mixamo/manifest.tsv' '%s'", model, dir, ref);
    ck_assert_int_eq(sw_test_run_cli(args, out, sizeof out), 2);
    for (int v = 0; v < 4; v++) sw_realism_free(&tables[v]);
    sw_reference_curves_free(&reference);
    sw_test_remove_dir(dir);
}
END_TEST

/* ------------------------------------------------------------------------------------------
 * The tool, and a reader the project did not write
 * ---------------------------------------------------------------------------------------- */

START_TEST(cli_retarget) {
    char dir[256], model[512], args[2048], out[16384];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    snprintf(model, sizeof model, "%s/model.swm", dir);
    sw_gen_desc gen = sw_test_small_set(5);
    write_model_file(&gen, model);
    /* Blender's shapes (tests/data/blender): six channels on every joint, standing as their
     * OFFSETs say; and Z up, turned to Y up as every command reads it, which the tool says, and
     * synthesized downhill through the retargeted model, written back Z up */
    snprintf(args, sizeof args, "retarget '%s' '%s/blender/positions.bvh' -o '%s/blender.swm'", model, SW_TEST_DATA_DIR, dir);
    ck_assert_int_eq(sw_test_run_cli(args, out, sizeof out), 0);
    ck_assert_msg(strstr(out, "21 joints, 126 channels, 21 of them with a role"), "%s", out);
    snprintf(args, sizeof args, "retarget '%s' '%s/blender/zup.bvh' -o '%s/zup.swm'", model, SW_TEST_DATA_DIR, dir);
    ck_assert_int_eq(sw_test_run_cli(args, out, sizeof out), 0);
    ck_assert_msg(strstr(out, "the model is for") && strstr(out, "turned to Y up"), "%s", out);
    snprintf(args, sizeof args, "synth '%s' '%s/blender/zup.bvh' --slope -10 -o '%s/zup_out.bvh'", model, SW_TEST_DATA_DIR,
             dir);
    ck_assert_int_eq(sw_test_run_cli(args, out, sizeof out), 0);
    ck_assert_msg(strstr(out, "the model was retargeted onto it"), "%s", out);
    snprintf(args, sizeof args, "%s/zup_out.bvh", dir);
    sw_bvh written;
    sw_error err;
    ck_assert_int_eq(sw_bvh_read_file(args, NULL, &written, &err), SW_OK);
    sw_up_detection d;
    ck_assert_int_eq(sw_bvh_detect_up(&written, &d), SW_OK);
    ck_assert_int_eq(d.axis, SW_UP_Z);
    sw_bvh_free(&written);
    /* usage errors */
    snprintf(args, sizeof args, "retarget '%s'", model);
    ck_assert_int_eq(sw_test_run_cli(args, out, sizeof out), 2);
    ck_assert_int_eq(sw_test_run_cli("gen --skeleton bogus -o /tmp/never", out, sizeof out), 2);
    ck_assert_msg(strstr(out, "--skeleton 'bogus' is not one of the layouts"), "%s", out);
    sw_test_remove_dir(dir);
}
END_TEST

/* The tool on CMU's 35_01: the roles it finds and how, a model for the rig, a map naming an
 * absent joint, and synth through the retargeted model (read back by assimp when it is there). */
START_TEST(cli_retarget_on_a_cmu_file) {
    char dir[256], model[512], args[2048], out[16384];
    char cmu[1024];
    if (!sw_test_cmu_path("35_01", cmu, sizeof cmu)) {
        sw_test_skip("slopewalk retarget on a CMU file", "../shared/data/cmu is absent");
        return;
    }
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    snprintf(model, sizeof model, "%s/model.swm", dir);
    sw_gen_desc gen = sw_test_small_set(5);
    write_model_file(&gen, model);
    snprintf(args, sizeof args, "retarget --dry-run '%s' '%s'", model, cmu);
    ck_assert_int_eq(sw_test_run_cli(args, out, sizeof out), 0);
    ck_assert_msg(strstr(out, "  names: the CMU Daz convention"), "%s", out);
    ck_assert_msg(strstr(out, "  left_thigh       lThigh                   name"), "%s", out);
    ck_assert_msg(strstr(out, "  spine            abdomen                  topology"), "%s", out);
    ck_assert_msg(strstr(out, "  left_toe         -                        absent"), "%s", out);
    ck_assert_msg(strstr(out, "without a role (kept at rest, unchanged): leftEye, rightEye"), "%s", out);
    snprintf(args, sizeof args, "retarget '%s' '%s' -o '%s/cmu.swm'", model, cmu, dir);
    ck_assert_int_eq(sw_test_run_cli(args, out, sizeof out), 0);
    snprintf(args, sizeof args, "%s/cmu.swm", dir);
    sw_model *m;
    ck_assert_int_eq(sw_model_load_file(args, NULL, &m), SW_OK);
    sw_model_info info;
    sw_model_get_info(m, &info);
    ck_assert_int_eq(info.joint_count, 43);
    ck_assert_int_eq(info.channel_count, 132);
    sw_model_destroy(m);
    /* a map naming an absent joint: exit 1 and the file and line */
    snprintf(args, sizeof args, "%s/bad.map", dir);
    FILE *f = fopen(args, "w");
    ck_assert_ptr_nonnull(f);
    fputs("# roles\nleft_foot lAnkle\n", f);
    fclose(f);
    snprintf(args, sizeof args, "retarget --dry-run --map '%s/bad.map' '%s' '%s'", dir, model, cmu);
    ck_assert_int_eq(sw_test_run_cli(args, out, sizeof out), 1);
    ck_assert_msg(strstr(out, "bad.map:2: no joint named 'lAnkle'"), "%s", out);
    /* synth says it retargeted; the output is read by assimp, when it is installed */
    snprintf(args, sizeof args, "synth '%s' '%s' --slope 20 -o '%s/out.bvh'", model, cmu, dir);
    ck_assert_int_eq(sw_test_run_cli(args, out, sizeof out), 0);
    ck_assert_msg(strstr(out, "the model was retargeted onto it"), "%s", out);
    if (system("command -v assimp >/dev/null 2>&1") == 0) {
        snprintf(args, sizeof args, "assimp info '%s/out.bvh' 2>&1", dir);
        FILE *p = popen(args, "r");
        ck_assert_ptr_nonnull(p);
        size_t n = fread(out, 1, sizeof out - 1, p);
        out[n] = '\0';
        pclose(p);
        ck_assert_msg(strstr(out, "Animation Channels: 43"), "%s", out);
    } else {
        sw_test_skip("assimp reading the synthesized CMU walk", "assimp is not installed (Debian: assimp-utils)");
    }
    sw_test_remove_dir(dir);
}
END_TEST

Suite *sw_retarget_suite(void) {
    Suite *s = suite_create("retarget");
    TCase *tc = tcase_create("roles");
    tcase_add_test(tc, roles_of_the_standard_character);
    tcase_add_loop_test(tc, roles_by_name_in_every_convention, 0, (int)(sizeof renamings / sizeof renamings[0]));
    tcase_add_test(tc, roles_by_topology);
    tcase_add_test(tc, map_file_overrides_and_says_none);
    tcase_add_loop_test(tc, bad_map_files, 0, (int)(sizeof bad_maps / sizeof bad_maps[0]));
    tcase_add_test(tc, map_file_too_large_and_missing);
    suite_add_tcase(s, tc);
    tc = tcase_create("retarget");
    tcase_add_unchecked_fixture(tc, setup_model, teardown_model);
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, no_legs);
    tcase_add_test(tc, two_candidates_for_a_role);
    tcase_add_test(tc, zero_length_bone);
    tcase_add_test(tc, rest_pose_must_stand);
    tcase_add_test(tc, role_joint_needs_three_rotations);
    tcase_add_test(tc, left_and_right_exchanged);
    tcase_add_test(tc, root_needs_six_channels);
    tcase_add_test(tc, onto_its_own_skeleton_the_model_is_itself);
    tcase_add_test(tc, retarget_agrees_with_the_generators_layouts);
    tcase_add_test(tc, clip_onto_the_standard_skeleton);
    tcase_add_loop_test(tc, measured_transfer_on_every_layout, 0, 3);
    tcase_add_test(tc, joints_with_position_channels);
    tcase_add_test(tc, cli_retarget);
    suite_add_tcase(s, tc);
    tc = tcase_create("two-sided");
    tcase_add_unchecked_fixture(tc, setup_two_sided, teardown_two_sided);
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, realism_through_the_retarget);
    suite_add_tcase(s, tc);
    /* the CMU files: the same fixtures, tagged, run apart (a CTest entry that skips without them) */
    tc = tcase_create("cmu");
    tcase_set_tags(tc, SW_TEST_CMU_TAG);
    tcase_add_unchecked_fixture(tc, setup_model, teardown_model);
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, roles_of_the_cmu_files);
    tcase_add_test(tc, cmu_files_synthesize_with_the_standard_model);
    tcase_add_test(tc, cli_retarget_on_a_cmu_file);
    suite_add_tcase(s, tc);
    tc = tcase_create("cmu two-sided");
    tcase_set_tags(tc, SW_TEST_CMU_TAG);
    tcase_add_unchecked_fixture(tc, setup_two_sided, teardown_two_sided);
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, cmu_files_uphill_and_downhill);
    suite_add_tcase(s, tc);
    return s;
}
