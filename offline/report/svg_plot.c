/* The SVG chart writer of the report figures: axes, nice ticks, series, legend. */
#define _POSIX_C_SOURCE 200809L
#include "report/svg_plot.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "io/error_internal.h"
#include "io/atomic_file.h"

#define DEFAULT_WIDTH 640
#define DEFAULT_HEIGHT 420
#define MIN_SIZE 100
#define MAX_SIZE 4000
#define MAX_TICKS 64
#define PAD_FRACTION 0.05
#define POINT_RADIUS 3.5
#define BAR_FILL 0.8       /* a bar group covers this share of its slot */
#define CHAR_WIDTH 7.0     /* a generous average advance of 12 px sans-serif, for layout */
#define PIXEL_LIMIT 1.0e6  /* coordinates are clamped to +-this, far outside any image */

/* Okabe & Ito's colour-blind-safe set, without the yellow that vanishes on white. */
static const char *const palette[] = {"#0072b2", "#e69f00", "#009e73", "#d55e00",
                                      "#cc79a7", "#56b4e9", "#000000"};
#define PALETTE_COUNT ((int)(sizeof palette / sizeof palette[0]))

enum { MARK_CIRCLE, MARK_SQUARE, MARK_TRIANGLE, MARK_DIAMOND, MARK_COUNT };

const char *sw__plot_palette(int index) {
    if (index < 0) index = 0;
    return palette[index % PALETTE_COUNT];
}

static int marker_of(int index) { return index < 0 ? 0 : (index / PALETTE_COUNT) % MARK_COUNT; }

/* ---------------------------------------------------------------------------------------
 * Ranges and ticks
 * ------------------------------------------------------------------------------------- */

int sw__plot_ticks(double lo, double hi, int target, int integer_only, double *out_first,
                   double *out_step, int *out_count) {
    if (!isfinite(lo) || !isfinite(hi) || !(lo < hi) || !isfinite(hi - lo)) return 0;
    if (target < 2) target = 2;
    if (target > 32) target = 32;
    double raw = (hi - lo) / target;
    double mag = pow(10.0, floor(log10(raw)));
    double f = raw / mag;
    double unit = f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0;
    double step = unit * mag;
    if (integer_only && step < 1.0) step = 1.0;
    /* A tick within a billionth of a step of an end counts as inside (0.1 * 3 != 0.3). */
    double k0 = ceil(lo / step - 1e-9), k1 = floor(hi / step + 1e-9);
    double n = k1 - k0 + 1.0;
    while (n > MAX_TICKS) { /* only for a huge integer_only range; doubling keeps 1-2-5-ish */
        step *= 2.0;
        k0 = ceil(lo / step - 1e-9);
        k1 = floor(hi / step + 1e-9);
        n = k1 - k0 + 1.0;
    }
    if (out_first) *out_first = k0 * step;
    if (out_step) *out_step = step;
    if (out_count) *out_count = n < 0.0 ? 0 : (int)n;
    return 1;
}

/* The i-th tick value, with a rounding residue at 0 made an exact (positive) zero. */
static double tick_value(double first, double step, int i) {
    double v = first + i * step;
    if (fabs(v) < step * 1e-6) v = 0.0;
    return v;
}

/* Formats a tick value with as many decimals as the step needs. */
static void format_tick(char *buf, size_t size, double v, double step) {
    if (fabs(v) >= 1e7 || step < 1e-6) {
        snprintf(buf, size, "%.3g", v);
    } else {
        double digits = ceil(-log10(step) - 1e-9);
        int decimals = step >= 1.0 ? 0 : (int)digits;
        if (decimals > 9) decimals = 9;
        snprintf(buf, size, "%.*f", decimals, v);
    }
}

typedef struct range {
    double lo, hi;
    int any;
} range;

static void range_add(range *r, double v) {
    if (!isfinite(v)) return;
    if (!r->any) {
        r->lo = r->hi = v;
        r->any = 1;
    } else {
        if (v < r->lo) r->lo = v;
        if (v > r->hi) r->hi = v;
    }
}

/* Pads a data range by 5% each side (not on a side pinned at 0 by bars) and widens a
 * degenerate one. Returns 0 when the result is not finite (values near DBL_MAX). */
