/*
 * The generator's walks on other skeleton layouts (docs/generator.md, "Other skeletons"): the
 * standard character's world-space pose written onto a skeleton with other joints, names,
 * proportions, units, rest pose, local axes and Euler orders.
 *
 * Each variant is stated as the rig's author would state it, joint by joint: which segment of
 * the standard character it moves with, where it sits when the figure stands as the standard
 * character does at zero (arms down, legs straight), the turn that takes it from there to the
 * variant's own rest pose (a T-pose, splayed legs, a slightly bent knee), and its local axes in
 * that rest pose. A frame is then written by forward kinematics of the standard walk, each
 * variant joint's world rotation being its segment's times its fixed rotation in the standing
 * figure, and the local rotations decomposed in the variant's orders. Nothing here finds roles
 * or derives frames from bone directions: that is the retarget's job (offline/retarget), and
 * these walks are what it is measured against.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/gen.h"
#include "slopewalk/offline/motion.h"
#include "gen/gen_internal.h"
#include "motion/fk_internal.h"
#include "motion/mat3.h"

#define PI 3.14159265358979323846
#define RAD (PI / 180.0)

/* One joint of a variant, as authored. */
typedef struct vjoint {
    char name[SW_NAME_MAX];
    int parent;
    int follows;             /* the standard character's joint (SW__J_*) whose motion it takes */
    double at[3];            /* position from the parent in the standing figure, cm, world axes */
    double turn[3];          /* the rest pose's turn of this joint's segment, Euler X Y Z degrees (ZXY) */
    double axes[3];          /* local axes in the rest pose relative to the segment, Euler X Y Z degrees (ZXY) */
    int has_end;
    double end[3];           /* End Site from the joint in the standing figure, cm, world axes */
    sw_rotation_order order; /* of its three rotation channels */
} vjoint;

#define VARIANT_MAX_JOINTS 48

typedef struct variant {
    const char *name;
    int count;
    vjoint joints[VARIANT_MAX_JOINTS];
    double size;        /* every length times this */
    double units;       /* file units per cm */
    int axes_are_world; /* 1: the rest pose has every local frame along the world's (BVH zero = rest) */
    int rest_frame;     /* 1: frame 0 of every walk holds the rest pose (the zero pose is none) */
} variant;

/* ------------------------------------------------------------------------------------------
 * Authoring helpers
 * ---------------------------------------------------------------------------------------- */

static int add(variant *v, const char *name, int parent, int follows, double x, double y, double z,
               sw_rotation_order order) {
    vjoint *j = &v->joints[v->count];
    memset(j, 0, sizeof *j);
    snprintf(j->name, sizeof j->name, "%s", name);
    j->parent = parent;
    j->follows = follows;
    j->at[0] = x;
    j->at[1] = y;
    j->at[2] = z;
    j->order = order;
    return v->count++;
}

static void end_site(variant *v, int joint, double x, double y, double z) {
    v->joints[joint].has_end = 1;
    v->joints[joint].end[0] = x;
    v->joints[joint].end[1] = y;
    v->joints[joint].end[2] = z;
}

static void turn(variant *v, int joint, double x, double y, double z) {
    v->joints[joint].turn[0] = x;
    v->joints[joint].turn[1] = y;
    v->joints[joint].turn[2] = z;
}

static void axes(variant *v, int joint, double x, double y, double z) {
    v->joints[joint].axes[0] = x;
    v->joints[joint].axes[1] = y;
    v->joints[joint].axes[2] = z;
}

/* ------------------------------------------------------------------------------------------
 * The variants
 * ---------------------------------------------------------------------------------------- */

/* CMU's Daz-friendly layout (as 35_01.bvh): 43 joints, 132 channels, the root Z Y X and every
 * other joint Z X Y, a T-pose at zero with the knees slightly bent, buttock joints above the
 * hips, eyes and two-joint fingers; a slightly smaller person. */
