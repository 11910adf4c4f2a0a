/* Model files: writer and loader agree, every corruption gets its own code, the committed
 * version-1 fixture loads with exact values. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "crc32.h"
#include "model_format.h"
#include "test_util.h"

Suite *sw_model_suite(void);

/* A small model whose every value is a formula, so a test can check any value it loads:
 * 3 joints (root with 6 channels, two with 3), C = 12, M = 8, two sides with 2 and 1
 * components. */
enum { TJ = 3, TC = 12, TM = 8 };

typedef struct test_model {
    sw_joint joints[TJ];
    sw_skeleton skeleton;
    double reference[TM * TC], mean[TM * TC], weights[TC], ranges[2 * TC];
    int pca_index[3];
    double r[3], intercept[3], slope[3], components[3 * TM * TC];
    sw_model_data data;
} test_model;

static double formula(int which, int i) { return sin(0.37 * i + which) * (10.0 + which); }

static void make_test_model(test_model *t, int downhill) {
    memset(t, 0, sizeof *t);
    const char *names[TJ] = {"Hips", "mixamorig:Spine", "RightUpLeg"};
    for (int j = 0; j < TJ; j++) {
        sw_joint *joint = &t->joints[j];
        strcpy(joint->name, names[j]);
        joint->parent = j - 1;
        joint->channel_count = j == 0 ? 6 : 3;
        joint->first_channel = j == 0 ? 0 : 3 + 3 * j;
        for (int k = 0; k < joint->channel_count; k++)
            joint->channels[k] = (sw_channel_type)(j == 0 ? k : 5 - k);
        for (int k = 0; k < 3; k++) joint->offset[k] = formula(7, 3 * j + k);
        joint->has_end_site = j == 2;
        joint->end_site[1] = j == 2 ? -42.5 : 0.0;
    }
    t->skeleton = (sw_skeleton){TJ, TC, t->joints};
    for (int i = 0; i < TM * TC; i++) {
        t->reference[i] = formula(1, i);
        t->mean[i] = formula(2, i);
    }
    for (int c = 0; c < TC; c++) {
        t->weights[c] = c >= 9 ? 1.0 : 0.0;
        t->ranges[2 * c] = -90.0 - c;
        t->ranges[2 * c + 1] = 90.0 + c;
    }
    for (int q = 0; q < 3; q++) {
        t->pca_index[q] = q == 2 ? 0 : 2 * q + 1;
        t->r[q] = 0.75 + 0.1 * q;
        t->intercept[q] = formula(3, q);
        t->slope[q] = formula(4, q) / 10.0;
    }
    for (int i = 0; i < 3 * TM * TC; i++) t->components[i] = formula(5, i) / 100.0;
    sw_model_data *d = &t->data;
    d->skeleton = &t->skeleton;
    d->frame_count = TM;
    d->people_count = 6;
    d->sample_count = 30;
    d->parameter = "slope_deg";
    d->parameter_min = downhill ? -10.0 : 0.0;
    d->parameter_max = 20.0;
    d->reference_duration = 1.125;
    d->dtw_band = 0.25;
    d->dtw_slope_factor = 2.0;
    d->dtw_max_run = 3;
    d->reference = t->reference;
    d->mean = t->mean;
    d->weights = t->weights;
    d->ranges = t->ranges;
    d->side_count = downhill ? 2 : 1;
    d->sides[0] = (sw_model_side_data){0, 2, t->pca_index, t->r, t->intercept, t->slope, t->components, 1.1, 0.004};
    d->sides[1] = (sw_model_side_data){1,           1,           t->pca_index + 2, t->r + 2, t->intercept + 2,
                                       t->slope + 2, t->components + 2 * TM * TC, 1.1, -0.002};
}

static unsigned char *write_test_model(int downhill, size_t *size) {
    test_model t;
    make_test_model(&t, downhill);
    unsigned char *bytes;
    sw_error err;
    ck_assert_msg(sw_model_write_memory(&t.data, &bytes, size, &err) == SW_OK, "%s", err.message);
    return bytes;
}

/* Every value the loader returns equals the written double rounded to float (or the double
 * itself for the f64 fields): exact comparisons. */
static void check_loaded(const sw_model *model, int downhill, size_t file_size, int version) {
    test_model t;
    make_test_model(&t, downhill);
    sw_model_info info;
    sw_model_get_info(model, &info);
    ck_assert_int_eq(info.format_version, version);
    ck_assert_uint_eq(info.file_size, file_size);
    ck_assert_int_eq(info.channel_count, TC);
    ck_assert_int_eq(info.frame_count, TM);
    ck_assert_int_eq(info.joint_count, TJ);
    ck_assert_int_eq(info.people_count, 6);
    ck_assert_int_eq(info.sample_count, 30);
    ck_assert_int_eq(info.side_count, downhill ? 2 : 1);
    ck_assert_str_eq(info.parameter, "slope_deg");
    ck_assert_double_eq(info.parameter_min, downhill ? -10.0 : 0.0);
    ck_assert_double_eq(info.parameter_max, 20.0);
    ck_assert_double_eq(info.reference_duration, 1.125);
    ck_assert_double_eq(info.dtw_band, 0.25);
    ck_assert_double_eq(info.dtw_slope_factor, 2.0);
    ck_assert_int_eq(info.dtw_max_run, 3);
    for (int j = 0; j < TJ; j++) {
        sw_model_joint mj;
        ck_assert_int_eq(sw_model_get_joint(model, j, &mj), SW_OK);
        ck_assert_str_eq(mj.name, t.joints[j].name);
        ck_assert_int_eq(mj.parent, t.joints[j].parent);
        ck_assert_int_eq(mj.channel_count, t.joints[j].channel_count);
        ck_assert_int_eq(mj.first_channel, t.joints[j].first_channel);
        for (int k = 0; k < mj.channel_count; k++) ck_assert_int_eq(mj.channels[k], (int)t.joints[j].channels[k]);
        for (int k = 0; k < 3; k++) ck_assert_double_eq(mj.offset[k], t.joints[j].offset[k]);
        ck_assert_int_eq(mj.has_end_site, t.joints[j].has_end_site);
        ck_assert_double_eq(mj.end_site[1], t.joints[j].end_site[1]);
    }
    sw_model_joint none;
    ck_assert_int_eq(sw_model_get_joint(model, TJ, &none), SW_ERROR_INDEX_OUT_OF_RANGE);
    ck_assert_int_eq(sw_model_get_joint(model, -1, &none), SW_ERROR_INDEX_OUT_OF_RANGE);
    ck_assert_int_eq(sw_model_get_joint(NULL, 0, &none), SW_ERROR_INVALID_ARGUMENT);
    for (int i = 0; i < TM * TC; i++) {
        ck_assert_float_eq(sw_model_reference(model)[i], (float)t.reference[i]);
        ck_assert_float_eq(sw_model_mean(model)[i], (float)t.mean[i]);
    }
    for (int c = 0; c < TC; c++) {
        ck_assert_float_eq(sw_model_weights(model)[c], (float)t.weights[c]);
        ck_assert_float_eq(sw_model_channel_ranges(model)[2 * c + 1], (float)t.ranges[2 * c + 1]);
    }
    for (int s = 0; s < (downhill ? 2 : 1); s++) {
        sw_model_side side;
        ck_assert_int_eq(sw_model_get_side(model, s, &side), SW_OK);
        const sw_model_side_data *want = &t.data.sides[s];
        ck_assert_int_eq(side.side, s);
        ck_assert_int_eq(side.component_count, want->component_count);
        ck_assert_double_eq(side.cycle_intercept, want->cycle_intercept);
        ck_assert_double_eq(side.cycle_slope, want->cycle_slope);
        for (int q = 0; q < side.component_count; q++) {
            ck_assert_int_eq(side.pca_index[q], want->pca_index[q]);
            ck_assert_double_eq(side.r[q], want->r[q]);
            ck_assert_double_eq(side.intercept[q], want->intercept[q]);
            ck_assert_double_eq(side.slope[q], want->slope[q]);
        }
        for (int i = 0; i < side.component_count * TM * TC; i++)
            ck_assert_float_eq(side.components[i], (float)want->components[i]);
    }
    sw_model_side absent;
    ck_assert_int_eq(sw_model_get_side(model, downhill ? 2 : 1, &absent), SW_ERROR_INDEX_OUT_OF_RANGE);
}

