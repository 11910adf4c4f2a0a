/* The layout check (src/layout.c): a cycle laid out otherwise than the model's skeleton is
 * refused before a value of it is read, with SW_ERROR_LAYOUT_MISMATCH and a sentence naming the
 * first difference. Every wrong buffer here is allocated at exactly its own size, so under
 * AddressSanitizer any read past it (a 42-channel cycle read as 66 would be one) fails the test. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

Suite *sw_layout_suite(void);

static struct {
    int ready;
    sw_gen_desc gen;
    sw_model *model;          /* fitted on the generator's 21 joints, 66 channels */
    sw_level_cycle cycle;     /* a level cycle in that layout, with its layout */
} fx;

static void fixture_setup(void) {
    if (fx.ready) return;
    fx.gen = sw_test_small_set(77);
    sw_test_fit_model(&fx.gen, NULL, &fx.model);
    sw_test_level_cycle(&fx.gen, 0, 0.0, &fx.cycle);
    fx.ready = 1;
}

static void fixture_teardown(void) {}

/* A cycle of n frames and `channels` floats per frame in a block of exactly that size,
 * smooth and finite (so that only the layout can be what is refused). */
static float *exact_cycle(int n, size_t channels) {
    float *v = malloc((size_t)n * channels * sizeof *v);
    ck_assert_ptr_nonnull(v);
    for (int f = 0; f < n; f++)
        for (size_t c = 0; c < channels; c++) v[(size_t)f * channels + c] = 10.0f * sinf(0.2f * (float)f + (float)c);
    return v;
}

static sw_walk_desc desc_of(const float *cycle, size_t channels, int frames, const sw_layout *layout) {
    sw_walk_desc d = {0};
    d.cycle = cycle;
    d.channel_count = channels;
    d.frame_count = frames;
    d.frame_rate = 120.0f;
    d.layout = layout;
    return d;
}

/* Binding refuses it, as a walk and as a character's own cycle, and leaves *out NULL. */
static void assert_refused(const sw_walk_desc *d) {
    sw_walk *w = (sw_walk *)&fx; /* a stale value the call must reset */
    ck_assert_int_eq(sw_walk_create(fx.model, d, &w), SW_ERROR_LAYOUT_MISMATCH);
    ck_assert_ptr_null(w);
    sw_character_desc cd = {0};
    cd.bind = d;
    sw_character *ch = (sw_character *)&fx;
    ck_assert_int_eq(sw_character_create(fx.model, &cd, &ch), SW_ERROR_LAYOUT_MISMATCH);
    ck_assert_ptr_null(ch);
    size_t bytes = 1, scratch = 1;
    ck_assert_int_eq(sw_character_memory_size(fx.model, &cd, &bytes, &scratch), SW_ERROR_LAYOUT_MISMATCH);
}

/* Cycles whose channel count alone differs from the model's 66 (42 and 132, CMU's count, well
 * away; 65 and 67, one either side; 0) are refused with the count named. */
START_TEST(test_wrong_channel_counts) {
    const size_t counts[] = {42, 132, 65, 67, 0};
    const int N = 40;
    for (size_t k = 0; k < sizeof counts / sizeof counts[0]; k++) {
        float *cycle = exact_cycle(N, counts[k] ? counts[k] : 1);
        sw_walk_desc d = desc_of(cycle, counts[k], N, NULL);
        assert_refused(&d);
        sw_layout_mismatch m;
        ck_assert_int_eq(sw_model_check_layout(fx.model, counts[k], NULL, &m), SW_ERROR_LAYOUT_MISMATCH);
        ck_assert_int_eq(m.difference, SW_LAYOUT_CHANNEL_COUNT);
        ck_assert_int_eq(m.given, (long)counts[k]);
        ck_assert_int_eq(m.expected, 66);
        ck_assert_int_eq(m.joint, -1);
        char want[128];
        snprintf(want, sizeof want, "the cycle has %zu channels per frame, the model 66", counts[k]);
        ck_assert_str_eq(m.message, want);
        free(cycle);
    }
}
END_TEST

/* The real 132-channel case: a CMU walk's level cycle with its own layout. The first joint
 * that differs is named (the CMU root is 'hip'), not only the count. */