static void make_cmu(variant *v) {
    v->name = "cmu";
    v->size = 0.93;
    v->units = 1.0;
    v->axes_are_world = 1;
    const sw_rotation_order o = SW_ORDER_ZXY;
    int hip = add(v, "hip", -1, SW__J_HIPS, 0, 0, 0, SW_ORDER_ZYX);
    int abdomen = add(v, "abdomen", hip, SW__J_SPINE, 0, 10, -0.5, o);
    int chest = add(v, "chest", abdomen, SW__J_CHEST, 0, 16, -0.5, o);
    int neck = add(v, "neck", chest, SW__J_NECK, 0, 22, -2, o);
    int head = add(v, "head", neck, SW__J_HEAD, 0, 8, 1, o);
    end_site(v, add(v, "leftEye", head, SW__J_HEAD, 3.5, 8, 8, o), 1, 0, 0);
    end_site(v, add(v, "rightEye", head, SW__J_HEAD, -3.5, 8, 8, o), 1, 0, 0);
    static const char *const fingers[5] = {"Thumb", "Index", "Mid", "Ring", "Pinky"};
    for (int side = 0; side < 2; side++) {
        double m = side ? -1 : 1; /* x mirrored for the right */
        const char *s = side ? "r" : "l";
        char n[SW_NAME_MAX];
        snprintf(n, sizeof n, "%sCollar", s);
        int collar = add(v, n, chest, side ? SW__J_RSHOULDER : SW__J_LSHOULDER, m * 2.7, 19, -4, o);
        snprintf(n, sizeof n, "%sShldr", s);
        int shoulder = add(v, n, collar, side ? SW__J_RARM : SW__J_LARM, m * 14, -1, 1.5, o);
        turn(v, shoulder, 0, 0, m * 90); /* T-pose: the arm raised sideways */
        snprintf(n, sizeof n, "%sForeArm", s);
        int forearm = add(v, n, shoulder, side ? SW__J_RFOREARM : SW__J_LFOREARM, 0, -28, 0, o);
        snprintf(n, sizeof n, "%sHand", s);
        int hand = add(v, n, forearm, side ? SW__J_RHAND : SW__J_LHAND, 0, -23, 0, o);
        for (int f = 0; f < 5; f++) {
            double spread = f == 0 ? 3.0 : 2.0 - 1.3 * (f - 1);
            snprintf(n, sizeof n, "%s%s1", s, fingers[f]);
            int a = add(v, n, hand, side ? SW__J_RHAND : SW__J_LHAND, m * 0.3 * f, f == 0 ? -2 : -8, spread, o);
            snprintf(n, sizeof n, "%s%s2", s, fingers[f]);
            end_site(v, add(v, n, a, side ? SW__J_RHAND : SW__J_LHAND, 0, -3, 0.5, o), 0, -2, 0.3);
        }
    }
    for (int side = 0; side < 2; side++) {
        double m = side ? -1 : 1;
        const char *s = side ? "r" : "l";
        char n[SW_NAME_MAX];
        snprintf(n, sizeof n, "%sButtock", s);
        int buttock = add(v, n, hip, SW__J_HIPS, m * 8.5, 2, 1, o);
        snprintf(n, sizeof n, "%sThigh", s);
        int thigh = add(v, n, buttock, side ? SW__J_RUPLEG : SW__J_LUPLEG, m * 0.5, -6, -1, o);
        turn(v, thigh, -2, 0, 0); /* the thigh a little forward at rest */
        snprintf(n, sizeof n, "%sShin", s);
        int shin = add(v, n, thigh, side ? SW__J_RLEG : SW__J_LLEG, 0, -41, 0, o);
        turn(v, shin, 6, 0, 0); /* and the knee bent by 6 degrees */
        snprintf(n, sizeof n, "%sFoot", s);
        end_site(v, add(v, n, shin, side ? SW__J_RFOOT : SW__J_LFOOT, 0, -44, 0, o), m * 1, -4, 13);
    }
}