START_TEST(round_trip_and_determinism) {
    size_t size, size2;
    unsigned char *a = write_test_model(_i, &size), *b = write_test_model(_i, &size2);
    ck_assert_uint_eq(size, size2);
    ck_assert_int_eq(memcmp(a, b, size), 0);
    sw_model *model;
    ck_assert_int_eq(sw_model_load_memory(a, size, NULL, &model), SW_OK);
    check_loaded(model, _i, size, SW_MODEL_FORMAT_VERSION);
    sw_model_destroy(model);
    free(a);
    free(b);
}
END_TEST

/* The committed version-1 fixture loads, forever, with the exact values of the formulas. */
START_TEST(committed_v1_fixture_loads) {
    sw_model *model;
    const char *path = SW_TEST_DATA_DIR "/model_v1.swm";
    ck_assert_int_eq(sw_model_load_file(path, NULL, &model), SW_OK);
    FILE *f = fopen(path, "rb");
    ck_assert_ptr_nonnull(f);
    fseek(f, 0, SEEK_END);
    size_t size = (size_t)ftell(f);
    fclose(f);
    check_loaded(model, 1, size, 1);
    sw_model_alignment al;
    ck_assert_int_eq(sw_model_get_alignment(model, &al), SW_OK);
    ck_assert_int_eq(al.method, 0); /* no ALGN section: the paper's DTW, no gait events */
    ck_assert_int_eq(al.has_gait_events, 0);
    sw_model_destroy(model);
}
END_TEST

/* Given the fixture's data (no ALGN section), the writer writes the fixture's very bytes but
 * for the format version (the header's, outside the payload's CRC). */
START_TEST(writer_reproduces_the_fixture) {
    size_t size;
    unsigned char *bytes = write_test_model(1, &size);
    FILE *f = fopen(SW_TEST_DATA_DIR "/model_v1.swm", "rb");
    ck_assert_ptr_nonnull(f);
    unsigned char *fixture = malloc(size + 1);
    size_t got = fread(fixture, 1, size + 1, f);
    fclose(f);
    ck_assert_uint_eq(got, size);
    ck_assert_uint_eq(sw__rd_u32(fixture + 8), 1);
    ck_assert_uint_eq(sw__rd_u32(bytes + 8), SW_MODEL_FORMAT_VERSION);
    sw__wr_u32(fixture + 8, SW_MODEL_FORMAT_VERSION);
    ck_assert_int_eq(memcmp(fixture, bytes, size), 0);
    free(fixture);
    free(bytes);
}
END_TEST

/* The offline check gives the loader's code and names the section and field. */
static void assert_explained(const unsigned char *bytes, size_t size, sw_result loader, const char *says) {
    sw_error err;
    ck_assert_int_eq(sw_model_check_memory(bytes, size, "m.swm", &err), loader);
    ck_assert_int_eq(err.result, loader);
    ck_assert_str_eq(err.file, "m.swm");
    ck_assert_msg(strstr(err.message, says), "expected '%s' in '%s'", says, err.message);
    ck_assert_ptr_nonnull(strstr(err.message, sw_result_string(loader)));
}

/* Corruptions of the header: each field in turn. */
static const struct {
    const char *what;
    size_t offset;
    uint32_t value;
    sw_result expected;
    const char *says; /* in sw_model_check_memory's message */
} header_cases[] = {
    {"magic", 0, 0x4D4F4443u, SW_ERROR_BAD_MAGIC, "header, magic: not a slopewalk model file"},
    {"magic line ending", 4, 0x0A1A0A0Au, SW_ERROR_BAD_MAGIC, "header, magic"},
    {"version 0", 8, 0, SW_ERROR_VERSION_TOO_OLD, "header, format_version: 0, older than 1"},
    {"version after the newest", 8, SW_MODEL_FORMAT_VERSION + 1, SW_ERROR_VERSION_TOO_NEW, "newer than this library's"},
    {"version huge", 8, 0xFFFFFFFFu, SW_ERROR_VERSION_TOO_NEW, "header, format_version: 4294967295"},
    {"header size", 12, 48, SW_ERROR_BAD_HEADER, "header, header_size: 48, not 40"},
    {"header size 0", 12, 0, SW_ERROR_BAD_HEADER, "header, header_size: 0"},
    {"unknown flag", 16, 2, SW_ERROR_BAD_HEADER, "header, flags: unknown bits 0x2"},
    {"flag without downhill side", 16, 1, SW_ERROR_BAD_HEADER, "header, flags: the downhill bit is set, and the file has no downhill SIDE"},
    {"no sections", 20, 0, SW_ERROR_BAD_HEADER, "header, section_count: 0 is outside 1..64"},
    {"too many sections", 20, 65, SW_ERROR_BAD_HEADER, "header, section_count: 65"},
    {"one section fewer", 20, 6, SW_ERROR_BAD_SECTION, "bytes after the last of the 6 sections"},
    {"payload size low word up", 24, 0xFFFFFFF0u, SW_ERROR_TRUNCATED, "header, payload_size: "},
    {"payload size high word", 28, 1, SW_ERROR_TRUNCATED, "header, payload_size: "},
    {"crc", 32, 0x12345678u, SW_ERROR_CHECKSUM_MISMATCH, "header, payload_crc32: 0x12345678, the payload's is 0x"},
    {"reserved", 36, 1, SW_ERROR_BAD_HEADER, "header, reserved: not 0"},
};

START_TEST(every_header_field_wrong) {
    size_t size;
    unsigned char *bytes = write_test_model(0, &size);
    sw__wr_u32(bytes + header_cases[_i].offset, header_cases[_i].value);
    sw_model *model = (sw_model *)bytes;
    sw_result r = sw_model_load_memory(bytes, size, NULL, &model);
    ck_assert_msg(r == header_cases[_i].expected, "%s: got %s", header_cases[_i].what, sw_result_string(r));
    ck_assert_ptr_null(model);
    assert_explained(bytes, size, r, header_cases[_i].says);
    free(bytes);
}
END_TEST

START_TEST(payload_size_too_small_is_trailing_bytes) {
    size_t size;
    unsigned char *bytes = write_test_model(0, &size);
    unsigned char *longer = calloc(size + 4, 1);
    memcpy(longer, bytes, size);
    sw_model *model;
    ck_assert_int_eq(sw_model_load_memory(longer, size + 4, NULL, &model), SW_ERROR_BAD_HEADER);
    free(longer);
    free(bytes);
}
END_TEST

