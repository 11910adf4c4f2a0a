/* A small recursive-descent JSON reader (json_read.h). Strict RFC 8259 grammar plus the
 * NaN / Infinity tokens; positions are kept for every value so that callers can name the
 * line of a bad field. */
#include "io/json_read.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "io/bvh_number.h"
#include "io/error_internal.h"

typedef struct parser {
    const char *text;
    size_t size, pos;
    const char *name;
    sw_error *err;
    sw_result failed;  /* SW_OK until the first error */
    int line;          /* of p->pos: only white space holds line breaks, skip_space counts them */
    size_t line_start;
} parser;

/* Line and column (1-based, in bytes) of offset pos, which lies on the current line. */
static void locate(const parser *p, size_t pos, int *line, int *column) {
    *line = p->line;
    *column = (int)(pos - p->line_start) + 1;
}

static int fail_at(parser *p, size_t pos, sw_result r, const char *what) {
    if (p->failed == SW_OK) {
        int line, column;
        locate(p, pos, &line, &column);
        sw__error_set(p->err, r, p->name, line, column, "%s", what);
        p->failed = r;
    }
    return 0;
}

static int peek(const parser *p) { return p->pos < p->size ? (unsigned char)p->text[p->pos] : -1; }

static void skip_space(parser *p) {
    while (p->pos < p->size) {
        char c = p->text[p->pos];
        if (c != ' ' && c != '\t' && c != '\n' && c != '\r') break;
        if (c == '\n') {
            p->line++;
            p->line_start = p->pos + 1;
        }
        p->pos++;
    }
}

static int match_word(parser *p, const char *word) {
    size_t n = strlen(word);
    if (p->size - p->pos < n || memcmp(p->text + p->pos, word, n) != 0) return 0;
    p->pos += n;
    return 1;
}

static int is_digit(int c) { return c >= '0' && c <= '9'; }

/* -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?, then the exact value of that text. */
static int parse_number(parser *p, sw__json *out) {
    size_t start = p->pos, i = p->pos;
    const char *t = p->text;
#define AT(k) ((k) < p->size ? (unsigned char)t[k] : -1)
    if (AT(i) == '-') i++;
    if (AT(i) == '0') i++;
    else if (is_digit(AT(i)))
        while (is_digit(AT(i))) i++;
    else return fail_at(p, i, SW_ERROR_SYNTAX, "expected a digit in the number");
    if (AT(i) == '.') {
        i++;
        if (!is_digit(AT(i))) return fail_at(p, i, SW_ERROR_SYNTAX, "expected a digit after the decimal point");
        while (is_digit(AT(i))) i++;
    }
    if (AT(i) == 'e' || AT(i) == 'E') {
        i++;
        if (AT(i) == '+' || AT(i) == '-') i++;
        if (!is_digit(AT(i))) return fail_at(p, i, SW_ERROR_SYNTAX, "expected a digit in the exponent");
        while (is_digit(AT(i))) i++;
    }
#undef AT
    char buf[512];
    size_t n = i - start;
    if (n >= sizeof buf) return fail_at(p, start, SW_ERROR_SYNTAX, "a number longer than 511 characters");
    memcpy(buf, t + start, n);
    buf[n] = '\0';
    const char *end;
    double v;
    sw__number_status st = sw__number_parse(buf, &end, &v);
    if (st == SW__NUMBER_NOT_FINITE) v = buf[0] == '-' ? -INFINITY : INFINITY;
    else if (st != SW__NUMBER_OK) return fail_at(p, start, SW_ERROR_SYNTAX, "not a number");
    out->type = SW__JSON_NUMBER;
    out->number = v;
    p->pos = i;
    return 1;
}

static int hex4(const parser *p, size_t at, unsigned *out) {
    if (p->size - at < 4) return 0;
    unsigned v = 0;
    for (int k = 0; k < 4; k++) {
        char c = p->text[at + (size_t)k];
        v <<= 4;
        if (c >= '0' && c <= '9') v |= (unsigned)(c - '0');
        else if (c >= 'a' && c <= 'f') v |= (unsigned)(c - 'a' + 10);
        else if (c >= 'A' && c <= 'F') v |= (unsigned)(c - 'A' + 10);
        else return 0;
    }
    *out = v;
    return 1;
}

static size_t put_utf8(char *dst, unsigned cp) {
    if (cp < 0x80) {
        dst[0] = (char)cp;
        return 1;
    }
    if (cp < 0x800) {
        dst[0] = (char)(0xC0 | (cp >> 6));
        dst[1] = (char)(0x80 | (cp & 0x3F));
        return 2;
    }
    if (cp < 0x10000) {
        dst[0] = (char)(0xE0 | (cp >> 12));
        dst[1] = (char)(0x80 | ((cp >> 6) & 0x3F));
        dst[2] = (char)(0x80 | (cp & 0x3F));
        return 3;
    }
    dst[0] = (char)(0xF0 | (cp >> 18));
    dst[1] = (char)(0x80 | ((cp >> 12) & 0x3F));
    dst[2] = (char)(0x80 | ((cp >> 6) & 0x3F));
    dst[3] = (char)(0x80 | (cp & 0x3F));
    return 4;
}

