/*
 * The BVH reader: one pass over a NUL-terminated copy of the text.
 *
 * Layout: a small tokenizer, the hierarchy grammar (iterative, with an explicit stack, so
 * nesting depth is bounded by the joint cap and never by the C stack), then the motion
 * section, parsed line by line with the exact number parser inlined (io/bvh_number.h).
 * Line and column are computed only when an error is reported, by counting line breaks
 * (LF, CRLF or a bare CR) up to the offending byte, so the hot path carries no counters.
 *
 * Binary data (a NUL or a control byte other than \t \n \v \f \r anywhere) outranks every
 * other finding. The check costs no pass of its own over the frames: the frame scanner accepts
 * only white space and number bytes, so a successful scan has seen no binary byte there; the
 * bytes before the frames are checked when the frames start; and every failure first looks
 * for a binary byte in the whole text (find_binary), so the result is the same as checking
 * first.
 */
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/bvh.h"
#include "io/bvh_number.h"
#include "io/error_internal.h"
#include "io/fs.h"

_Static_assert(SW__FILE_PADDING >= 1 + SW__NUMBER_PADDING, "the text buffers hold the number parser's padding");

/* Everything one read needs; lives on the caller's stack. */
typedef struct reader {
    const char *text; /* NUL-terminated, SW__FILE_PADDING zero bytes in all */
    size_t size; /* bytes before the NUL */
    const char *name; /* for messages */
    const char *p; /* the cursor */
    sw_error *err;
    sw_joint *joints;
    int joint_count, joint_capacity;
    int channel_count;
} reader;

/* Token text for a message: at most 40 bytes of the token at t, quoted by the caller. */
typedef struct token_text {
    char s[48];
} token_text;

static int is_space(unsigned char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }
static int is_blank(unsigned char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }
static int is_newline(unsigned char c) { return c == '\n' || c == '\r'; }

static const char *token_end(const char *t) {
    while (!sw__is_token_end((unsigned char)*t)) t++;
    return t;
}

static token_text quote(const char *t) {
    token_text q;
    size_t n = (size_t)(token_end(t) - t);
    if (n == 0) {
        snprintf(q.s, sizeof q.s, "the end of the file");
    } else if (n > 40) {
        snprintf(q.s, sizeof q.s, "'%.37s...'", t);
    } else {
        snprintf(q.s, sizeof q.s, "'%.*s'", (int)n, t);
    }
    return q;
}

/* 1-based line and column of byte `at`; line breaks are LF, CRLF and bare CR. */
static void locate(const reader *r, const char *at, int *line, int *column) {
    long l = 1, c = 1;
    for (const char *s = r->text; s < at; s++) {
        if (*s == '\n' || (*s == '\r' && s[1] != '\n')) {
            l++;
            c = 1;
        } else if (*s != '\r') {
            c++;
        }
    }
    *line = l > INT32_MAX ? INT32_MAX : (int)l;
    *column = c > INT32_MAX ? INT32_MAX : (int)c;
}

/* The first byte that never occurs in a text file: NUL, or a control byte but \t\n\v\f\r. */
static const char *find_binary(const char *text, size_t size) {
    const unsigned char *s = (const unsigned char *)text;
    for (size_t i = 0; i < size; i++) {
        unsigned char c = s[i];
        if (c < 0x20 ? !(c >= '\t' && c <= '\r') : c == 0x7f) return text + i;
    }
    return NULL;
}

/* Fills r->err at position `at` (NULL: no position) and returns `result`. */
static sw_result report(reader *r, sw_result result, const char *at, const char *format, va_list args) {
    if (!r->err) return result;
    int line = 0, column = 0;
    if (at) locate(r, at, &line, &column);
    char message[SW_ERROR_MESSAGE_MAX];
    vsnprintf(message, sizeof message, format, args);
    sw__error_set(r->err, result, r->name, line, column, "%s", message);
    return result;
}

static sw_result report_at(reader *r, sw_result result, const char *at, const char *format, ...) SW_PRINTF(4, 5);
static sw_result report_at(reader *r, sw_result result, const char *at, const char *format, ...) {
    va_list args;
    va_start(args, format);
    result = report(r, result, at, format, args);
    va_end(args);
    return result;
}

