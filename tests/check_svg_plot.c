/* The SVG chart writer: structure, axis mapping, ticks, escaping, degenerate data, bars,
 * legend, determinism, argument checks, and one figure of each report kind. */
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include "report/svg_plot.h"
#include "test_util.h"

Suite *sw_svg_plot_suite(void);

/* Coordinates are printed with two decimals, so a printed number is within 0.005 px of the
 * exact one. A position recomputed from the printed plot area (x, width) and compared with a
 * printed coordinate carries at most three such roundings: 0.015 px; 0.02 allows for it. */
#define PIXEL_TOLERANCE 0.02

/* ---------------------------------------------------------------------------------------
 * Helpers: render to memory, look things up in the output, check the tag structure
 * ------------------------------------------------------------------------------------- */

static char *render(const sw_plot *plot) {
    FILE *f = tmpfile();
    ck_assert_ptr_nonnull(f);
    sw_error err;
    sw_result res = sw_plot_write_svg_stream(plot, f, &err);
    ck_assert_msg(res == SW_OK, "write failed: %s", err.message);
    long size = ftell(f);
    ck_assert_int_gt(size, 0);
    rewind(f);
    char *buf = malloc((size_t)size + 1);
    ck_assert_ptr_nonnull(buf);
    ck_assert_uint_eq(fread(buf, 1, (size_t)size, f), (size_t)size);
    buf[size] = '\0';
    fclose(f);
    return buf;
}

static char *read_whole(const char *path) {
    FILE *f = fopen(path, "rb");
    ck_assert_ptr_nonnull(f);
    fseek(f, 0, SEEK_END);
    long size = ftell(f);
    rewind(f);
    char *buf = malloc((size_t)size + 1);
    ck_assert_ptr_nonnull(buf);
    ck_assert_uint_eq(fread(buf, 1, (size_t)size, f), (size_t)size);
    buf[size] = '\0';
    fclose(f);
    return buf;
}

static int count_of(const char *s, const char *needle) {
    int n = 0;
    size_t len = strlen(needle);
    for (const char *p = strstr(s, needle); p; p = strstr(p + len, needle)) n++;
    return n;
}

/* Checks the structure of what the writer emits: it begins with <svg and ends with </svg>,
 * every element is closed in order (or self-closed), attribute quotes pair up inside tags,
 * and every '&' in text or attributes starts one of the five entities. Returns an empty
 * string when fine, else what went wrong. */
static const char *check_structure(const char *s) {
    static char why[200];
    char stack[64][32];
    int depth = 0;
    why[0] = '\0';
    if (strncmp(s, "<svg", 4) != 0) return "does not begin with <svg";
    size_t len = strlen(s);
    if (len < 7 || strcmp(s + len - 7, "</svg>\n") != 0) return "does not end with </svg>";
    for (const char *p = s; *p; p++) {
        if (*p == '&') {
            if (strncmp(p, "&amp;", 5) && strncmp(p, "&lt;", 4) && strncmp(p, "&gt;", 4) &&
                strncmp(p, "&quot;", 6) && strncmp(p, "&apos;", 6))
                return "a bare '&'";
            continue;
        }
        if (*p == '>') return "a '>' outside a tag";
        if (*p != '<') continue;
        int closing = p[1] == '/';
        const char *name = p + 1 + closing;
        size_t n = strcspn(name, " \t\n/>");
        if (n == 0 || n >= sizeof stack[0]) return "a tag without a sane name";
        /* The tag runs to the first '>' outside quotes. */
        const char *q = name + n;
        int quoted = 0;
        for (; *q && (quoted || *q != '>'); q++) {
            if (*q == '"') quoted = !quoted;
            else if (*q == '<') return "a '<' inside a tag";
        }
        if (!*q) return "an unterminated tag";
        int self_closing = q[-1] == '/';
        if (closing) {
            if (depth == 0 || strncmp(stack[depth - 1], name, n) != 0 || stack[depth - 1][n]) {
                snprintf(why, sizeof why, "</%.*s> closes %s", (int)n, name,
                         depth ? stack[depth - 1] : "nothing");
                return why;
            }
            depth--;
        } else if (!self_closing) {
            if (depth == 64) return "elements nested too deeply";
            memcpy(stack[depth], name, n);
            stack[depth][n] = '\0';
            depth++;
        }
        p = q;
    }
    if (depth != 0) {
        snprintf(why, sizeof why, "<%s> is never closed", stack[depth - 1]);
        return why;
    }
    return why;
}

#define ck_assert_well_formed(svg)                                                            \
    do {                                                                                      \
        const char *why_ = check_structure(svg);                                              \
        ck_assert_msg(why_[0] == '\0', "malformed SVG: %s", why_);                            \
    } while (0)

/* No "nan" or "inf" anywhere (case-insensitive): they would mean a division by zero. */
static void assert_no_nan_inf(const char *svg) {
    for (const char *p = svg; *p; p++) {
        ck_assert_msg(strncasecmp(p, "nan", 3) != 0, "nan in output at %.40s", p);
        ck_assert_msg(strncasecmp(p, "inf", 3) != 0, "inf in output at %.40s", p);
    }
}

/* The tag that contains position p (from its '<' to its '>'), copied into buf. */
static const char *tag_around(const char *svg, const char *p, char *buf, size_t size) {
    const char *start = p;
    while (start > svg && *start != '<') start--;
    const char *end = strchr(p, '>');
    ck_assert_ptr_nonnull(end);
    size_t n = (size_t)(end - start + 1);
    ck_assert_uint_lt(n, size);
    memcpy(buf, start, n);
    buf[n] = '\0';
    return buf;
}

/* The tag holding `needle`, or a failed assertion. */
static const char *find_tag(const char *svg, const char *needle, char *buf, size_t size) {
    const char *p = strstr(svg, needle);
    ck_assert_msg(p != NULL, "no element with %s", needle);
    return tag_around(svg, p, buf, size);
}

/* A numeric attribute of a tag (name=" ... "), or a failed assertion. */
static double attr_num(const char *tag, const char *name) {
    char key[40];
    snprintf(key, sizeof key, " %s=\"", name);
    const char *p = strstr(tag, key);
    ck_assert_msg(p != NULL, "attribute %s missing in %s", name, tag);
    char *end;
    double v = strtod(p + strlen(key), &end);
    ck_assert_msg(*end == '"', "attribute %s is not a number in %s", name, tag);
    return v;
}