/* A string literal at p->pos (the opening quote) into a malloc'ed UTF-8 string. An escape
 * never makes the text longer than its source, so the source length bounds the buffer. */
static char *parse_string(parser *p) {
    size_t start = p->pos++;
    size_t end = p->pos;
    while (end < p->size && p->text[end] != '"') end += p->text[end] == '\\' ? 2 : 1;
    if (end >= p->size) {
        fail_at(p, start, SW_ERROR_SYNTAX, "the string is not closed");
        return NULL;
    }
    char *s = malloc(end - p->pos + 1);
    if (!s) {
        fail_at(p, start, SW_ERROR_OUT_OF_MEMORY, "out of memory");
        return NULL;
    }
    size_t n = 0;
    while (p->pos < end) {
        unsigned char c = (unsigned char)p->text[p->pos];
        if (c < 0x20) {
            fail_at(p, p->pos, SW_ERROR_SYNTAX, "a control character inside a string (escape it)");
            free(s);
            return NULL;
        }
        if (c != '\\') {
            s[n++] = (char)c;
            p->pos++;
            continue;
        }
        char e = p->text[p->pos + 1];
        const char *simple = strchr("\"\\/bfnrt", e);
        if (e && simple) {
            static const char map[] = "\"\\/\b\f\n\r\t";
            s[n++] = map[simple - "\"\\/bfnrt"];
            p->pos += 2;
            continue;
        }
        unsigned cp;
        if (e != 'u' || !hex4(p, p->pos + 2, &cp)) {
            fail_at(p, p->pos, SW_ERROR_SYNTAX, "a bad escape in a string");
            free(s);
            return NULL;
        }
        size_t at = p->pos;
        p->pos += 6;
        if (cp >= 0xD800 && cp < 0xDC00) { /* a surrogate pair */
            unsigned lo;
            if (p->pos + 6 > end || p->text[p->pos] != '\\' || p->text[p->pos + 1] != 'u' ||
                !hex4(p, p->pos + 2, &lo) || lo < 0xDC00 || lo >= 0xE000) {
                fail_at(p, at, SW_ERROR_SYNTAX, "a lone surrogate escape in a string");
                free(s);
                return NULL;
            }
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
            p->pos += 6;
        } else if (cp >= 0xDC00 && cp < 0xE000) {
            fail_at(p, at, SW_ERROR_SYNTAX, "a lone surrogate escape in a string");
            free(s);
            return NULL;
        } else if (cp == 0) {
            fail_at(p, at, SW_ERROR_SYNTAX, "a \\u0000 escape (a NUL character) in a string");
            free(s);
            return NULL;
        }
        n += put_utf8(s + n, cp);
    }
    s[n] = '\0';
    p->pos = end + 1;
    return s;
}

static int parse_value(parser *p, sw__json *out, int depth);

/* Grows a child array by one zeroed slot; returns it or NULL. */
static sw__json *push_item(parser *p, sw__json *v, int *capacity) {
    if (v->count == *capacity) {
        int grown = *capacity ? *capacity * 2 : 8;
        sw__json *items = realloc(v->items, (size_t)grown * sizeof *items);
        if (!items) {
            fail_at(p, p->pos, SW_ERROR_OUT_OF_MEMORY, "out of memory");
            return NULL;
        }
        v->items = items;
        if (v->type == SW__JSON_OBJECT) {
            char **keys = realloc(v->keys, (size_t)grown * sizeof *keys);
            if (!keys) {
                fail_at(p, p->pos, SW_ERROR_OUT_OF_MEMORY, "out of memory");
                return NULL;
            }
            v->keys = keys;
        }
        *capacity = grown;
    }
    sw__json *item = &v->items[v->count];
    memset(item, 0, sizeof *item);
    return item;
}

static int parse_container(parser *p, sw__json *out, int depth) {
    int object = p->text[p->pos] == '{';
    char close = object ? '}' : ']';
    out->type = object ? SW__JSON_OBJECT : SW__JSON_ARRAY;
    if (depth >= SW__JSON_MAX_DEPTH) return fail_at(p, p->pos, SW_ERROR_LIMIT_EXCEEDED, "nesting deeper than 64 levels");
    p->pos++;
    skip_space(p);
    if (peek(p) == close) {
        p->pos++;
        return 1;
    }
    int capacity = 0;
    for (;;) {
        char *key = NULL;
        skip_space(p);
        if (object) {
            if (peek(p) < 0) return fail_at(p, p->pos, SW_ERROR_SYNTAX, "the text ends inside an object");
            if (peek(p) != '"') return fail_at(p, p->pos, SW_ERROR_SYNTAX, "expected a member name in quotes");
            size_t at = p->pos;
            if (!(key = parse_string(p))) return 0;
            for (int k = 0; k < out->count; k++)
                if (strcmp(out->keys[k], key) == 0) {
                    free(key);
                    return fail_at(p, at, SW_ERROR_SYNTAX, "a member name repeated in one object");
                }
            skip_space(p);
            if (peek(p) != ':') {
                free(key);
                return fail_at(p, p->pos, SW_ERROR_SYNTAX,
                               peek(p) < 0 ? "the text ends inside an object" : "expected ':' after the member name");
            }
            p->pos++;
        }
        sw__json *item = push_item(p, out, &capacity);
        if (!item) {
            free(key);
            return 0;
        }
        if (object) out->keys[out->count] = key;
        out->count++; /* counted at once, so that a failure below frees it */
        if (!parse_value(p, item, depth + 1)) return 0;
        skip_space(p);
        int c = peek(p);
        if (c == ',') {
            p->pos++;
            continue;
        }
        if (c == close) {
            p->pos++;
            return 1;
        }
        if (c < 0) return fail_at(p, p->pos, SW_ERROR_SYNTAX, object ? "the text ends inside an object" : "the text ends inside an array");
        return fail_at(p, p->pos, SW_ERROR_SYNTAX, object ? "expected ',' or '}'" : "expected ',' or ']'");
    }
}