/* SW_ERROR_BINARY_DATA at byte `bad`. */
static sw_result binary_data(reader *r, const char *bad) {
    return report_at(r, SW_ERROR_BINARY_DATA, bad, "byte 0x%02x is not text; this looks like a binary file, not a BVH",
                     (unsigned)(unsigned char)*bad);
}

/* A failure: SW_ERROR_BINARY_DATA when the text holds a binary byte anywhere (it outranks
 * every other finding), else `result` at `at` with the message. */
static sw_result fail(reader *r, sw_result result, const char *at, const char *format, ...) SW_PRINTF(4, 5);
static sw_result fail(reader *r, sw_result result, const char *at, const char *format, ...) {
    const char *bad = find_binary(r->text, r->size);
    if (bad) return binary_data(r, bad);
    va_list args;
    va_start(args, format);
    result = report(r, result, at, format, args);
    va_end(args);
    return result;
}

/* ---- tokenizer ------------------------------------------------------------------------ */

/* Moves past white space and returns the next token's start (at the NUL at the end). */
static const char *next_token(reader *r) {
    while (is_space((unsigned char)*r->p)) r->p++;
    return r->p;
}

/* Consumes the token at r->p (after next_token). */
static void take_token(reader *r) { r->p = token_end(r->p); }

/* Case-insensitive comparison of the token at t with an ASCII keyword. */
static int token_is(const char *t, const char *keyword) {
    size_t n = strlen(keyword);
    for (size_t i = 0; i < n; i++) {
        unsigned char a = (unsigned char)t[i], b = (unsigned char)keyword[i];
        if (a >= 'A' && a <= 'Z') a = (unsigned char)(a - 'A' + 'a');
        if (b >= 'A' && b <= 'Z') b = (unsigned char)(b - 'A' + 'a');
        if (a != b) return 0; /* also stops at the token's end, since keywords hold no NUL */
    }
    return sw__is_token_end((unsigned char)t[n]);
}

static int channel_from_token(const char *t) {
    static const char *const names[6] = {"Xposition", "Yposition", "Zposition",
                                         "Xrotation", "Yrotation", "Zrotation"};
    for (int i = 0; i < 6; i++)
        if (token_is(t, names[i])) return i;
    return -1;
}

/* A whole number token in [0, cap]; returns 1 and *out, 0 for a non-integer, 2 for > cap. */
static int parse_count(const char *t, long long cap, long long *out) {
    const char *s = t;
    if (*s == '+') s++;
    if (*s < '0' || *s > '9') return 0;
    long long v = 0;
    int over = 0;
    for (; *s >= '0' && *s <= '9'; s++) {
        if (v > (cap - (*s - '0')) / 10)
            over = 1;
        else
            v = v * 10 + (*s - '0');
    }
    if (!sw__is_token_end((unsigned char)*s)) return 0;
    *out = v;
    return over ? 2 : 1;
}

/* Reads one number token (after white space) for `what`, e.g. "OFFSET of joint 'hip'". */
static sw_result read_number(reader *r, const char *what, double *out) {
    const char *t = next_token(r);
    const char *end;
    sw__number_status s = sw__number_parse(t, &end, out);
    if (s == SW__NUMBER_OK) {
        r->p = end;
        return SW_OK;
    }
    if (s == SW__NUMBER_OUT_OF_MEMORY)
        return fail(r, SW_ERROR_OUT_OF_MEMORY, t, "%s: out of memory reading the %zu-byte number %s", what,
                    (size_t)(end - t), quote(t).s);
    if (s == SW__NUMBER_NOT_FINITE)
        return fail(r, SW_ERROR_BAD_NUMBER, t, "%s: %s is too large for a double", what, quote(t).s);
    return fail(r, SW_ERROR_BAD_NUMBER, t, "%s: expected a number, found %s", what, quote(t).s);
}

/* ---- hierarchy ------------------------------------------------------------------------ */

/* Per open joint while the hierarchy is parsed. */
typedef struct open_joint {
    int index; /* joint index, or -1 for an End Site */
    int has_offset, has_channels, has_children;
} open_joint;

