/*
 * The BVH writer: validates a sw_bvh, then writes a standard, tab-indented BVH with LF line
 * endings. Joints are written depth first (children in index order) with an explicit stack,
 * and each frame's values follow that written order through the joints' first_channel, so
 * any parent-first joint order produces a file whose channels match its hierarchy.
 *
 * Numbers: OFFSETs and the frame time get the shortest of %.15g/%.16g/%.17g that reads back
 * to the same double (exact, and short for ordinary data); values get %.*g with the requested
 * significant digits. printf honours LC_NUMERIC, so the locale's decimal point is turned back
 * into '.' (BVH is always written with '.').
 */
#include <locale.h>
#include <math.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/bvh.h"
#include "io/bvh_number.h"
#include "io/error_internal.h"
#include "io/finite.h"
#include "io/atomic_file.h"

/* Output state: a line buffer flushed with fwrite, and the locale's decimal point. */
typedef struct writer {
    FILE *stream;
    char decimal_point; /* the locale's, when it is one byte and not '.'; else 0 */
    int failed;
    char buf[1 << 16];
    size_t used;
} writer;

static void flush(writer *w) {
    if (w->used && fwrite(w->buf, 1, w->used, w->stream) != w->used) w->failed = 1;
    w->used = 0;
}

static void put(writer *w, const char *s, size_t n) {
    if (n > sizeof w->buf - w->used) flush(w);
    if (n > sizeof w->buf) { /* never for our short pieces; kept for safety */
        if (fwrite(s, 1, n, w->stream) != n) w->failed = 1;
        return;
    }
    memcpy(w->buf + w->used, s, n);
    w->used += n;
}

static void puts_(writer *w, const char *s) { put(w, s, strlen(s)); }

static void indent(writer *w, int depth) {
    for (int i = 0; i < depth; i++) put(w, "\t", 1);
}

/* %.*g of v into out (>= 32 bytes) with '.' as the decimal point; returns the length. */
static size_t format_g(const writer *w, double v, int digits, char *out) {
    int n = snprintf(out, 32, "%.*g", digits, v);
    if (n < 0) n = 0;
    if (w->decimal_point) {
        char *dp = strchr(out, w->decimal_point);
        if (dp) *dp = '.';
    }
    return (size_t)n;
}

/* The shortest of 15, 16 or 17 significant digits that reads back to exactly v. */
static size_t format_exact(const writer *w, double v, char *out) {
    for (int digits = 15; digits < 17; digits++) {
        size_t n = format_g(w, v, digits, out);
        const char *end;
        double back;
        if (sw__number_parse(out, &end, &back) == SW__NUMBER_OK && memcmp(&back, &v, sizeof v) == 0) return n;
    }
    return format_g(w, v, 17, out);
}

static void put_offset(writer *w, int depth, const double xyz[3]) {
    char num[32];
    indent(w, depth);
    puts_(w, "OFFSET");
    for (int i = 0; i < 3; i++) {
        put(w, " ", 1);
        put(w, num, format_exact(w, xyz[i], num));
    }
    put(w, "\n", 1);
}

static int valid_name(const char *name) {
    const char *nul = memchr(name, '\0', SW_NAME_MAX);
    if (!nul || nul == name) return 0;
    size_t n = (size_t)(nul - name);
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)name[i];
        if (c <= ' ' || c == 0x7f || c == '{' || c == '}') return 0;
    }
    return 1;
}

static int finite3(const double v[3]) { return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]); }

#define INVALID(...)                                                                                         \
    do {                                                                                                     \
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "", 0, 0, __VA_ARGS__);                                \
        free(used);                                                                                          \
        return SW_ERROR_INVALID_ARGUMENT;                                                                    \
    } while (0)