/* The 3ds Max-friendly layout of CMU's 131_01_max.bvh: 31 joints with zero-length hip, lower
 * back, lower neck, collar and hand joints, Z Y X on the legs and spine and Z X Y on the arms,
 * the legs splayed by 20 degrees at rest, lengths in units of 5.6 cm. */
static void make_max(variant *v) {
    v->name = "max";
    v->size = 1.0;
    v->units = 1.0 / 5.6;
    v->axes_are_world = 1;
    const sw_rotation_order zyx = SW_ORDER_ZYX, zxy = SW_ORDER_ZXY;
    int hips = add(v, "Hips", -1, SW__J_HIPS, 0, 0, 0, zyx);
    for (int side = 0; side < 2; side++) {
        double m = side ? -1 : 1;
        const char *s = side ? "Right" : "Left";
        char n[SW_NAME_MAX];
        snprintf(n, sizeof n, "%sHipJoint", side ? "R" : "L");
        int joint = add(v, n, hips, SW__J_HIPS, 0, 0, 0, zyx);
        snprintf(n, sizeof n, "%sHip", s);
        int hip = add(v, n, joint, side ? SW__J_RUPLEG : SW__J_LUPLEG, m * 8, -6, 2, zyx);
        turn(v, hip, 0, 0, m * 20); /* the whole leg splayed outward at rest */
        snprintf(n, sizeof n, "%sKnee", s);
        int knee = add(v, n, hip, side ? SW__J_RLEG : SW__J_LLEG, 0, -42, 0, zyx);
        snprintf(n, sizeof n, "%sAnkle", s);
        int ankle = add(v, n, knee, side ? SW__J_RFOOT : SW__J_LFOOT, 0, -40, 0, zyx);
        snprintf(n, sizeof n, "%sToe", s);
        end_site(v, add(v, n, ankle, side ? SW__J_RTOE : SW__J_LTOE, 0, -6, 12, zyx), 0, 0, 6);
    }
    int lowerback = add(v, "lowerback", hips, SW__J_SPINE, 0, 0, 0, zyx);
    int chest = add(v, "Chest", lowerback, SW__J_SPINE, 0, 11, 0, zyx);
    int chest2 = add(v, "Chest2", chest, SW__J_CHEST, 0, 11, 0, zyx);
    int lowerneck = add(v, "lowerneck", chest2, SW__J_CHEST, 0, 0, 0, zyx);
    int neck = add(v, "Neck", lowerneck, SW__J_NECK, 0, 9, 0.5, zyx);
    end_site(v, add(v, "Head", neck, SW__J_HEAD, 0, 9, 0, zyx), 0, 9, 0);
    for (int side = 0; side < 2; side++) {
        double m = side ? -1 : 1;
        const char *s = side ? "Right" : "Left", *c = side ? "r" : "l", *C = side ? "R" : "L";
        char n[SW_NAME_MAX];
        snprintf(n, sizeof n, "%sCollar", s);
        int collar = add(v, n, chest2, side ? SW__J_RSHOULDER : SW__J_LSHOULDER, 0, 0, 0, zyx);
        snprintf(n, sizeof n, "%sShoulder", s);
        int shoulder = add(v, n, collar, side ? SW__J_RARM : SW__J_LARM, m * 17, 8, 0, zxy);
        snprintf(n, sizeof n, "%sElbow", s);
        int elbow = add(v, n, shoulder, side ? SW__J_RFOREARM : SW__J_LFOREARM, 0, -24, 0, zxy);
        snprintf(n, sizeof n, "%sWrist", s);
        int wrist = add(v, n, elbow, side ? SW__J_RHAND : SW__J_LHAND, 0, -18, 0, zxy);
        snprintf(n, sizeof n, "%shand", c);
        int hand = add(v, n, wrist, side ? SW__J_RHAND : SW__J_LHAND, 0, 0, 0, zxy);
        snprintf(n, sizeof n, "%sFingers", C);
        end_site(v, add(v, n, hand, side ? SW__J_RHAND : SW__J_LHAND, 0, -3.7, 0, zxy), 0, -3, 0);
        snprintf(n, sizeof n, "%sThumb", C);
        end_site(v, add(v, n, wrist, side ? SW__J_RHAND : SW__J_LHAND, 0, 0, 0, zxy), 0, -3, 3);
    }
}