/* Appends a joint named by the token at r->p, checking caps and duplicates. */
static sw_result add_joint(reader *r, int parent, const char *keyword) {
    const char *t = next_token(r);
    size_t n = (size_t)(token_end(t) - t);
    if (n == 0 || *t == '{' || *t == '}')
        return fail(r, SW_ERROR_SYNTAX, t, "%s needs a joint name before the '{', found %s", keyword,
                    quote(t).s);
    if (n >= SW_NAME_MAX)
        return fail(r, SW_ERROR_LIMIT_EXCEEDED, t, "the joint name %s has %zu bytes, more than the cap of %d",
                    quote(t).s, n, SW_NAME_MAX - 1);
    if (memchr(t, '{', n) || memchr(t, '}', n))
        return fail(r, SW_ERROR_SYNTAX, t,
                    "the joint name %s holds a brace; put white space between a name and a brace",
                    quote(t).s);
    if (r->joint_count >= SW_BVH_MAX_JOINTS)
        return fail(r, SW_ERROR_LIMIT_EXCEEDED, t, "the file has more than %d joints, the reader's cap",
                    SW_BVH_MAX_JOINTS);
    for (int i = 0; i < r->joint_count; i++)
        if (strlen(r->joints[i].name) == n && memcmp(r->joints[i].name, t, n) == 0)
            return fail(r, SW_ERROR_DUPLICATE_NAME, t,
                        "a second joint is named %s; joint names must be unique", quote(t).s);
    if (r->joint_count == r->joint_capacity) {
        int cap = r->joint_capacity ? r->joint_capacity * 2 : 64;
        if (cap > SW_BVH_MAX_JOINTS) cap = SW_BVH_MAX_JOINTS;
        sw_joint *grown = realloc(r->joints, (size_t)cap * sizeof *grown);
        if (!grown) return fail(r, SW_ERROR_OUT_OF_MEMORY, NULL, "out of memory for %d joints", cap);
        r->joints = grown;
        r->joint_capacity = cap;
    }
    sw_joint *j = &r->joints[r->joint_count++];
    memset(j, 0, sizeof *j);
    memcpy(j->name, t, n);
    j->parent = parent;
    j->first_channel = r->channel_count;
    take_token(r);
    return SW_OK;
}

/* Expects the token '{' after `what`. */
static sw_result expect_open_brace(reader *r, const char *what) {
    const char *t = next_token(r);
    if (!token_is(t, "{"))
        return fail(r, SW_ERROR_SYNTAX, t, "expected '{' after %s, found %s", what, quote(t).s);
    take_token(r);
    return SW_OK;
}

/* Reads the 3 numbers of an OFFSET; owner names it in messages (< 2 * SW_NAME_MAX bytes). */
static sw_result read_offset(reader *r, const char *owner, double out[3]) {
    char what[2 * SW_NAME_MAX + 64];
    snprintf(what, sizeof what, "the OFFSET of %s takes 3 numbers", owner);
    for (int i = 0; i < 3; i++) {
        sw_result res = read_number(r, what, &out[i]);
        if (res != SW_OK) return res;
    }
    return SW_OK;
}

static sw_result read_channels(reader *r, sw_joint *j) {
    const char *t = next_token(r);
    long long n = 0;
    int k = parse_count(t, 1000000, &n);
    if (k == 0 || n > 6)
        return fail(r, SW_ERROR_BAD_CHANNEL, t,
                    "CHANNELS of joint '%s' must start with a count from 0 to 6, found %s", j->name,
                    quote(t).s);
    take_token(r);
    int seen = 0;
    for (int c = 0; c < (int)n; c++) {
        t = next_token(r);
        int type = channel_from_token(t);
        if (type < 0) {
            if (*t == '\0' || token_is(t, "JOINT") || token_is(t, "End") || token_is(t, "}") ||
                token_is(t, "OFFSET") || token_is(t, "CHANNELS") || token_is(t, "MOTION"))
                return fail(r, SW_ERROR_BAD_CHANNEL, t,
                            "CHANNELS of joint '%s' declares %lld channels but names %d", j->name, n, c);
            return fail(r, SW_ERROR_BAD_CHANNEL, t,
                        "unknown channel %s in joint '%s'; expected Xposition, Yposition, Zposition, "
                        "Xrotation, Yrotation or Zrotation",
                        quote(t).s, j->name);
        }
        if (seen & (1 << type))
            return fail(r, SW_ERROR_BAD_CHANNEL, t, "channel %s appears twice in joint '%s'", quote(t).s,
                        j->name);
        seen |= 1 << type;
        j->channels[c] = (sw_channel_type)type;
        take_token(r);
    }
    t = next_token(r);
    if (channel_from_token(t) >= 0)
        return fail(r, SW_ERROR_BAD_CHANNEL, t,
                    "CHANNELS of joint '%s' declares %lld channels but names more", j->name, n);
    j->channel_count = (int)n;
    j->first_channel = r->channel_count;
    r->channel_count += (int)n;
    return SW_OK;
}

