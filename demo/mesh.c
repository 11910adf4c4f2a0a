/* mesh.c - vertex buffers (position + normal, 6 floats a vertex) and the unit shapes the
 * figures and panels are built from. */
#include <math.h>
#include <stdlib.h>

#include "demo.h"
#include "gl.h"

int demo_mesh_create(const float *vertices, int vertex_count, const unsigned *indices, int index_count,
                     demo_mesh *out) {
    *out = (demo_mesh){0};
    glGenVertexArrays(1, &out->vao);
    glBindVertexArray(out->vao);
    glGenBuffers(1, &out->vbo);
    glBindBuffer(GL_ARRAY_BUFFER, out->vbo);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)vertex_count * 6 * (GLsizeiptr)sizeof(float), vertices,
                 vertices ? GL_STATIC_DRAW : GL_DYNAMIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), (void *)0);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), (void *)(3 * sizeof(float)));
    if (indices) {
        glGenBuffers(1, &out->ibo);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, out->ibo);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)index_count * (GLsizeiptr)sizeof(unsigned), indices,
                     GL_STATIC_DRAW);
    }
    glBindVertexArray(0);
    out->count = indices ? index_count : vertex_count;
    return glGetError() == GL_NO_ERROR;
}

void demo_mesh_destroy(demo_mesh *m) {
    if (m->ibo) glDeleteBuffers(1, &m->ibo);
    if (m->vbo) glDeleteBuffers(1, &m->vbo);
    if (m->vao) glDeleteVertexArrays(1, &m->vao);
    *m = (demo_mesh){0};
}

void demo_mesh_draw(const demo_mesh *m) {
    glBindVertexArray(m->vao);
    if (m->ibo) glDrawElements(GL_TRIANGLES, m->count, GL_UNSIGNED_INT, (void *)0);
    else glDrawArrays(GL_TRIANGLES, 0, m->count);
}

static float *put(float *v, float x, float y, float z, float nx, float ny, float nz) {
    v[0] = x, v[1] = y, v[2] = z, v[3] = nx, v[4] = ny, v[5] = nz;
    return v + 6;
}

#define SEGMENTS 16
#define RINGS 10

int demo_shapes_create(demo_shapes *out) {
    const float pi = 3.14159265f;
    *out = (demo_shapes){0};
    /* Scratch big enough for the largest shape (the sphere: RINGS x SEGMENTS x 6 vertices). */
    float *v = malloc(sizeof(float) * 6 * 6 * RINGS * SEGMENTS);
    if (!v) return 0;
    float *p = v;
    for (int i = 0; i < SEGMENTS; i++) { /* cylinder: two triangles per segment */
        float a0 = 2 * pi * (float)i / SEGMENTS, a1 = 2 * pi * (float)(i + 1) / SEGMENTS;
        float c0 = cosf(a0), s0 = sinf(a0), c1 = cosf(a1), s1 = sinf(a1);
        p = put(p, c0, 0, s0, c0, 0, s0), p = put(p, c1, 1, s1, c1, 0, s1), p = put(p, c1, 0, s1, c1, 0, s1);
        p = put(p, c0, 0, s0, c0, 0, s0), p = put(p, c0, 1, s0, c0, 0, s0), p = put(p, c1, 1, s1, c1, 0, s1);
    }
    int ok = demo_mesh_create(v, (int)(p - v) / 6, NULL, 0, &out->cylinder);
    p = v;
    for (int r = 0; r < RINGS; r++) { /* sphere: latitude rings */
        float t0 = pi * (float)r / RINGS, t1 = pi * (float)(r + 1) / RINGS;
        for (int i = 0; i < SEGMENTS; i++) {
            float a0 = 2 * pi * (float)i / SEGMENTS, a1 = 2 * pi * (float)(i + 1) / SEGMENTS;
            float q[4][3] = {{sinf(t0) * cosf(a0), cosf(t0), sinf(t0) * sinf(a0)},
                             {sinf(t0) * cosf(a1), cosf(t0), sinf(t0) * sinf(a1)},
                             {sinf(t1) * cosf(a1), cosf(t1), sinf(t1) * sinf(a1)},
                             {sinf(t1) * cosf(a0), cosf(t1), sinf(t1) * sinf(a0)}};
            const int tri[6] = {0, 1, 2, 0, 2, 3};
            for (int k = 0; k < 6; k++) {
                const float *c = q[tri[k]];
                p = put(p, c[0], c[1], c[2], c[0], c[1], c[2]);
            }
        }
    }
    ok = ok && demo_mesh_create(v, (int)(p - v) / 6, NULL, 0, &out->sphere);
    p = v;
    for (int axis = 0; axis < 3; axis++) { /* box: two faces per axis */
        for (int sign = -1; sign <= 1; sign += 2) {
            float n[3] = {0, 0, 0}, u[3] = {0, 0, 0}, w[3] = {0, 0, 0};
            n[axis] = (float)sign;
            u[(axis + 1) % 3] = 1;
            w[(axis + 2) % 3] = 1;
            float corner[4][3];
            const float cu[4] = {-0.5f, 0.5f, 0.5f, -0.5f}, cw[4] = {-0.5f, -0.5f, 0.5f, 0.5f};
            for (int k = 0; k < 4; k++)
                for (int d = 0; d < 3; d++) corner[k][d] = 0.5f * n[d] + cu[k] * u[d] + cw[k] * w[d];
            const int tri[6] = {0, 1, 2, 0, 2, 3};
            for (int k = 0; k < 6; k++) {
                const float *c = corner[tri[k]];
                p = put(p, c[0], c[1], c[2], n[0], n[1], n[2]);
            }
        }
    }
    ok = ok && demo_mesh_create(v, (int)(p - v) / 6, NULL, 0, &out->box);
    free(v);
    if (!ok) demo_shapes_destroy(out);
    return ok;
}

void demo_shapes_destroy(demo_shapes *s) {
    demo_mesh_destroy(&s->cylinder);
    demo_mesh_destroy(&s->sphere);
    demo_mesh_destroy(&s->box);
}
