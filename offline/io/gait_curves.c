/* Per-person gait curves from JSON (slopewalk/offline/curves.h): validated record by record,
 * every error naming the person, the condition and the field. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/curves.h"
#include "io/error_internal.h"
#include "io/fs.h"
#include "io/json_read.h"

static const char *const condition_names[SW_RAMP_CONDITION_COUNT] = {"level", "incline", "decline"};
static const char *const joint_names[SW_SAGITTAL_COUNT] = {"hip", "knee", "ankle"};
static const char *const curve_fields[SW_SAGITTAL_COUNT] = {"hip_flexion_deg", "knee_flexion_deg",
                                                            "ankle_dorsiflexion_deg"};

const char *sw_ramp_condition_name(sw_ramp_condition c) {
    return c >= 0 && c < SW_RAMP_CONDITION_COUNT ? condition_names[c] : "?";
}

const char *sw_sagittal_joint_name(sw_sagittal_joint j) {
    return j >= 0 && j < SW_SAGITTAL_COUNT ? joint_names[j] : "?";
}

void sw_gait_curves_free(sw_gait_curves *c) {
    if (!c) return;
    free(c->people);
    free(c->values);
    memset(c, 0, sizeof *c);
}

/* The state of one read: where to report, and the records' curves before they are packed. */
typedef struct reader {
    const char *name;
    sw_error *err;
    sw_gait_curves *out;
    int capacity;
    const sw__json *(*curves)[SW_RAMP_CONDITION_COUNT][SW_SAGITTAL_COUNT]; /* per person */
    int (*record_line)[SW_RAMP_CONDITION_COUNT];                           /* 0: not seen */
} reader;

static sw_result bad(reader *rd, sw_result r, const sw__json *at, const char *format, ...) SW_PRINTF(4, 5);
static sw_result bad(reader *rd, sw_result r, const sw__json *at, const char *format, ...) {
    char message[SW_ERROR_MESSAGE_MAX];
    va_list args;
    va_start(args, format);
    vsnprintf(message, sizeof message, format, args);
    va_end(args);
    sw__error_set(rd->err, r, rd->name, at ? at->line : 0, at ? at->column : 0, "%s", message);
    return r;
}