/* Checks that an open joint got its OFFSET and CHANNELS before a child or its '}'. */
static sw_result check_header(reader *r, const open_joint *o, const char *at) {
    if (o->index < 0) return SW_OK;
    const char *name = r->joints[o->index].name;
    if (!o->has_offset)
        return fail(r, SW_ERROR_SYNTAX, at, "joint '%s' has no OFFSET before %s", name, quote(at).s);
    if (!o->has_channels)
        return fail(r, SW_ERROR_SYNTAX, at,
                    "joint '%s' has no CHANNELS line before %s (write CHANNELS 0 for a joint without "
                    "channels)",
                    name, quote(at).s);
    return SW_OK;
}

/* One item of an open End Site (the top of the stack): its OFFSET, then '}'. */
static sw_result end_site_item(reader *r, open_joint *stack, int *depth, const char *t) {
    open_joint *o = &stack[*depth - 1];
    if (token_is(t, "OFFSET") && !o->has_offset) {
        take_token(r);
        sw_joint *parent = &r->joints[stack[*depth - 2].index];
        char owner[SW_NAME_MAX + 32];
        snprintf(owner, sizeof owner, "the End Site of '%s'", parent->name);
        sw_result res = read_offset(r, owner, parent->end_site);
        if (res != SW_OK) return res;
        parent->has_end_site = 1;
        o->has_offset = 1;
        return SW_OK;
    }
    if (token_is(t, "}") && o->has_offset) {
        take_token(r);
        (*depth)--;
        return SW_OK;
    }
    return fail(r, SW_ERROR_SYNTAX, t, "an End Site holds just an OFFSET and '}', found %s", quote(t).s);
}

/* "End Site {" inside joint j, after check_header; pushes the End Site. */
static sw_result open_end_site(reader *r, open_joint *stack, int *depth, const sw_joint *j, const char *t) {
    if (j->has_end_site) return fail(r, SW_ERROR_SYNTAX, t, "joint '%s' has a second End Site", j->name);
    take_token(r);
    const char *site = next_token(r);
    if (!token_is(site, "Site"))
        return fail(r, SW_ERROR_SYNTAX, site, "expected 'Site' after 'End', found %s", quote(site).s);
    take_token(r);
    sw_result res = expect_open_brace(r, "End Site");
    if (res != SW_OK) return res;
    stack[*depth - 1].has_children = 1;
    stack[(*depth)++] = (open_joint){-1, 0, 0, 0};
    return SW_OK;
}

