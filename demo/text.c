/* text.c - on-screen text with stb_easy_font (public domain, Debian's libstb-dev): the font
 * gives quads in pixels, y down; they become triangles drawn flat through an orthographic
 * projection of the framebuffer. */
#include <stdlib.h>
#include <string.h>

#include <stb/stb_easy_font.h>

#include "demo.h"
#include "gl.h"

#define TEXT_MAX_QUADS 6000

int demo_text_create(demo_text *out) {
    *out = (demo_text){0};
    out->capacity = TEXT_MAX_QUADS * 6;
    out->quad_bytes = TEXT_MAX_QUADS * 4 * 16; /* 4 vertices of 16 bytes a quad */
    out->vertices = malloc((size_t)out->capacity * 6 * sizeof(float));
    out->quads = malloc((size_t)out->quad_bytes);
    if (!out->vertices || !out->quads || !demo_mesh_create(NULL, out->capacity, NULL, 0, &out->mesh)) {
        demo_text_destroy(out);
        return 0;
    }
    return 1;
}

void demo_text_destroy(demo_text *t) {
    demo_mesh_destroy(&t->mesh);
    free(t->vertices);
    free(t->quads);
    *t = (demo_text){0};
}

static void draw_triangles(demo_text *t, const demo_shader *s, mat4 model, const float color[3],
                           float alpha, int count) {
    glBindBuffer(GL_ARRAY_BUFFER, t->mesh.vbo);
    glBufferSubData(GL_ARRAY_BUFFER, 0, (GLsizeiptr)count * 6 * (GLsizeiptr)sizeof(float), t->vertices);
    demo_shader_draw_setup(s, model, color, DEMO_MODE_FLAT, alpha);
    glBindVertexArray(t->mesh.vao);
    glDrawArrays(GL_TRIANGLES, 0, count);
}

void demo_text_draw(demo_text *t, const demo_shader *s, int fb_width, int fb_height, float x, float y,
                    float scale, const float color[3], int panel, const char *text) {
    char buf[4096];
    size_t n = strlen(text);
    if (n >= sizeof buf) n = sizeof buf - 1;
    memcpy(buf, text, n);
    buf[n] = '\0';
    int quads = stb_easy_font_print(0, 0, buf, NULL, t->quads, t->quad_bytes);
    if (quads * 6 > t->capacity) quads = t->capacity / 6;

    mat4 proj, model;
    glm_ortho(0, (float)fb_width, (float)fb_height, 0, -1, 1, proj); /* pixels, y down */
    demo_shader_use(s, proj);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    if (panel) { /* one quad behind the text: two triangles through the text buffer */
        float w = (float)stb_easy_font_width(buf) * scale, h = (float)stb_easy_font_height(buf) * scale;
        float pad = 3 * scale;
        const float dark[3] = {0.05f, 0.06f, 0.08f};
        const float c[6][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
        for (int k = 0; k < 6; k++) {
            float *v = t->vertices + k * 6;
            v[0] = c[k][0], v[1] = c[k][1], v[2] = 0, v[3] = 0, v[4] = 0, v[5] = 1;
        }
        glm_translate_make(model, (vec3){x - pad, y - pad, 0});
        glm_scale(model, (vec3){w + 2 * pad, h + 2 * pad, 1});
        draw_triangles(t, s, model, dark, 0.6f, 6);
    }
    const float *q = t->quads;
    float *v = t->vertices;
    const int tri[6] = {0, 1, 2, 0, 2, 3};
    for (int i = 0; i < quads; i++) {
        for (int k = 0; k < 6; k++) {
            const float *p = q + (i * 4 + tri[k]) * 4; /* x, y, z, colour: 16 bytes */
            *v++ = p[0], *v++ = p[1], *v++ = 0, *v++ = 0, *v++ = 0, *v++ = 1;
        }
    }
    glm_translate_make(model, (vec3){x, y, 0});
    glm_scale(model, (vec3){scale, scale, 1});
    draw_triangles(t, s, model, color, 1, quads * 6);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
}
