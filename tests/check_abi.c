/* The runtime's ABI rules (docs/runtime.md, "ABI rules"): the version, 32-bit enums, every
 * result named, the desc size rule, outputs that need float alignment only and carry their
 * capacity, the memory queries, the zero-default options. The export list and the soname
 * are checked on the built library by tests/abi_exports.sh. */
#include <ctype.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

/* The public headers must not bring cglm along (its versor's alignment was part of the ABI). */
#if defined(cglm_h) || defined(cglm_types_h)
#error "slopewalk.h or slopewalk_offline.h includes cglm"
#endif

Suite *sw_abi_suite(void);

static struct {
    int ready;
    sw_gen_desc gen;
    sw_model *model;      /* the generator's 21 joints, 66 channels; uphill 0..10 */
    sw_model_info info;
    sw_level_cycle cycle;
    sw_walk *walk;
} fx;

static sw_walk_desc bind_desc(void) { return sw_level_cycle_walk_desc(&fx.cycle); }

static void fixture_setup(void) {
    if (fx.ready) return;
    fx.gen = sw_test_small_set(91);
    sw_test_fit_model(&fx.gen, NULL, &fx.model);
    sw_model_get_info(fx.model, &fx.info);
    sw_test_level_cycle(&fx.gen, 0, 0.0, &fx.cycle);
    sw_walk_desc d = bind_desc();
    if (sw_walk_create(fx.model, &d, &fx.walk) != SW_OK) abort();
    fx.ready = 1;
}

static void fixture_teardown(void) {}

static sw_character *character_at(float phase, float slope) {
    sw_character_desc cd = {0};
    cd.walk = fx.walk;
    cd.start_phase = phase;
    cd.start_slope = slope;
    sw_character *ch = NULL;
    ck_assert_int_eq(sw_character_create(fx.model, &cd, &ch), SW_OK);
    return ch;
}

START_TEST(test_version) {
    ck_assert_int_eq(SW_VERSION, SW_VERSION_MAJOR * 10000 + SW_VERSION_MINOR * 100 + SW_VERSION_PATCH);
    ck_assert_int_eq(sw_version(), SW_VERSION);
    char want[32];
    snprintf(want, sizeof want, "%d.%d.%d", SW_VERSION_MAJOR, SW_VERSION_MINOR, SW_VERSION_PATCH);
    ck_assert_str_eq(sw_version_string(), want);
    /* the header's macros are the project's version (CMake's project(VERSION)) */
    ck_assert_str_eq(sw_version_string(), SW_PROJECT_VERSION);
    int major = -1, minor = -1, patch = -1;
    ck_assert_int_eq(sscanf(sw_version_string(), "%d.%d.%d", &major, &minor, &patch), 3);
    ck_assert_int_eq(major * 10000 + minor * 100 + patch, sw_version());
}
END_TEST

START_TEST(test_enums_are_32_bits) {
    ck_assert_uint_eq(sizeof(sw_result), 4);
    ck_assert_uint_eq(sizeof(sw_rotation_order), 4);
    ck_assert_uint_eq(sizeof(sw_layout_difference), 4);
    ck_assert_uint_eq(sizeof(sw_additive_mode), 4);
    ck_assert_uint_eq(sizeof(sw_contact_event), 4);
    ck_assert_uint_eq(sizeof(SW_ERROR_SYNTAX), sizeof(sw_result)); /* the offline codes are sw_result */
    /* the offline placements are plain floats, whatever cglm's alignment settings */
    ck_assert_uint_eq(sizeof(sw_joint_world), 10 * sizeof(float));
}
END_TEST

/* Every code by its macro's name, runtime and offline, so a renumbering or a missing name
 * shows; each name is "MACRO: description", the descriptions distinct, so no two codes read
 * alike; values nobody defined are "unknown". */