/* One item of an open joint (the top of the stack): OFFSET, CHANNELS, JOINT, End Site or '}'. */
static sw_result joint_item(reader *r, open_joint *stack, int *depth, const char *t) {
    open_joint *o = &stack[*depth - 1];
    sw_joint *j = &r->joints[o->index];
    sw_result res;
    if (token_is(t, "OFFSET")) {
        if (o->has_offset || o->has_children)
            return fail(r, SW_ERROR_SYNTAX, t, "joint '%s' has a second OFFSET or one after its children", j->name);
        take_token(r);
        char owner[SW_NAME_MAX + 16];
        snprintf(owner, sizeof owner, "joint '%s'", j->name);
        if ((res = read_offset(r, owner, j->offset)) != SW_OK) return res;
        o->has_offset = 1;
    } else if (token_is(t, "CHANNELS")) {
        if (o->has_channels || o->has_children)
            return fail(r, SW_ERROR_SYNTAX, t, "joint '%s' has a second CHANNELS line or one after its children",
                        j->name);
        take_token(r);
        if ((res = read_channels(r, j)) != SW_OK) return res;
        o->has_channels = 1;
    } else if (token_is(t, "JOINT")) {
        if ((res = check_header(r, o, t)) != SW_OK) return res;
        o->has_children = 1;
        take_token(r);
        if ((res = add_joint(r, o->index, "JOINT")) != SW_OK) return res;
        if ((res = expect_open_brace(r, "the JOINT name")) != SW_OK) return res;
        stack[(*depth)++] = (open_joint){r->joint_count - 1, 0, 0, 0};
    } else if (token_is(t, "End")) {
        if ((res = check_header(r, o, t)) != SW_OK) return res;
        return open_end_site(r, stack, depth, j, t);
    } else if (token_is(t, "}")) {
        if ((res = check_header(r, o, t)) != SW_OK) return res;
        take_token(r);
        (*depth)--;
    } else if (*t == '\0' || token_is(t, "MOTION") || token_is(t, "ROOT")) {
        return fail(r, SW_ERROR_SYNTAX, t, "a '}' is missing: joint '%s' is still open at %s", j->name, quote(t).s);
    } else if (channel_from_token(t) >= 0) {
        return fail(r, SW_ERROR_BAD_CHANNEL, t, "channel name %s outside a CHANNELS line in joint '%s'",
                    quote(t).s, j->name);
    } else {
        return fail(r, SW_ERROR_SYNTAX, t,
                    "unknown keyword %s in joint '%s'; expected OFFSET, CHANNELS, JOINT, End Site "
                    "or '}'",
                    quote(t).s, j->name);
    }
    return SW_OK;
}

static sw_result read_hierarchy(reader *r) {
    /* One level per open joint plus one for an End Site; add_joint enforces the joint cap
     * before anything is pushed, so depth never exceeds max_depth. */
    static const int max_depth = SW_BVH_MAX_JOINTS + 1;
    open_joint *stack = malloc((size_t)max_depth * sizeof *stack);
    if (!stack) return fail(r, SW_ERROR_OUT_OF_MEMORY, NULL, "out of memory for the joint stack");
    int depth = 0;
    sw_result res = SW_OK;
    const char *t = next_token(r);
    if (!token_is(t, "ROOT")) {
        res = fail(r, SW_ERROR_SYNTAX, t, "expected ROOT after HIERARCHY, found %s", quote(t).s);
    } else {
        take_token(r);
        res = add_joint(r, -1, "ROOT");
        if (res == SW_OK) res = expect_open_brace(r, "ROOT");
        if (res == SW_OK) stack[depth++] = (open_joint){0, 0, 0, 0};
    }
    while (res == SW_OK && depth > 0) {
        t = next_token(r);
        res = stack[depth - 1].index < 0 ? end_site_item(r, stack, &depth, t) : joint_item(r, stack, &depth, t);
    }
    free(stack);
    return res;
}

/* ---- motion --------------------------------------------------------------------------- */

/* Reads a keyword that may be written "Word:" or "Word :"; t is at the token. */
static int take_colon_keyword(reader *r, const char *word_colon, const char *word) {
    const char *t = next_token(r);
    if (token_is(t, word_colon)) {
        take_token(r);
        return 1;
    }
    if (token_is(t, word)) {
        const char *save = r->p;
        take_token(r);
        if (token_is(next_token(r), ":")) {
            take_token(r);
            return 1;
        }
        r->p = save;
    }
    return 0;
}

/* Counts the number tokens left on the line at p (for a "too many numbers" message). */
static int count_rest_of_line(const char *p) {
    int n = 0;
    for (;;) {
        while (is_blank((unsigned char)*p)) p++;
        if (*p == '\0' || is_newline((unsigned char)*p)) return n;
        n++;
        p = token_end(p);
    }
}