START_TEST(test_cmu_cycle_is_refused) {
    char path[1024];
    if (!sw_test_cmu_path("35_01", path, sizeof path)) {
        sw_test_skip("a CMU cycle against the generator's model", "../shared/data/cmu is absent");
        return;
    }
    sw_bvh bvh;
    sw_error err;
    ck_assert_int_eq(sw_bvh_read_file(path, NULL, &bvh, &err), SW_OK);
    sw_level_cycle cycle;
    ck_assert_int_eq(sw_level_cycle_from_bvh(&bvh, NULL, 1.0, &cycle, &err), SW_OK);
    ck_assert_int_eq(cycle.channel_count, 132);
    sw_walk_desc d = desc_of(cycle.values, (size_t)cycle.channel_count, cycle.frame_count, &cycle.layout);
    assert_refused(&d);
    sw_layout_mismatch m;
    ck_assert_int_eq(sw_model_check_layout(fx.model, 132, &cycle.layout, &m), SW_ERROR_LAYOUT_MISMATCH);
    ck_assert_int_eq(m.difference, SW_LAYOUT_JOINT_NAME);
    ck_assert_int_eq(m.joint, 0);
    ck_assert_str_eq(m.message, "joint 0 is named 'hip', the model's 'Hips'");
    /* Without the layout the count alone still refuses it. */
    d.layout = NULL;
    assert_refused(&d);
    sw_level_cycle_free(&cycle);
    sw_bvh_free(&bvh);
}
END_TEST

/* The model's own layout agrees, with and without every optional array. */
START_TEST(test_own_layout_agrees) {
    sw_layout_mismatch m;
    ck_assert_int_eq(sw_model_check_layout(fx.model, 66, &fx.cycle.layout, &m), SW_OK);
    ck_assert_int_eq(m.difference, SW_LAYOUT_SAME);
    ck_assert_str_eq(m.message, "the layouts agree");
    ck_assert_int_eq(sw_model_check_layout(fx.model, 66, NULL, NULL), SW_OK);
    sw_layout partial = fx.cycle.layout;
    partial.joint_names = NULL;
    partial.joint_parents = NULL;
    ck_assert_int_eq(sw_model_check_layout(fx.model, 66, &partial, &m), SW_OK);
    partial = fx.cycle.layout;
    partial.joint_count = 0; /* joints not checked; the channel types still are */
    ck_assert_int_eq(sw_model_check_layout(fx.model, 66, &partial, &m), SW_OK);
    sw_walk_desc d = desc_of(fx.cycle.values, 66, fx.cycle.frame_count, &fx.cycle.layout);
    sw_walk *w = NULL;
    ck_assert_int_eq(sw_walk_create(fx.model, &d, &w), SW_OK);
    sw_walk_destroy(w);
}
END_TEST

/* Copies of the model's layout with one thing changed, in arrays of exactly joint_count and
 * channel_count entries. */
typedef struct edited_layout {
    sw_layout layout;
    const char **names;
    int *parents;
    uint8_t *counts, *types;
    char (*text)[SW_NAME_MAX];
} edited_layout;

static void edit_make(edited_layout *e, size_t joints, size_t channels) {
    const sw_layout *src = &fx.cycle.layout;
    e->names = malloc(joints * sizeof *e->names);
    e->parents = malloc(joints * sizeof *e->parents);
    e->counts = malloc(joints);
    e->types = malloc(channels ? channels : 1);
    e->text = malloc(joints * sizeof *e->text);
    for (size_t j = 0; j < joints; j++) {
        size_t from = j < src->joint_count ? j : src->joint_count - 1;
        snprintf(e->text[j], SW_NAME_MAX, "%s", src->joint_names[from]);
        e->names[j] = e->text[j];
        e->parents[j] = src->joint_parents[from];
        e->counts[j] = src->joint_channel_counts[from];
    }
    for (size_t c = 0; c < channels; c++) e->types[c] = src->channel_types[c < 66 ? c : 65];
    e->layout = (sw_layout){0};
    e->layout.joint_count = joints;
    e->layout.joint_names = e->names;
    e->layout.joint_parents = e->parents;
    e->layout.joint_channel_counts = e->counts;
    e->layout.channel_types = e->types;
}

static void edit_free(edited_layout *e) {
    free(e->names);
    free(e->parents);
    free(e->counts);
    free(e->types);
    free(e->text);
}

enum { EDIT_NAME, EDIT_PARENT, EDIT_JOINT_CHANNELS, EDIT_TYPE, EDIT_FEWER_JOINTS, EDIT_MORE_JOINTS, EDIT_COUNT };

/* Each kind of difference: its code, the joint and channel it names, the numbers and the
 * sentence. The standard skeleton: joint 0 Hips (6 channels), then 20 joints of 3 (Z, X, Y
 * rotation), so joint j > 0 at channels 3 j + 3 .. 3 j + 5: joint 17 RightUpLeg at 54..56,
 * parent 0. */