/* A Mixamo-like rig: mixamorig: names, three spine joints, _End joints, X Y Z channels, a
 * T-pose rest with every joint's local Y along its bone (the Maya convention) and twists about
 * it, so the rest pose has non-zero rotations and the zero pose is no posture at all: frame 0
 * of each walk holds the rest pose, as exporters often write it. */
static void make_mixamo(variant *v) {
    v->name = "mixamo";
    v->size = 1.05;
    v->units = 1.0;
    v->axes_are_world = 0;
    v->rest_frame = 1;
    const sw_rotation_order o = SW_ORDER_XYZ;
    int hips = add(v, "mixamorig:Hips", -1, SW__J_HIPS, 0, 0, 0, o);
    int spine = add(v, "mixamorig:Spine", hips, SW__J_SPINE, 0, 9, 0, o);
    int spine1 = add(v, "mixamorig:Spine1", spine, SW__J_SPINE, 0, 10, 0, o);
    int spine2 = add(v, "mixamorig:Spine2", spine1, SW__J_CHEST, 0, 11, 0, o);
    int neck = add(v, "mixamorig:Neck", spine2, SW__J_NECK, 0, 18, 0, o);
    int head = add(v, "mixamorig:Head", neck, SW__J_HEAD, 0, 10, 1, o);
    axes(v, head, 0, 15, 0);
    end_site(v, add(v, "mixamorig:HeadTop_End", head, SW__J_HEAD, 0, 18, 0, o), 0, 2, 0);
    for (int side = 0; side < 2; side++) {
        double m = side ? -1 : 1;
        const char *s = side ? "Right" : "Left";
        char n[SW_NAME_MAX];
        snprintf(n, sizeof n, "mixamorig:%sShoulder", s);
        int shoulder = add(v, n, spine2, side ? SW__J_RSHOULDER : SW__J_LSHOULDER, m * 5, 14, 0, o);
        axes(v, shoulder, 0, 0, -m * 90); /* local Y outward along the collar bone */
        snprintf(n, sizeof n, "mixamorig:%sArm", s);
        int arm = add(v, n, shoulder, side ? SW__J_RARM : SW__J_LARM, m * 13, 0, 0, o);
        turn(v, arm, 0, 0, m * 90);    /* T-pose */
        axes(v, arm, 0, -m * 20, 180); /* local Y down the arm, twisted */
        snprintf(n, sizeof n, "mixamorig:%sForeArm", s);
        int forearm = add(v, n, arm, side ? SW__J_RFOREARM : SW__J_LFOREARM, 0, -28, 0, o);
        axes(v, forearm, 0, -m * 20, 180);
        snprintf(n, sizeof n, "mixamorig:%sHand", s);
        int hand = add(v, n, forearm, side ? SW__J_RHAND : SW__J_LHAND, 0, -26, 0, o);
        axes(v, hand, 0, -m * 20, 180);
        snprintf(n, sizeof n, "mixamorig:%sHandIndex1", s);
        int index = add(v, n, hand, side ? SW__J_RHAND : SW__J_LHAND, 0, -10, 2, o);
        axes(v, index, 0, -m * 20, 180);
        end_site(v, index, 0, -6, 0);
        snprintf(n, sizeof n, "mixamorig:%sHandThumb1", s);
        int thumb = add(v, n, hand, side ? SW__J_RHAND : SW__J_LHAND, 0, -3, 3, o);
        axes(v, thumb, 0, -m * 20, 180);
        end_site(v, thumb, 0, -4, 2);
    }
    for (int side = 0; side < 2; side++) {
        double m = side ? -1 : 1;
        const char *s = side ? "Right" : "Left";
        char n[SW_NAME_MAX];
        snprintf(n, sizeof n, "mixamorig:%sUpLeg", s);
        int upleg = add(v, n, hips, side ? SW__J_RUPLEG : SW__J_LUPLEG, m * 9, -5, 0, o);
        axes(v, upleg, 180, m * 30, 0); /* local Y down the leg, twisted */
        snprintf(n, sizeof n, "mixamorig:%sLeg", s);
        int leg = add(v, n, upleg, side ? SW__J_RLEG : SW__J_LLEG, 0, -44, 0, o);
        axes(v, leg, 180, m * 30, 0);
        snprintf(n, sizeof n, "mixamorig:%sFoot", s);
        int foot = add(v, n, leg, side ? SW__J_RFOOT : SW__J_LFOOT, 0, -43, 0, o);
        axes(v, foot, 70, 0, 0); /* local Y along the foot, forward and down */
        snprintf(n, sizeof n, "mixamorig:%sToeBase", s);
        int toe = add(v, n, foot, side ? SW__J_RTOE : SW__J_LTOE, 0, -6, 13, o);
        axes(v, toe, 90, 0, 0);
        snprintf(n, sizeof n, "mixamorig:%sToe_End", s);
        end_site(v, add(v, n, toe, side ? SW__J_RTOE : SW__J_LTOE, 0, -1, 7, o), 0, 0, 1);
        axes(v, toe + 1, 90, 0, 0);
    }
}

