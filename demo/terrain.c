/* terrain.c - the hilly path the walkers follow. Along +Z the ground's slope follows a
 * profile of key points (level, 10, 20 and 28 degrees uphill, level, then a long descent),
 * eased between them; the height is its integral, so the slope under a walker is exactly
 * the gradient along its walking direction. The descent is scaled so that one period closes
 * and the path repeats forever. Beyond the path (x > 2 m) the ground rises into a bank that
 * frames the view; toward the cameras (x = -3 m) it is cut off like a diorama, so that the
 * profile of the path reads against the cut face. */
#include <math.h>
#include <stdlib.h>

#include "demo.h"
#include "gl.h"

#define DEG (3.14159265f / 180.0f)
#define STEP (DEMO_TERRAIN_PERIOD / DEMO_TERRAIN_SAMPLES)
#define X_NEAR -300.0f /* the cut edge toward the cameras: the path's profile shows there */
#define X_FAR 900.0f
#define SKIRT 250.0f   /* how deep the cut face goes */

/* (z in cm, slope in degrees); the last point closes the period. */
static const float profile[][2] = {
    {0, 0},      {300, 0},     {500, 10},    {800, 10},   {1000, 20}, {1200, 20}, {1400, 28},
    {1650, 28},  {1800, 0},    {2100, 0},    {2300, -10}, {4400, -10}, {4600, 0}, {4800, 0},
};

static float profile_slope(float z) {
    int n = (int)(sizeof profile / sizeof profile[0]);
    for (int i = 0; i + 1 < n; i++) {
        if (z <= profile[i + 1][0]) {
            float t = (z - profile[i][0]) / (profile[i + 1][0] - profile[i][0]);
            t = t * t * (3 - 2 * t); /* smoothstep: no kink at the key points */
            return profile[i][1] + (profile[i + 1][1] - profile[i][1]) * t;
        }
    }
    return 0;
}

static float bank(float x, float z) {
    float a = fabsf(x);
    if (a < 200) return 0;
    float t = fminf((a - 200) / 500, 1);
    float wave = 2 * 3.14159265f * z / DEMO_TERRAIN_PERIOD;
    return t * t * (140 + 70 * sinf(3 * wave + 0.004f * x) + 40 * sinf(7 * wave));
}