/* MOTION, "Frames: N" and "Frame Time: T" (each keyword's colon may stand apart). */
static sw_result read_motion_header(reader *r, long long *out_frames, const char **out_frames_at,
                                    double *out_frame_time) {
    const char *t = next_token(r);
    if (!token_is(t, "MOTION"))
        return fail(r, SW_ERROR_SYNTAX, t, "expected MOTION after the hierarchy, found %s", quote(t).s);
    take_token(r);
    t = next_token(r);
    if (!take_colon_keyword(r, "Frames:", "Frames"))
        return fail(r, SW_ERROR_SYNTAX, t, "expected 'Frames:' after MOTION, found %s", quote(t).s);
    t = next_token(r);
    *out_frames_at = t;
    int k = parse_count(t, (long long)1 << 40, out_frames);
    if (k == 0)
        return fail(r, SW_ERROR_BAD_NUMBER, t, "'Frames:' needs a whole number of frames, found %s",
                    quote(t).s);
    if (k == 2 || *out_frames > SW_BVH_MAX_FRAMES)
        return fail(r, SW_ERROR_LIMIT_EXCEEDED, t, "'Frames:' declares %s frames, over the cap of %d",
                    quote(t).s, SW_BVH_MAX_FRAMES);
    take_token(r);

    t = next_token(r);
    if (!token_is(t, "Frame"))
        return fail(r, SW_ERROR_SYNTAX, t, "expected 'Frame Time:' after the frame count, found %s",
                    quote(t).s);
    take_token(r);
    t = next_token(r);
    if (!take_colon_keyword(r, "Time:", "Time"))
        return fail(r, SW_ERROR_SYNTAX, t, "expected 'Time:' after 'Frame', found %s", quote(t).s);
    t = next_token(r);
    sw_result res = read_number(r, "'Frame Time:' needs the seconds per frame", out_frame_time);
    if (res != SW_OK) return res;
    if (!(*out_frame_time > 0.0) || *out_frame_time > 1e6)
        return fail(r, SW_ERROR_BAD_FRAME_TIME, t,
                    "the frame time %s is not a duration: it must be above 0 and at most 1e6 seconds",
                    quote(t).s);
    return SW_OK;
}

/* The values array for `frames` declared frames: caps first, then an allocation no larger
 * than the rest of the text can fill: every value takes a digit and a separator, so F frames
 * of C values need >= 2*F*C - 1 bytes. A file that declares more frames than that is short,
 * whatever it holds. */
static sw_result alloc_values(reader *r, long long frames, const char *frames_at, double **out_values,
                              size_t *out_alloc_frames) {
    const size_t channels = (size_t)r->channel_count;
    if (channels && (size_t)frames > SW_BVH_MAX_VALUES / channels)
        return fail(r, SW_ERROR_LIMIT_EXCEEDED, frames_at,
                    "%lld frames x %zu channels is over the cap of %zu values", frames, channels,
                    (size_t)SW_BVH_MAX_VALUES);
    size_t rest = r->size - (size_t)(r->p - r->text);
    size_t alloc_frames = (size_t)frames;
    /* +1: room for a frame that starts within the bound but cannot complete, so that its
     * error is reported as for any other short line. */
    if (channels && alloc_frames > (rest + 1) / (2 * channels) + 1)
        alloc_frames = (rest + 1) / (2 * channels) + 1;
    size_t alloc_values = alloc_frames * channels;
    *out_values = malloc((alloc_values ? alloc_values : 1) * sizeof **out_values);
    if (!*out_values) return fail(r, SW_ERROR_OUT_OF_MEMORY, NULL, "out of memory for %zu values", alloc_values);
    *out_alloc_frames = alloc_frames;
    return SW_OK;
}

/* Frame f's line at *p (white space before it already skipped): C numbers into v, then the end
 * of the line. *cut: the text ended inside the line and options allow that (the line is
 * dropped). Advances *p. */