static const struct {
    const char *name;
    void (*make)(variant *v);
    const char *what;
} variants[] = {
    {"cmu", make_cmu, "CMU's Daz-friendly layout: 43 joints, 132 channels, a T-pose at zero"},
    {"mixamo", make_mixamo, "Mixamo-like: mixamorig: names, X Y Z channels, bone-aligned local axes, rest pose in frame 0"},
    {"max", make_max, "the 3ds Max layout of CMU's 131_01_max: 31 joints, mixed orders, splayed legs at rest"},
};
#define VARIANT_COUNT ((int)(sizeof variants / sizeof variants[0]))

const char *sw_gen_skeleton_name(int index) {
    if (index == 0) return "builtin";
    return index > 0 && index <= VARIANT_COUNT ? variants[index - 1].name : NULL;
}

const char *sw_gen_skeleton_description(int index) {
    if (index == 0) return "the standard character: 21 joints, 66 channels, Z X Y (the default)";
    return index > 0 && index <= VARIANT_COUNT ? variants[index - 1].what : NULL;
}

int sw__gen_variant_index(const char *name) {
    if (!name || !*name || strcmp(name, "builtin") == 0) return 0;
    for (int i = 0; i < VARIANT_COUNT; i++)
        if (strcmp(name, variants[i].name) == 0) return i + 1;
    return -1;
}

/* ------------------------------------------------------------------------------------------
 * The standing figure, the rest pose and the skeleton of a variant
 * ---------------------------------------------------------------------------------------- */

static m3 euler_zxy(const double xyz_deg[3]) {
    m3 z = m3_axis(2, xyz_deg[2] * RAD), x = m3_axis(0, xyz_deg[0] * RAD), y = m3_axis(1, xyz_deg[1] * RAD);
    m3 zx = m3_mul(&z, &x);
    return m3_mul(&zx, &y);
}

static m3 transpose(const m3 *a) {
    m3 r;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) r.a[i][j] = a->a[j][i];
    return r;
}

/* What a variant's writer needs: per joint its rotation in the standing figure (world, when
 * its segment is at the identity) and its rest channels; and the skeleton. */
typedef struct built {
    variant v;
    m3 standing[VARIANT_MAX_JOINTS]; /* E: world frame of the joint in the standing figure */
    double rest_xyz[VARIANT_MAX_JOINTS][3];
    double root_height;              /* of the rest frame, file units */
    double scale;                    /* variant cm per standard cm of translation (leg ratio) */
    sw_skeleton skeleton;
} built;

