/*
 * Private: a small SVG chart writer for the report figures of the fit (PCA score scatter,
 * cumulative contribution, Pearson r per component, scores and cycle duration against slope).
 *
 * Recipe:
 *
 *     const double x[] = {-5, 0, 5, 10}, y[] = {1.1, 1.0, 0.95, 0.9};
 *     const double fx[] = {-5, 10}, fy[] = {1.08, 0.88};
 *     sw_plot_series s[2] = {
 *         {.label = "cycles", .x = x, .y = y, .count = 4, .style = SW_PLOT_POINTS},
 *         {.label = "fit", .x = fx, .y = fy, .count = 2, .style = SW_PLOT_LINE, .dashed = 1},
 *     };
 *     sw_plot plot = {.title = "Cycle duration", .x_label = "slope (deg)",
 *                     .y_label = "duration (s)", .series = s, .series_count = 2};
 *     if (sw_plot_write_svg(&plot, "duration.svg", &err) != SW_OK) sw_error_print(&err, stderr);
 *
 * What a figure holds: a white background, a title (when given), a framed plot area with a
 * light grid at the ticks, tick labels at "nice" values (steps of 1, 2 or 5 x 10^k), axis
 * labels, a solid zero line when 0 lies in the y range, the dashed reference lines, the
 * series (clipped to the plot area), and a legend outside the plot area on the right when more
 * than one series has a label (left out when the figure is too narrow to keep a plot area of
 * 60 px beside it). Legend labels longer than a third of the width are cut with an ellipsis;
 * rows that do not fit the height are summed up as "+ N more".
 *
 * Axis ranges: without fixed_x / fixed_y, the range is that of the finite data (bars count
 * from 0 and cover their width; reference lines count on y) padded by 5% on each side, except
 * that an axis whose bars all stand on one side of 0 ends exactly at 0 there. A degenerate
 * range (one value, or a span below 1e-9 of the magnitude) is widened to +-10% of the value
 * (+-1 around 0); no data at all gives 0..1. Ticks are not forced onto the range ends.
 *
 * Points and lines: points with a non-finite x or y are skipped; a line breaks at them (the
 * finite runs on either side are drawn apart). Lines join the points in the order given.
 * Bars stand on the zero line (on the nearer plot edge when a fixed range leaves 0 out);
 * several bar series share each x slot side by side. A bar slot is the smallest gap between
 * distinct bar x values (1 when there is a single x value); a bar is 80% of it.
 *
 * Markers are circles for series 0..6, then squares, triangles and diamonds, so that series
 * sharing a palette colour still differ.
 *
 * Output: deterministic (the same input gives the same bytes); coordinates with two
 * decimals, in the C locale (the tool never changes it). Text is taken as UTF-8 and escaped
 * for XML (& < > " '); control characters become spaces. The root element carries no XML
 * declaration, so the file begins with "<svg". Elements a reader may look up: the plot area
 * <rect id="plot-area">, <line id="zero-line">, <g id="series-N">, markers and bars with
 * class "point" / "bar" and data-x / data-y holding the data values, tick labels with class
 * "tick-x" / "tick-y", <g id="legend"> with class "legend-label" texts.
 *
 * Thread-safety: no shared state. Allocation: a temporary sorted copy of the bar x values,
 * freed before returning.
 */
#ifndef SW_OFFLINE_SVG_PLOT_H
#define SW_OFFLINE_SVG_PLOT_H

#include <stdio.h>

#include "slopewalk/offline/error.h"

/* How a series is drawn. 0 is the default (points). */
typedef enum sw_plot_style {
    SW_PLOT_POINTS = 0,  /* markers of radius 3.5 px */
    SW_PLOT_LINE,        /* a polyline, 2 px wide */
    SW_PLOT_BARS,        /* vertical bars from the zero line to y */
    SW_PLOT_LINE_POINTS, /* a polyline with markers */
    SW_PLOT_STYLE_COUNT_
} sw_plot_style;

typedef struct sw_plot_series {
    const char *label;  /* legend text; NULL or "" keeps the series out of the legend */
    const double *x;    /* count values each; may be NULL only when count is 0 */
    const double *y;
    int count;          /* >= 0 */
    int style;          /* sw_plot_style */
    const char *color;  /* any SVG colour ("#d55e00"); NULL: the palette colour of the index */
    int dashed;         /* lines drawn dashed (ignored for points and bars) */
} sw_plot_series;

typedef struct sw_plot {
    const char *title;    /* NULL or "": no title */
    const char *x_label;  /* include the units: "slope (deg)"; NULL: none */
    const char *y_label;
    int width, height;    /* pixels, 100..4000; 0: 640 (width), 420 (height) */
    const sw_plot_series *series; /* series_count entries; NULL only when series_count is 0 */
    int series_count;     /* >= 0 */
    const double *hlines; /* dashed horizontal reference lines at these y (e.g. -0.7, 0.7), each
                             labelled with its value in the right margin; non-finite skipped */
    int hline_count;      /* >= 0 */
    int x_integer_ticks;  /* x ticks only at whole numbers (a component index), all of them
                             when they fit 30 px apart, and only within the data's x extent */
    double x_min, x_max;  /* used when fixed_x (resp. fixed_y): finite, min < max, no padding */
    double y_min, y_max;
    int fixed_x, fixed_y;
} sw_plot;

/* Writes the figure as SVG to `path` (created or truncated). Arguments are checked before the
 * file is touched; a regular file that fails half-way is removed (a device such as /dev/full
 * or /dev/stdout never is).
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL plot or path, a negative count, a NULL array with a
 * positive count, an unknown style, width or height outside 100..4000, a fixed range that is
 * not finite or not increasing), SW_ERROR_IO (with the path: cannot create, write or close),
 * SW_ERROR_OUT_OF_MEMORY. */
sw_result sw_plot_write_svg(const sw_plot *plot, const char *path, sw_error *err);

/* The same to an open stream (which is flushed, not closed). SW_ERROR_IO when the stream
 * reports an error; what was written then is incomplete. */
sw_result sw_plot_write_svg_stream(const sw_plot *plot, FILE *f, sw_error *err);

/* The tick positions of an axis: the multiples of a nice step (1, 2 or 5 x 10^k, at least 1
 * when integer_only) that lie in [lo, hi], aiming at about `target` ticks (>= 2). Writes the
 * first tick, the step and the count (at most 64); returns 0 when lo..hi is not a finite,
 * increasing range. Exposed for the tests. */
int sw__plot_ticks(double lo, double hi, int target, int integer_only, double *out_first,
                   double *out_step, int *out_count);

/* The palette colour of series `index` (Okabe-Ito, colour-blind safe; repeats after 7). */
const char *sw__plot_palette(int index);

#endif