static sw_result read_frame_line(reader *r, const sw_bvh_read_options *options, long long f, double *v,
                                 const char **p_io, int *cut) {
    const int C = r->channel_count;
    const char *p = *p_io;
    for (int c = 0; c < C; c++) {
        while (is_blank((unsigned char)*p)) p++;
        const char *end;
        sw__number_status s = sw__number_parse_inline(p, &end, v + c);
        if (s == SW__NUMBER_OK) {
            p = end;
            continue;
        }
        if (end == p) { /* an empty token: the line or the text ended */
            if (*p == '\0' && options->allow_missing_frames) {
                *cut = 1; /* a cut-off last line: drop it */
                *p_io = p;
                return SW_OK;
            }
            return fail(r, SW_ERROR_FRAME_MISMATCH, p, "frame %lld has %d numbers, the hierarchy declares %d", f + 1,
                        c, C);
        }
        if (s == SW__NUMBER_OUT_OF_MEMORY)
            return fail(r, SW_ERROR_OUT_OF_MEMORY, p, "frame %lld, channel %d: out of memory reading the "
                        "%zu-byte number %s", f + 1, c + 1, (size_t)(end - p), quote(p).s);
        return fail(r, SW_ERROR_BAD_NUMBER, p, "frame %lld, channel %d: %s %s", f + 1, c + 1, quote(p).s,
                    s == SW__NUMBER_NOT_FINITE ? "is too large for a double" : "is not a number");
    }
    while (is_blank((unsigned char)*p)) p++;
    if (*p != '\0' && !is_newline((unsigned char)*p))
        return fail(r, SW_ERROR_FRAME_MISMATCH, p, "frame %lld has %d numbers, the hierarchy declares %d", f + 1,
                    C + count_rest_of_line(p), C);
    *p_io = p;
    return SW_OK;
}

/* The frame lines after the Frame Time line: *out_count complete frames into values, and
 * nothing but white space after the declared count. */
static sw_result read_frames(reader *r, const sw_bvh_read_options *options, long long frames, double *values,
                             size_t alloc_frames, long long *out_count) {
    const int C = r->channel_count;
    const char *p = r->p;
    /* The scan below sees only white space and number bytes; what came before it is checked
     * here for binary bytes (a joint name may hold any byte but white space and braces). */
    const char *bad = find_binary(r->text, (size_t)(p - r->text));
    if (bad) return binary_data(r, bad);
    /* The rest of the Frame Time line must be blank. */
    while (is_blank((unsigned char)*p)) p++;
    if (*p != '\0' && !is_newline((unsigned char)*p))
        return fail(r, SW_ERROR_SYNTAX, p, "unexpected %s after the frame time; frames start on the next line",
                    quote(p).s);
    long long f = 0;
    if (C == 0) {
        /* Frame lines of a skeleton without channels are empty: nothing to count. */
        while (is_space((unsigned char)*p)) p++;
        if (*p != '\0')
            return fail(r, SW_ERROR_FRAME_MISMATCH, p, "a frame line holds %s, but the hierarchy declares no channels",
                        quote(p).s);
        f = frames;
    }
    int cut = 0; /* the text ended inside a frame line */
    for (; f < frames; f++) {
        while (is_space((unsigned char)*p)) p++; /* line breaks and blank lines between frames */
        if (*p == '\0') break;
        if ((size_t)f >= alloc_frames) /* cannot happen (alloc_values' bound); guards the buffer */
            return fail(r, SW_ERROR_FRAME_MISMATCH, p, "frame %lld cannot be complete", f + 1);
        sw_result res = read_frame_line(r, options, f, values + (size_t)f * (size_t)C, &p, &cut);
        if (res != SW_OK) return res;
        if (cut) break;
    }
    if (f < frames) {
        if (!options->allow_missing_frames)
            return fail(r, SW_ERROR_FRAME_MISMATCH, p, "the file ends after %lld frame lines, 'Frames:' declares %lld",
                        f, frames);
    } else {
        while (is_space((unsigned char)*p)) p++;
        if (*p != '\0')
            return fail(r, SW_ERROR_FRAME_MISMATCH, p, "more frame lines than the %lld that 'Frames:' declares", frames);
    }
    if (p != r->text + r->size) return binary_data(r, p); /* the scan stopped at a NUL inside the text */
    *out_count = f;
    return SW_OK;
}

static sw_result read_motion(reader *r, const sw_bvh_read_options *options, sw_bvh *out) {
    long long frames = 0, count = 0;
    const char *frames_at = NULL;
    double frame_time = 0.0, *values = NULL;
    size_t alloc_frames = 0;
    sw_result res = read_motion_header(r, &frames, &frames_at, &frame_time);
    if (res == SW_OK) res = alloc_values(r, frames, frames_at, &values, &alloc_frames);
    if (res == SW_OK) res = read_frames(r, options, frames, values, alloc_frames, &count);
    if (res != SW_OK) {
        free(values);
        return res;
    }
    out->frame_count = (int)count;
    out->frame_time = frame_time;
    out->values = values;
    return SW_OK;
}

/* ---- entry points --------------------------------------------------------------------- */