#define NAMED(code) {code, #code}
static const struct {
    sw_result code;
    const char *name;
} every_code[] = {
    NAMED(SW_OK), NAMED(SW_ERROR_INVALID_ARGUMENT), NAMED(SW_ERROR_OUT_OF_MEMORY), NAMED(SW_ERROR_IO),
    NAMED(SW_ERROR_FILE_TOO_LARGE), NAMED(SW_ERROR_EMPTY_INPUT), NAMED(SW_ERROR_NOT_BVH),
    NAMED(SW_ERROR_BINARY_DATA), NAMED(SW_ERROR_SYNTAX), NAMED(SW_ERROR_BAD_CHANNEL), NAMED(SW_ERROR_BAD_NUMBER),
    NAMED(SW_ERROR_FRAME_MISMATCH), NAMED(SW_ERROR_BAD_FRAME_TIME), NAMED(SW_ERROR_DUPLICATE_NAME),
    NAMED(SW_ERROR_LIMIT_EXCEEDED), NAMED(SW_ERROR_TRUNCATED), NAMED(SW_ERROR_BAD_MAGIC),
    NAMED(SW_ERROR_VERSION_TOO_OLD), NAMED(SW_ERROR_VERSION_TOO_NEW), NAMED(SW_ERROR_BAD_HEADER),
    NAMED(SW_ERROR_CHECKSUM_MISMATCH), NAMED(SW_ERROR_BAD_SECTION), NAMED(SW_ERROR_MISSING_SECTION),
    NAMED(SW_ERROR_NON_FINITE), NAMED(SW_ERROR_INDEX_OUT_OF_RANGE), NAMED(SW_ERROR_LAYOUT_MISMATCH),
    NAMED(SW_ERROR_BUFFER_TOO_SMALL), NAMED(SW_ERROR_GAIT_EVENTS),
};

START_TEST(test_result_names) {
    const size_t n = sizeof every_code / sizeof every_code[0];
    ck_assert_uint_eq(n, 28);
    for (size_t i = 0; i < n; i++) {
        /* the values are the ones 0.1 had, and the new codes appended */
        ck_assert_int_eq((int)every_code[i].code, (int)i);
        const char *s = sw_result_string(every_code[i].code);
        size_t len = strlen(every_code[i].name);
        ck_assert_msg(strncmp(s, every_code[i].name, len) == 0 && s[len] == ':' && s[len + 1] == ' ',
                      "%d is named '%s'", (int)every_code[i].code, s);
        /* a description in words ("success", "the data ends early"), not the macro again */
        const char *what = s + len + 2;
        ck_assert_msg(strlen(what) >= 5 && islower((unsigned char)what[0]) && strstr(what, "SW_") == NULL,
                      "%s: the description '%s' says little", every_code[i].name, what);
        for (size_t j = 0; j < i; j++)
            ck_assert_msg(strcmp(what, strchr(sw_result_string(every_code[j].code), ':') + 2) != 0,
                          "%s and %s read alike: '%s'", every_code[j].name, every_code[i].name, what);
    }
    const int unknown[] = {28, -1, 1000, 0x7FFFFFFF};
    for (size_t i = 0; i < sizeof unknown / sizeof unknown[0]; i++)
        ck_assert_str_eq(sw_result_string((sw_result)unknown[i]), "SW_ERROR_UNKNOWN: unknown result code");
}
END_TEST

/* The leading size of every struct a caller fills: 0 and sizeof are this layout; any other
 * value is a layout the library cannot know, refused with SW_ERROR_INVALID_ARGUMENT. */
static const uint32_t bad_sizes[] = {1, 3, 4, 7, 0xFFFFFFFFu};