static int range_finish(range *r, int pin_zero) {
    if (!r->any) {
        r->lo = 0.0;
        r->hi = 1.0;
        return 1;
    }
    double span = r->hi - r->lo;
    double mag = fmax(fabs(r->lo), fabs(r->hi));
    if (!isfinite(span)) return 0;
    if (span <= 1e-9 * mag || span == 0.0) {
        double c = 0.5 * r->lo + 0.5 * r->hi;
        double d = c == 0.0 ? 1.0 : 0.1 * fabs(c);
        r->lo = c - d;
        r->hi = c + d;
    } else {
        int keep_lo = pin_zero && r->lo == 0.0, keep_hi = pin_zero && r->hi == 0.0;
        if (!keep_lo) r->lo -= PAD_FRACTION * span;
        if (!keep_hi) r->hi += PAD_FRACTION * span;
    }
    return isfinite(r->lo) && isfinite(r->hi) && isfinite(r->hi - r->lo) && r->lo < r->hi;
}

static int compare_double(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* ---------------------------------------------------------------------------------------
 * Output helpers
 * ------------------------------------------------------------------------------------- */

/* Rounds to the two decimals printed, so sums of printed numbers match exactly. */
static double round2(double v) {
    if (!isfinite(v)) v = v > 0.0 ? PIXEL_LIMIT : -PIXEL_LIMIT; /* NaN never gets here */
    if (v > PIXEL_LIMIT) v = PIXEL_LIMIT;
    if (v < -PIXEL_LIMIT) v = -PIXEL_LIMIT;
    v = round(v * 100.0) / 100.0;
    if (v == 0.0) v = 0.0; /* -0 -> 0 */
    return v;
}

static void put_num(FILE *f, double v) { fprintf(f, "%.2f", round2(v)); }

static void put_attr(FILE *f, const char *name, double v) {
    fprintf(f, " %s=\"", name);
    put_num(f, v);
    fputc('"', f);
}

/* A data value for a data-* attribute: six significant digits, no "-0". */
static void put_data(FILE *f, const char *name, double v) {
    if (v == 0.0) v = 0.0;
    fprintf(f, " %s=\"%.6g\"", name, v);
}

/* Characters (not bytes) of a UTF-8 string. */
static size_t utf8_length(const char *s) {
    size_t n = 0;
    for (; s && *s; s++)
        if (((unsigned char)*s & 0xC0) != 0x80) n++;
    return n;
}

/* Writes s escaped for XML text or attributes. With max_chars > 0 and a longer s, writes the
 * first max_chars - 1 characters and an ellipsis. */
static void put_text(FILE *f, const char *s, size_t max_chars) {
    if (!s) return;
    size_t limit = max_chars > 0 && utf8_length(s) > max_chars ? max_chars - 1 : (size_t)-1;
    size_t chars = 0;
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        if ((*p & 0xC0) != 0x80 && chars++ == limit) {
            fputs("\xE2\x80\xA6", f); /* U+2026 */
            return;
        }
        switch (*p) {
        case '&': fputs("&amp;", f); break;
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '"': fputs("&quot;", f); break;
        case '\'': fputs("&apos;", f); break;
        default: fputc(*p < 0x20 || *p == 0x7F ? ' ' : (int)*p, f); break;
        }
    }
}

static int has_text(const char *s) { return s && s[0]; }

/* ---------------------------------------------------------------------------------------
 * Layout
 * ------------------------------------------------------------------------------------- */

typedef struct axis {
    double lo, hi;            /* data range */
    double first, step;       /* ticks */
    int tick_count;
} axis;

typedef struct layout {
    double width, height;
    double px0, px1, py0, py1; /* plot area: left, right, top, bottom (pixels) */
    axis x, y;
    double slot;               /* bar slot width in x data units */
    int bar_series;            /* how many bar series share a slot */
    int legend_count;          /* labelled series */
    int show_legend;           /* more than one, and room for them */
    double legend_x;           /* left edge of the legend */
    size_t legend_chars;       /* label length cap (0: none) */
    double hline_label_x;
} layout;

static double map_x(const layout *L, double x) {
    return L->px0 + (x - L->x.lo) / (L->x.hi - L->x.lo) * (L->px1 - L->px0);
}

static double map_y(const layout *L, double y) {
    return L->py1 - (y - L->y.lo) / (L->y.hi - L->y.lo) * (L->py1 - L->py0);
}

static int clamp_int(int v, int lo, int hi) { return v < lo ? lo : v > hi ? hi : v; }

static sw_result fail(sw_error *err, sw_result result, const char *message) {
    sw__error_set(err, result, "", 0, 0, "%s", message);
    return result;
}