static int parse_value(parser *p, sw__json *out, int depth) {
    skip_space(p);
    int line, column;
    locate(p, p->pos, &line, &column);
    out->line = line;
    out->column = column;
    int c = peek(p);
    if (c == '{' || c == '[') return parse_container(p, out, depth);
    if (c == '"') {
        out->type = SW__JSON_STRING;
        return (out->string = parse_string(p)) != NULL;
    }
    if (c == '-' && match_word(p, "-Infinity")) {
        out->type = SW__JSON_NUMBER;
        out->number = -INFINITY;
        return 1;
    }
    if (c == '-' || is_digit(c)) return parse_number(p, out);
    if (match_word(p, "true")) out->type = SW__JSON_TRUE;
    else if (match_word(p, "false")) out->type = SW__JSON_FALSE;
    else if (match_word(p, "null")) out->type = SW__JSON_NULL;
    else if (match_word(p, "NaN")) {
        out->type = SW__JSON_NUMBER;
        out->number = NAN;
    } else if (match_word(p, "Infinity")) {
        out->type = SW__JSON_NUMBER;
        out->number = INFINITY;
    } else if (c == 0) return fail_at(p, p->pos, SW_ERROR_BINARY_DATA, "a NUL byte: the file is not text");
    else if (c < 0) return fail_at(p, p->pos, SW_ERROR_SYNTAX, "the text ends where a value was expected");
    else return fail_at(p, p->pos, SW_ERROR_SYNTAX, "expected a value (object, array, string, number, true, false or null)");
    return 1;
}

void sw__json_free(sw__json *v) {
    if (!v) return;
    for (int i = 0; i < v->count; i++) {
        sw__json_free(&v->items[i]);
        if (v->keys) free(v->keys[i]);
    }
    free(v->items);
    free(v->keys);
    free(v->string);
    memset(v, 0, sizeof *v);
}

sw_result sw__json_parse(const char *text, size_t size, const char *name, sw__json *out, sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    if (!text && size) return SW_ERROR_INVALID_ARGUMENT;
    parser p = {text, size, 0, name ? name : "<memory>", err, SW_OK, 1, 0};
    if (size > SW__JSON_MAX_SIZE) {
        sw__error_set(err, SW_ERROR_LIMIT_EXCEEDED, p.name, 0, 0, "the text has %zu bytes, more than the cap of %zu",
                      size, SW__JSON_MAX_SIZE);
        return SW_ERROR_LIMIT_EXCEEDED;
    }
    skip_space(&p);
    if (p.pos == size) {
        sw__error_set(err, SW_ERROR_EMPTY_INPUT, p.name, 0, 0, "the file is empty");
        return SW_ERROR_EMPTY_INPUT;
    }
    if (parse_value(&p, out, 0)) {
        skip_space(&p);
        if (p.pos < size) {
            if (p.text[p.pos] == '\0') fail_at(&p, p.pos, SW_ERROR_BINARY_DATA, "a NUL byte: the file is not text");
            else fail_at(&p, p.pos, SW_ERROR_SYNTAX, "text after the end of the JSON value");
        }
    }
    if (p.failed != SW_OK) {
        sw__json_free(out);
        return p.failed;
    }
    return SW_OK;
}

const sw__json *sw__json_member(const sw__json *object, const char *key) {
    if (!object || object->type != SW__JSON_OBJECT) return NULL;
    for (int i = 0; i < object->count; i++)
        if (strcmp(object->keys[i], key) == 0) return &object->items[i];
    return NULL;
}

const char *sw__json_type_name(sw__json_type type) {
    switch (type) {
    case SW__JSON_NULL: return "null";
    case SW__JSON_FALSE: return "false";
    case SW__JSON_TRUE: return "true";
    case SW__JSON_NUMBER: return "a number";
    case SW__JSON_STRING: return "a string";
    case SW__JSON_ARRAY: return "an array";
    case SW__JSON_OBJECT: return "an object";
    }
    return "?";
}