START_TEST(test_desc_sizes) {
    char path[1024];
    snprintf(path, sizeof path, "%s/model_v1.swm", SW_TEST_DATA_DIR);
    FILE *f = fopen(path, "rb");
    ck_assert_ptr_nonnull(f);
    unsigned char bytes[1 << 16];
    size_t size = fread(bytes, 1, sizeof bytes, f);
    fclose(f);
    sw_model *m = NULL;
    sw_model_desc md = {0};
    ck_assert_int_eq(sw_model_load_memory(bytes, size, &md, &m), SW_OK);
    sw_model_destroy(m);
    md.size = (uint32_t)sizeof md;
    ck_assert_int_eq(sw_model_load_memory(bytes, size, &md, &m), SW_OK);
    sw_model_destroy(m);
    for (size_t k = 0; k < sizeof bad_sizes / sizeof bad_sizes[0]; k++) {
        md.size = bad_sizes[k];
        ck_assert_int_eq(sw_model_load_memory(bytes, size, &md, &m), SW_ERROR_INVALID_ARGUMENT);
        ck_assert_int_eq(sw_model_load_file(path, &md, &m), SW_ERROR_INVALID_ARGUMENT);
        ck_assert_ptr_null(m);
    }
    md.size = (uint32_t)sizeof md + 8;
    ck_assert_int_eq(sw_model_load_memory(bytes, size, &md, &m), SW_ERROR_INVALID_ARGUMENT);

    sw_walk_desc wd = bind_desc();
    sw_character_desc cd = {0};
    cd.walk = fx.walk;
    sw_layout layout = fx.cycle.layout;
    wd.layout = &layout;
    const uint32_t good[] = {0, (uint32_t)sizeof wd, (uint32_t)sizeof cd, (uint32_t)sizeof layout};
    for (int g = 0; g < 2; g++) {
        sw_walk *w = NULL;
        sw_character *ch = NULL;
        wd.size = good[g ? 1 : 0];
        cd.size = good[g ? 2 : 0];
        layout.size = good[g ? 3 : 0];
        ck_assert_int_eq(sw_walk_create(fx.model, &wd, &w), SW_OK);
        ck_assert_int_eq(sw_character_create(fx.model, &cd, &ch), SW_OK);
        ck_assert_int_eq(sw_model_check_layout(fx.model, 66, &layout, NULL), SW_OK);
        sw_walk_destroy(w);
        sw_character_destroy(ch);
    }
    for (size_t k = 0; k < sizeof bad_sizes / sizeof bad_sizes[0]; k++) {
        sw_walk *w = NULL;
        sw_character *ch = NULL;
        wd.size = bad_sizes[k];
        ck_assert_int_eq(sw_walk_create(fx.model, &wd, &w), SW_ERROR_INVALID_ARGUMENT);
        wd.size = 0;
        layout.size = bad_sizes[k];
        ck_assert_int_eq(sw_walk_create(fx.model, &wd, &w), SW_ERROR_INVALID_ARGUMENT);
        ck_assert_int_eq(sw_model_check_layout(fx.model, 66, &layout, NULL), SW_ERROR_INVALID_ARGUMENT);
        layout.size = 0;
        cd.size = bad_sizes[k];
        ck_assert_int_eq(sw_character_create(fx.model, &cd, &ch), SW_ERROR_INVALID_ARGUMENT);
        ck_assert_int_eq(sw_character_memory_size(fx.model, &cd, NULL, NULL), SW_ERROR_INVALID_ARGUMENT);
        cd.size = 0;
        ck_assert_ptr_null(w);
        ck_assert_ptr_null(ch);
    }
}
END_TEST

/* Outputs at float alignment only: the same bits at every 4-byte offset from a 16-byte
 * boundary (cglm's versor faulted at the unaligned ones). Under UBSan a misaligned access
 * inside the library would also be reported. */
START_TEST(test_misaligned_outputs) {
    const int J = fx.info.joint_count;
    const size_t n = 4 * (size_t)J;
    float *storage = aligned_alloc(16, (n + 16) * sizeof(float));
    float *first_q = malloc(n * sizeof *first_q), *first_a = malloc(n * sizeof *first_a);
    ck_assert(((uintptr_t)storage & 15u) == 0);
    sw_character *ch = character_at(0.3f, 8.0f);
    float root0[3], delta0[3], q0[4], m0[3][3];
    const float xyz[3] = {10.0f, -35.0f, 70.0f};
    for (int off = 0; off < 4; off++) {
        float *out = storage + off;
        float root[3];
        ck_assert_int_eq(sw_character_pose_quat(ch, out, n, root), SW_OK);
        if (off == 0) {
            memcpy(first_q, out, n * sizeof *out);
            memcpy(root0, root, sizeof root);
        }
        ck_assert(memcmp(out, first_q, n * sizeof *out) == 0);
        ck_assert(memcmp(root, root0, sizeof root) == 0);
        ck_assert_int_eq(sw_character_pose_additive(ch, SW_ADDITIVE_PRE_MULTIPLY, out, n, root), SW_OK);
        if (off == 0) {
            memcpy(first_a, out, n * sizeof *out);
            memcpy(delta0, root, sizeof root);
        }
        ck_assert(memcmp(out, first_a, n * sizeof *out) == 0);
        ck_assert(memcmp(root, delta0, sizeof root) == 0);
        sw_euler_to_quat(xyz, SW_ORDER_ZXY, out);
        if (off == 0) memcpy(q0, out, sizeof q0);
        ck_assert(memcmp(out, q0, sizeof q0) == 0);
        float (*m)[3] = (float(*)[3])(void *)out;
        sw_euler_to_mat3(xyz, SW_ORDER_ZXY, m);
        if (off == 0) memcpy(m0, m, sizeof m0);
        ck_assert(memcmp(m, m0, sizeof m0) == 0);
    }
    /* and the values are rotations: unit quaternions */
    for (int j = 0; j < J; j++) {
        const float *q = first_q + 4 * j;
        ck_assert_double_eq_tol(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-5);
    }
    sw_character_destroy(ch);
    free(storage);
    free(first_q);
    free(first_a);
}
END_TEST