static sw_result validate(const sw_plot *plot, sw_error *err) {
    if (!plot) return fail(err, SW_ERROR_INVALID_ARGUMENT, "the plot is NULL");
    if (plot->width != 0 && (plot->width < MIN_SIZE || plot->width > MAX_SIZE))
        return fail(err, SW_ERROR_INVALID_ARGUMENT, "the width must be 0 (640) or 100..4000 pixels");
    if (plot->height != 0 && (plot->height < MIN_SIZE || plot->height > MAX_SIZE))
        return fail(err, SW_ERROR_INVALID_ARGUMENT, "the height must be 0 (420) or 100..4000 pixels");
    if (plot->series_count < 0 || (plot->series_count > 0 && !plot->series))
        return fail(err, SW_ERROR_INVALID_ARGUMENT, "the series count is negative or the series array is NULL");
    if (plot->hline_count < 0 || (plot->hline_count > 0 && !plot->hlines))
        return fail(err, SW_ERROR_INVALID_ARGUMENT, "the reference line count is negative or the array is NULL");
    if (plot->fixed_x && !(isfinite(plot->x_min) && isfinite(plot->x_max) && plot->x_min < plot->x_max &&
                           isfinite(plot->x_max - plot->x_min)))
        return fail(err, SW_ERROR_INVALID_ARGUMENT, "the fixed x range must be finite with x_min < x_max");
    if (plot->fixed_y && !(isfinite(plot->y_min) && isfinite(plot->y_max) && plot->y_min < plot->y_max &&
                           isfinite(plot->y_max - plot->y_min)))
        return fail(err, SW_ERROR_INVALID_ARGUMENT, "the fixed y range must be finite with y_min < y_max");
    for (int i = 0; i < plot->series_count; i++) {
        const sw_plot_series *s = &plot->series[i];
        if (s->count < 0 || (s->count > 0 && (!s->x || !s->y))) {
            sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "", 0, 0,
                          "series %d: the count is negative or x or y is NULL", i);
            return SW_ERROR_INVALID_ARGUMENT;
        }
        if (s->style < 0 || s->style >= SW_PLOT_STYLE_COUNT_) {
            sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "", 0, 0, "series %d: unknown style %d", i,
                          s->style);
            return SW_ERROR_INVALID_ARGUMENT;
        }
    }
    return SW_OK;
}

/* The bar slot: the smallest gap between distinct finite bar x values, 1 for a single one. */
static sw_result bar_slot(const sw_plot *plot, double *out_slot, sw_error *err) {
    size_t total = 0;
    for (int i = 0; i < plot->series_count; i++)
        if (plot->series[i].style == SW_PLOT_BARS) total += (size_t)plot->series[i].count;
    *out_slot = 1.0;
    if (total < 2) return SW_OK;
    double *xs = malloc(total * sizeof *xs);
    if (!xs) return fail(err, SW_ERROR_OUT_OF_MEMORY, "out of memory sorting the bar positions");
    size_t n = 0;
    for (int i = 0; i < plot->series_count; i++) {
        const sw_plot_series *s = &plot->series[i];
        if (s->style != SW_PLOT_BARS) continue;
        for (int k = 0; k < s->count; k++)
            if (isfinite(s->x[k]) && isfinite(s->y[k])) xs[n++] = s->x[k];
    }
    qsort(xs, n, sizeof *xs, compare_double);
    double best = HUGE_VAL;
    for (size_t k = 1; k < n; k++) {
        double gap = xs[k] - xs[k - 1];
        if (gap > 0.0 && gap < best) best = gap;
    }
    free(xs);
    if (isfinite(best)) *out_slot = best;
    return SW_OK;
}

/* The axis ranges (into L->x, L->y) from the finite data, bars and reference lines, or the
 * fixed ranges; counts the legend entries and bar series; data_x: the data's own x extent. */
static sw_result axis_ranges(const sw_plot *plot, layout *L, range *data_x, sw_error *err) {
    range rx = {0}, ry = {0};
    int has_bars = 0;
    for (int i = 0; i < plot->series_count; i++) {
        const sw_plot_series *s = &plot->series[i];
        if (has_text(s->label)) L->legend_count++;
        if (s->style == SW_PLOT_BARS) {
            L->bar_series++;
            has_bars = 1;
        }
        for (int k = 0; k < s->count; k++) {
            double x = s->x[k], y = s->y[k];
            if (!isfinite(x) || !isfinite(y)) continue;
            range_add(data_x, x);
            if (s->style == SW_PLOT_BARS) {
                range_add(&rx, x - 0.5 * L->slot);
                range_add(&rx, x + 0.5 * L->slot);
                range_add(&ry, 0.0);
            } else {
                range_add(&rx, x);
            }
            range_add(&ry, y);
        }
    }
    for (int i = 0; i < plot->hline_count; i++) range_add(&ry, plot->hlines[i]);

    if (plot->fixed_x) {
        rx.lo = plot->x_min;
        rx.hi = plot->x_max;
    } else if (!range_finish(&rx, 0)) {
        return fail(err, SW_ERROR_INVALID_ARGUMENT, "the x values span too wide a range to plot");
    }
    if (plot->fixed_y) {
        ry.lo = plot->y_min;
        ry.hi = plot->y_max;
    } else if (!range_finish(&ry, has_bars)) {
        return fail(err, SW_ERROR_INVALID_ARGUMENT, "the y values span too wide a range to plot");
    }
    L->x.lo = rx.lo;
    L->x.hi = rx.hi;
    L->y.lo = ry.lo;
    L->y.hi = ry.hi;
    return SW_OK;
}