/* Checks everything the file format needs; fills *err with the first problem. */
static sw_result validate(const sw_bvh *bvh, sw_error *err) {
    unsigned char *used = NULL;
    if (!bvh) INVALID("the BVH is NULL");
    const sw_skeleton *sk = &bvh->skeleton;
    if (sk->joint_count < 1 || sk->joint_count > SW_BVH_MAX_JOINTS || !sk->joints)
        INVALID("the skeleton has %d joints; it needs 1 to %d and a joint array", sk->joint_count,
                SW_BVH_MAX_JOINTS);
    if (sk->channel_count < 0 || sk->channel_count > SW_BVH_MAX_CHANNELS)
        INVALID("the skeleton has %d channels, outside 0 to %d", sk->channel_count, SW_BVH_MAX_CHANNELS);
    if (bvh->frame_count < 0 || bvh->frame_count > SW_BVH_MAX_FRAMES)
        INVALID("the frame count %d is outside 0 to %d", bvh->frame_count, SW_BVH_MAX_FRAMES);
    if (sk->channel_count && (size_t)bvh->frame_count > SW_BVH_MAX_VALUES / (size_t)sk->channel_count)
        INVALID("%d frames x %d channels is over the cap of values", bvh->frame_count, sk->channel_count);
    if (!isfinite(bvh->frame_time) || !(bvh->frame_time > 0.0) || bvh->frame_time > 1e6)
        INVALID("the frame time %g is not above 0 and at most 1e6 seconds", bvh->frame_time);
    if (bvh->frame_count > 0 && sk->channel_count > 0 && !bvh->values) INVALID("the values are NULL");

    used = calloc((size_t)sk->channel_count + 1, 1);
    if (!used) {
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, "", 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    int total = 0;
    for (int i = 0; i < sk->joint_count; i++) {
        const sw_joint *j = &sk->joints[i];
        if (!valid_name(j->name))
            INVALID("joint %d has an empty name, one over %d bytes, or one with white space or braces", i,
                    SW_NAME_MAX - 1);
        if (i == 0 ? j->parent != -1 : (j->parent < 0 || j->parent >= i))
            INVALID("joint '%s' (%d) has parent %d; joint 0 is the root (-1) and parents come first", j->name,
                    i, j->parent);
        if (j->channel_count < 0 || j->channel_count > 6)
            INVALID("joint '%s' has %d channels, outside 0 to 6", j->name, j->channel_count);
        if (j->first_channel < 0 || j->first_channel > sk->channel_count - j->channel_count)
            INVALID("joint '%s' has channels %d..%d, outside the skeleton's %d", j->name, j->first_channel,
                    j->first_channel + j->channel_count - 1, sk->channel_count);
        int seen = 0;
        for (int c = 0; c < j->channel_count; c++) {
            unsigned t = (unsigned)j->channels[c];
            if (t >= SW_CHANNEL_TYPE_COUNT_ || (seen & (1 << t)))
                INVALID("joint '%s' has a bad or repeated channel type at position %d", j->name, c);
            seen |= 1 << t;
            if (used[j->first_channel + c]++)
                INVALID("joint '%s' shares channel %d with another joint", j->name, j->first_channel + c);
        }
        total += j->channel_count;
        if (!finite3(j->offset) || (j->has_end_site && !finite3(j->end_site)))
            INVALID("joint '%s' has a non-finite OFFSET or End Site", j->name);
        for (int k = 0; k < i; k++)
            if (strcmp(sk->joints[k].name, j->name) == 0) INVALID("two joints are named '%s'", j->name);
    }
    if (total != sk->channel_count)
        INVALID("the joints have %d channels in all, the skeleton says %d", total, sk->channel_count);
    long at = sw__first_non_finite(bvh->values, (size_t)bvh->frame_count * (size_t)sk->channel_count);
    if (at >= 0)
        INVALID("value %zu (frame %zu, channel %zu) is not finite", (size_t)at, (size_t)at / (size_t)sk->channel_count,
                (size_t)at % (size_t)sk->channel_count);
    free(used);
    return SW_OK;
}
#undef INVALID

/* Writes the hierarchy and fills order[] with the joints in written (depth-first) order. */
static void write_hierarchy(writer *w, const sw_skeleton *sk, int *order, int *first_child, int *next_sibling,
                            int *stack) {
    for (int i = 0; i < sk->joint_count; i++) first_child[i] = next_sibling[i] = -1;
    for (int i = sk->joint_count - 1; i > 0; i--) { /* backwards: lists end up in index order */
        int p = sk->joints[i].parent;
        next_sibling[i] = first_child[p];
        first_child[p] = i;
    }
    puts_(w, "HIERARCHY\n");
    int depth = 0, written = 0;
    stack[depth++] = 0;
    int opening = 1; /* 1: open stack top; 0: top's subtree is done, close it */
    while (depth > 0) {
        int j = stack[depth - 1];
        const sw_joint *jt = &sk->joints[j];
        if (opening) {
            order[written++] = j;
            indent(w, depth - 1);
            puts_(w, j == 0 ? "ROOT " : "JOINT ");
            puts_(w, jt->name);
            put(w, "\n", 1);
            indent(w, depth - 1);
            puts_(w, "{\n");
            put_offset(w, depth, jt->offset);
            indent(w, depth);
            char count[16];
            snprintf(count, sizeof count, "CHANNELS %d", jt->channel_count);
            puts_(w, count);
            for (int c = 0; c < jt->channel_count; c++) {
                put(w, " ", 1);
                puts_(w, sw_channel_type_name(jt->channels[c]));
            }
            put(w, "\n", 1);
            if (first_child[j] >= 0) {
                stack[depth++] = first_child[j];
                continue;
            }
        }
        /* j's children are written: its End Site, its '}', then its next sibling. */
        if (jt->has_end_site) {
            indent(w, depth);
            puts_(w, "End Site\n");
            indent(w, depth);
            puts_(w, "{\n");
            put_offset(w, depth + 1, jt->end_site);
            indent(w, depth);
            puts_(w, "}\n");
        }
        indent(w, depth - 1);
        puts_(w, "}\n");
        depth--;
        if (depth > 0 && next_sibling[j] >= 0) {
            stack[depth++] = next_sibling[j];
            opening = 1;
        } else {
            opening = 0;
        }
    }
}

/* The options' digit count (0 means 9), or 0 with *err filled when out of range. */
static int check_digits(const sw_bvh_write_options *options, sw_error *err) {
    int digits = options ? options->significant_digits : 0;
    if (digits == 0) digits = 9;
    if (digits < 1 || digits > 17) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "", 0, 0,
                      "significant_digits is %d; it must be 0 (default 9) or 1 to 17", digits);
        return 0;
    }
    return digits;
}