START_TEST(truncation_everywhere) {
    size_t size;
    unsigned char *bytes = write_test_model(1, &size);
    for (size_t n = 0; n < size; n++) {
        /* a copy of exactly n bytes, so ASan sees any read past the end */
        unsigned char *cut = malloc(n ? n : 1);
        memcpy(cut, bytes, n);
        sw_model *model;
        sw_result r = sw_model_load_memory(cut, n, NULL, &model);
        ck_assert_msg(r == SW_ERROR_TRUNCATED, "cut at %zu: %s", n, sw_result_string(r));
        free(cut);
    }
    free(bytes);
}
END_TEST

START_TEST(flipped_bytes_fail_the_crc) {
    size_t size;
    unsigned char *bytes = write_test_model(1, &size);
    for (size_t i = SW_MODEL_HEADER_SIZE; i < size; i += 7) {
        bytes[i] ^= 0x10;
        sw_model *model;
        ck_assert_int_eq(sw_model_load_memory(bytes, size, NULL, &model), SW_ERROR_CHECKSUM_MISMATCH);
        bytes[i] ^= 0x10;
    }
    free(bytes);
}
END_TEST

/* Offsets inside the payload of the fixed fields, for corruptions behind a valid CRC. */
static size_t meta_body(void) { return SW_MODEL_HEADER_SIZE + 8; }
static size_t skel_body(const unsigned char *b) {
    return meta_body() + ((sw__rd_u32(b + meta_body() - 4) + 3u) & ~3u) + 8;
}

static void fix_crc(unsigned char *b, size_t size) {
    sw__wr_u32(b + 32, sw__crc32(0, b + SW_MODEL_HEADER_SIZE, size - SW_MODEL_HEADER_SIZE));
}

typedef enum { SET_U32, SET_F64, SET_BYTE } edit_kind;

static const struct {
    const char *what;
    int in_skel;
    size_t offset;
    edit_kind kind;
    double value;
    sw_result expected;
    const char *says; /* in sw_model_check_memory's message */
} payload_cases[] = {
    {"channels over the cap", 0, 0, SET_U32, 1e6, SW_ERROR_LIMIT_EXCEEDED, "META, channel_count: 1000000 is outside 1..6144"},
    {"channels that overflow 32 bits in M x C", 0, 0, SET_U32, 4294967295.0, SW_ERROR_LIMIT_EXCEEDED, "META, channel_count: 4294967295"},
    {"channels 0", 0, 0, SET_U32, 0, SW_ERROR_LIMIT_EXCEEDED, "META, channel_count: 0"},
    {"channels one fewer", 0, 0, SET_U32, TC - 1, SW_ERROR_BAD_SECTION, "SKEL, joint 2: the joints' channels pass META's channel_count 11"},
    {"frames 3", 0, 4, SET_U32, 3, SW_ERROR_LIMIT_EXCEEDED, "META, frame_count: 3 is outside 4..1024"},
    {"frames one more", 0, 4, SET_U32, TM + 1, SW_ERROR_BAD_SECTION, "REFC: 384 bytes, M x C binary32 make 432"},
    {"joints over the cap", 0, 8, SET_U32, 5000, SW_ERROR_LIMIT_EXCEEDED, "META, joint_count: 5000"},
    {"joints one more", 0, 8, SET_U32, TJ + 1, SW_ERROR_BAD_SECTION, "SKEL: ends before joint 3 of 4"},
    {"people above samples", 0, 12, SET_U32, 31, SW_ERROR_LIMIT_EXCEEDED, "META, people: 31 is outside 0..30"},
    {"side count 3", 0, 20, SET_U32, 3, SW_ERROR_INDEX_OUT_OF_RANGE, "META, side_count: 3 is neither 1 nor 2"},
    {"side count 2 with one side", 0, 20, SET_U32, 2, SW_ERROR_MISSING_SECTION, "META, side_count: 2, but the file has 1 SIDE section"},
    {"parameter min NaN", 0, 24, SET_F64, NAN, SW_ERROR_NON_FINITE, "META, parameter_min: "},
    {"parameter max infinite", 0, 32, SET_F64, INFINITY, SW_ERROR_NON_FINITE, "META, parameter_max: inf is not finite"},
    {"parameter range inverted", 0, 24, SET_F64, 50.0, SW_ERROR_BAD_SECTION, "META, parameter_min: 50 is above parameter_max 20"},
    {"reference duration 0", 0, 40, SET_F64, 0.0, SW_ERROR_BAD_SECTION, "META, reference_duration: 0 is not above 0"},
    {"DTW band above 1", 0, 48, SET_F64, 1.5, SW_ERROR_BAD_SECTION, "META, dtw_band: 1.5 is outside (0, 1]"},
    {"DTW slope factor below 1", 0, 56, SET_F64, 0.5, SW_ERROR_BAD_SECTION, "META, dtw_slope_factor: 0.5 is outside [1, 1000]"},
    {"DTW slope factor NaN", 0, 56, SET_F64, NAN, SW_ERROR_NON_FINITE, "META, dtw_slope_factor: "},
    {"DTW run limit huge", 0, 64, SET_U32, 5000, SW_ERROR_LIMIT_EXCEEDED, "META, dtw_max_run: 5000"},
    {"name length 0", 0, 68, SET_U32, 0, SW_ERROR_LIMIT_EXCEEDED, "META, parameter name length: 0 is outside 1..63"},
    {"name length 64", 0, 68, SET_U32, 64, SW_ERROR_LIMIT_EXCEEDED, "META, parameter name length: 64"},
    {"name with a space", 0, SW_META_FIXED_SIZE, SET_BYTE, ' ', SW_ERROR_BAD_SECTION, "META, parameter name: byte 0 (0x20) is not a printable character"},
    {"root with a parent", 1, 1 + 4, SET_U32, 0, SW_ERROR_INDEX_OUT_OF_RANGE, "SKEL, joint 0 (Hips) parent: 0 is not -1 (the root)"},
    {"joint name length 0", 1, 0, SET_BYTE, 0, SW_ERROR_BAD_SECTION, "SKEL, joint 0: a name of 0 bytes, outside 1..63"},
    {"joint name length 255", 1, 0, SET_BYTE, 255, SW_ERROR_BAD_SECTION, "SKEL, joint 0: a name of 255 bytes"},
    {"root offset NaN", 1, 1 + 4 + 4, SET_F64, NAN, SW_ERROR_NON_FINITE, "SKEL, joint 0 (Hips) offset[0]: "},
    {"root channel count 7", 1, 1 + 4 + 4 + 24, SET_BYTE, 7, SW_ERROR_LIMIT_EXCEEDED, "SKEL, joint 0 (Hips) channel count: 7 is more than 6"},
    {"root channel type 6", 1, 1 + 4 + 4 + 24 + 1, SET_BYTE, 6, SW_ERROR_INDEX_OUT_OF_RANGE, "SKEL, joint 0 (Hips) channel 0 type: 6 is not 0..5"},
    {"root end-site flag 2", 1, 1 + 4 + 4 + 24 + 1 + 6, SET_BYTE, 2, SW_ERROR_BAD_SECTION, "SKEL, joint 0 (Hips) has_end_site: 2 is neither 0 nor 1"},
};