/* Places the legend at the right when more than one series has a label and a plot area of
 * 60 px is left beside it; returns the right edge left for the plot. */
static double place_legend(const sw_plot *plot, layout *L, double right) {
    if (L->legend_count <= 1) return right;
    size_t chars = 0;
    for (int i = 0; i < plot->series_count; i++) {
        size_t n = has_text(plot->series[i].label) ? utf8_length(plot->series[i].label) : 0;
        if (n > chars) chars = n;
    }
    /* The legend never takes more than a third of the width; longer labels are cut. */
    double cap = L->width / 3.0 - 40.0;
    size_t max_chars = cap > CHAR_WIDTH * 4.0 ? (size_t)(cap / CHAR_WIDTH) : 4;
    if (chars > max_chars) {
        chars = max_chars;
        L->legend_chars = max_chars;
    }
    double legend_width = 16.0 + 28.0 + CHAR_WIDTH * (double)chars;
    if (right - legend_width - L->px0 < 60.0) return right;
    L->legend_x = right - legend_width + 16.0;
    L->show_legend = 1;
    return right - legend_width;
}

/* The x ticks for a plot area plot_width wide; with x_integer_ticks, whole numbers only and
 * only within the data's extent. */
static void x_ticks(const sw_plot *plot, layout *L, double plot_width, const range *data_x) {
    int x_target = clamp_int((int)(plot_width / 90.0), 3, 10);
    /* Whole numbers that fit at ~40 px apart are all labelled (every component index). */
    if (plot->x_integer_ticks && L->x.hi - L->x.lo <= plot_width / 30.0) x_target = (int)ceil(L->x.hi - L->x.lo) + 1;
    sw__plot_ticks(L->x.lo, L->x.hi, x_target, plot->x_integer_ticks, &L->x.first, &L->x.step, &L->x.tick_count);
    if (!plot->x_integer_ticks || !data_x->any) return;
    /* Only indices the data has: no component 0 or 11 in the padding of 1..10. */
    double first = L->x.first, eps = 1e-9 * L->x.step;
    int count = L->x.tick_count;
    while (count > 0 && first < data_x->lo - eps) {
        first += L->x.step;
        count--;
    }
    while (count > 0 && first + (count - 1) * L->x.step > data_x->hi + eps) count--;
    if (count > 0) {
        L->x.first = first;
        L->x.tick_count = count;
    }
}

static sw_result compute_layout(const sw_plot *plot, layout *L, sw_error *err) {
    memset(L, 0, sizeof *L);
    L->width = plot->width ? plot->width : DEFAULT_WIDTH;
    L->height = plot->height ? plot->height : DEFAULT_HEIGHT;
    sw_result res = bar_slot(plot, &L->slot, err);
    if (res != SW_OK) return res;
    range data_x = {0};
    res = axis_ranges(plot, L, &data_x, err);
    if (res != SW_OK) return res;

    /* Vertical: title band, plot, tick labels and x label. */
    L->py0 = has_text(plot->title) ? 40.0 : 16.0;
    L->py1 = L->height - (has_text(plot->x_label) ? 52.0 : 32.0);
    L->py1 = fmax(L->py1, L->py0 + 20.0); /* see px1 below */
    int y_target = clamp_int((int)((L->py1 - L->py0) / 60.0), 3, 10);
    sw__plot_ticks(L->y.lo, L->y.hi, y_target, 0, &L->y.first, &L->y.step, &L->y.tick_count);

    /* Horizontal: y label, tick labels, plot, reference line labels, legend. */
    size_t tick_chars = 1;
    for (int i = 0; i < L->y.tick_count; i++) {
        char buf[64];
        format_tick(buf, sizeof buf, tick_value(L->y.first, L->y.step, i), L->y.step);
        if (strlen(buf) > tick_chars) tick_chars = strlen(buf);
    }
    L->px0 = 10.0 + (has_text(plot->y_label) ? 20.0 : 0.0) + CHAR_WIDTH * (double)tick_chars + 8.0;
    double right = L->width - 16.0;
    size_t hline_chars = 0;
    for (int i = 0; i < plot->hline_count; i++) {
        char buf[64];
        if (!isfinite(plot->hlines[i])) continue;
        snprintf(buf, sizeof buf, "%.4g", plot->hlines[i]);
        if (strlen(buf) > hline_chars) hline_chars = strlen(buf);
    }
    if (hline_chars > 0) right -= 6.0 + 6.5 * (double)hline_chars;
    L->hline_label_x = right + 4.0;
    right = place_legend(plot, L, right);
    /* A tiny figure keeps a plot area of at least 20 x 20 px, even if labels then overlap. */
    L->px1 = fmax(right, L->px0 + 20.0);
    x_ticks(plot, L, L->px1 - L->px0, &data_x);
    return SW_OK;
}