static int name_ok(const char *s) {
    size_t n = strlen(s);
    if (n == 0 || n >= SW_NAME_MAX || s[0] == '.') return 0;
    for (; *s; s++) {
        char ch = *s;
        if (!((ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_' ||
              ch == '-' || ch == '.'))
            return 0;
    }
    return 1;
}

/* The index of person `name`, added when new; -1 (with *err) at the cap or out of memory. */
static int person_index(reader *rd, const char *name, const sw__json *at) {
    sw_gait_curves *o = rd->out;
    for (int p = 0; p < o->person_count; p++)
        if (strcmp(o->people[p].person, name) == 0) return p;
    if (o->person_count == SW_CURVES_MAX_PEOPLE) {
        bad(rd, SW_ERROR_LIMIT_EXCEEDED, at, "%s: more than 1000 people", name);
        return -1;
    }
    if (o->person_count == rd->capacity) {
        int grown = rd->capacity ? rd->capacity * 2 : 16;
        sw_person_curves *people = realloc(o->people, (size_t)grown * sizeof *people);
        if (people) o->people = people;
        void *curves = people ? realloc(rd->curves, (size_t)grown * sizeof *rd->curves) : NULL;
        if (curves) rd->curves = curves;
        void *lines = curves ? realloc(rd->record_line, (size_t)grown * sizeof *rd->record_line) : NULL;
        if (!lines) {
            bad(rd, SW_ERROR_OUT_OF_MEMORY, at, "out of memory");
            return -1;
        }
        rd->record_line = lines;
        rd->capacity = grown;
    }
    int p = o->person_count++;
    memset(&o->people[p], 0, sizeof o->people[p]);
    memset(rd->curves[p], 0, sizeof rd->curves[p]);
    memset(rd->record_line[p], 0, sizeof rd->record_line[p]);
    snprintf(o->people[p].person, sizeof o->people[p].person, "%s", name);
    return p;
}

/* One record: its person, condition, stride and three curves, checked. */
static sw_result read_record(reader *rd, const sw__json *rec, int index) {
    char where[48];
    snprintf(where, sizeof where, "record %d", index + 1);
    if (rec->type != SW__JSON_OBJECT)
        return bad(rd, SW_ERROR_SYNTAX, rec, "%s: expected an object, found %s", where, sw__json_type_name(rec->type));
    const sw__json *person = sw__json_member(rec, "person"), *cond = sw__json_member(rec, "condition");
    if (!person || person->type != SW__JSON_STRING)
        return bad(rd, SW_ERROR_SYNTAX, person ? person : rec, "%s: 'person' %s", where,
                   person ? "must be a string" : "is missing");
    if (!name_ok(person->string))
        return bad(rd, SW_ERROR_SYNTAX, person, "%s: the person '%.40s' must be 1-63 letters, digits, '_', '-' or '.' "
                   "(not starting with '.')", where, person->string);
    const char *who = person->string;
    if (!cond || cond->type != SW__JSON_STRING)
        return bad(rd, SW_ERROR_SYNTAX, cond ? cond : rec, "%s: 'condition' %s", who,
                   cond ? "must be a string" : "is missing");
    int c = -1;
    for (int k = 0; k < SW_RAMP_CONDITION_COUNT; k++)
        if (strcmp(cond->string, condition_names[k]) == 0) c = k;
    if (c < 0)
        return bad(rd, SW_ERROR_SYNTAX, cond, "%s: the condition '%.40s' is not level, incline or decline", who,
                   cond->string);
    const char *cn = condition_names[c];
    int p = person_index(rd, who, person);
    if (p < 0) return rd->err ? rd->err->result : SW_ERROR_OUT_OF_MEMORY;
    if (rd->record_line[p][c]) {
        return bad(rd, SW_ERROR_DUPLICATE_NAME, rec, "%s %s: a second record (the first is on line %d)", who, cn,
                   rd->record_line[p][c]);
    }
    rd->record_line[p][c] = rec->line;

    const sw__json *stride = sw__json_member(rec, "stride_s");
    if (!stride || stride->type != SW__JSON_NUMBER)
        return bad(rd, SW_ERROR_SYNTAX, stride ? stride : rec, "%s %s: 'stride_s' %s", who, cn,
                   stride ? "must be a number" : "is missing");
    if (!isfinite(stride->number))
        return bad(rd, SW_ERROR_NON_FINITE, stride, "%s %s: 'stride_s' is not finite", who, cn);
    if (!(stride->number >= SW_CURVES_MIN_STRIDE_S && stride->number <= SW_CURVES_MAX_STRIDE_S))
        return bad(rd, SW_ERROR_BAD_NUMBER, stride, "%s %s: 'stride_s' %g is not a stride duration in %g..%g s", who, cn,
                   stride->number, SW_CURVES_MIN_STRIDE_S, SW_CURVES_MAX_STRIDE_S);
    rd->out->people[p].stride_s[c] = stride->number;

    for (int j = 0; j < SW_SAGITTAL_COUNT; j++) {
        const char *field = curve_fields[j];
        const sw__json *a = sw__json_member(rec, field);
        if (!a || a->type != SW__JSON_ARRAY)
            return bad(rd, SW_ERROR_SYNTAX, a ? a : rec, "%s %s: '%s' must be an array of numbers", who, cn, field);
        if (a->count > SW_CURVES_MAX_SAMPLES)
            return bad(rd, SW_ERROR_LIMIT_EXCEEDED, a, "%s %s: '%s' has more than 10000 values", who, cn, field);
        if (rd->out->sample_count == 0) {
            if (a->count < SW_CURVES_MIN_SAMPLES)
                return bad(rd, SW_ERROR_FRAME_MISMATCH, a, "%s %s: '%s' has fewer than 16 values", who, cn, field);
            rd->out->sample_count = a->count;
        } else if (a->count != rd->out->sample_count) {
            return bad(rd, SW_ERROR_FRAME_MISMATCH, a, "%s %s: '%s' has %d values, the first curve %d", who, cn, field,
                       a->count, rd->out->sample_count);
        }
        for (int i = 0; i < a->count; i++) {
            const sw__json *v = &a->items[i];
            if (v->type != SW__JSON_NUMBER)
                return bad(rd, SW_ERROR_SYNTAX, v, "%s %s: '%s' value %d is %s, not a number", who, cn, field, i,
                           sw__json_type_name(v->type));
            if (!isfinite(v->number))
                return bad(rd, SW_ERROR_NON_FINITE, v, "%s %s: '%s' value %d is not finite", who, cn, field, i);
        }
        rd->curves[p][c][j] = a;
    }
    return SW_OK;
}

/* Every person has every condition; then the curves go into one block. */
static sw_result pack(reader *rd, const sw__json *root) {
    sw_gait_curves *o = rd->out;
    if (o->person_count == 0) return bad(rd, SW_ERROR_EMPTY_INPUT, root, "the array holds no records");
    for (int p = 0; p < o->person_count; p++)
        for (int c = 0; c < SW_RAMP_CONDITION_COUNT; c++)
            if (!rd->record_line[p][c]) {
                sw__json first = {0}; /* points at the person's first record */
                for (int k = SW_RAMP_CONDITION_COUNT - 1; k >= 0; k--)
                    if (rd->record_line[p][k] && (!first.line || rd->record_line[p][k] < first.line))
                        first.line = rd->record_line[p][k];
                first.column = 1;
                return bad(rd, SW_ERROR_SYNTAX, &first, "%s: no '%s' record (every person needs level, incline and decline)",
                           o->people[p].person, condition_names[c]);
            }
    size_t per_person = (size_t)SW_RAMP_CONDITION_COUNT * SW_SAGITTAL_COUNT * (size_t)o->sample_count;
    o->values = malloc((size_t)o->person_count * per_person * sizeof *o->values);
    if (!o->values) return bad(rd, SW_ERROR_OUT_OF_MEMORY, NULL, "out of memory");
    double *v = o->values;
    for (int p = 0; p < o->person_count; p++)
        for (int c = 0; c < SW_RAMP_CONDITION_COUNT; c++)
            for (int j = 0; j < SW_SAGITTAL_COUNT; j++) {
                const sw__json *a = rd->curves[p][c][j];
                for (int i = 0; i < o->sample_count; i++) v[i] = a->items[i].number;
                o->people[p].deg[c][j] = v;
                v += o->sample_count;
            }
    return SW_OK;
}

sw_result sw_gait_curves_read_memory(const void *data, size_t size, const char *name, sw_gait_curves *out,
                                     sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    if (!data && size) return SW_ERROR_INVALID_ARGUMENT;
    reader rd = {name ? name : "<memory>", err, out, 0, NULL, NULL};
    sw__json root;
    sw_result r = sw__json_parse(data, size, rd.name, &root, err);
    if (r != SW_OK) return r;
    if (root.type != SW__JSON_ARRAY)
        r = bad(&rd, SW_ERROR_SYNTAX, &root, "expected an array of records, found %s", sw__json_type_name(root.type));
    for (int i = 0; r == SW_OK && i < root.count; i++) r = read_record(&rd, &root.items[i], i);
    if (r == SW_OK) r = pack(&rd, &root);
    sw__json_free(&root);
    free(rd.curves);
    free(rd.record_line);
    if (r != SW_OK) sw_gait_curves_free(out);
    return r;
}

sw_result sw_gait_curves_read_file(const char *path, sw_gait_curves *out, sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    if (!path) return SW_ERROR_INVALID_ARGUMENT;
    char *data;
    size_t size;
    sw_result r = sw__read_file(path, SW__JSON_MAX_SIZE, &data, &size, err);
    if (r != SW_OK) return r;
    r = sw_gait_curves_read_memory(data, size, path, out, err);
    free(data);
    return r;
}