START_TEST(payload_corruptions_behind_a_valid_crc) {
    size_t size;
    unsigned char *b = write_test_model(0, &size);
    size_t at = (payload_cases[_i].in_skel ? skel_body(b) : meta_body()) + payload_cases[_i].offset;
    switch (payload_cases[_i].kind) {
    case SET_U32: sw__wr_u32(b + at, (uint32_t)payload_cases[_i].value); break;
    case SET_F64: sw__wr_f64(b + at, payload_cases[_i].value); break;
    case SET_BYTE: b[at] = (unsigned char)payload_cases[_i].value; break;
    }
    fix_crc(b, size);
    sw_model *model;
    sw_result r = sw_model_load_memory(b, size, NULL, &model);
    ck_assert_msg(r == payload_cases[_i].expected, "%s: got %s", payload_cases[_i].what, sw_result_string(r));
    ck_assert_ptr_null(model);
    assert_explained(b, size, r, payload_cases[_i].says);
    free(b);
}
END_TEST

/* Finds a section's body by tag in a written model. */
static size_t find_section(const unsigned char *b, size_t size, uint32_t tag) {
    size_t at = SW_MODEL_HEADER_SIZE;
    while (at + 8 <= size) {
        uint32_t t = sw__rd_u32(b + at), n = sw__rd_u32(b + at + 4);
        if (t == tag) return at + 8;
        at += 8 + ((n + 3u) & ~3u);
    }
    ck_abort_msg("no such section");
    return 0;
}

START_TEST(section_level_corruptions) {
    size_t size;
    unsigned char *b = write_test_model(1, &size);
    sw_model *model;
    /* a NaN inside the mean */
    size_t mean = find_section(b, size, SW_TAG_MEAN);
    unsigned char *c = malloc(size);
    memcpy(c, b, size);
    sw__wr_f32(c + mean + 4 * 5, NAN);
    fix_crc(c, size);
    ck_assert_int_eq(sw_model_load_memory(c, size, NULL, &model), SW_ERROR_NON_FINITE);
    assert_explained(c, size, SW_ERROR_NON_FINITE, "MEAN, value 5: ");
    /* an infinite component value */
    memcpy(c, b, size);
    size_t side = find_section(c, size, SW_TAG_SIDE);
    sw__wr_f32(c + side + SW_SIDE_FIXED_SIZE + 2 * SW_SIDE_PER_COMPONENT + 4 * 3, INFINITY);
    fix_crc(c, size);
    ck_assert_int_eq(sw_model_load_memory(c, size, NULL, &model), SW_ERROR_NON_FINITE);
    assert_explained(c, size, SW_ERROR_NON_FINITE, "SIDE 0, component 0, value 3: inf is not finite");
    /* a component count that overflows K x M x C */
    memcpy(c, b, size);
    sw__wr_u32(c + side + 4, 0xFFFFFFFFu);
    fix_crc(c, size);
    ck_assert_int_eq(sw_model_load_memory(c, size, NULL, &model), SW_ERROR_LIMIT_EXCEEDED);
    assert_explained(c, size, SW_ERROR_LIMIT_EXCEEDED, "SIDE 0, component count: 4294967295 is outside 1..64");
    /* a PCA index past the samples */
    memcpy(c, b, size);
    sw__wr_u32(c + side + SW_SIDE_FIXED_SIZE, 30);
    fix_crc(c, size);
    ck_assert_int_eq(sw_model_load_memory(c, size, NULL, &model), SW_ERROR_INDEX_OUT_OF_RANGE);
    assert_explained(c, size, SW_ERROR_INDEX_OUT_OF_RANGE, "SIDE 0, component 0 pca_index: 30 is not below the 30 samples");
    /* r out of [-1, 1] */
    memcpy(c, b, size);
    sw__wr_f64(c + side + SW_SIDE_FIXED_SIZE + 4, 1.5);
    fix_crc(c, size);
    ck_assert_int_eq(sw_model_load_memory(c, size, NULL, &model), SW_ERROR_BAD_SECTION);
    assert_explained(c, size, SW_ERROR_BAD_SECTION, "SIDE 0, component 0 r: 1.5 is outside [-1, 1]");
    /* side number 2 */
    memcpy(c, b, size);
    sw__wr_u32(c + side, 2);
    fix_crc(c, size);
    ck_assert_int_eq(sw_model_load_memory(c, size, NULL, &model), SW_ERROR_INDEX_OUT_OF_RANGE);
    assert_explained(c, size, SW_ERROR_INDEX_OUT_OF_RANGE, "SIDE, side: 2 is neither 0 (uphill) nor 1 (downhill)");
    /* the same side twice */
    memcpy(c, b, size);
    size_t second = side + ((sw__rd_u32(c + side - 4) + 3u) & ~3u) + 8;
    sw__wr_u32(c + second, 0);
    fix_crc(c, size);
    ck_assert_int_eq(sw_model_load_memory(c, size, NULL, &model), SW_ERROR_BAD_SECTION);
    assert_explained(c, size, SW_ERROR_BAD_SECTION, "SIDE: side 0 appears twice");
    /* a section size past the payload */
    memcpy(c, b, size);
    sw__wr_u32(c + mean - 4, 0x7FFFFFF0u);
    fix_crc(c, size);
    ck_assert_int_eq(sw_model_load_memory(c, size, NULL, &model), SW_ERROR_BAD_SECTION);
    assert_explained(c, size, SW_ERROR_BAD_SECTION, "(MEAN): its size 2147483632 runs past the payload");
    /* a required section renamed: unknown sections are skipped, so it is missing */
    memcpy(c, b, size);
    sw__wr_u32(c + mean - 8, SW_TAG('X', 'X', 'X', 'X'));
    fix_crc(c, size);
    ck_assert_int_eq(sw_model_load_memory(c, size, NULL, &model), SW_ERROR_MISSING_SECTION);
    assert_explained(c, size, SW_ERROR_MISSING_SECTION, "MEAN: the required section is missing");
    /* all DTW weights zero */
    memcpy(c, b, size);
    size_t w = find_section(c, size, SW_TAG_WGHT);
    memset(c + w, 0, 4 * TC);
    fix_crc(c, size);
    ck_assert_int_eq(sw_model_load_memory(c, size, NULL, &model), SW_ERROR_BAD_SECTION);
    assert_explained(c, size, SW_ERROR_BAD_SECTION, "WGHT: every weight is 0");
    free(c);
    free(b);
}
END_TEST

/* The gait lines (GAIT, docs/model-format.md): written for the sides that have them, read back
 * to the bit; a file without them (the committed fixture) says so; every corruption of the
 * section its own code. */
static unsigned char *write_gait_model(int downhill, size_t *size) {
    test_model t;
    make_test_model(&t, downhill);
    t.data.sides[0].stride_intercept = 131.25;
    t.data.sides[0].stride_slope = 0.5;
    t.data.sides[0].ground_linear = -0.0625;
    t.data.sides[0].ground_square = -0.03125;
    t.data.sides[1].stride_intercept = 129.5;
    t.data.sides[1].stride_slope = -1.25;
    t.data.sides[1].ground_linear = 0.125;
    t.data.sides[1].ground_square = -0.015625;
    unsigned char *bytes;
    sw_error err;
    ck_assert_msg(sw_model_write_memory(&t.data, &bytes, size, &err) == SW_OK, "%s", err.message);
    return bytes;
}

/* The two-sided gait model b (size bytes) with each GAIT field corrupted behind a valid CRC:
 * refused by the loader with the case's code, and by sw_model_check_memory with its sentence. */