/* ---------------------------------------------------------------------------------------
 * Drawing
 * ------------------------------------------------------------------------------------- */

static void put_marker(FILE *f, int shape, double cx, double cy, const char *color, int legend) {
    const double r = POINT_RADIUS;
    const char *cls = legend ? "" : " class=\"point\"";
    switch (shape) {
    case MARK_SQUARE:
        fprintf(f, "<rect%s", cls);
        put_attr(f, "x", cx - 0.9 * r);
        put_attr(f, "y", cy - 0.9 * r);
        put_attr(f, "width", 1.8 * r);
        put_attr(f, "height", 1.8 * r);
        break;
    case MARK_TRIANGLE:
    case MARK_DIAMOND: {
        fprintf(f, "<path%s d=\"M", cls);
        double s = 1.25 * r;
        if (shape == MARK_TRIANGLE) {
            put_num(f, cx); fputc(' ', f); put_num(f, cy - s); fputs(" L", f);
            put_num(f, cx + s); fputc(' ', f); put_num(f, cy + 0.75 * s); fputs(" L", f);
            put_num(f, cx - s); fputc(' ', f); put_num(f, cy + 0.75 * s);
        } else {
            put_num(f, cx); fputc(' ', f); put_num(f, cy - s); fputs(" L", f);
            put_num(f, cx + s); fputc(' ', f); put_num(f, cy); fputs(" L", f);
            put_num(f, cx); fputc(' ', f); put_num(f, cy + s); fputs(" L", f);
            put_num(f, cx - s); fputc(' ', f); put_num(f, cy);
        }
        fputs(" Z\"", f);
        break;
    }
    default:
        fprintf(f, "<circle%s", cls);
        put_attr(f, "cx", cx);
        put_attr(f, "cy", cy);
        fputs(" r=\"3.5\"", f);
        break;
    }
    fputs(" fill=\"", f);
    put_text(f, color, 0);
    fputc('"', f);
}

static void put_line_start(FILE *f, const char *color, int dashed) {
    fputs("<path fill=\"none\" stroke=\"", f);
    put_text(f, color, 0);
    fputs("\" stroke-width=\"2\" stroke-linejoin=\"round\" stroke-linecap=\"round\"", f);
    if (dashed) fputs(" stroke-dasharray=\"7 4\"", f);
}

