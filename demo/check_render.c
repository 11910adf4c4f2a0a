/* check_render - checks the renderer's PNGs by pixel statistics (not golden images: llvmpipe
 * and softpipe differ in detail): the expected size, not blank, and yellow and cyan figures
 * where the layout puts them.
 *   check_render DIR    (DIR holds slopes-in-set.png, slopes-out-of-set.png, hills-contact-sheet.png) */
#include <stdio.h>
#include <stdlib.h>

#include "demo.h"

static int failures;

#define EXPECT(cond, ...)                                                                                   \
    do {                                                                                                    \
        if (!(cond)) {                                                                                      \
            fprintf(stderr, "FAIL: " __VA_ARGS__);                                                          \
            fputc('\n', stderr);                                                                            \
            failures++;                                                                                     \
        }                                                                                                   \
    } while (0)

/* Saturated, clearly lit figure colours; the ground, sky, ramps and text are grey or pale. */
static int is_yellow(const unsigned char *p) { return p[0] > 140 && p[1] > 100 && p[2] < 90 && p[0] - p[2] > 90; }
static int is_cyan(const unsigned char *p) { return p[2] > 140 && p[1] > 100 && p[0] < 90 && p[2] - p[0] > 90; }

typedef struct stats {
    long yellow, cyan, pixels;
    double mean, var; /* of luminance */
} stats;

static stats region(const unsigned char *img, int width, int x0, int y0, int x1, int y1) {
    stats s = {0};
    double sum = 0, sum2 = 0;
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++) {
            const unsigned char *p = img + ((size_t)y * (size_t)width + (size_t)x) * 4;
            double l = 0.3 * p[0] + 0.59 * p[1] + 0.11 * p[2];
            sum += l, sum2 += l * l;
            s.yellow += is_yellow(p);
            s.cyan += is_cyan(p);
            s.pixels++;
        }
    s.mean = sum / (double)s.pixels;
    s.var = sum2 / (double)s.pixels - s.mean * s.mean;
    return s;
}

static unsigned char *load(const char *dir, const char *name, int want_w, int want_h) {
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    unsigned char *img;
    int w, h;
    if (!demo_png_read(path, &img, &w, &h)) {
        failures++;
        return NULL;
    }
    EXPECT(w == want_w && h == want_h, "%s: %d x %d, expected %d x %d", name, w, h, want_w, want_h);
    if (w != want_w || h != want_h) {
        free(img);
        return NULL;
    }
    stats all = region(img, w, 0, 0, w, h);
    EXPECT(all.var > 100, "%s: blank (luminance variance %.1f)", name, all.var);
    return img;
}

/* Fig. 12 / 13: seven columns; the first holds the yellow figure, the others cyan ones. */
static void check_slopes(const char *dir, const char *name) {
    const int w = DEMO_FIG_WIDTH, h = DEMO_FIG_HEIGHT;
    unsigned char *img = load(dir, name, w, h);
    if (!img) return;
    /* The columns as render.c lays them out: figure i at (i + 0.68) / (COUNT - 1 + 1.36) of the width. */
    for (int i = 0; i < DEMO_FIG_COUNT; i++) {
        double c = (i + 0.68) / (DEMO_FIG_COUNT - 1 + 1.36) * w, half = 0.35 * w / (DEMO_FIG_COUNT + 0.36);
        /* Leave out the labels (bottom 60 px) and the title (top 50 px): they are in colour too. */
        stats s = region(img, w, (int)(c - half), 50, (int)(c + half), h - 60);
        long want = s.pixels / 100, stray = s.pixels / 2000;
        if (i == 0) {
            EXPECT(s.yellow > want, "%s: figure 0 has %ld yellow pixels, want > %ld", name, s.yellow, want);
            EXPECT(s.cyan <= stray, "%s: figure 0 has %ld cyan pixels", name, s.cyan);
        } else {
            EXPECT(s.cyan > want, "%s: figure %d has %ld cyan pixels, want > %ld", name, i, s.cyan, want);
            EXPECT(s.yellow <= stray, "%s: figure %d has %ld yellow pixels", name, i, s.yellow);
        }
    }
    free(img);
}

/* The contact sheet: every tile shows both walkers. */
static void check_sheet(const char *dir, const char *name) {
    const int tw = DEMO_SHEET_TILE_WIDTH, th = DEMO_SHEET_TILE_HEIGHT;
    unsigned char *img = load(dir, name, tw * DEMO_SHEET_COLUMNS, th * DEMO_SHEET_ROWS);
    if (!img) return;
    for (int row = 0; row < DEMO_SHEET_ROWS; row++)
        for (int col = 0; col < DEMO_SHEET_COLUMNS; col++) {
            /* Below the tile's label. */
            stats s = region(img, tw * DEMO_SHEET_COLUMNS, col * tw, row * th + 60, (col + 1) * tw, (row + 1) * th);
            EXPECT(s.yellow > 200, "%s: tile %d,%d has %ld yellow pixels", name, row, col, s.yellow);
            EXPECT(s.cyan > 200, "%s: tile %d,%d has %ld cyan pixels", name, row, col, s.cyan);
            EXPECT(s.var > 50, "%s: tile %d,%d is flat", name, row, col);
        }
    free(img);
}

/* The feet's close-up: every tile shows its walker, yellow above (no IK), cyan below (IK). */
static void check_feet(const char *dir, const char *name) {
    const int tw = DEMO_FEET_TILE_WIDTH, th = DEMO_FEET_TILE_HEIGHT, w = tw * DEMO_FEET_COLUMNS;
    unsigned char *img = load(dir, name, w, th * DEMO_FEET_ROWS);
    if (!img) return;
    for (int row = 0; row < DEMO_FEET_ROWS; row++)
        for (int col = 0; col < DEMO_FEET_COLUMNS; col++) {
            stats s = region(img, w, col * tw, row * th + 40, (col + 1) * tw, (row + 1) * th);
            EXPECT((row ? s.cyan : s.yellow) > 2000, "%s: tile %d,%d shows no walker", name, row, col);
            EXPECT(s.var > 50, "%s: tile %d,%d is flat", name, row, col);
        }
    free(img);
}

int main(int argc, char **argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: check_render DIR\n");
        return 2;
    }
    check_slopes(argv[1], "slopes-in-set.png");
    check_slopes(argv[1], "slopes-out-of-set.png");
    check_sheet(argv[1], "hills-contact-sheet.png");
    check_feet(argv[1], "feet-20deg.png");
    if (failures) fprintf(stderr, "check_render: %d failure(s)\n", failures);
    else printf("check_render: all images as expected\n");
    return failures ? 1 : 0;
}
