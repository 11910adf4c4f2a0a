/* png.c - RGBA PNGs through libpng's simplified API. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <png.h>

#include "demo.h"

int demo_png_write(const char *path, const unsigned char *rgba, int width, int height) {
    png_image image;
    memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    image.width = (png_uint_32)width;
    image.height = (png_uint_32)height;
    image.format = PNG_FORMAT_RGBA;
    /* A negative stride: the rows are bottom-up. */
    if (!png_image_write_to_file(&image, path, 0, rgba, -width * 4, NULL)) {
        fprintf(stderr, "%s: cannot write the PNG: %s\n", path, image.message);
        return 0;
    }
    return 1;
}

int demo_png_read(const char *path, unsigned char **out, int *width, int *height) {
    png_image image;
    memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    *out = NULL;
    if (!png_image_begin_read_from_file(&image, path)) {
        fprintf(stderr, "%s: %s\n", path, image.message);
        return 0;
    }
    image.format = PNG_FORMAT_RGBA;
    unsigned char *buf = malloc(PNG_IMAGE_SIZE(image));
    if (!buf || !png_image_finish_read(&image, NULL, buf, 0, NULL)) {
        fprintf(stderr, "%s: %s\n", path, buf ? image.message : "out of memory");
        free(buf);
        png_image_free(&image);
        return 0;
    }
    *out = buf;
    *width = (int)image.width;
    *height = (int)image.height;
    return 1;
}