static void gait_corruptions_refused(const unsigned char *b, size_t size) {
    sw_model *model;
    size_t at = find_section(b, size, SW_TAG_GAIT);
    const struct {
        const char *what;
        size_t offset; /* from the body; ~0: the section's size field */
        int f64;
        double value;
        sw_result expected;
        const char *says; /* in sw_model_check_memory's message */
    } cases[] = {
        {"no lines", 0, 0, 0, SW_ERROR_INDEX_OUT_OF_RANGE, "GAIT, count: 0"},
        {"three lines", 0, 0, 3, SW_ERROR_INDEX_OUT_OF_RANGE, "GAIT, count: 3"},
        {"one line for two", 0, 0, 1, SW_ERROR_BAD_SECTION, "GAIT: 76 bytes, 1 line takes 40"},
        {"side 2", 4, 0, 2, SW_ERROR_INDEX_OUT_OF_RANGE, "GAIT, line 0 side: 2 is neither"},
        {"a side twice", 4 + SW_GAIT_PER_SIDE, 0, 0, SW_ERROR_BAD_SECTION, "GAIT, line 1 side: side 0 appears twice"},
        {"a NaN stride", 8, 1, NAN, SW_ERROR_NON_FINITE, "GAIT, side 0 stride_intercept: nan"},
        {"an infinite ground term", 8 + 24, 1, INFINITY, SW_ERROR_NON_FINITE, "GAIT, side 0 ground_square: inf"},
        {"no stride at 0", 8, 1, 0.0, SW_ERROR_BAD_SECTION, "GAIT, side 0 stride_intercept: 0, a stride must be > 0"},
        {"a negative stride", 8 + SW_GAIT_PER_SIDE, 1, -5.0, SW_ERROR_BAD_SECTION, "GAIT, side 1 stride_intercept: -5"},
        {"a ground past the limit", 8 + 24, 1, 1e300, SW_ERROR_LIMIT_EXCEEDED, "GAIT, side 0 ground: "},
        {"a size that is not its lines'", ~(size_t)0, 0, 4 + SW_GAIT_PER_SIDE + 4, SW_ERROR_BAD_SECTION,
         "bytes after the last of the"}, /* the sections no longer tile the payload */
    };
    unsigned char *c = malloc(size);
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        memcpy(c, b, size);
        if (cases[k].offset == ~(size_t)0) sw__wr_u32(c + at - 4, (uint32_t)cases[k].value);
        else if (cases[k].f64) sw__wr_f64(c + at + cases[k].offset, cases[k].value);
        else sw__wr_u32(c + at + cases[k].offset, (uint32_t)cases[k].value);
        fix_crc(c, size);
        sw_result r = sw_model_load_memory(c, size, NULL, &model);
        ck_assert_msg(r == cases[k].expected, "%s: got %s", cases[k].what, sw_result_string(r));
        ck_assert_ptr_null(model);
        sw_error err;
        ck_assert_int_eq(sw_model_check_memory(c, size, "m.swm", &err), cases[k].expected);
        ck_assert_msg(strstr(err.message, cases[k].says), "%s: '%s' does not say '%s'", cases[k].what, err.message,
                      cases[k].says);
    }
    free(c);
}

/* A GAIT line for a side the file lacks. */
static void gait_line_for_a_missing_side_refused(void) {
    size_t size;
    sw_model *model;
    unsigned char *b = write_gait_model(0, &size);
    size_t at = find_section(b, size, SW_TAG_GAIT);
    sw__wr_u32(b + at + 4, 1);
    fix_crc(b, size);
    ck_assert_int_eq(sw_model_load_memory(b, size, NULL, &model), SW_ERROR_INDEX_OUT_OF_RANGE);
    {
        sw_error err;
        ck_assert_int_eq(sw_model_check_memory(b, size, "m.swm", &err), SW_ERROR_INDEX_OUT_OF_RANGE);
        ck_assert_msg(strstr(err.message, "GAIT, line 0 side: 1, and the file has no SIDE 1"), "%s", err.message);
    }
    free(b);
}

/* The writer refuses the gait lines the loader would. */
static void writer_refuses_bad_gait_lines(void) {
    size_t size;
    test_model t;
    make_test_model(&t, 0);
    t.data.sides[0].stride_intercept = -1.0;
    unsigned char *bytes;
    sw_error err;
    ck_assert_int_eq(sw_model_write_memory(&t.data, &bytes, &size, &err), SW_ERROR_INVALID_ARGUMENT);
    t.data.sides[0].stride_intercept = 130.0;
    t.data.sides[0].ground_square = NAN;
    ck_assert_int_eq(sw_model_write_memory(&t.data, &bytes, &size, &err), SW_ERROR_INVALID_ARGUMENT);
}

START_TEST(gait_lines) {
    size_t size;
    unsigned char *b = write_gait_model(1, &size);
    sw_model *model;
    ck_assert_int_eq(sw_model_load_memory(b, size, NULL, &model), SW_OK);
    sw_model_gait g;
    ck_assert_int_eq(sw_model_get_gait(model, 0, &g), SW_OK);
    ck_assert(g.stride_intercept == 131.25 && g.stride_slope == 0.5 && g.ground_linear == -0.0625 &&
              g.ground_square == -0.03125);
    ck_assert_int_eq(sw_model_get_gait(model, 1, &g), SW_OK);
    ck_assert(g.stride_intercept == 129.5 && g.stride_slope == -1.25 && g.ground_linear == 0.125 &&
              g.ground_square == -0.015625);
    ck_assert_int_eq(sw_model_get_gait(model, 2, &g), SW_ERROR_INDEX_OUT_OF_RANGE);
    ck_assert_int_eq(sw_model_get_gait(NULL, 0, &g), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_model_get_gait(model, 0, NULL), SW_ERROR_INVALID_ARGUMENT);
    sw_model_destroy(model);
    /* the fixture, written before the section: no gait lines, and characters keep their stride */
    ck_assert_int_eq(sw_model_load_file(SW_TEST_DATA_DIR "/model_v1.swm", NULL, &model), SW_OK);
    ck_assert_int_eq(sw_model_get_gait(model, 0, &g), SW_ERROR_MISSING_SECTION);
    sw_model_destroy(model);
    gait_corruptions_refused(b, size);
    free(b);
    gait_line_for_a_missing_side_refused();
    writer_refuses_bad_gait_lines();
}
END_TEST

START_TEST(random_corruption_never_crashes) {
    /* Random bytes changed behind a valid CRC: whatever the result, no crash and no read out
     * of bounds (the ASan run checks), and a success still gives a usable model. */
    size_t size;
    unsigned char *b = write_test_model(1, &size);
    unsigned char *c = malloc(size);
    uint64_t state = 88172645463325252ull;
    for (int trial = 0; trial < 3000; trial++) {
        memcpy(c, b, size);
        int edits = 1 + trial % 4;
        for (int e = 0; e < edits; e++) {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            size_t at = SW_MODEL_HEADER_SIZE + (size_t)(state % (size - SW_MODEL_HEADER_SIZE));
            c[at] = (unsigned char)(state >> 32);
        }
        fix_crc(c, size);
        sw_model *model;
        if (sw_model_load_memory(c, size, NULL, &model) == SW_OK) {
            sw_model_info info;
            sw_model_get_info(model, &info);
            ck_assert_int_eq(info.channel_count, TC);
            sw_model_destroy(model);
        }
    }
    free(c);
    free(b);
}
END_TEST

static int alloc_calls, free_calls;
static void *count_alloc(size_t size, void *user) {
    (void)user;
    alloc_calls++;
    return malloc(size);
}
static void count_free(void *p, void *user) {
    (void)user;
    free_calls++;
    free(p);
}

