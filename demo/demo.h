/*
 * demo.h - the pieces shared by the window demo (demo.c, GLFW) and the headless renderer
 * (render.c, OSMesa): one file per idea.
 *
 *   shader.c   the one GLSL program (lit limbs, gridded terrain, flat text), core or compat
 *   mesh.c     vertex buffers and the unit shapes limbs are made of (cylinder, sphere, box)
 *   terrain.c  the hilly path: height, slope along the walking direction, its mesh
 *   walker.c   a person's level walk, a runtime character playing it, joint world positions
 *   figure.c   a skeleton drawn as solid capsules
 *   scene.c    two walkers (level in yellow, slope-adapted in cyan) on the terrain
 *   text.c     the on-screen text (stb_easy_font)
 *   png.c      writing (and reading, for the test) RGBA PNGs with libpng
 *
 * The GL headers stay inside the .c files: the renderer includes <GL/osmesa.h> (whose gl.h
 * clashes with glcorearb.h), so GL objects appear here as unsigned ints.
 * Units are the data's (centimetres for the built-in generator), Y up, walking toward +Z.
 */
#ifndef SW_DEMO_H
#define SW_DEMO_H

#include <cglm/cglm.h>

#include "slopewalk/slopewalk.h"
#include "slopewalk/slopewalk_offline.h"

/* --- shader.c --------------------------------------------------------------------------- */
typedef enum demo_mode { DEMO_MODE_LIT = 0, DEMO_MODE_TERRAIN = 1, DEMO_MODE_FLAT = 2 } demo_mode;

typedef struct demo_shader {
    unsigned program;
    int u_view_proj, u_model, u_color, u_alpha, u_mode, u_light;
} demo_shader;

/* core: 1 for a 3.3 core context (GLSL 330), 0 for a compatibility one (GLSL 120).
 * Returns 0 and prints the compiler's log on failure. */
int demo_shader_create(int core, demo_shader *out);
void demo_shader_destroy(demo_shader *s);
void demo_shader_use(const demo_shader *s, mat4 view_proj);
void demo_shader_draw_setup(const demo_shader *s, mat4 model, const float color[3], demo_mode mode,
                            float alpha);

/* --- mesh.c ----------------------------------------------------------------------------- */
/* Vertices are 6 floats: position, normal. */
typedef struct demo_mesh {
    unsigned vao, vbo, ibo;
    int count; /* vertices drawn (indices when ibo) */
} demo_mesh;

int demo_mesh_create(const float *vertices, int vertex_count, const unsigned *indices, int index_count,
                     demo_mesh *out);
void demo_mesh_destroy(demo_mesh *m);
void demo_mesh_draw(const demo_mesh *m);

typedef struct demo_shapes {
    demo_mesh cylinder; /* radius 1, from y = 0 to y = 1 (open) */
    demo_mesh sphere;   /* radius 1 */
    demo_mesh box;      /* [-0.5, 0.5]^3 */
} demo_shapes;
int demo_shapes_create(demo_shapes *out);
void demo_shapes_destroy(demo_shapes *s);

/* --- terrain.c -------------------------------------------------------------------------- */
#define DEMO_TERRAIN_PERIOD 4800.0f /* the profile repeats every 48 m along +Z */
#define DEMO_TERRAIN_SAMPLES 960    /* 5 cm per sample */

typedef struct demo_terrain {
    float height[DEMO_TERRAIN_SAMPLES + 1]; /* H(z) along the path, one period */
    float slope[DEMO_TERRAIN_SAMPLES + 1];  /* its slope in degrees (uphill > 0) */
    demo_mesh mesh;                         /* one period, x in [-300, 900] */
    demo_mesh skirt;                        /* its cut face at x = -300, toward the cameras */
} demo_terrain;

/* Builds the profile: level stretches, climbs of 10, 20 and 28 degrees, a long descent that
 * closes the loop. with_mesh: also build the GL mesh (needs a current context). */
int demo_terrain_create(int with_mesh, demo_terrain *out);
void demo_terrain_destroy(demo_terrain *t);
float demo_terrain_height(const demo_terrain *t, float x, float z);
/* The gradient along the walking direction (+Z) at z, in degrees. */
float demo_terrain_slope(const demo_terrain *t, float z);
/* The ground's unit normal at (x, z), from the height's differences 5 cm either way. */
void demo_terrain_normal(const demo_terrain *t, float x, float z, vec3 out);
/* Draws the periods that overlap [z0, z1]. */
void demo_terrain_draw(const demo_terrain *t, const demo_shader *s, float z0, float z1);

/* --- walker.c --------------------------------------------------------------------------- */
/* A person: a level-walk BVH, its prepared cycle, and its skeleton for forward kinematics. */
typedef struct demo_person {
    char name[64];
    sw_bvh bvh;
    sw_level_cycle cycle;
    double root_scale;  /* the model's leg length over this person's (root travel is scaled) */
    int root_pos[3];    /* the root's position channels */
    int feet[2];        /* the right and left foot joints */
    sw_model *own_model; /* the model retargeted onto this person's skeleton when it is not the
                            model's (NULL otherwise); the walkers play it instead */
} demo_person;

/* Prints a message naming the file on failure. A walk on another humanoid skeleton than the
 * model's gets the model retargeted onto it (slopewalk/offline/retarget.h). */
sw_result demo_person_load(const sw_model *model, const char *path, demo_person *out);
void demo_person_free(demo_person *p);

