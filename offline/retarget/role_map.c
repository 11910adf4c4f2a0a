/* The role map file: `ROLE JOINT` lines that override the roles names and topology find
 * (docs/retarget.md, "Map files"). Untrusted text: every line is checked, every message names
 * the file, line and column. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/retarget.h"
#include "io/error_internal.h"

#define MAP_MAX_BYTES (64 * 1024)

void sw_role_map_free(sw_role_map *map) {
    if (!map) return;
    free(map->entries);
    memset(map, 0, sizeof *map);
}

static int is_space(char c) { return c == ' ' || c == '\t'; }

/* One line (without its end): the role and its joints into *e; SW_OK with e->role = -1 for a
 * blank or comment line. */
static sw_result parse_line(const char *line, size_t n, int number, const sw_role_map *map, sw_role_map_entry *e,
                            sw_error *err) {
    const char *name = map->name;
    e->role = -1;
    e->joint_count = 0;
    e->line = number;
    size_t i = 0;
    char token[SW_NAME_MAX];
    int have_role = 0, none = 0;
    for (;;) {
        while (i < n && is_space(line[i])) i++;
        if (i == n || line[i] == '#') break;
        size_t start = i;
        while (i < n && !is_space(line[i]) && line[i] != '#') i++;
        size_t len = i - start;
        int column = (int)start + 1;
        if (len >= SW_NAME_MAX) {
            sw__error_set(err, SW_ERROR_SYNTAX, name, number, column, "a name of %zu characters; at most %d", len, SW_NAME_MAX - 1);
            return SW_ERROR_SYNTAX;
        }
        memcpy(token, line + start, len);
        token[len] = '\0';
        if (!have_role) {
            sw_role role;
            if (!sw_role_from_name(token, &role)) {
                sw__error_set(err, SW_ERROR_SYNTAX, name, number, column,
                              "unknown role '%s' (roles: pelvis, spine, chest, neck, head, left_ or right_ shoulder, "
                              "upper_arm, forearm, hand, thigh, shin, foot, toe)", token);
                return SW_ERROR_SYNTAX;
            }
            for (int k = 0; k < map->entry_count; k++)
                if (map->entries[k].role == (int)role) {
                    sw__error_set(err, SW_ERROR_SYNTAX, name, number, column, "the role %s is given twice (first on line %d)",
                                  token, map->entries[k].line);
                    return SW_ERROR_SYNTAX;
                }
            e->role = (int)role;
            have_role = 1;
            continue;
        }
        int most = e->role == SW_ROLE_COUNT ? SW_ROLES_MAX_SPINE : 1;
        if (none || (strcmp(token, "-") == 0 && e->joint_count > 0) || e->joint_count == most) {
            sw__error_set(err, SW_ERROR_SYNTAX, name, number, column, "too many joints for the role %s (it takes %s)",
                          sw_role_name((sw_role)e->role), e->role == SW_ROLE_COUNT ? "up to 16, bottom first, or -" : "one, or -");
            return SW_ERROR_SYNTAX;
        }
        if (strcmp(token, "-") == 0) {
            none = 1;
            continue;
        }
        memcpy(e->joints[e->joint_count++], token, len + 1);
    }
    if (have_role && !none && e->joint_count == 0) {
        sw__error_set(err, SW_ERROR_SYNTAX, name, number, (int)n + 1, "the role %s has no joint (write - for none)",
                      sw_role_name((sw_role)e->role));
        return SW_ERROR_SYNTAX;
    }
    return SW_OK;
}

sw_result sw_role_map_read_memory(const void *data, size_t size, const char *name, sw_role_map *out, sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    snprintf(out->name, sizeof out->name, "%s", name ? name : "<map>");
    if (!data && size > 0) return SW_ERROR_INVALID_ARGUMENT;
    if (size > MAP_MAX_BYTES) {
        sw__error_set(err, SW_ERROR_FILE_TOO_LARGE, out->name, 0, 0, "a map file of %zu bytes; at most %d", size, MAP_MAX_BYTES);
        return SW_ERROR_FILE_TOO_LARGE;
    }
    const char *text = data;
    out->entries = calloc(SW_ROLE_MAP_MAX_ENTRIES, sizeof *out->entries);
    if (!out->entries) {
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, out->name, 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    int line = 1;
    for (size_t at = 0; at < size; line++) {
        size_t end = at;
        while (end < size && text[end] != '\n' && text[end] != '\r') end++;
        for (size_t k = at; k < end; k++) {
            unsigned char c = (unsigned char)text[k];
            if ((c < 0x20 && c != '\t') || c == 0x7f) {
                sw__error_set(err, SW_ERROR_BINARY_DATA, out->name, line, (int)(k - at) + 1,
                              "byte 0x%02x is not text", c);
                sw_role_map_free(out);
                return SW_ERROR_BINARY_DATA;
            }
        }
        sw_role_map_entry e;
        sw_result r = parse_line(text + at, end - at, line, out, &e, err);
        if (r != SW_OK) {
            sw_role_map_free(out);
            return r;
        }
        if (e.role >= 0) {
            if (out->entry_count == SW_ROLE_MAP_MAX_ENTRIES) { /* unreachable while roles are unique; kept as the cap */
                sw__error_set(err, SW_ERROR_LIMIT_EXCEEDED, out->name, line, 1, "more than %d roles", SW_ROLE_MAP_MAX_ENTRIES);
                sw_role_map_free(out);
                return SW_ERROR_LIMIT_EXCEEDED;
            }
            out->entries[out->entry_count++] = e;
        }
        at = end; /* past LF, CR LF or a bare CR */
        if (at < size) at += (text[at] == '\r' && at + 1 < size && text[at + 1] == '\n') ? 2 : 1;
    }
    return SW_OK;
}

sw_result sw_role_map_read_file(const char *path, sw_role_map *out, sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    if (!path) return SW_ERROR_INVALID_ARGUMENT;
    FILE *f = fopen(path, "rb");
    if (!f) {
        sw__error_set(err, SW_ERROR_IO, path, 0, 0, "cannot open the map file");
        return SW_ERROR_IO;
    }
    char *buffer = malloc(MAP_MAX_BYTES + 1);
    if (!buffer) {
        fclose(f);
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, path, 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    size_t n = fread(buffer, 1, MAP_MAX_BYTES + 1, f);
    int bad = ferror(f);
    fclose(f);
    sw_result r;
    if (bad) {
        sw__error_set(err, SW_ERROR_IO, path, 0, 0, "cannot read the map file");
        r = SW_ERROR_IO;
    } else if (n > MAP_MAX_BYTES) {
        sw__error_set(err, SW_ERROR_FILE_TOO_LARGE, path, 0, 0, "the map file is larger than %d bytes", MAP_MAX_BYTES);
        r = SW_ERROR_FILE_TOO_LARGE;
    } else {
        r = sw_role_map_read_memory(buffer, n, path, out, err);
    }
    free(buffer);
    return r;
}