typedef struct area {
    double x, y, w, h;
} area;

static area plot_area(const char *svg) {
    char tag[512];
    find_tag(svg, "id=\"plot-area\"", tag, sizeof tag);
    area a = {attr_num(tag, "x"), attr_num(tag, "y"), attr_num(tag, "width"), attr_num(tag, "height")};
    ck_assert(a.w > 100 && a.h > 100);
    return a;
}

/* The centre of the marker whose data attributes are exactly these strings. */
static void marker_at(const char *svg, const char *data_x, const char *data_y, double *cx, double *cy) {
    char needle[96], tag[512];
    snprintf(needle, sizeof needle, "data-x=\"%s\" data-y=\"%s\"", data_x, data_y);
    find_tag(svg, needle, tag, sizeof tag);
    ck_assert_msg(strncmp(tag, "<circle", 7) == 0, "not a circle: %s", tag);
    *cx = attr_num(tag, "cx");
    *cy = attr_num(tag, "cy");
}

/* The texts of the elements with class `cls`, in order, joined by '|'. */
static void texts_of(const char *svg, const char *cls, char *out, size_t size) {
    char needle[64];
    snprintf(needle, sizeof needle, "class=\"%s\"", cls);
    out[0] = '\0';
    for (const char *p = strstr(svg, needle); p; p = strstr(p + 1, needle)) {
        const char *gt = strchr(p, '>'), *lt = gt ? strchr(gt, '<') : NULL;
        ck_assert_ptr_nonnull(lt);
        size_t used = strlen(out);
        snprintf(out + used, size - used, "%s%.*s", used ? "|" : "", (int)(lt - gt - 1), gt + 1);
    }
}

/* ---------------------------------------------------------------------------------------
 * Structure
 * ------------------------------------------------------------------------------------- */

START_TEST(test_well_formed_with_every_element) {
    const double x[] = {1, 2, 3, 4}, y[] = {0.5, -0.8, 0.9, 0.1}, h[] = {-0.7, 0.7};
    sw_plot_series s[] = {
        {.label = "points", .x = x, .y = y, .count = 4, .style = SW_PLOT_POINTS},
        {.label = "line", .x = x, .y = y, .count = 4, .style = SW_PLOT_LINE, .dashed = 1},
        {.label = "bars", .x = x, .y = y, .count = 4, .style = SW_PLOT_BARS},
        {.label = "both", .x = x, .y = y, .count = 4, .style = SW_PLOT_LINE_POINTS, .color = "#123456"},
    };
    sw_plot plot = {.title = "All kinds", .x_label = "component", .y_label = "r", .series = s,
                    .series_count = 4, .hlines = h, .hline_count = 2, .x_integer_ticks = 1};
    char *svg = render(&plot);
    ck_assert_well_formed(svg);
    assert_no_nan_inf(svg);
    ck_assert_ptr_nonnull(strstr(svg, "width=\"640\" height=\"420\""));
    ck_assert_int_eq(count_of(svg, "class=\"point\""), 8); /* points + line-points */
    ck_assert_int_eq(count_of(svg, "class=\"bar\""), 4);
    ck_assert_int_eq(count_of(svg, "class=\"hline\""), 2);
    ck_assert_int_eq(count_of(svg, "id=\"zero-line\""), 1);
    ck_assert_ptr_nonnull(strstr(svg, "fill=\"#123456\""));
    ck_assert_ptr_nonnull(strstr(svg, ">All kinds</text>"));
    ck_assert_ptr_nonnull(strstr(svg, ">component</text>"));
    free(svg);
}
END_TEST