/* A buffer below the pose's size is refused and left as it was; an exact one is filled (the
 * buffers are malloc'ed at exactly the size given, so ASan sees a write past them). */
START_TEST(test_capacities) {
    const size_t C = (size_t)fx.info.channel_count, n = 4 * (size_t)fx.info.joint_count;
    sw_character *ch = character_at(0.6f, 5.0f);
    float *pose = malloc(C * sizeof *pose), *q = malloc(n * sizeof *q), root[3] = {-7.0f, -7.0f, -7.0f};
    for (size_t i = 0; i < C; i++) pose[i] = -7.0f;
    for (size_t i = 0; i < n; i++) q[i] = -7.0f;
    ck_assert_int_eq(sw_character_pose(ch, pose, C - 1), SW_ERROR_BUFFER_TOO_SMALL);
    ck_assert_int_eq(sw_character_pose(ch, pose, 0), SW_ERROR_BUFFER_TOO_SMALL);
    ck_assert_int_eq(sw_character_pose_quat(ch, q, n - 1, root), SW_ERROR_BUFFER_TOO_SMALL);
    ck_assert_int_eq(sw_character_pose_additive(ch, SW_ADDITIVE_POST_MULTIPLY, q, n - 1, root),
                     SW_ERROR_BUFFER_TOO_SMALL);
    ck_assert_int_eq(sw_character_pose_additive(ch, (sw_additive_mode)2, q, n, root), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_character_pose_quat(ch, q, n, NULL), SW_ERROR_INVALID_ARGUMENT);
    for (size_t i = 0; i < C; i++) ck_assert_float_eq(pose[i], -7.0f);
    for (size_t i = 0; i < n; i++) ck_assert_float_eq(q[i], -7.0f);
    for (int k = 0; k < 3; k++) ck_assert_float_eq(root[k], -7.0f);
    ck_assert_int_eq(sw_character_pose(ch, pose, C), SW_OK);
    ck_assert_int_eq(sw_character_pose_quat(ch, q, n, root), SW_OK);
    ck_assert_int_eq(sw_character_pose_additive(ch, SW_ADDITIVE_POST_MULTIPLY, q, n, root), SW_OK);
    ck_assert_float_ne(pose[C - 1], -7.0f);
    ck_assert_float_ne(q[n - 1], -7.0f);
    sw_character_destroy(ch);
    free(pose);
    free(q);
}
END_TEST