/* Parses text[0..size) (with text[size] == NUL) into *out. */
static sw_result parse(const char *text, size_t size, const char *name, const sw_bvh_read_options *options,
                       sw_bvh *out, sw_error *err) {
    reader r = {0};
    r.text = text;
    r.size = size;
    r.name = name;
    r.p = text;
    r.err = err;

    if (size >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0) r.p += 3; /* a UTF-8 byte-order mark */
    const char *t = next_token(&r);
    if (*t == '\0') return fail(&r, SW_ERROR_EMPTY_INPUT, NULL, "the input is empty or only white space");
    if (!token_is(t, "HIERARCHY"))
        return fail(&r, SW_ERROR_NOT_BVH, t, "not a BVH file: it starts with %s, not HIERARCHY", quote(t).s);
    take_token(&r);

    sw_result res = read_hierarchy(&r);
    if (res == SW_OK) {
        t = next_token(&r);
        if (token_is(t, "ROOT"))
            res = fail(&r, SW_ERROR_SYNTAX, t, "a second ROOT; slopewalk reads one skeleton per file");
        else if (token_is(t, "}"))
            res = fail(&r, SW_ERROR_SYNTAX, t, "a '}' without a matching '{'");
    }
    if (res == SW_OK) res = read_motion(&r, options, out);
    if (res != SW_OK) {
        free(r.joints);
        memset(out, 0, sizeof *out);
        return res;
    }
    /* Trim the joint array to its size (a failed shrink keeps the larger block). */
    sw_joint *trimmed = realloc(r.joints, (size_t)r.joint_count * sizeof *trimmed);
    out->skeleton.joints = trimmed ? trimmed : r.joints;
    out->skeleton.joint_count = r.joint_count;
    out->skeleton.channel_count = r.channel_count;
    return SW_OK;
}

static size_t size_cap(const sw_bvh_read_options *options) {
    size_t cap = options->max_file_size;
    return cap == 0 || cap > SW_BVH_MAX_FILE_SIZE ? SW_BVH_MAX_FILE_SIZE : cap;
}

sw_result sw_bvh_read_memory(const void *data, size_t size, const char *name,
                             const sw_bvh_read_options *options, sw_bvh *out, sw_error *err) {
    static const sw_bvh_read_options defaults = {0};
    if (!name) name = "<memory>";
    sw__error_clear(err);
    if (!out) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, name, 0, 0, "the output pointer is NULL");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    memset(out, 0, sizeof *out);
    if (!data && size) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, name, 0, 0, "the data pointer is NULL");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    if (!options) options = &defaults;
    size_t cap = size_cap(options);
    if (size > cap) {
        sw__error_set(err, SW_ERROR_FILE_TOO_LARGE, name, 0, 0,
                      "the input has %zu bytes, more than the cap of %zu bytes", size, cap);
        return SW_ERROR_FILE_TOO_LARGE;
    }
    /* A private copy with the zero bytes the scanner relies on: the NUL terminator and the
     * number parser's padding (size <= cap <= SW_BVH_MAX_FILE_SIZE: no overflow). */
    char *text = malloc(size + SW__FILE_PADDING);
    if (!text) {
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, name, 0, 0, "out of memory for %zu bytes", size + SW__FILE_PADDING);
        return SW_ERROR_OUT_OF_MEMORY;
    }
    if (size) memcpy(text, data, size);
    memset(text + size, 0, SW__FILE_PADDING);
    sw_result res = parse(text, size, name, options, out, err);
    free(text);
    return res;
}

sw_result sw_bvh_read_file(const char *path, const sw_bvh_read_options *options, sw_bvh *out, sw_error *err) {
    static const sw_bvh_read_options defaults = {0};
    sw__error_clear(err);
    if (!out || !path) {
        if (out) memset(out, 0, sizeof *out);
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, path ? path : "", 0, 0,
                      "the path or the output is NULL");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    memset(out, 0, sizeof *out);
    if (!options) options = &defaults;
    char *text = NULL;
    size_t size = 0;
    sw_result res = sw__read_file(path, size_cap(options), &text, &size, err);
    if (res != SW_OK) return res;
    res = parse(text, size, path, options, out, err);
    free(text);
    return res;
}