static sw_result build(int index, built *b) {
    memset(b, 0, sizeof *b);
    variants[index - 1].make(&b->v);
    const variant *v = &b->v;
    m3 turned[VARIANT_MAX_JOINTS], rest[VARIANT_MAX_JOINTS];
    double position[VARIANT_MAX_JOINTS][3];
    b->skeleton.joints = calloc((size_t)v->count, sizeof *b->skeleton.joints);
    if (!b->skeleton.joints) return SW_ERROR_OUT_OF_MEMORY;
    double leg = 0;
    int channel = 0;
    for (int j = 0; j < v->count; j++) {
        const vjoint *vj = &v->joints[j];
        m3 own_turn = euler_zxy(vj->turn), own_axes = euler_zxy(vj->axes), id = m3_axis(0, 0.0);
        const m3 *parent_turn = vj->parent >= 0 ? &turned[vj->parent] : &id;
        turned[j] = m3_mul(parent_turn, &own_turn); /* the rest pose's cumulative segment turn */
        rest[j] = v->axes_are_world ? id : m3_mul(&turned[j], &own_axes); /* the joint's frame at rest */
        m3 back = transpose(&turned[j]);
        b->standing[j] = m3_mul(&back, &rest[j]);
        double at[3], world[3];
        for (int k = 0; k < 3; k++) at[k] = vj->at[k] * v->size;
        m3_apply(parent_turn, 0, at, world);
        for (int k = 0; k < 3; k++) position[j][k] = (vj->parent >= 0 ? position[vj->parent][k] : 0) + world[k];
        sw_joint *out = &b->skeleton.joints[j];
        snprintf(out->name, sizeof out->name, "%s", vj->name);
        out->parent = vj->parent;
        const m3 *parent_rest = vj->parent >= 0 ? &rest[vj->parent] : &id;
        m3_apply(parent_rest, 1, world, out->offset);
        for (int k = 0; k < 3; k++) out->offset[k] *= v->units;
        if (vj->has_end) {
            double e[3], ew[3];
            for (int k = 0; k < 3; k++) e[k] = vj->end[k] * v->size;
            m3_apply(&turned[j], 0, e, ew);
            m3_apply(&rest[j], 1, ew, out->end_site);
            for (int k = 0; k < 3; k++) out->end_site[k] *= v->units;
            out->has_end_site = 1;
        }
        out->first_channel = channel;
        int n = 0, axes_of[3];
        if (j == 0)
            for (int k = 0; k < 3; k++) out->channels[n++] = (sw_channel_type)(SW_CHANNEL_XPOSITION + k);
        sw_rotation_order_axes(vj->order, axes_of);
        for (int k = 0; k < 3; k++) out->channels[n++] = (sw_channel_type)(SW_CHANNEL_XROTATION + axes_of[k]);
        out->channel_count = n;
        channel += n;
        m3 local = m3_tmul(parent_rest, &rest[j]);
        sw_rotation_to_euler((const double(*)[3])local.a, vj->order, NULL, b->rest_xyz[j]);
        if (vj->follows == SW__J_LLEG || vj->follows == SW__J_LFOOT) /* thigh and shin lengths */
            if (v->joints[vj->parent].follows != vj->follows) leg += sqrt(at[0] * at[0] + at[1] * at[1] + at[2] * at[2]);
    }
    b->skeleton.joint_count = v->count;
    b->skeleton.channel_count = channel;
    b->scale = leg / (SW__GEN_THIGH + SW__GEN_SHIN);
    b->root_height = SW__GEN_STAND_HEIGHT * b->scale * v->units;
    return SW_OK;
}