START_TEST(one_allocation_through_the_allocator) {
    size_t size;
    unsigned char *b = write_test_model(1, &size);
    sw_model_desc desc = {0, {count_alloc, count_free, NULL}};
    alloc_calls = free_calls = 0;
    sw_model *model;
    ck_assert_int_eq(sw_model_load_memory(b, size, &desc, &model), SW_OK);
    ck_assert_int_eq(alloc_calls, 1);
    sw_model_destroy(model);
    ck_assert_int_eq(free_calls, 1);
    /* half an allocator is an argument error */
    sw_model_desc half = {0, {count_alloc, NULL, NULL}};
    ck_assert_int_eq(sw_model_load_memory(b, size, &half, &model), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_model_load_memory(NULL, size, NULL, &model), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_model_load_file("/nonexistent.swm", NULL, &model), SW_ERROR_IO);
    sw_model_destroy(NULL);
    free(b);
}
END_TEST

START_TEST(writer_refuses_what_the_loader_would) {
    test_model t;
    make_test_model(&t, 0);
    unsigned char *bytes;
    size_t size;
    sw_error err;
    t.mean[3] = NAN;
    ck_assert_int_eq(sw_model_write_memory(&t.data, &bytes, &size, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_ptr_nonnull(strstr(err.message, "non-finite"));
    make_test_model(&t, 0);
    strcpy(t.joints[1].name, "has space");
    ck_assert_int_eq(sw_model_write_memory(&t.data, &bytes, &size, &err), SW_ERROR_INVALID_ARGUMENT);
    make_test_model(&t, 0);
    t.data.parameter = "";
    ck_assert_int_eq(sw_model_write_memory(&t.data, &bytes, &size, &err), SW_ERROR_INVALID_ARGUMENT);
    make_test_model(&t, 0);
    t.r[0] = 1.01;
    ck_assert_int_eq(sw_model_write_memory(&t.data, &bytes, &size, &err), SW_ERROR_INVALID_ARGUMENT);
    make_test_model(&t, 0);
    ck_assert_int_eq(sw_model_write_file(&t.data, "/nonexistent/dir/m.swm", &err), SW_ERROR_IO);
}
END_TEST

/* ---- the alignment section (ALGN) --------------------------------------------------------- */

/* The test model with an alignment section: events on joints 2 (right) and 1 (left). */
static unsigned char *write_aligned_model(size_t *size) {
    test_model t;
    make_test_model(&t, 0);
    t.data.has_alignment = 1;
    t.data.alignment = SW_ALIGN_EVENTS_DTW;
    t.data.right_foot = 2;
    t.data.left_foot = 1;
    t.data.reference_events[SW_GAIT_LEFT_TOE_OFF] = 0.125;
    t.data.reference_events[SW_GAIT_LEFT_HEEL_STRIKE] = 0.5;
    t.data.reference_events[SW_GAIT_RIGHT_TOE_OFF] = 0.625;
    t.data.events_band = 0.0625;
    t.data.events_smoothing = 3;
    unsigned char *bytes;
    sw_error err;
    ck_assert_msg(sw_model_write_memory(&t.data, &bytes, size, &err) == SW_OK, "%s", err.message);
    return bytes;
}

START_TEST(alignment_section_round_trip) {
    size_t size;
    unsigned char *b = write_aligned_model(&size);
    sw_model *model;
    ck_assert_int_eq(sw_model_load_memory(b, size, NULL, &model), SW_OK);
    sw_model_alignment al;
    ck_assert_int_eq(sw_model_get_alignment(model, &al), SW_OK);
    ck_assert_int_eq(al.method, SW_ALIGN_EVENTS_DTW);
    ck_assert_int_eq(al.has_gait_events, 1);
    ck_assert_int_eq(al.right_foot, 2);
    ck_assert_int_eq(al.left_foot, 1);
    ck_assert_double_eq(al.events_band, 0.0625);
    ck_assert_int_eq(al.events_smoothing, 3);
    ck_assert_float_eq(al.reference_events.right_heel_strike, 0.0f);
    ck_assert_float_eq(al.reference_events.left_toe_off, 0.125f);
    ck_assert_float_eq(al.reference_events.left_heel_strike, 0.5f);
    ck_assert_float_eq(al.reference_events.right_toe_off, 0.625f);
    ck_assert_int_eq(sw_model_get_alignment(NULL, &al), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(al.has_gait_events, 0);
    ck_assert_int_eq(sw_model_get_alignment(model, NULL), SW_ERROR_INVALID_ARGUMENT);
    check_loaded(model, 0, size, SW_MODEL_FORMAT_VERSION); /* the rest is as without the section */
    sw_model_destroy(model);
    /* without the section: DTW and no events (the files of format version 1) */
    unsigned char *plain = write_test_model(0, &size);
    ck_assert_int_eq(sw_model_load_memory(plain, size, NULL, &model), SW_OK);
    ck_assert_int_eq(sw_model_get_alignment(model, &al), SW_OK);
    ck_assert_int_eq(al.method, SW_ALIGN_DTW);
    ck_assert_int_eq(al.has_gait_events, 0);
    ck_assert_int_eq(al.right_foot, -1);
    sw_model_destroy(model);
    free(plain);
    free(b);
}
END_TEST

/* Each ALGN field wrong, behind a valid CRC: offsets into its body (docs/model-format.md). */
static const struct {
    const char *what;
    size_t offset;
    edit_kind kind;
    double value;
    sw_result expected;
    const char *says; /* in sw_model_check_memory's message */
} algn_cases[] = {
    {"method past the last", 0, SET_U32, SW_ALIGN_COUNT, SW_ERROR_INDEX_OUT_OF_RANGE, "ALGN, method: 4 is not 0..3"},
    {"right foot the root", 4, SET_U32, 0, SW_ERROR_INDEX_OUT_OF_RANGE, "ALGN, right foot: joint 0 is outside 1.."},
    {"right foot past the joints", 4, SET_U32, TJ, SW_ERROR_INDEX_OUT_OF_RANGE, "ALGN, right foot: joint "},
    {"left foot huge", 8, SET_U32, 4294967295.0, SW_ERROR_INDEX_OUT_OF_RANGE, "ALGN, left foot: joint 4294967295 is outside 1.."},
    {"both feet one joint", 8, SET_U32, 2, SW_ERROR_BAD_SECTION, "ALGN, left foot: joint 2 is the right foot too"},
    {"left toe-off NaN", 12, SET_F64, NAN, SW_ERROR_NON_FINITE, "ALGN, left toe-off: nan is not finite"},
    {"left toe-off at the heel strike", 12, SET_F64, 0.0, SW_ERROR_BAD_SECTION, "ALGN, events: left toe-off 0, left heel strike 0.5, right toe-off 0.625 are not in walking order"},
    {"left heel strike before the toe-off", 20, SET_F64, 0.1, SW_ERROR_BAD_SECTION, "ALGN, events: left toe-off 0.125, left heel strike 0.1,"},
    {"right toe-off after the cycle", 28, SET_F64, 1.0, SW_ERROR_BAD_SECTION, "right toe-off 1 are not in walking order"},
    {"right toe-off infinite", 28, SET_F64, INFINITY, SW_ERROR_NON_FINITE, "ALGN, right toe-off: inf is not finite"},
    {"band 0", 36, SET_F64, 0.0, SW_ERROR_BAD_SECTION, "ALGN, band: 0 is outside (0, 1]"},
    {"band above 1", 36, SET_F64, 1.5, SW_ERROR_BAD_SECTION, "ALGN, band: 1.5 is outside (0, 1]"},
    {"band NaN", 36, SET_F64, NAN, SW_ERROR_NON_FINITE, "ALGN, band: nan is not finite"},
    {"smoothing 65 passes", 44, SET_U32, 65, SW_ERROR_BAD_SECTION, "ALGN, smoothing: 65 passes, more than 64"},
};

START_TEST(alignment_section_corruptions) {
    size_t size;
    unsigned char *b = write_aligned_model(&size);
    size_t at = find_section(b, size, SW_TAG_ALGN) + algn_cases[_i].offset;
    switch (algn_cases[_i].kind) {
    case SET_U32: sw__wr_u32(b + at, (uint32_t)algn_cases[_i].value); break;
    case SET_F64: sw__wr_f64(b + at, algn_cases[_i].value); break;
    case SET_BYTE: b[at] = (unsigned char)algn_cases[_i].value; break;
    }
    fix_crc(b, size);
    sw_model *model = (sw_model *)b;
    sw_result r = sw_model_load_memory(b, size, NULL, &model);
    ck_assert_msg(r == algn_cases[_i].expected, "%s: got %s", algn_cases[_i].what, sw_result_string(r));
    ck_assert_ptr_null(model);
    assert_explained(b, size, r, algn_cases[_i].says);
    free(b);
}
END_TEST

/* A section of the wrong size, and the section twice. */
START_TEST(alignment_section_size_and_repeat) {
    size_t size;
    unsigned char *b = write_aligned_model(&size);
    size_t body = find_section(b, size, SW_TAG_ALGN);
    sw_model *model;
    /* 4 bytes shorter, the rest moved up and the payload shortened: a consistent file whose
     * ALGN body is not 48 bytes */
    unsigned char *c = malloc(size);
    memcpy(c, b, size);
    sw__wr_u32(c + body - 4, SW_ALGN_SIZE - 4);
    memmove(c + body + SW_ALGN_SIZE - 4, c + body + SW_ALGN_SIZE, size - body - SW_ALGN_SIZE);
    sw__wr_u64(c + 24, size - 4 - SW_MODEL_HEADER_SIZE);
    fix_crc(c, size - 4);
    ck_assert_int_eq(sw_model_load_memory(c, size - 4, NULL, &model), SW_ERROR_BAD_SECTION);
    assert_explained(c, size - 4, SW_ERROR_BAD_SECTION, "ALGN: 44 bytes, not 48");
    free(c);
    /* the section twice: append a copy and count it */
    size_t section = 8 + SW_ALGN_SIZE;
    c = malloc(size + section);
    memcpy(c, b, size);
    memcpy(c + size, b + body - 8, section);
    sw__wr_u32(c + 20, sw__rd_u32(b + 20) + 1);
    sw__wr_u64(c + 24, size + section - SW_MODEL_HEADER_SIZE);
    fix_crc(c, size + section);
    ck_assert_int_eq(sw_model_load_memory(c, size + section, NULL, &model), SW_ERROR_BAD_SECTION);
    assert_explained(c, size + section, SW_ERROR_BAD_SECTION, "ALGN: the section appears twice");
    free(c);
    free(b);
}
END_TEST

/* A foot deeper than the runtime's chains (SW__CHAIN_MAX = 32 entries from the root down to
 * the toe tip, which follows first children to an End Site): on a line of 31 joints ending in
 * an End Site, the right foot at joint 29 makes exactly 32 entries (30, joint 30, the End
 * Site); on a line of 40 joints the right foot at joint 35 makes 36 before its toe. */
START_TEST(alignment_foot_chain_too_deep) {
    enum { J = 40, C = 6 + 3 * (J - 1) };
    static sw_joint joints[J];
    static double reference[TM * C], mean[TM * C], weights[C], ranges[2 * C], components[TM * C];
    memset(joints, 0, sizeof joints);
    for (int j = 0; j < J; j++) {
        snprintf(joints[j].name, sizeof joints[j].name, "J%d", j);
        joints[j].parent = j - 1;
        joints[j].channel_count = j == 0 ? 6 : 3;
        joints[j].first_channel = j == 0 ? 0 : 3 + 3 * j;
        for (int k = 0; k < joints[j].channel_count; k++) joints[j].channels[k] = (sw_channel_type)(j == 0 ? k : 5 - k);
        joints[j].offset[1] = -1.0;
    }
    for (int i = 0; i < TM * C; i++) {
        reference[i] = formula(1, i);
        mean[i] = formula(2, i);
        components[i] = formula(5, i) / 100.0;
    }
    for (int c = 0; c < C; c++) {
        weights[c] = 1.0;
        ranges[2 * c] = -90.0;
        ranges[2 * c + 1] = 90.0;
    }
    int pca_index = 0;
    double r = 0.9, intercept = 0.5, slope = 0.1;
    sw_skeleton skeleton = {J, C, joints};
    sw_model_data d = {0};
    d.skeleton = &skeleton;
    d.frame_count = TM;
    d.people_count = 1;
    d.sample_count = 2;
    d.parameter = "slope_deg";
    d.parameter_max = 20.0;
    d.reference_duration = 1.0;
    d.dtw_band = 0.25;
    d.dtw_slope_factor = 2.0;
    d.reference = reference;
    d.mean = mean;
    d.weights = weights;
    d.ranges = ranges;
    d.side_count = 1;
    d.sides[0] = (sw_model_side_data){0, 1, &pca_index, &r, &intercept, &slope, components, 1.1, 0.004};
    d.has_alignment = 1;
    d.alignment = SW_ALIGN_EVENTS;
    d.left_foot = 1;
    d.reference_events[SW_GAIT_LEFT_TOE_OFF] = 0.125;
    d.reference_events[SW_GAIT_LEFT_HEEL_STRIKE] = 0.5;
    d.reference_events[SW_GAIT_RIGHT_TOE_OFF] = 0.625;
    d.events_band = 0.0625;
    unsigned char *bytes;
    size_t size;
    sw_error err;
    sw_model *model;
    skeleton.joint_count = 31;
    skeleton.channel_count = 6 + 3 * 30;
    joints[30].has_end_site = 1;
    d.right_foot = 29;
    ck_assert_msg(sw_model_write_memory(&d, &bytes, &size, &err) == SW_OK, "%s", err.message);
    ck_assert_int_eq(sw_model_load_memory(bytes, size, NULL, &model), SW_OK);
    sw_model_destroy(model);
    free(bytes);
    skeleton = (sw_skeleton){J, C, joints};
    joints[30].has_end_site = 0;
    joints[J - 1].has_end_site = 1;
    d.right_foot = 35;
    ck_assert_msg(sw_model_write_memory(&d, &bytes, &size, &err) == SW_OK, "%s", err.message);
    ck_assert_int_eq(sw_model_load_memory(bytes, size, NULL, &model), SW_ERROR_LIMIT_EXCEEDED);
    ck_assert_ptr_null(model);
    assert_explained(bytes, size, SW_ERROR_LIMIT_EXCEEDED,
                     "ALGN, right foot: the chain from the root to joint 35 and on to its toe tip is longer than 32 joints");
    free(bytes);
}
END_TEST

START_TEST(writer_refuses_a_bad_alignment) {
    test_model t;
    unsigned char *bytes;
    size_t size;
    sw_error err;
    for (int k = 0; k < 5; k++) {
        make_test_model(&t, 0);
        t.data.has_alignment = 1;
        t.data.alignment = SW_ALIGN_EVENTS;
        t.data.right_foot = 2;
        t.data.left_foot = 1;
        double events[3] = {0.1, 0.5, 0.6};
        memcpy(t.data.reference_events, events, sizeof events);
        t.data.events_band = 0.05;
        if (k == 0) t.data.alignment = 9;
        if (k == 1) t.data.left_foot = 2;
        if (k == 2) t.data.reference_events[1] = 0.05;
        if (k == 3) t.data.events_band = 0.0;
        if (k == 4) t.data.events_smoothing = 100;
        ck_assert_int_eq(sw_model_write_memory(&t.data, &bytes, &size, &err), SW_ERROR_INVALID_ARGUMENT);
    }
}
END_TEST

/* What the writer -> loader fuzz target found the writer letting through, though the loader
 * refuses it (the inputs are in tests/data/fuzz/model_roundtrip, replayed by fuzz_model_roundtrip). */
START_TEST(writer_refuses_the_fuzz_findings) {
    test_model t;
    unsigned char *bytes = NULL;
    size_t size;
    sw_error err;
    make_test_model(&t, 0);
    t.joints[2].parent = -5; /* the loader: SW_ERROR_INDEX_OUT_OF_RANGE */
    ck_assert_int_eq(sw_model_write_memory(&t.data, &bytes, &size, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_ptr_nonnull(strstr(err.message, "RightUpLeg has a bad parent"));
    make_test_model(&t, 0);
    t.data.sample_count = 2000000; /* the loader: SW_ERROR_LIMIT_EXCEEDED */
    ck_assert_int_eq(sw_model_write_memory(&t.data, &bytes, &size, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_ptr_nonnull(strstr(err.message, "at most 1000000 samples"));
    make_test_model(&t, 0);
    /* each term fits a float, their sum does not: the loader's difference vector would be
     * infinite (SW_ERROR_NON_FINITE) */
    t.slope[0] = t.slope[1] = 1.0;
    t.components[5] = t.components[TM * TC + 5] = 2.0e38;
    ck_assert_int_eq(sw_model_write_memory(&t.data, &bytes, &size, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_ptr_nonnull(strstr(err.message, "side 0: the difference vector overflows a float at value 5"));
    t.components[TM * TC + 5] = -2.0e38; /* cancelling terms are fine */
    ck_assert_int_eq(sw_model_write_memory(&t.data, &bytes, &size, &err), SW_OK);
    sw_model *model;
    ck_assert_int_eq(sw_model_load_memory(bytes, size, NULL, &model), SW_OK);
    sw_model_destroy(model);
    /* the same file with the second term's sign flipped: the loader refuses it, and says where */
    size_t side = find_section(bytes, size, SW_TAG_SIDE);
    sw__wr_f32(bytes + side + SW_SIDE_FIXED_SIZE + 2 * SW_SIDE_PER_COMPONENT + 4 * (TM * TC + 5), 2.0e38f);
    fix_crc(bytes, size);
    ck_assert_int_eq(sw_model_load_memory(bytes, size, NULL, &model), SW_ERROR_NON_FINITE);
    assert_explained(bytes, size, SW_ERROR_NON_FINITE, "SIDE 0, difference vector value 5: the components times their "
                                                        "slopes overflow a float");
    free(bytes);
}
END_TEST

/* A side whose difference vector times the largest slope a character may ask for (100 x the
 * largest fitted value) passes 1e30 could overflow a pose (what fuzz_model found): the writer
 * refuses to write it, and the loader refuses it, saying where. */
START_TEST(difference_vector_too_large_for_any_pose) {
    test_model t;
    unsigned char *bytes = NULL;
    size_t size;
    sw_error err;
    make_test_model(&t, 0);
    t.slope[0] = 1e28; /* with components of about 0.1 and slopes up to 100 x 20: about 1e30 */
    ck_assert_int_eq(sw_model_write_memory(&t.data, &bytes, &size, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_msg(strstr(err.message, "times the largest slope a character may ask for (2000) passes 1e+30"), "%s",
                  err.message);
    make_test_model(&t, 0);
    ck_assert_int_eq(sw_model_write_memory(&t.data, &bytes, &size, &err), SW_OK);
    size_t side = find_section(bytes, size, SW_TAG_SIDE);
    sw__wr_f64(bytes + side + SW_SIDE_FIXED_SIZE + 20, 1e28); /* component 0's slope */
    fix_crc(bytes, size);
    sw_model *model;
    ck_assert_int_eq(sw_model_load_memory(bytes, size, NULL, &model), SW_ERROR_LIMIT_EXCEEDED);
    assert_explained(bytes, size, SW_ERROR_LIMIT_EXCEEDED, "times the largest slope a character may ask for (2000) passes 1e+30");
    /* a slope a thousand times smaller is fine: the bound is not a tight one */
    sw__wr_f64(bytes + side + SW_SIDE_FIXED_SIZE + 20, 1e25);
    fix_crc(bytes, size);
    ck_assert_int_eq(sw_model_load_memory(bytes, size, NULL, &model), SW_OK);
    sw_model_destroy(model);
    free(bytes);
}
END_TEST

START_TEST(crc32_known_value) {
    /* the standard check value of CRC-32/ISO-HDLC */
    ck_assert_uint_eq(sw__crc32(0, "123456789", 9), 0xCBF43926u);
    ck_assert_uint_eq(sw__crc32(sw__crc32(0, "1234", 4), "56789", 5), 0xCBF43926u);
    ck_assert_uint_eq(sw__crc32(0, "", 0), 0u);
}
END_TEST

Suite *sw_model_suite(void) {
    Suite *s = suite_create("model");
    TCase *tc = tcase_create("model");
    tcase_set_timeout(tc, 120);
    tcase_add_loop_test(tc, round_trip_and_determinism, 0, 2);
    tcase_add_test(tc, committed_v1_fixture_loads);
    tcase_add_test(tc, writer_reproduces_the_fixture);
    tcase_add_loop_test(tc, every_header_field_wrong, 0, (int)(sizeof header_cases / sizeof header_cases[0]));
    tcase_add_test(tc, payload_size_too_small_is_trailing_bytes);
    tcase_add_test(tc, truncation_everywhere);
    tcase_add_test(tc, flipped_bytes_fail_the_crc);
    tcase_add_loop_test(tc, payload_corruptions_behind_a_valid_crc, 0,
                        (int)(sizeof payload_cases / sizeof payload_cases[0]));
    tcase_add_test(tc, section_level_corruptions);
    tcase_add_test(tc, gait_lines);
    tcase_add_test(tc, random_corruption_never_crashes);
    tcase_add_test(tc, one_allocation_through_the_allocator);
    tcase_add_test(tc, writer_refuses_what_the_loader_would);
    tcase_add_test(tc, writer_refuses_the_fuzz_findings);
    tcase_add_test(tc, difference_vector_too_large_for_any_pose);
    tcase_add_test(tc, crc32_known_value);
    tcase_add_test(tc, alignment_section_round_trip);
    tcase_add_loop_test(tc, alignment_section_corruptions, 0, (int)(sizeof algn_cases / sizeof algn_cases[0]));
    tcase_add_test(tc, alignment_section_size_and_repeat);
    tcase_add_test(tc, alignment_foot_chain_too_deep);
    tcase_add_test(tc, writer_refuses_a_bad_alignment);
    suite_add_tcase(s, tc);
    return s;
}

/* `sw_tests --write-model-fixture PATH` writes the version-1 fixture (used once, when the
 * format was released; the file is committed and must never change). */
int sw_test_write_model_fixture(const char *path);
int sw_test_write_model_fixture(const char *path) {
    test_model t;
    make_test_model(&t, 1);
    sw_error err;
    return sw_model_write_file(&t.data, path, &err) == SW_OK ? 0 : 1;
}