START_TEST(test_checker_rejects_broken_markup) {
    /* The structure checker itself must catch what it is there to catch. */
    ck_assert_str_ne(check_structure("<svg><g></svg>\n"), "");
    ck_assert_str_ne(check_structure("<svg><g/></g></svg>\n"), "");
    ck_assert_str_ne(check_structure("<svg><text>a & b</text></svg>\n"), "");
    ck_assert_str_ne(check_structure("<svg><text>a > b</text></svg>\n"), "");
    ck_assert_str_ne(check_structure("<svg x=\"1></svg>\n"), "");
    ck_assert_str_eq(check_structure("<svg><g a=\"&lt;\"><x/></g></svg>\n"), "");
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * Axis mapping
 * ------------------------------------------------------------------------------------- */

START_TEST(test_point_lands_at_mapped_pixel_fixed_range) {
    const double x[] = {2.5, 7}, y[] = {0.5, -1};
    sw_plot_series s = {.x = x, .y = y, .count = 2};
    sw_plot plot = {.series = &s, .series_count = 1, .fixed_x = 1, .x_min = 0, .x_max = 10,
                    .fixed_y = 1, .y_min = -1, .y_max = 1, .width = 800, .height = 500};
    char *svg = render(&plot);
    area a = plot_area(svg);
    double cx, cy;
    marker_at(svg, "2.5", "0.5", &cx, &cy);
    ck_assert_double_eq_tol(cx, a.x + 0.25 * a.w, PIXEL_TOLERANCE);
    ck_assert_double_eq_tol(cy, a.y + 0.25 * a.h, PIXEL_TOLERANCE); /* 0.5 is 3/4 up */
    marker_at(svg, "7", "-1", &cx, &cy);
    ck_assert_double_eq_tol(cx, a.x + 0.7 * a.w, PIXEL_TOLERANCE);
    ck_assert_double_eq_tol(cy, a.y + a.h, PIXEL_TOLERANCE); /* the bottom edge */
    ck_assert_ptr_nonnull(strstr(svg, "width=\"800\" height=\"500\""));
    free(svg);
}
END_TEST

START_TEST(test_point_lands_at_mapped_pixel_padded_range) {
    /* Data 0..10 x 0..2: the axes run over -0.5..10.5 and -0.1..2.1 (5% padding). */
    const double x[] = {0, 10, 4}, y[] = {0, 2, 1.5};
    sw_plot_series s = {.x = x, .y = y, .count = 3};
    sw_plot plot = {.series = &s, .series_count = 1};
    char *svg = render(&plot);
    area a = plot_area(svg);
    double cx, cy;
    marker_at(svg, "4", "1.5", &cx, &cy);
    ck_assert_double_eq_tol(cx, a.x + (4 + 0.5) / 11.0 * a.w, PIXEL_TOLERANCE);
    ck_assert_double_eq_tol(cy, a.y + a.h - (1.5 + 0.1) / 2.2 * a.h, PIXEL_TOLERANCE);
    marker_at(svg, "0", "0", &cx, &cy);
    ck_assert_double_eq_tol(cx, a.x + 0.5 / 11.0 * a.w, PIXEL_TOLERANCE);
    /* The zero line sits at y = 0: 0.1 / 2.2 of the height above the bottom. */
    char tag[512];
    find_tag(svg, "id=\"zero-line\"", tag, sizeof tag);
    ck_assert_double_eq_tol(attr_num(tag, "y1"), a.y + a.h - 0.1 / 2.2 * a.h, PIXEL_TOLERANCE);
    free(svg);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * Ticks
 * ------------------------------------------------------------------------------------- */

START_TEST(test_ticks_zero_to_one) {
    double first, step;
    int count;
    ck_assert(sw__plot_ticks(0.0, 1.0, 6, 0, &first, &step, &count));
    ck_assert_double_eq_tol(first, 0.0, 1e-12);
    ck_assert_double_eq_tol(step, 0.2, 1e-12);
    ck_assert_int_eq(count, 6); /* 0, 0.2, 0.4, 0.6, 0.8, 1 */
    /* And the labels the figure prints for a fixed 0..1 y axis. */
    const double x[] = {0, 1}, y[] = {0.2, 0.9};
    sw_plot_series s = {.x = x, .y = y, .count = 2};
    sw_plot plot = {.series = &s, .series_count = 1, .fixed_y = 1, .y_min = 0, .y_max = 1};
    char *svg = render(&plot);
    char labels[512];
    texts_of(svg, "tick-y", labels, sizeof labels);
    ck_assert_str_eq(labels, "0.0|0.2|0.4|0.6|0.8|1.0");
    free(svg);
}
END_TEST

START_TEST(test_ticks_minus_three_to_twenty_seven) {
    double first, step;
    int count;
    ck_assert(sw__plot_ticks(-3.0, 27.0, 6, 0, &first, &step, &count));
    ck_assert_msg(step == 5.0 || step == 10.0, "step %g", step);
    ck_assert_double_eq_tol(fmod(first, step), 0.0, 1e-12);
    ck_assert(first >= -3.0 && first - step < -3.0);            /* the first inside */
    double last = first + (count - 1) * step;
    ck_assert(last <= 27.0 && last + step > 27.0);              /* the last inside */
    ck_assert_double_eq_tol(first, 0.0, 1e-12);
    ck_assert_double_eq_tol(step, 5.0, 1e-12);
    ck_assert_int_eq(count, 6); /* 0 ... 25 */
}
END_TEST

START_TEST(test_ticks_other_ranges) {
    double first, step;
    int count;
    /* Negative, small magnitude: -0.031..0.047 with 5 -> steps of 0.02 from -0.02. */
    ck_assert(sw__plot_ticks(-0.031, 0.047, 5, 0, &first, &step, &count));
    ck_assert_double_eq_tol(step, 0.02, 1e-15);
    ck_assert_double_eq_tol(first, -0.02, 1e-15);
    ck_assert_int_eq(count, 4); /* -0.02, 0, 0.02, 0.04 */
    /* Component indices 1..10 padded: whole steps, never 0.5. */
    ck_assert(sw__plot_ticks(0.05, 10.95, 10, 1, &first, &step, &count));
    ck_assert_double_eq(step, 1.0);
    ck_assert_double_eq(first, 1.0);
    ck_assert_int_eq(count, 10);
    ck_assert(sw__plot_ticks(0.6, 3.4, 10, 1, &first, &step, &count));
    ck_assert_double_eq(step, 1.0);
    ck_assert_int_eq(count, 3);
    /* Large: 0..12000 -> 2000 (six ticks to 12000 would be 0, 2000, ... 12000 = 7). */
    ck_assert(sw__plot_ticks(0, 12000, 6, 0, &first, &step, &count));
    ck_assert_double_eq(step, 2000.0);
    ck_assert_int_eq(count, 7);
    /* Not a range: refused, outputs untouched. */
    count = 99;
    ck_assert(!sw__plot_ticks(1.0, 1.0, 6, 0, &first, &step, &count));
    ck_assert(!sw__plot_ticks(2.0, 1.0, 6, 0, &first, &step, &count));
    ck_assert(!sw__plot_ticks(NAN, 1.0, 6, 0, &first, &step, &count));
    ck_assert(!sw__plot_ticks(0.0, INFINITY, 6, 0, &first, &step, &count));
    ck_assert_int_eq(count, 99);
}
END_TEST

START_TEST(test_integer_ticks_in_output) {
    const double x[] = {1, 2, 3}, y[] = {0.5, 0.3, 0.2};
    sw_plot_series s = {.x = x, .y = y, .count = 3, .style = SW_PLOT_BARS};
    sw_plot plot = {.series = &s, .series_count = 1, .x_integer_ticks = 1};
    char *svg = render(&plot);
    char labels[512];
    texts_of(svg, "tick-x", labels, sizeof labels);
    ck_assert_str_eq(labels, "1|2|3");
    free(svg);
    /* Ten components: every index labelled, none in the padding (no 0, no 11). */
    const double c10[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
    s = (sw_plot_series){.x = c10, .y = c10, .count = 10, .style = SW_PLOT_BARS};
    svg = render(&plot);
    texts_of(svg, "tick-x", labels, sizeof labels);
    ck_assert_str_eq(labels, "1|2|3|4|5|6|7|8|9|10");
    free(svg);
    /* Forty: too many to label each; whole steps of 5 or 10 within 1..40. */
    double c40[40];
    for (int i = 0; i < 40; i++) c40[i] = i + 1;
    s = (sw_plot_series){.x = c40, .y = c40, .count = 40, .style = SW_PLOT_BARS};
    svg = render(&plot);
    texts_of(svg, "tick-x", labels, sizeof labels);
    ck_assert_msg(strcmp(labels, "5|10|15|20|25|30|35|40") == 0 || strcmp(labels, "10|20|30|40") == 0,
                  "ticks %s", labels);
    free(svg);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * Text, bad data, degenerate ranges
 * ------------------------------------------------------------------------------------- */

START_TEST(test_escaping) {
    const double x[] = {0, 1}, y[] = {0, 1};
    sw_plot_series s[] = {{.label = "a<b", .x = x, .y = y, .count = 2},
                          {.label = "\"q\" & 'r'", .x = x, .y = y, .count = 2}};
    sw_plot plot = {.title = "<&>", .x_label = "x\ty", .y_label = "\xC3\xA9t\xC3\xA9 (s)",
                    .series = s, .series_count = 2};
    char *svg = render(&plot);
    ck_assert_well_formed(svg);
    ck_assert_ptr_nonnull(strstr(svg, ">&lt;&amp;&gt;</text>"));
    ck_assert_ptr_null(strstr(svg, "<&>"));
    ck_assert_ptr_nonnull(strstr(svg, ">a&lt;b</text>"));
    ck_assert_ptr_nonnull(strstr(svg, ">&quot;q&quot; &amp; &apos;r&apos;</text>"));
    ck_assert_ptr_nonnull(strstr(svg, ">x y</text>"));                  /* control -> space */
    ck_assert_ptr_nonnull(strstr(svg, ">\xC3\xA9t\xC3\xA9 (s)</text>")); /* UTF-8 kept */
    free(svg);
}
END_TEST

START_TEST(test_non_finite_points_skipped) {
    const double x[] = {0, 1, NAN, 3, 4, INFINITY, 6};
    const double y[] = {1, 2, 3, -INFINITY, 5, 6, NAN};
    sw_plot_series s[] = {{.x = x, .y = y, .count = 7},
                          {.x = x, .y = y, .count = 7, .style = SW_PLOT_LINE}};
    sw_plot plot = {.series = s, .series_count = 2};
    char *svg = render(&plot);
    ck_assert_well_formed(svg);
    assert_no_nan_inf(svg);
    /* Finite: (0,1), (1,2), (4,5). */
    ck_assert_int_eq(count_of(svg, "class=\"point\""), 3);
    /* The line breaks at the gap: M (0,1) L (1,2) M (4,5). */
    char tag[1024];
    find_tag(strstr(svg, "id=\"series-1\""), "<path", tag, sizeof tag);
    ck_assert_int_eq(count_of(tag, "M"), 2);
    ck_assert_int_eq(count_of(tag, "L"), 1);
    /* The range is that of the finite points only: x -0.2..4.2. */
    area a = plot_area(svg);
    double cx, cy;
    marker_at(svg, "4", "5", &cx, &cy);
    ck_assert_double_eq_tol(cx, a.x + 4.2 / 4.4 * a.w, PIXEL_TOLERANCE);
    free(svg);
}
END_TEST

START_TEST(test_degenerate_ranges) {
    const double one_x[] = {3}, one_y[] = {3};
    const double same_x[] = {2, 2, 2}, var_y[] = {1, 2, 3};
    const double zero[] = {0, 0}, nan2[] = {NAN, NAN};
    const double tiny_x[] = {1.0, 1.0 + 1e-14}, huge[] = {1e300, -1e300};
    const sw_plot_series cases[] = {
        {.x = one_x, .y = one_y, .count = 1},
        {.x = same_x, .y = var_y, .count = 3},
        {.x = var_y, .y = same_x, .count = 3, .style = SW_PLOT_LINE},
        {.x = zero, .y = zero, .count = 2, .style = SW_PLOT_BARS},
        {.x = nan2, .y = nan2, .count = 2, .style = SW_PLOT_LINE_POINTS},
        {.x = tiny_x, .y = tiny_x, .count = 2},
        {.x = one_x, .y = one_y, .count = 0},
        {.x = huge, .y = zero, .count = 2}, /* span 2e300: finite, still plottable */
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        sw_plot plot = {.series = &cases[i], .series_count = 1};
        char *svg = render(&plot);
        ck_assert_well_formed(svg);
        assert_no_nan_inf(svg);
        ck_assert_msg(count_of(svg, "class=\"tick-x\"") >= 2, "case %zu: x ticks", i);
        ck_assert_msg(count_of(svg, "class=\"tick-y\"") >= 2, "case %zu: y ticks", i);
        free(svg);
    }
    /* A single point is widened symmetrically (3 +- 0.3), so it sits in the middle. */
    sw_plot plot = {.series = &cases[0], .series_count = 1};
    char *svg = render(&plot);
    area a = plot_area(svg);
    double cx, cy;
    marker_at(svg, "3", "3", &cx, &cy);
    ck_assert_double_eq_tol(cx, a.x + 0.5 * a.w, PIXEL_TOLERANCE);
    ck_assert_double_eq_tol(cy, a.y + 0.5 * a.h, PIXEL_TOLERANCE);
    free(svg);
    /* No series at all: axes 0..1. */
    sw_plot empty = {.title = "nothing"};
    svg = render(&empty);
    ck_assert_well_formed(svg);
    assert_no_nan_inf(svg);
    free(svg);
    /* The smallest figure with everything on: still a positive plot area, no legend room. */
    const double h[] = {0.5};
    sw_plot_series two[] = {{.label = "a", .x = var_y, .y = var_y, .count = 3},
                            {.label = "b", .x = var_y, .y = var_y, .count = 3}};
    sw_plot tiny = {.title = "t", .x_label = "x", .y_label = "y", .width = 100, .height = 100,
                    .series = two, .series_count = 2, .hlines = h, .hline_count = 1};
    svg = render(&tiny);
    ck_assert_well_formed(svg);
    assert_no_nan_inf(svg);
    char tag[512];
    find_tag(svg, "id=\"plot-area\"", tag, sizeof tag);
    ck_assert_double_ge(attr_num(tag, "width"), 20.0);
    ck_assert_double_ge(attr_num(tag, "height"), 20.0);
    ck_assert_ptr_null(strstr(svg, "id=\"legend\""));
    free(svg);
    /* A span beyond double range is refused rather than drawn as inf. */
    const double too_wide[] = {1.7e308, -1.7e308};
    sw_plot_series s = {.x = too_wide, .y = zero, .count = 2};
    sw_plot wide = {.series = &s, .series_count = 1};
    sw_error err;
    FILE *f = tmpfile();
    ck_assert_int_eq(sw_plot_write_svg_stream(&wide, f, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_ptr_nonnull(strstr(err.message, "x values"));
    fclose(f);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * Bars, reference lines, legend
 * ------------------------------------------------------------------------------------- */

/* Every bar's top or bottom edge is exactly the zero line's y (the writer rounds the base
 * and the end before taking the height, so the printed numbers add up). Returns the count. */
static int check_bars_on(const char *svg, double base) {
    int n = 0;
    for (const char *p = strstr(svg, "class=\"bar\""); p; p = strstr(p + 1, "class=\"bar\"")) {
        char tag[512];
        tag_around(svg, p, tag, sizeof tag);
        double y = attr_num(tag, "y"), h = attr_num(tag, "height");
        ck_assert_msg(fabs(y - base) < 1e-9 || fabs(y + h - base) < 1e-9,
                      "bar %s does not stand on %.2f", tag, base);
        ck_assert(h >= 0.0);
        n++;
    }
    return n;
}

START_TEST(test_bars_start_at_zero_line) {
    const double x[] = {1, 2, 3, 4, 5}, r[] = {0.9, -0.75, 0.3, -0.1, 0.0}, h[] = {-0.7, 0.7};
    sw_plot_series s = {.x = x, .y = r, .count = 5, .style = SW_PLOT_BARS};
    sw_plot plot = {.series = &s, .series_count = 1, .hlines = h, .hline_count = 2,
                    .fixed_y = 1, .y_min = -1, .y_max = 1, .x_integer_ticks = 1};
    char *svg = render(&plot);
    area a = plot_area(svg);
    char tag[512];
    find_tag(svg, "id=\"zero-line\"", tag, sizeof tag);
    double zero_y = attr_num(tag, "y1");
    ck_assert_double_eq_tol(zero_y, a.y + 0.5 * a.h, PIXEL_TOLERANCE);
    ck_assert_int_eq(check_bars_on(svg, zero_y), 5);
    /* The 0.9 bar reaches 0.9: its top is at 0.05 of the height. */
    find_tag(svg, "data-x=\"1\" data-y=\"0.9\"", tag, sizeof tag);
    ck_assert_double_eq_tol(attr_num(tag, "y"), a.y + 0.05 * a.h, PIXEL_TOLERANCE);
    ck_assert_double_eq_tol(attr_num(tag, "height"), 0.45 * a.h, PIXEL_TOLERANCE);
    /* Bars are 80% of the unit slot, centred on x: 1 +- 0.4 on a 0.5..5.5 axis (5% padding of
     * the bar extent 0.5..5.5 gives 0.25..5.75). */
    double left = a.x + (1 - 0.4 - 0.25) / 5.5 * a.w, right = a.x + (1 + 0.4 - 0.25) / 5.5 * a.w;
    ck_assert_double_eq_tol(attr_num(tag, "x"), left, PIXEL_TOLERANCE);
    ck_assert_double_eq_tol(attr_num(tag, "width"), right - left, PIXEL_TOLERANCE);
    /* The dashed reference lines at +-0.7 with their labels. */
    ck_assert_int_eq(count_of(svg, "class=\"hline\""), 2);
    ck_assert_int_eq(count_of(svg, "stroke-dasharray=\"6 4\""), 2);
    find_tag(svg, "class=\"hline\"", tag, sizeof tag);
    ck_assert_double_eq_tol(attr_num(tag, "y1"), a.y + 0.85 * a.h, PIXEL_TOLERANCE); /* -0.7 */
    char labels[128];
    texts_of(svg, "hline-label", labels, sizeof labels);
    ck_assert_str_eq(labels, "-0.7|0.7");
    free(svg);
}
END_TEST

START_TEST(test_positive_bars_stand_on_axis) {
    /* All bars >= 0: the y axis starts exactly at 0 (no padding below), the zero line is the
     * bottom edge, and the bars stand on it. */
    const double x[] = {1, 2, 3}, y[] = {0.45, 0.3, 0.25};
    sw_plot_series s = {.x = x, .y = y, .count = 3, .style = SW_PLOT_BARS};
    sw_plot plot = {.series = &s, .series_count = 1};
    char *svg = render(&plot);
    area a = plot_area(svg);
    char tag[512];
    find_tag(svg, "id=\"zero-line\"", tag, sizeof tag);
    ck_assert_double_eq_tol(attr_num(tag, "y1"), a.y + a.h, PIXEL_TOLERANCE);
    ck_assert_int_eq(check_bars_on(svg, attr_num(tag, "y1")), 3);
    free(svg);
    /* A fixed range above 0: bars stand on the bottom edge, no zero line. */
    plot.fixed_y = 1;
    plot.y_min = 0.2;
    plot.y_max = 0.5;
    svg = render(&plot);
    a = plot_area(svg);
    ck_assert_ptr_null(strstr(svg, "zero-line"));
    ck_assert_int_eq(check_bars_on(svg, round((a.y + a.h) * 100) / 100), 3);
    free(svg);
}
END_TEST

START_TEST(test_grouped_bars_do_not_overlap) {
    const double x[] = {1, 2}, y1[] = {0.6, 0.3}, y2[] = {0.6, 0.9};
    sw_plot_series s[] = {{.label = "a", .x = x, .y = y1, .count = 2, .style = SW_PLOT_BARS},
                          {.label = "b", .x = x, .y = y2, .count = 2, .style = SW_PLOT_BARS}};
    sw_plot plot = {.series = s, .series_count = 2};
    char *svg = render(&plot);
    char ta[512], tb[512];
    find_tag(svg, "data-x=\"1\" data-y=\"0.6\"", ta, sizeof ta);
    find_tag(strstr(svg, "id=\"series-1\""), "data-x=\"1\" data-y=\"0.6\"", tb, sizeof tb);
    double a_right = attr_num(ta, "x") + attr_num(ta, "width");
    ck_assert_double_le_tol(a_right, attr_num(tb, "x"), 0.011);
    ck_assert_double_eq_tol(attr_num(ta, "width"), attr_num(tb, "width"), 0.011);
    free(svg);
}
END_TEST

START_TEST(test_legend_lists_labels) {
    const double x[] = {0, 1}, y[] = {0, 1};
    sw_plot_series s[] = {
        {.label = "person 1", .x = x, .y = y, .count = 2},
        {.label = NULL, .x = x, .y = y, .count = 2},
        {.label = "person 2", .x = x, .y = y, .count = 2, .style = SW_PLOT_LINE},
        {.label = "fit", .x = x, .y = y, .count = 2, .style = SW_PLOT_LINE, .dashed = 1},
    };
    sw_plot plot = {.series = s, .series_count = 4};
    char *svg = render(&plot);
    ck_assert_well_formed(svg);
    char labels[256];
    texts_of(svg, "legend-label", labels, sizeof labels);
    ck_assert_str_eq(labels, "person 1|person 2|fit");
    /* Outside the plot area, on the right. */
    area a = plot_area(svg);
    char tag[512];
    find_tag(svg, "class=\"legend-label\"", tag, sizeof tag);
    ck_assert_double_gt(attr_num(tag, "x"), a.x + a.w);
    free(svg);
    /* One labelled series: no legend. */
    plot.series_count = 2;
    svg = render(&plot);
    ck_assert_ptr_null(strstr(svg, "id=\"legend\""));
    free(svg);
}
END_TEST

START_TEST(test_legend_long_and_many_labels) {
    enum { N = 40 };
    const double x[] = {0, 1}, y[] = {0, 1};
    sw_plot_series s[N];
    char names[N][64];
    for (int i = 0; i < N; i++) {
        snprintf(names[i], sizeof names[i], "person %d with a very long descriptive name", i);
        s[i] = (sw_plot_series){.label = names[i], .x = x, .y = y, .count = 2};
    }
    sw_plot plot = {.series = s, .series_count = N};
    char *svg = render(&plot);
    ck_assert_well_formed(svg);
    area a = plot_area(svg);
    ck_assert_double_ge(a.w, 640.0 / 2); /* the legend takes at most a third (plus margins) */
    ck_assert_ptr_nonnull(strstr(svg, "\xE2\x80\xA6</text>")); /* cut with an ellipsis */
    /* 40 rows do not fit in ~330 px at 14 px: the rest is summed up. */
    int shown = count_of(svg, "class=\"legend-label\"");
    ck_assert_int_lt(shown, N);
    char more[32];
    snprintf(more, sizeof more, ">+ %d more</text>", N - shown);
    ck_assert_ptr_nonnull(strstr(svg, more));
    /* Series 7.. reuse the colours with other marker shapes. */
    ck_assert_str_eq(sw__plot_palette(7), sw__plot_palette(0));
    ck_assert_ptr_nonnull(strstr(strstr(svg, "id=\"series-7\""), "<rect class=\"point\""));
    free(svg);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * Determinism, files, arguments
 * ------------------------------------------------------------------------------------- */

START_TEST(test_deterministic_and_file_equals_stream) {
    const double x[] = {-10, -5, 0, 5, 10}, y[] = {1.12, 1.07, 1.01, 0.98, 0.93};
    sw_plot_series s[] = {{.label = "cycles", .x = x, .y = y, .count = 5},
                          {.label = "fit", .x = x, .y = y, .count = 5, .style = SW_PLOT_LINE}};
    sw_plot plot = {.title = "t", .x_label = "slope (deg)", .y_label = "duration (s)",
                    .series = s, .series_count = 2};
    char *a = render(&plot), *b = render(&plot);
    ck_assert_str_eq(a, b);
    char dir[64], path[128];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    snprintf(path, sizeof path, "%s/plot.svg", dir);
    sw_error err;
    ck_assert_int_eq(sw_plot_write_svg(&plot, path, &err), SW_OK);
    char *c = read_whole(path);
    ck_assert_str_eq(a, c);
    ck_assert_int_eq(sw_test_remove_dir(dir), 0);
    free(a);
    free(b);
    free(c);
}
END_TEST

typedef struct bad_case {
    const char *what;
    int null_plot, null_path;
    sw_plot plot;
} bad_case;

static const double bx[] = {0, 1}, by[] = {0, 1};
static const sw_plot_series good_series = {.x = bx, .y = by, .count = 2};
static const sw_plot_series bad_series[] = {
    {.x = bx, .y = by, .count = -1},
    {.x = NULL, .y = by, .count = 2},
    {.x = bx, .y = NULL, .count = 2},
    {.x = bx, .y = by, .count = 2, .style = SW_PLOT_STYLE_COUNT_},
    {.x = bx, .y = by, .count = 2, .style = -1},
};

static const bad_case bad_cases[] = {
    {"NULL plot", 1, 0, {0}},
    {"NULL path", 0, 1, {.series = &good_series, .series_count = 1}},
    {"negative series count", 0, 0, {.series = &good_series, .series_count = -1}},
    {"NULL series", 0, 0, {.series = NULL, .series_count = 1}},
    {"negative point count", 0, 0, {.series = &bad_series[0], .series_count = 1}},
    {"NULL x", 0, 0, {.series = &bad_series[1], .series_count = 1}},
    {"NULL y", 0, 0, {.series = &bad_series[2], .series_count = 1}},
    {"style too large", 0, 0, {.series = &bad_series[3], .series_count = 1}},
    {"negative style", 0, 0, {.series = &bad_series[4], .series_count = 1}},
    {"width 99", 0, 0, {.width = 99}},
    {"width 4001", 0, 0, {.width = 4001}},
    {"negative height", 0, 0, {.height = -420}},
    {"height 4001", 0, 0, {.height = 4001}},
    {"negative hline count", 0, 0, {.hlines = by, .hline_count = -1}},
    {"NULL hlines", 0, 0, {.hlines = NULL, .hline_count = 2}},
    {"fixed x empty", 0, 0, {.fixed_x = 1, .x_min = 1, .x_max = 1}},
    {"fixed x reversed", 0, 0, {.fixed_x = 1, .x_min = 2, .x_max = 1}},
    {"fixed y NaN", 0, 0, {.fixed_y = 1, .y_min = NAN, .y_max = 1}},
    {"fixed y infinite", 0, 0, {.fixed_y = 1, .y_min = 0, .y_max = INFINITY}},
};

START_TEST(test_bad_arguments) {
    const bad_case *c = &bad_cases[_i];
    char dir[64], path[128];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    snprintf(path, sizeof path, "%s/bad.svg", dir);
    sw_error err;
    sw_result res = sw_plot_write_svg(c->null_plot ? NULL : &c->plot, c->null_path ? NULL : path, &err);
    ck_assert_msg(res == SW_ERROR_INVALID_ARGUMENT, "%s: got %d", c->what, (int)res);
    ck_assert_int_eq(err.result, SW_ERROR_INVALID_ARGUMENT);
    ck_assert_msg(err.message[0] != '\0', "%s: no message", c->what);
    struct stat st;
    ck_assert_msg(stat(path, &st) != 0, "%s: a file was created", c->what);
    if (!c->null_path) {
        FILE *f = tmpfile();
        ck_assert_int_eq(sw_plot_write_svg_stream(c->null_plot ? NULL : &c->plot, f, NULL),
                         SW_ERROR_INVALID_ARGUMENT);
        ck_assert_int_eq(ftell(f), 0); /* nothing written */
        fclose(f);
    }
    ck_assert_int_eq(sw_test_remove_dir(dir), 0);
}
END_TEST

START_TEST(test_io_errors) {
    sw_plot plot = {.series = &good_series, .series_count = 1};
    sw_error err;
    const char *path = "/nonexistent-dir-sw/plot.svg";
    ck_assert_int_eq(sw_plot_write_svg(&plot, path, &err), SW_ERROR_IO);
    ck_assert_str_eq(err.file, path);
    ck_assert_ptr_nonnull(strstr(err.message, "cannot create"));
    ck_assert_int_eq(sw_plot_write_svg_stream(&plot, NULL, &err), SW_ERROR_INVALID_ARGUMENT);
    /* A stream that cannot be written: a read-only one. */
    FILE *f = fopen("/dev/null", "r");
    ck_assert_ptr_nonnull(f);
    ck_assert_int_eq(sw_plot_write_svg_stream(&plot, f, &err), SW_ERROR_IO);
    fclose(f);
    /* A full device: the failure shows at flush or close, and the device node survives (a
     * writer that removes what it failed to write must not unlink it when run as root). */
    struct stat st;
    if (stat("/dev/full", &st) == 0 && S_ISCHR(st.st_mode)) {
        ck_assert_int_eq(sw_plot_write_svg(&plot, "/dev/full", &err), SW_ERROR_IO);
        ck_assert_str_eq(err.file, "/dev/full");
        ck_assert_int_eq(stat("/dev/full", &st), 0);
        ck_assert(S_ISCHR(st.st_mode));
    } else {
        sw_test_skip("svg_plot /dev/full", "no /dev/full character device");
    }
    /* A regular file that fails half-way is removed: a file size limit of 512 bytes makes
     * the write fail with EFBIG (SIGXFSZ ignored); the limit is restored after. */
    char dir[64], path2[128];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    snprintf(path2, sizeof path2, "%s/cut.svg", dir);
    struct rlimit old_limit, small;
    ck_assert_int_eq(getrlimit(RLIMIT_FSIZE, &old_limit), 0);
    small = old_limit;
    small.rlim_cur = 512;
    void (*old_handler)(int) = signal(SIGXFSZ, SIG_IGN);
    ck_assert_int_eq(setrlimit(RLIMIT_FSIZE, &small), 0);
    sw_result res = sw_plot_write_svg(&plot, path2, &err);
    setrlimit(RLIMIT_FSIZE, &old_limit);
    signal(SIGXFSZ, old_handler);
    ck_assert_int_eq(res, SW_ERROR_IO);
    ck_assert_str_eq(err.file, path2);
    ck_assert_int_ne(stat(path2, &st), 0);
    ck_assert_int_eq(sw_test_remove_dir(dir), 0);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * One figure of each report kind (written to SW_SVG_EXAMPLES when set, for looking at)
 * ------------------------------------------------------------------------------------- */

static unsigned rng_state = 12345u;
static double noise(void) { /* uniform in -1..1, deterministic */
    rng_state = rng_state * 1103515245u + 12345u;
    return ((rng_state >> 8) & 0xFFFF) / 32767.5 - 1.0;
}

static void write_example(const char *dir, const char *name, const sw_plot *plot) {
    char path[512];
    snprintf(path, sizeof path, "%s/%s.svg", dir, name);
    sw_error err;
    ck_assert_msg(sw_plot_write_svg(plot, path, &err) == SW_OK, "%s: %s", name, err.message);
    char *svg = read_whole(path);
    ck_assert_well_formed(svg);
    assert_no_nan_inf(svg);
    free(svg);
}

/* The report's five figures drawn from made-up but shaped data (a person's scores, a
 * geometric spectrum, correlations across the +-0.7 lines, a line through the averages, the
 * cycle durations), each written and checked by write_example. */
enum { PERSONS = 5, CYCLES = 12, SLOPES = 5, COMPONENTS = 10 };
static const char *const persons[PERSONS] = {"person 1", "person 2", "person 3", "person 4", "person 5"};
static const double slopes[SLOPES] = {-10, -5, 0, 5, 10};
static const double fit_x[2] = {-10, 10};

static void component_numbers(double comp[COMPONENTS]) {
    for (int k = 0; k < COMPONENTS; k++) comp[k] = k + 1;
}

static void figure_pca_scores(const char *dir) {
    /* 1. PCA scores, components 1 and 2, one series per person. */
    double px[PERSONS][CYCLES], py[PERSONS][CYCLES];
    sw_plot_series scatter[PERSONS];
    for (int p = 0; p < PERSONS; p++) {
        for (int c = 0; c < CYCLES; c++) {
            px[p][c] = 3.0 * (p - 2) + 1.2 * noise();
            py[p][c] = 1.5 * ((p * 7) % 5 - 2) + 1.0 * noise();
        }
        scatter[p] = (sw_plot_series){.label = persons[p], .x = px[p], .y = py[p], .count = CYCLES};
    }
    sw_plot fig1 = {.title = "PCA scores of the gait cycles", .x_label = "component 1 score",
                    .y_label = "component 2 score", .series = scatter, .series_count = PERSONS};
    write_example(dir, "1_pca_scores", &fig1);

}

static void figure_contribution(const char *dir) {
    /* 2. Contribution and cumulative contribution per component. */
    double comp[COMPONENTS], contrib[COMPONENTS], cumul[COMPONENTS], sum = 0;
    component_numbers(comp);
    for (int k = 0; k < COMPONENTS; k++) {
        contrib[k] = 100.0 * 0.38 * pow(0.62, k); /* a geometric spectrum: sums to 99.2 */
        sum += contrib[k];
        cumul[k] = sum;
    }
    sw_plot_series fig2_series[] = {
        {.label = "contribution", .x = comp, .y = contrib, .count = COMPONENTS, .style = SW_PLOT_BARS},
        {.label = "cumulative", .x = comp, .y = cumul, .count = COMPONENTS,
         .style = SW_PLOT_LINE_POINTS},
    };
    sw_plot fig2 = {.title = "Contribution of the principal components", .x_label = "component",
                    .y_label = "contribution (%)", .series = fig2_series, .series_count = 2,
                    .x_integer_ticks = 1};
    write_example(dir, "2_contribution", &fig2);

}

static void figure_pearson_r(const char *dir) {
    double comp[COMPONENTS];
    component_numbers(comp);
    /* 3. Pearson r between slope and each component's score, with the +-0.7 thresholds. */
    static const double r[COMPONENTS] = {0.93, -0.41, 0.78, 0.12, -0.74, 0.05, -0.22, 0.31, -0.08, 0.15};
    static const double thresholds[] = {-0.7, 0.7};
    sw_plot_series fig3_series = {.label = "r", .x = comp, .y = r, .count = COMPONENTS,
                                  .style = SW_PLOT_BARS};
    sw_plot fig3 = {.title = "Correlation of component scores with slope", .x_label = "component",
                    .y_label = "Pearson r", .series = &fig3_series, .series_count = 1,
                    .hlines = thresholds, .hline_count = 2, .x_integer_ticks = 1, .fixed_y = 1,
                    .y_min = -1, .y_max = 1};
    write_example(dir, "3_pearson_r", &fig3);

}

static void figure_score_vs_slope(const char *dir) {
    /* 4. Component 1 score against slope: each person, their average, the fitted line. */
    double score[PERSONS][SLOPES], avg[SLOPES] = {0};
    sw_plot_series fig4_series[PERSONS + 2];
    for (int p = 0; p < PERSONS; p++) {
        for (int k = 0; k < SLOPES; k++) {
            score[p][k] = 0.35 * slopes[k] + 0.8 * (p - 2) + 0.6 * noise();
            avg[k] += score[p][k] / PERSONS;
        }
        fig4_series[p] = (sw_plot_series){.label = persons[p], .x = slopes, .y = score[p],
                                          .count = SLOPES};
    }
    double fit_y[2];
    {
        double mx = 0, my = 0, sxy = 0, sxx = 0;
        for (int k = 0; k < SLOPES; k++) mx += slopes[k] / SLOPES, my += avg[k] / SLOPES;
        for (int k = 0; k < SLOPES; k++)
            sxy += (slopes[k] - mx) * (avg[k] - my), sxx += (slopes[k] - mx) * (slopes[k] - mx);
        for (int k = 0; k < 2; k++) fit_y[k] = my + sxy / sxx * (fit_x[k] - mx);
    }
    fig4_series[PERSONS] = (sw_plot_series){.label = "average", .x = slopes, .y = avg,
                                            .count = SLOPES, .style = SW_PLOT_LINE_POINTS,
                                            .color = "#000000"};
    fig4_series[PERSONS + 1] = (sw_plot_series){.label = "fit of the average", .x = fit_x, .y = fit_y,
                                                .count = 2, .style = SW_PLOT_LINE, .dashed = 1,
                                                .color = "#555555"};
    sw_plot fig4 = {.title = "Component 1 score against slope", .x_label = "slope (deg)",
                    .y_label = "component 1 score", .series = fig4_series,
                    .series_count = PERSONS + 2};
    write_example(dir, "4_score_vs_slope", &fig4);

}

static void figure_duration_vs_slope(const char *dir) {
    /* 5. Cycle duration against slope with its fitted line. */
    double sx[PERSONS * SLOPES], dur[PERSONS * SLOPES], dfit[2];
    for (int i = 0; i < PERSONS * SLOPES; i++) {
        sx[i] = slopes[i % SLOPES];
        dur[i] = 1.08 - 0.006 * sx[i] + 0.03 * noise();
    }
    dfit[0] = 1.08 + 0.06;
    dfit[1] = 1.08 - 0.06;
    sw_plot_series fig5_series[] = {
        {.label = "cycles", .x = sx, .y = dur, .count = PERSONS * SLOPES},
        {.label = "least-squares line", .x = fit_x, .y = dfit, .count = 2, .style = SW_PLOT_LINE},
    };
    sw_plot fig5 = {.title = "Gait cycle duration against slope", .x_label = "slope (deg)",
                    .y_label = "cycle duration (s)", .series = fig5_series, .series_count = 2};
    write_example(dir, "5_duration_vs_slope", &fig5);

}

START_TEST(test_report_figures) {
    char tmp[64];
    const char *dir = getenv("SW_SVG_EXAMPLES");
    int keep = dir && dir[0];
    if (keep) mkdir(dir, 0777);
    else dir = sw_test_temp_dir(tmp, sizeof tmp);
    ck_assert_ptr_nonnull(dir);
    figure_pca_scores(dir);
    figure_contribution(dir);
    figure_pearson_r(dir);
    figure_score_vs_slope(dir);
    figure_duration_vs_slope(dir);
    if (!keep) ck_assert_int_eq(sw_test_remove_dir(dir), 0);
}
END_TEST

Suite *sw_svg_plot_suite(void) {
    Suite *s = suite_create("svg_plot");
    TCase *tc = tcase_create("structure");
    tcase_add_test(tc, test_well_formed_with_every_element);
    tcase_add_test(tc, test_checker_rejects_broken_markup);
    tcase_add_test(tc, test_point_lands_at_mapped_pixel_fixed_range);
    tcase_add_test(tc, test_point_lands_at_mapped_pixel_padded_range);
    suite_add_tcase(s, tc);

    tc = tcase_create("ticks");
    tcase_add_test(tc, test_ticks_zero_to_one);
    tcase_add_test(tc, test_ticks_minus_three_to_twenty_seven);
    tcase_add_test(tc, test_ticks_other_ranges);
    tcase_add_test(tc, test_integer_ticks_in_output);
    suite_add_tcase(s, tc);

    tc = tcase_create("data");
    tcase_add_test(tc, test_escaping);
    tcase_add_test(tc, test_non_finite_points_skipped);
    tcase_add_test(tc, test_degenerate_ranges);
    tcase_add_test(tc, test_bars_start_at_zero_line);
    tcase_add_test(tc, test_positive_bars_stand_on_axis);
    tcase_add_test(tc, test_grouped_bars_do_not_overlap);
    tcase_add_test(tc, test_legend_lists_labels);
    tcase_add_test(tc, test_legend_long_and_many_labels);
    suite_add_tcase(s, tc);

    tc = tcase_create("api");
    tcase_add_test(tc, test_deterministic_and_file_equals_stream);
    tcase_add_loop_test(tc, test_bad_arguments, 0, (int)(sizeof bad_cases / sizeof bad_cases[0]));
    tcase_add_test(tc, test_io_errors);
    tcase_add_test(tc, test_report_figures);
    suite_add_tcase(s, tc);
    return s;
}