typedef struct demo_walker {
    sw_character *ch;
    const demo_person *person;
    float *pose;           /* C channels from the runtime */
    double *frame;         /* the same, root back on the person's scale, for FK */
    sw_joint_world *world; /* joint_count placements, treadmill-like (root near the origin) */
    float *rotations;      /* joint_count x 4: the quaternion pose the foot IK works on */
    sw_foot_ik_result feet; /* the last frame's foot IK (where to sample the ground next) */
    int planted;           /* 1: the last update ran the foot IK */
} demo_walker;

typedef struct demo_walker_options {
    float smoothing_time; /* seconds; 0: none */
    int limits;
    float start_phase, start_slope;
} demo_walker_options;

/* The ground under a walker, for its foot IK: the character's origin in the world and the
 * terrain (NULL: a plane of the given slope through the origin). */
typedef struct demo_ground {
    const demo_terrain *terrain;
    float slope;      /* for the plane, degrees */
    vec3 origin;      /* the walker's place: under its root, on the ground */
} demo_ground;

sw_result demo_walker_create(const sw_model *model, const demo_person *person, const demo_walker_options *o,
                             demo_walker *out);
void demo_walker_destroy(demo_walker *w);
/* Advances the runtime by dt on this slope and runs FK on the new pose. With ground (not
 * NULL) the feet are planted on it by the runtime's foot IK first; world stays relative to the
 * ground's origin either way. */
void demo_walker_update(demo_walker *w, float dt, float slope, const demo_ground *ground);
void demo_walker_state(const demo_walker *w, sw_character_state *out);
/* How far the pose's lowest point (End Sites included) lies above a plane of this gradient
 * (tan of the slope, rising toward +Z) through the origin below the root; negative: below. */
float demo_walker_lowest(const demo_walker *w, float tan_slope);

/* --- figure.c --------------------------------------------------------------------------- */
/* Draws a skeleton's bones as capsules, moved by `at`, lit, in `color` (left limbs darker). */
void demo_figure_draw(const demo_shader *s, const demo_shapes *shapes, const sw_skeleton *skeleton,
                      const sw_joint_world *world, const vec3 at, const float color[3]);

/* --- scene.c ---------------------------------------------------------------------------- */
extern const float demo_yellow[3], demo_cyan[3];

typedef struct demo_scene {
    const sw_model *model;
    const demo_terrain *terrain;
    const demo_person *person;
    demo_walker level, slope; /* yellow: the unmodified level walk; cyan: slope-adapted */
    float z;                  /* distance along the path, both walkers */
    float lane;               /* half the distance between them (x) */
    float slope_in;           /* what the cyan walker was given this frame */
    int manual;               /* 1: slope_in is manual_slope, not the terrain's */
    float manual_slope;
    int smoothing, limits;
    int ik;                   /* 1: both walkers stand on their feet by the foot IK */
} demo_scene;

sw_result demo_scene_create(const sw_model *model, const demo_terrain *terrain, const demo_person *person,
                            int smoothing, int limits, demo_scene *out);
/* Rebinds both walkers (another person, smoothing or limits), keeping the phase. */
sw_result demo_scene_rebind(demo_scene *sc, const demo_person *person);
void demo_scene_destroy(demo_scene *sc);
void demo_scene_step(demo_scene *sc, float dt);
/* World position of a walker's root placement (terrain under it); which: 0 yellow, 1 cyan. */
void demo_scene_anchor(const demo_scene *sc, int which, vec3 out);
void demo_scene_draw(const demo_scene *sc, const demo_shader *s, const demo_shapes *shapes);

/* --- text.c ----------------------------------------------------------------------------- */
typedef struct demo_text {
    demo_mesh mesh;
    float *vertices; /* scratch, capacity vertices */
    int capacity;
    void *quads;     /* stb_easy_font's output */
    int quad_bytes;
} demo_text;

int demo_text_create(demo_text *out);
void demo_text_destroy(demo_text *t);
/* Draws text (newlines allowed) at pixel (x, y) from the top left, `scale` pixels per font
 * unit, over a translucent dark panel when panel != 0. Blending is switched on and off here. */
void demo_text_draw(demo_text *t, const demo_shader *s, int fb_width, int fb_height, float x, float y,
                    float scale, const float color[3], int panel, const char *text);

/* --- png.c ------------------------------------------------------------------------------ */
/* rgba: width x height x 4 bytes, rows bottom-up (as glReadPixels gives them). Returns 1 on
 * success; prints a message on failure. */
int demo_png_write(const char *path, const unsigned char *rgba, int width, int height);
/* Reads a PNG as RGBA, rows top-down; *out is malloc'ed. Returns 1 on success. */
int demo_png_read(const char *path, unsigned char **out, int *width, int *height);

/* --- the renderer's images (render.c; the test checks these) ---------------------------- */
#define DEMO_FIG_WIDTH 1680
#define DEMO_FIG_HEIGHT 560
#define DEMO_FIG_COUNT 7 /* level, then 5, 10, 15, 20, 25, 30 degrees */
#define DEMO_SHEET_COLUMNS 4
#define DEMO_SHEET_ROWS 3
#define DEMO_SHEET_TILE_WIDTH 480
#define DEMO_SHEET_TILE_HEIGHT 320
#define DEMO_FEET_COLUMNS 2 /* the close-up of the feet at 20 degrees: phases across ... */
#define DEMO_FEET_ROWS 2    /* ... without the foot IK (top), with it (bottom) */
#define DEMO_FEET_TILE_WIDTH 840
#define DEMO_FEET_TILE_HEIGHT 315
#define DEMO_FEET_SLOPE 20.0f

#endif /* SW_DEMO_H */