int demo_terrain_create(int with_mesh, demo_terrain *out) {
    *out = (demo_terrain){0};
    /* Integrate tan(slope); scale the descent (negative slopes) so the loop closes. */
    double up = 0, down = 0;
    for (int i = 0; i < DEMO_TERRAIN_SAMPLES; i++) {
        float t = tanf(profile_slope(((float)i + 0.5f) * STEP) * DEG) * STEP;
        if (t > 0) up += (double)t;
        else down -= (double)t;
    }
    float down_scale = down > 0 ? (float)(up / down) : 1;
    double h = 0;
    for (int i = 0; i <= DEMO_TERRAIN_SAMPLES; i++) {
        float s = profile_slope((float)i * STEP);
        if (s < 0) s = atanf(tanf(s * DEG) * down_scale) / DEG;
        out->slope[i] = s;
        out->height[i] = (float)h;
        if (i < DEMO_TERRAIN_SAMPLES) {
            float m = profile_slope(((float)i + 0.5f) * STEP);
            float t = tanf(m * DEG) * STEP;
            h += (double)(t < 0 ? t * down_scale : t);
        }
    }
    if (!with_mesh) return 1;

    /* One period as a grid: 40 cm across, 25 cm along; then the cut face. */
    const int nx = (int)((X_FAR - X_NEAR) / 40), nz = (int)(DEMO_TERRAIN_PERIOD / 25);
    size_t vcount = (size_t)(nx + 1) * (size_t)(nz + 1), icount = (size_t)nx * (size_t)nz * 6;
    float *v = malloc(vcount * 6 * sizeof *v);
    unsigned *idx = malloc(icount * sizeof *idx);
    if (!v || !idx) {
        free(v);
        free(idx);
        return 0;
    }
    for (int j = 0; j <= nz; j++) {
        for (int i = 0; i <= nx; i++) {
            float x = X_NEAR + 40.0f * (float)i, z = 25.0f * (float)j;
            float *p = v + ((size_t)j * (size_t)(nx + 1) + (size_t)i) * 6;
            vec3 n;
            demo_terrain_normal(out, x, z, n);
            p[0] = x, p[1] = demo_terrain_height(out, x, z), p[2] = z;
            p[3] = n[0], p[4] = n[1], p[5] = n[2];
        }
    }
    unsigned *q = idx;
    for (int j = 0; j < nz; j++) {
        for (int i = 0; i < nx; i++) {
            unsigned a = (unsigned)(j * (nx + 1) + i), b = a + 1, c = a + (unsigned)(nx + 1), d = c + 1;
            *q++ = a, *q++ = c, *q++ = b, *q++ = b, *q++ = c, *q++ = d;
        }
    }
    int ok = demo_mesh_create(v, (int)vcount, idx, (int)icount, &out->mesh);
    float *p = v; /* the cut face, two triangles per 25 cm facing -X (fewer floats than the grid) */
    for (int j = 0; j < nz; j++) {
        float za = 25.0f * (float)j, zb = za + 25;
        float ya = demo_terrain_height(out, X_NEAR, za), yb = demo_terrain_height(out, X_NEAR, zb);
        const float corner[6][3] = {{X_NEAR, ya, za}, {X_NEAR, yb, zb}, {X_NEAR, yb - SKIRT, zb},
                               {X_NEAR, ya, za}, {X_NEAR, yb - SKIRT, zb}, {X_NEAR, ya - SKIRT, za}};
        for (int k = 0; k < 6; k++, p += 6) p[0] = corner[k][0], p[1] = corner[k][1], p[2] = corner[k][2], p[3] = -1, p[4] = 0, p[5] = 0;
    }
    ok = ok && demo_mesh_create(v, nz * 6, NULL, 0, &out->skirt);
    free(v);
    free(idx);
    return ok;
}

void demo_terrain_destroy(demo_terrain *t) {
    demo_mesh_destroy(&t->mesh);
    demo_mesh_destroy(&t->skirt);
}

/* Linear interpolation in a periodic table. */
static float lookup(const float *table, float z) {
    float periods = floorf(z / DEMO_TERRAIN_PERIOD);
    float u = (z - periods * DEMO_TERRAIN_PERIOD) / STEP;
    int i = (int)u;
    if (i >= DEMO_TERRAIN_SAMPLES) i = DEMO_TERRAIN_SAMPLES - 1;
    if (i < 0) i = 0;
    float f = u - (float)i;
    return table[i] + (table[i + 1] - table[i]) * f;
}

float demo_terrain_height(const demo_terrain *t, float x, float z) {
    return lookup(t->height, z) + bank(x, z);
}

float demo_terrain_slope(const demo_terrain *t, float z) {
    return lookup(t->slope, z);
}

void demo_terrain_normal(const demo_terrain *t, float x, float z, vec3 out) {
    float dx = demo_terrain_height(t, x + 5, z) - demo_terrain_height(t, x - 5, z);
    float dz = demo_terrain_height(t, x, z + 5) - demo_terrain_height(t, x, z - 5);
    out[0] = -dx / 10, out[1] = 1, out[2] = -dz / 10;
    glm_vec3_normalize(out);
}

void demo_terrain_draw(const demo_terrain *t, const demo_shader *s, float z0, float z1) {
    static const float ground[3] = {0.46f, 0.52f, 0.42f}, soil[3] = {0.45f, 0.36f, 0.27f};
    for (float k = floorf(z0 / DEMO_TERRAIN_PERIOD); k * DEMO_TERRAIN_PERIOD <= z1; k += 1) {
        mat4 model;
        glm_translate_make(model, (vec3){0, 0, k * DEMO_TERRAIN_PERIOD});
        demo_shader_draw_setup(s, model, ground, DEMO_MODE_TERRAIN, 1);
        demo_mesh_draw(&t->mesh);
        demo_shader_draw_setup(s, model, soil, DEMO_MODE_LIT, 1);
        demo_mesh_draw(&t->skirt);
    }
}