/* Writes a validated bvh. Errors: SW_ERROR_OUT_OF_MEMORY, SW_ERROR_IO. */
static sw_result write_valid(const sw_bvh *bvh, FILE *stream, int digits, sw_error *err) {
    const sw_skeleton *sk = &bvh->skeleton;
    writer *w = malloc(sizeof *w);
    int *ints = malloc((size_t)sk->joint_count * 4 * sizeof *ints);
    if (!w || !ints) {
        free(w);
        free(ints);
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, "", 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    w->stream = stream;
    w->failed = 0;
    w->used = 0;
    const char *dp = localeconv()->decimal_point;
    w->decimal_point = dp && dp[0] && dp[0] != '.' && dp[1] == '\0' ? dp[0] : 0;

    int n = sk->joint_count;
    int *order = ints;
    write_hierarchy(w, sk, order, ints + n, ints + 2 * n, ints + 3 * n);

    char num[32];
    puts_(w, "MOTION\n");
    char line[64];
    snprintf(line, sizeof line, "Frames: %d\nFrame Time: ", bvh->frame_count);
    puts_(w, line);
    put(w, num, format_exact(w, bvh->frame_time, num));
    put(w, "\n", 1);
    const int C = sk->channel_count;
    for (int f = 0; f < bvh->frame_count && !w->failed; f++) {
        const double *frame = bvh->values + (size_t)f * (size_t)C;
        int first = 1;
        for (int k = 0; k < n; k++) {
            const sw_joint *j = &sk->joints[order[k]];
            for (int c = 0; c < j->channel_count; c++) {
                if (!first) put(w, " ", 1);
                first = 0;
                put(w, num, format_g(w, frame[j->first_channel + c], digits, num));
            }
        }
        put(w, "\n", 1);
    }
    flush(w);
    int failed = w->failed || fflush(stream) != 0 || ferror(stream);
    free(w);
    free(ints);
    if (failed) {
        sw__error_set(err, SW_ERROR_IO, "", 0, 0, "writing the BVH failed: %s", strerror(errno));
        return SW_ERROR_IO;
    }
    return SW_OK;
}

sw_result sw_bvh_write_stream(const sw_bvh *bvh, FILE *stream, const sw_bvh_write_options *options,
                              sw_error *err) {
    sw__error_clear(err);
    if (!stream) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "", 0, 0, "the stream is NULL");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    int digits = check_digits(options, err);
    if (!digits) return SW_ERROR_INVALID_ARGUMENT;
    sw_result res = validate(bvh, err);
    if (res != SW_OK) return res;
    return write_valid(bvh, stream, digits, err);
}

/* sw__write_file's callback: the validated BVH at the chosen precision. */
struct write_job {
    const sw_bvh *bvh;
    int digits;
};
static sw_result write_job_run(FILE *f, const void *context, sw_error *err) {
    const struct write_job *job = context;
    return write_valid(job->bvh, f, job->digits, err);
}

sw_result sw_bvh_write_file(const sw_bvh *bvh, const char *path, const sw_bvh_write_options *options,
                            sw_error *err) {
    sw__error_clear(err);
    if (!path) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "", 0, 0, "the path is NULL");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    /* Validate first: bad input never reaches the file system. */
    int digits = check_digits(options, err);
    if (!digits) return SW_ERROR_INVALID_ARGUMENT;
    sw_result res = validate(bvh, err);
    if (res != SW_OK) return res;
    struct write_job job = {bvh, digits};
    return sw__write_file(path, write_job_run, &job, err);
}