static void draw_series(FILE *f, const sw_plot *plot, const layout *L) {
    int bar_index = 0;
    for (int i = 0; i < plot->series_count; i++) {
        const sw_plot_series *s = &plot->series[i];
        const char *color = s->color ? s->color : sw__plot_palette(i);
        fprintf(f, "<g id=\"series-%d\">\n", i);
        if (s->style == SW_PLOT_LINE || s->style == SW_PLOT_LINE_POINTS) {
            int started = 0, pen_down = 0;
            for (int k = 0; k < s->count; k++) {
                double x = s->x[k], y = s->y[k];
                if (!isfinite(x) || !isfinite(y)) {
                    pen_down = 0;
                    continue;
                }
                if (!started) {
                    put_line_start(f, color, s->dashed);
                    fputs(" d=\"", f);
                    started = 1;
                } else {
                    fputc(' ', f);
                }
                fputc(pen_down ? 'L' : 'M', f);
                put_num(f, map_x(L, x));
                fputc(' ', f);
                put_num(f, map_y(L, y));
                pen_down = 1;
            }
            if (started) fputs("\"/>\n", f);
        }
        if (s->style == SW_PLOT_BARS) {
            double group = BAR_FILL * L->slot;
            double w = group / L->bar_series;
            double base = round2(fmin(fmax(map_y(L, 0.0), L->py0), L->py1));
            for (int k = 0; k < s->count; k++) {
                double x = s->x[k], y = s->y[k];
                if (!isfinite(x) || !isfinite(y)) continue;
                double cx = x - 0.5 * group + (bar_index + 0.5) * w;
                double left = round2(map_x(L, cx - 0.5 * w)), rightx = round2(map_x(L, cx + 0.5 * w));
                if (rightx - left < 1.0) rightx = left + 1.0;
                double top = round2(fmin(fmax(map_y(L, y), L->py0 - 2.0), L->py1 + 2.0));
                fputs("<rect class=\"bar\"", f);
                put_attr(f, "x", left);
                put_attr(f, "y", fmin(base, top));
                put_attr(f, "width", rightx - left);
                put_attr(f, "height", fabs(top - base));
                fputs(" fill=\"", f);
                put_text(f, color, 0);
                fputs("\" fill-opacity=\"0.85\"", f);
                put_data(f, "data-x", x);
                put_data(f, "data-y", y);
                fputs("/>\n", f);
            }
            bar_index++;
        }
        if (s->style == SW_PLOT_POINTS || s->style == SW_PLOT_LINE_POINTS) {
            for (int k = 0; k < s->count; k++) {
                double x = s->x[k], y = s->y[k];
                if (!isfinite(x) || !isfinite(y)) continue;
                double cx = map_x(L, x), cy = map_y(L, y);
                /* Markers wholly outside a fixed range would be clipped anyway. */
                if (cx < L->px0 - 5.0 || cx > L->px1 + 5.0 || cy < L->py0 - 5.0 || cy > L->py1 + 5.0)
                    continue;
                put_marker(f, marker_of(i), cx, cy, color, 0);
                fputs(" stroke=\"#ffffff\" stroke-width=\"0.75\"", f);
                put_data(f, "data-x", x);
                put_data(f, "data-y", y);
                fputs("/>\n", f);
            }
        }
        fputs("</g>\n", f);
    }
}

static void draw_legend(FILE *f, const sw_plot *plot, const layout *L) {
    double avail = L->py1 - L->py0 - 4.0;
    int n = L->legend_count;
    double row = 18.0;
    if (n * row > avail) row = fmax(14.0, avail / n);
    int rows = (int)(avail / row);
    int shown = n <= rows ? n : rows - 1;
    fputs("<g id=\"legend\" font-size=\"12\">\n", f);
    int r = 0;
    for (int i = 0; i < plot->series_count && r < shown; i++) {
        const sw_plot_series *s = &plot->series[i];
        if (!has_text(s->label)) continue;
        const char *color = s->color ? s->color : sw__plot_palette(i);
        double cy = L->py0 + 4.0 + (r + 0.5) * row, x0 = L->legend_x;
        if (s->style == SW_PLOT_BARS) {
            fputs("<rect", f);
            put_attr(f, "x", x0 + 4.0);
            put_attr(f, "y", cy - 6.0);
            put_attr(f, "width", 14.0);
            put_attr(f, "height", 12.0);
            fputs(" fill=\"", f);
            put_text(f, color, 0);
            fputs("\" fill-opacity=\"0.85\"/>\n", f);
        }
        if (s->style == SW_PLOT_LINE || s->style == SW_PLOT_LINE_POINTS) {
            put_line_start(f, color, s->dashed);
            fputs(" d=\"M", f);
            put_num(f, x0);
            fputc(' ', f);
            put_num(f, cy);
            fputs(" H", f);
            put_num(f, x0 + 22.0);
            fputs("\"/>\n", f);
        }
        if (s->style == SW_PLOT_POINTS || s->style == SW_PLOT_LINE_POINTS) {
            put_marker(f, marker_of(i), x0 + 11.0, cy, color, 1);
            fputs("/>\n", f);
        }
        fputs("<text class=\"legend-label\"", f);
        put_attr(f, "x", x0 + 28.0);
        put_attr(f, "y", cy + 4.0);
        fputc('>', f);
        put_text(f, s->label, L->legend_chars);
        fputs("</text>\n", f);
        r++;
    }
    if (shown < n) {
        fputs("<text fill=\"#555555\"", f);
        put_attr(f, "x", L->legend_x + 28.0);
        put_attr(f, "y", L->py0 + 4.0 + (r + 0.5) * row + 4.0);
        fprintf(f, ">+ %d more</text>\n", n - shown);
    }
    fputs("</g>\n", f);
}