START_TEST(test_memory_queries) {
    size_t bytes = 0, scratch = 0;
    const int N = fx.cycle.frame_count;
    ck_assert_int_eq(sw_walk_memory_size(fx.model, N, &bytes, &scratch), SW_OK);
    ck_assert_uint_gt(bytes, 4 * (size_t)N * 66);
    ck_assert_uint_gt(scratch, 12 * (size_t)N * (size_t)fx.info.frame_count);
    ck_assert_int_eq(sw_walk_memory_size(fx.model, N, NULL, NULL), SW_OK);
    ck_assert_int_eq(sw_walk_memory_size(NULL, N, &bytes, &scratch), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_walk_memory_size(fx.model, 2, &bytes, &scratch), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_walk_memory_size(fx.model, SW_WALK_MAX_FRAMES + 1, &bytes, &scratch),
                     SW_ERROR_INVALID_ARGUMENT);
    /* a character over a shared walk needs no scratch; one binding its cycle the walk's */
    sw_character_desc cd = {0};
    cd.walk = fx.walk;
    size_t c_bytes = 0, c_scratch = 1;
    ck_assert_int_eq(sw_character_memory_size(fx.model, &cd, &c_bytes, &c_scratch), SW_OK);
    ck_assert_uint_eq(c_scratch, 0);
    ck_assert_uint_lt(c_bytes, 256);
    sw_walk_desc wd = bind_desc();
    cd.walk = NULL;
    cd.bind = &wd;
    ck_assert_int_eq(sw_character_memory_size(fx.model, &cd, &c_bytes, &c_scratch), SW_OK);
    ck_assert_uint_eq(c_scratch, scratch);
    ck_assert_uint_gt(c_bytes, bytes);
    ck_assert_int_eq(sw_character_memory_size(fx.model, NULL, &c_bytes, &c_scratch), SW_ERROR_INVALID_ARGUMENT);
}
END_TEST

/* The options whose 0 means a default can still ask for the value 0: limit_margin through
 * SW_LIMIT_MARGIN_NONE (the clamp at the data's range itself, 10 below the default's), and
 * extrapolation 1 (none beyond the fitted range). */
START_TEST(test_zero_defaults) {
    const size_t C = (size_t)fx.info.channel_count;
    float *wide = malloc(C * sizeof *wide), *tight = malloc(C * sizeof *tight);
    sw_character_desc cd = {0};
    cd.walk = fx.walk;
    cd.limits = 1;
    cd.extrapolation = 100.0f;
    cd.start_slope = 900.0f; /* far beyond every channel's range */
    cd.start_phase = 0.45f;
    sw_character *a = NULL, *b = NULL;
    ck_assert_int_eq(sw_character_create(fx.model, &cd, &a), SW_OK);
    cd.limit_margin = SW_LIMIT_MARGIN_NONE;
    ck_assert_int_eq(sw_character_create(fx.model, &cd, &b), SW_OK);
    sw_character_pose(a, wide, C);
    sw_character_pose(b, tight, C);
    int at_margin = 0;
    for (size_t c = 0; c < C; c++) {
        double d = fabs((double)wide[c] - (double)tight[c]);
        ck_assert_msg(d <= 10.0 + 1e-4, "channel %zu: %g apart", c, d);
        at_margin += fabs(d - 10.0) < 1e-3; /* clamped at both: exactly the margin apart */
    }
    ck_assert_int_gt(at_margin, 5);
    sw_character_destroy(a);
    sw_character_destroy(b);
    cd.limit_margin = -0.5f;
    ck_assert_int_eq(sw_character_create(fx.model, &cd, &a), SW_ERROR_INVALID_ARGUMENT);
    /* extrapolation 1: the slope stops at the fitted maximum (10 here) */
    cd.limit_margin = 0.0f;
    cd.extrapolation = 1.0f;
    ck_assert_int_eq(sw_character_create(fx.model, &cd, &a), SW_OK);
    sw_character_state st;
    ck_assert_int_eq(sw_character_get_state(a, &st), SW_OK);
    ck_assert_double_eq_tol(st.slope, fx.info.parameter_max, 1e-6);
    ck_assert_int_eq(st.clamped, 1);
    sw_character_destroy(a);
    free(wide);
    free(tight);
}
END_TEST

Suite *sw_abi_suite(void) {
    Suite *s = suite_create("abi");
    TCase *tc = tcase_create("rules");
    tcase_add_unchecked_fixture(tc, fixture_setup, fixture_teardown);
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_version);
    tcase_add_test(tc, test_enums_are_32_bits);
    tcase_add_test(tc, test_result_names);
    tcase_add_test(tc, test_desc_sizes);
    tcase_add_test(tc, test_misaligned_outputs);
    tcase_add_test(tc, test_capacities);
    tcase_add_test(tc, test_memory_queries);
    tcase_add_test(tc, test_zero_defaults);
    suite_add_tcase(s, tc);
    return s;
}