START_TEST(test_each_difference_is_named) {
    edited_layout e;
    size_t joints = 21, channels = 66;
    if (_i == EDIT_FEWER_JOINTS) joints = 20, channels = 63;
    if (_i == EDIT_MORE_JOINTS) joints = 22, channels = 69;
    edit_make(&e, joints, channels);
    sw_layout_difference what = SW_LAYOUT_SAME;
    int joint = -1, channel = -1;
    long given = 0, expected = 0;
    const char *sentence = NULL;
    switch (_i) {
    case EDIT_NAME:
        snprintf(e.text[17], SW_NAME_MAX, "RightThigh");
        what = SW_LAYOUT_JOINT_NAME, joint = 17;
        sentence = "joint 17 is named 'RightThigh', the model's 'RightUpLeg'";
        break;
    case EDIT_PARENT:
        e.parents[17] = 1;
        what = SW_LAYOUT_JOINT_PARENT, joint = 17, given = 1, expected = 0;
        sentence = "joint 17 ('RightUpLeg') has parent 1, the model's has parent 0";
        break;
    case EDIT_JOINT_CHANNELS:
        e.counts[3] = 6;
        what = SW_LAYOUT_JOINT_CHANNEL_COUNT, joint = 3, given = 6, expected = 3;
        break;
    case EDIT_TYPE:
        e.types[55] = 5; /* RightUpLeg's X rotation given as Z */
        what = SW_LAYOUT_CHANNEL_TYPE, joint = 17, channel = 55, given = 5, expected = 3;
        sentence = "channel 55 (joint 17 'RightUpLeg', its channel 1) is Zrotation, the model's is Xrotation";
        break;
    case EDIT_FEWER_JOINTS: /* the first 20 joints agree: then the count is the difference */
        what = SW_LAYOUT_JOINT_COUNT, given = 20, expected = 21;
        sentence = "the cycle has 20 joints, the model 21";
        break;
    case EDIT_MORE_JOINTS:
        what = SW_LAYOUT_JOINT_COUNT, given = 22, expected = 21;
        break;
    default: ck_abort();
    }
    sw_layout_mismatch m;
    ck_assert_int_eq(sw_model_check_layout(fx.model, channels, &e.layout, &m), SW_ERROR_LAYOUT_MISMATCH);
    ck_assert_int_eq(m.difference, what);
    ck_assert_int_eq(m.joint, joint);
    ck_assert_int_eq(m.channel, channel);
    if (given || expected) {
        ck_assert_int_eq(m.given, given);
        ck_assert_int_eq(m.expected, expected);
    }
    if (sentence) ck_assert_str_eq(m.message, sentence);
    ck_assert(strlen(m.message) > 10);
    /* A binding with this layout is refused, the cycle sized as the layout says. */
    float *cycle = exact_cycle(30, channels);
    sw_walk_desc d = desc_of(cycle, channels, 30, &e.layout);
    assert_refused(&d);
    free(cycle);
    edit_free(&e);
}
END_TEST

START_TEST(test_bad_layouts_are_invalid) {
    edited_layout e;
    edit_make(&e, 21, 66);
    e.names[4] = NULL;
    ck_assert_int_eq(sw_model_check_layout(fx.model, 66, &e.layout, NULL), SW_ERROR_INVALID_ARGUMENT);
    e.names[4] = e.text[4];
    e.layout.size = 7; /* not a layout size this library knows */
    ck_assert_int_eq(sw_model_check_layout(fx.model, 66, &e.layout, NULL), SW_ERROR_INVALID_ARGUMENT);
    sw_walk_desc d = desc_of(fx.cycle.values, 66, fx.cycle.frame_count, &e.layout);
    sw_walk *w = NULL;
    ck_assert_int_eq(sw_walk_create(fx.model, &d, &w), SW_ERROR_INVALID_ARGUMENT);
    e.layout.size = (uint32_t)sizeof e.layout;
    ck_assert_int_eq(sw_model_check_layout(fx.model, 66, &e.layout, NULL), SW_OK);
    ck_assert_int_eq(sw_model_check_layout(NULL, 66, &e.layout, NULL), SW_ERROR_INVALID_ARGUMENT);
    /* A joint count far beyond the model's reads no further than the model's joints: the
     * arrays here hold 21 entries, and ASan would see a read of the 22nd. */
    e.layout.joint_count = 1000000;
    sw_layout_mismatch m;
    ck_assert_int_eq(sw_model_check_layout(fx.model, 66, &e.layout, &m), SW_ERROR_LAYOUT_MISMATCH);
    ck_assert_int_eq(m.difference, SW_LAYOUT_JOINT_COUNT);
    ck_assert_int_eq(m.given, 1000000);
    edit_free(&e);
}
END_TEST

Suite *sw_layout_suite(void) {
    Suite *s = suite_create("layout");
    TCase *tc = tcase_create("check");
    tcase_add_unchecked_fixture(tc, fixture_setup, fixture_teardown);
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_wrong_channel_counts);
    tcase_add_test(tc, test_own_layout_agrees);
    tcase_add_loop_test(tc, test_each_difference_is_named, 0, EDIT_COUNT);
    tcase_add_test(tc, test_bad_layouts_are_invalid);
    suite_add_tcase(s, tc);
    TCase *cmu = tcase_create("cmu");
    tcase_set_tags(cmu, SW_TEST_CMU_TAG);
    tcase_add_unchecked_fixture(cmu, fixture_setup, fixture_teardown);
    tcase_set_timeout(cmu, 120);
    tcase_add_test(cmu, test_cmu_cycle_is_refused);
    suite_add_tcase(s, cmu);
    return s;
}