/* The root element, the plot area's clip path and the white background. */
static void draw_background(FILE *f, const layout *L) {
    fprintf(f,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" viewBox=\"0 0 %d %d\""
            " font-family=\"Helvetica, Arial, sans-serif\" font-size=\"12\">\n",
            (int)L->width, (int)L->height, (int)L->width, (int)L->height);
    fputs("<defs><clipPath id=\"sw-plot-clip\"><rect", f);
    put_attr(f, "x", L->px0);
    put_attr(f, "y", L->py0);
    put_attr(f, "width", L->px1 - L->px0);
    put_attr(f, "height", L->py1 - L->py0);
    fputs("/></clipPath></defs>\n", f);
    fputs("<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n", f);
}

/* The grid at the ticks and the zero line. */
static void draw_grid(FILE *f, const layout *L) {
    fputs("<path class=\"grid\" fill=\"none\" stroke=\"#e3e3e3\" stroke-width=\"1\" d=\"", f);
    for (int i = 0; i < L->x.tick_count; i++) {
        fputs(i ? " M" : "M", f);
        put_num(f, map_x(L, tick_value(L->x.first, L->x.step, i)));
        fputc(' ', f);
        put_num(f, L->py0);
        fputs(" V", f);
        put_num(f, L->py1);
    }
    for (int i = 0; i < L->y.tick_count; i++) {
        fputs(i || L->x.tick_count ? " M" : "M", f);
        put_num(f, L->px0);
        fputc(' ', f);
        put_num(f, map_y(L, tick_value(L->y.first, L->y.step, i)));
        fputs(" H", f);
        put_num(f, L->px1);
    }
    fputs("\"/>\n", f);
    if (L->y.lo <= 0.0 && 0.0 <= L->y.hi) {
        double y0 = round2(map_y(L, 0.0));
        fputs("<line id=\"zero-line\"", f);
        put_attr(f, "x1", L->px0);
        put_attr(f, "y1", y0);
        put_attr(f, "x2", L->px1);
        put_attr(f, "y2", y0);
        fputs(" stroke=\"#777777\" stroke-width=\"1.5\"/>\n", f);
    }
}

/* The dashed reference lines (labels = 0, inside the clip) or their labels in the right
 * margin (labels = 1); lines outside the y range are left out. */
static void draw_hlines(FILE *f, const sw_plot *plot, const layout *L, int labels) {
    for (int i = 0; i < plot->hline_count; i++) {
        double v = plot->hlines[i];
        if (!isfinite(v) || v < L->y.lo || v > L->y.hi) continue;
        if (!labels) {
            fputs("<line class=\"hline\"", f);
            put_attr(f, "x1", L->px0);
            put_attr(f, "y1", map_y(L, v));
            put_attr(f, "x2", L->px1);
            put_attr(f, "y2", map_y(L, v));
            fputs(" stroke=\"#444444\" stroke-width=\"1.5\" stroke-dasharray=\"6 4\"/>\n", f);
            continue;
        }
        char buf[64];
        snprintf(buf, sizeof buf, "%.4g", v == 0.0 ? 0.0 : v);
        fputs("<text class=\"hline-label\" fill=\"#444444\"", f);
        put_attr(f, "x", L->hline_label_x);
        put_attr(f, "y", map_y(L, v) + 4.0);
        fprintf(f, ">%s</text>\n", buf);
    }
}

