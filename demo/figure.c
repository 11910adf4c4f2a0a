/* figure.c - a skeleton drawn as solid limbs: each bone (parent joint to joint, and joint to
 * End Site) a capsule, a cylinder with a sphere on each end; the torso thicker, the head a
 * ball. Radii are in the data's units (cm) and scale with the bone for other skeletons. */
#include <ctype.h>
#include <math.h>
#include <string.h>

#include "demo.h"

static int name_has(const char *name, const char *word) {
    char lower[SW_NAME_MAX];
    size_t n = strlen(name);
    if (n >= sizeof lower) n = sizeof lower - 1;
    for (size_t i = 0; i < n; i++) lower[i] = (char)tolower((unsigned char)name[i]);
    lower[n] = '\0';
    return strstr(lower, word) != NULL;
}

static void add3(const float *a, const float *b, vec3 out) {
    out[0] = a[0] + b[0], out[1] = a[1] + b[1], out[2] = a[2] + b[2];
}

static void sphere(const demo_shader *s, const demo_shapes *shapes, vec3 c, float r, const float color[3]) {
    mat4 m;
    glm_translate_make(m, c);
    glm_scale_uni(m, r);
    demo_shader_draw_setup(s, m, color, DEMO_MODE_LIT, 1);
    demo_mesh_draw(&shapes->sphere);
}

static void capsule(const demo_shader *s, const demo_shapes *shapes, vec3 a, vec3 b, float r,
                    const float color[3]) {
    vec3 d;
    glm_vec3_sub(b, a, d);
    float len = glm_vec3_norm(d);
    sphere(s, shapes, a, r, color);
    sphere(s, shapes, b, r, color);
    if (len < 1e-4f) return;
    /* A basis whose y axis runs along the bone. */
    vec3 y, x, z, helper = {1, 0, 0};
    glm_vec3_scale(d, 1.0f / len, y);
    if (fabsf(y[0]) > 0.9f) glm_vec3_copy((vec3){0, 0, 1}, helper);
    glm_vec3_cross(helper, y, z);
    glm_vec3_normalize(z);
    glm_vec3_cross(y, z, x);
    mat4 m = {{x[0] * r, x[1] * r, x[2] * r, 0},
              {d[0], d[1], d[2], 0},
              {z[0] * r, z[1] * r, z[2] * r, 0},
              {a[0], a[1], a[2], 1}};
    demo_shader_draw_setup(s, m, color, DEMO_MODE_LIT, 1);
    demo_mesh_draw(&shapes->cylinder);
}

void demo_figure_draw(const demo_shader *s, const demo_shapes *shapes, const sw_skeleton *skeleton,
                      const sw_joint_world *world, const vec3 at, const float base_color[3]) {
    for (int j = 0; j < skeleton->joint_count; j++) {
        const sw_joint *joint = &skeleton->joints[j];
        /* The left limbs a shade darker, so that the legs read apart from the side. */
        int left = name_has(joint->name, "left") || (joint->name[0] == 'l' && isupper((unsigned char)joint->name[1]));
        float color[3];
        for (int k = 0; k < 3; k++) color[k] = base_color[k] * (left ? 0.68f : 1.0f);
        vec3 p, e;
        add3(world[j].position, at, p);
        add3(world[j].end_site, at, e);
        if (joint->parent >= 0) {
            vec3 q;
            add3(world[joint->parent].position, at, q);
            float len = glm_vec3_distance(p, q);
            const char *parent_name = skeleton->joints[joint->parent].name;
            int torso = name_has(parent_name, "spine") || name_has(parent_name, "chest") ||
                        name_has(parent_name, "hips") || name_has(parent_name, "thorax");
            float r = torso && !name_has(joint->name, "leg") ? 6.5f : fminf(fmaxf(0.11f * len, 2.6f), 5.0f);
            capsule(s, shapes, q, p, r, color);
        }
        if (joint->has_end_site) {
            if (name_has(joint->name, "head")) {
                vec3 c;
                glm_vec3_lerp(p, e, 0.5f, c);
                sphere(s, shapes, c, 0.5f * glm_vec3_distance(p, e) + 1.5f, color);
            } else {
                capsule(s, shapes, p, e, fminf(fmaxf(0.11f * glm_vec3_distance(p, e), 2.4f), 4.0f), color);
            }
        }
    }
}