sw_result sw_gen_skeleton(const char *name, sw_skeleton *out) {
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    int index = sw__gen_variant_index(name);
    if (index < 0) return SW_ERROR_INVALID_ARGUMENT;
    if (index == 0) return sw_gen_standard_skeleton(out);
    built *b = malloc(sizeof *b);
    if (!b) return SW_ERROR_OUT_OF_MEMORY;
    sw_result r = build(index, b);
    if (r == SW_OK) *out = b->skeleton;
    else sw_skeleton_free(&b->skeleton);
    free(b);
    return r;
}

/* ------------------------------------------------------------------------------------------
 * Writing a walk
 * ---------------------------------------------------------------------------------------- */

/* Writes joint j's rotation channels from its local rotation, nearest to the previous frame. */
static void write_rotation(const sw_joint *joint, sw_rotation_order order, const m3 *local, const double *near_row,
                           double *row) {
    double near[3], xyz[3];
    int first = joint->channel_count - 3; /* the root's positions come first */
    for (int k = 0; k < 3; k++) near[joint->channels[first + k] - SW_CHANNEL_XROTATION] = near_row[joint->first_channel + first + k];
    sw_rotation_to_euler((const double(*)[3])local->a, order, near, xyz);
    for (int k = 0; k < 3; k++) row[joint->first_channel + first + k] = xyz[joint->channels[first + k] - SW_CHANNEL_XROTATION];
}

sw_result sw__gen_on_variant(int index, const sw_bvh *standard, sw_bvh *out, int *out_first_frame) {
    memset(out, 0, sizeof *out);
    built *b = malloc(sizeof *b);
    if (!b) return SW_ERROR_OUT_OF_MEMORY;
    sw_result r = build(index, b);
    const int first = b->v.rest_frame ? 1 : 0;
    if (r == SW_OK) r = sw_bvh_create(&b->skeleton, standard->frame_count + first, standard->frame_time, out);
    sw__fk_state state[SW__J_COUNT];
    m3 world[VARIANT_MAX_JOINTS];
    const sw_skeleton *vs = &b->skeleton, *ss = &standard->skeleton;
    double *rest_row = r == SW_OK ? calloc((size_t)vs->channel_count, sizeof *rest_row) : NULL;
    if (r == SW_OK && !rest_row) r = SW_ERROR_OUT_OF_MEMORY;
    for (int j = 0; r == SW_OK && j < vs->joint_count; j++)
        for (int k = 0; k < 3; k++) {
            const sw_joint *joint = &vs->joints[j];
            int c = joint->channel_count - 3 + k;
            rest_row[joint->first_channel + c] = b->rest_xyz[j][joint->channels[c] - SW_CHANNEL_XROTATION];
        }
    if (r == SW_OK && first) {
        memcpy(out->values, rest_row, (size_t)vs->channel_count * sizeof *rest_row);
        out->values[1] = b->root_height; /* root Yposition */
    }
    for (int f = 0; r == SW_OK && f < standard->frame_count; f++) {
        const double *in = standard->values + (size_t)f * (size_t)ss->channel_count;
        double *row = out->values + (size_t)(f + first) * (size_t)vs->channel_count;
        const double *near = f > 0 ? row - vs->channel_count : rest_row;
        for (int j = 0; j < ss->joint_count; j++)
            sw__fk_place(&ss->joints[j], in, ss->joints[j].parent >= 0 ? &state[ss->joints[j].parent] : NULL, &state[j]);
        for (int j = 0; j < vs->joint_count; j++) {
            const vjoint *vj = &b->v.joints[j];
            world[j] = m3_mul(&state[vj->follows].rotation, &b->standing[j]);
            m3 local = vj->parent >= 0 ? m3_tmul(&world[vj->parent], &world[j]) : world[j];
            write_rotation(&vs->joints[j], vj->order, &local, near, row);
        }
        for (int k = 0; k < 3; k++) row[k] = in[k] * b->scale * b->v.units; /* the root's translation */
    }
    free(rest_row);
    sw_skeleton_free(&b->skeleton);
    free(b);
    if (r != SW_OK) sw_bvh_free(out);
    if (out_first_frame) *out_first_frame = first;
    return r;
}