/* The plot area's frame, the tick marks and the tick labels. */
static void draw_frame_and_ticks(FILE *f, const layout *L) {
    fputs("<rect id=\"plot-area\"", f);
    put_attr(f, "x", L->px0);
    put_attr(f, "y", L->py0);
    put_attr(f, "width", L->px1 - L->px0);
    put_attr(f, "height", L->py1 - L->py0);
    fputs(" fill=\"none\" stroke=\"#333333\" stroke-width=\"1.5\"/>\n", f);
    if (L->x.tick_count + L->y.tick_count > 0) {
        fputs("<path class=\"ticks\" fill=\"none\" stroke=\"#333333\" stroke-width=\"1.5\" d=\"", f);
        int first = 1;
        for (int i = 0; i < L->x.tick_count; i++, first = 0) {
            fputs(first ? "M" : " M", f);
            put_num(f, map_x(L, tick_value(L->x.first, L->x.step, i)));
            fputc(' ', f);
            put_num(f, L->py1);
            fputs(" v5", f);
        }
        for (int i = 0; i < L->y.tick_count; i++, first = 0) {
            fputs(first ? "M" : " M", f);
            put_num(f, L->px0);
            fputc(' ', f);
            put_num(f, map_y(L, tick_value(L->y.first, L->y.step, i)));
            fputs(" h-5", f);
        }
        fputs("\"/>\n", f);
    }
    fputs("<g fill=\"#222222\">\n", f);
    for (int i = 0; i < L->x.tick_count; i++) {
        char buf[64];
        double v = tick_value(L->x.first, L->x.step, i);
        format_tick(buf, sizeof buf, v, L->x.step);
        fputs("<text class=\"tick-x\" text-anchor=\"middle\"", f);
        put_attr(f, "x", map_x(L, v));
        put_attr(f, "y", L->py1 + 20.0);
        fprintf(f, ">%s</text>\n", buf);
    }
    for (int i = 0; i < L->y.tick_count; i++) {
        char buf[64];
        double v = tick_value(L->y.first, L->y.step, i);
        format_tick(buf, sizeof buf, v, L->y.step);
        fputs("<text class=\"tick-y\" text-anchor=\"end\"", f);
        put_attr(f, "x", L->px0 - 8.0);
        put_attr(f, "y", map_y(L, v) + 4.0);
        fprintf(f, ">%s</text>\n", buf);
    }
    fputs("</g>\n", f);
}

/* The axis labels and the title. */
static void draw_labels(FILE *f, const sw_plot *plot, const layout *L) {
    double pw = L->px1 - L->px0, ph = L->py1 - L->py0;
    if (has_text(plot->x_label)) {
        fputs("<text class=\"x-label\" text-anchor=\"middle\" font-size=\"13\"", f);
        put_attr(f, "x", L->px0 + 0.5 * pw);
        put_attr(f, "y", L->py1 + 40.0);
        fputc('>', f);
        put_text(f, plot->x_label, 0);
        fputs("</text>\n", f);
    }
    if (has_text(plot->y_label)) {
        fputs("<text class=\"y-label\" text-anchor=\"middle\" font-size=\"13\" transform=\"translate(", f);
        put_num(f, 24.0);
        fputc(' ', f);
        put_num(f, L->py0 + 0.5 * ph);
        fputs(") rotate(-90)\">", f);
        put_text(f, plot->y_label, 0);
        fputs("</text>\n", f);
    }
    if (has_text(plot->title)) {
        fputs("<text class=\"title\" text-anchor=\"middle\" font-size=\"14\" font-weight=\"bold\"", f);
        put_attr(f, "x", L->px0 + 0.5 * pw);
        put_attr(f, "y", 24.0);
        fputc('>', f);
        put_text(f, plot->title, 0);
        fputs("</text>\n", f);
    }
}

static void draw(FILE *f, const sw_plot *plot, const layout *L) {
    draw_background(f, L);
    draw_grid(f, L);
    fputs("<g clip-path=\"url(#sw-plot-clip)\">\n", f);
    draw_series(f, plot, L);
    draw_hlines(f, plot, L, 0);
    fputs("</g>\n", f);
    draw_hlines(f, plot, L, 1);
    draw_frame_and_ticks(f, L);
    draw_labels(f, plot, L);
    if (L->show_legend) draw_legend(f, plot, L);
    fputs("</svg>\n", f);
}

/* ---------------------------------------------------------------------------------------
 * Entry points
 * ------------------------------------------------------------------------------------- */

sw_result sw_plot_write_svg_stream(const sw_plot *plot, FILE *f, sw_error *err) {
    sw__error_clear(err);
    if (!f) return fail(err, SW_ERROR_INVALID_ARGUMENT, "the stream is NULL");
    sw_result res = validate(plot, err);
    if (res != SW_OK) return res;
    layout L;
    res = compute_layout(plot, &L, err);
    if (res != SW_OK) return res;
    draw(f, plot, &L);
    if (fflush(f) != 0 || ferror(f)) {
        sw__error_set(err, SW_ERROR_IO, "", 0, 0, "writing the SVG failed: %s", strerror(errno));
        return SW_ERROR_IO;
    }
    return SW_OK;
}

static sw_result write_plot(FILE *f, const void *context, sw_error *err) {
    return sw_plot_write_svg_stream(context, f, err);
}

sw_result sw_plot_write_svg(const sw_plot *plot, const char *path, sw_error *err) {
    sw__error_clear(err);
    if (!path) return fail(err, SW_ERROR_INVALID_ARGUMENT, "the path is NULL");
    sw_result res = validate(plot, err);
    if (res != SW_OK) return res;
    return sw__write_file(path, write_plot, plot, err);
}
