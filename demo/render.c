/* slopewalk-render - the demo's scene drawn offscreen with OSMesa (no X, no GLFW) to PNG:
 *   slopes-in-set.png, slopes-out-of-set.png   the paper's Fig. 12 / 13: one frame of the level
 *       walk (yellow) beside the walks synthesized at 5 ... 30 degrees (cyan), same phase, side view
 *   hills-contact-sheet.png                    frames of both walkers over the hilly terrain
 *   frames/frame_NNNN.png (--video N)          numbered frames for ffmpeg
 * Everything is drawn at twice the size and averaged down (supersampling). */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <GL/osmesa.h>

#include "demo.h"

#define SS 2 /* supersampling factor */

typedef struct renderer {
    OSMesaContext ctx;
    unsigned char *big, *small; /* the context's buffer (SS x SS larger) and the output */
    int core;
    demo_shader shader;
    demo_shapes shapes;
    demo_text text;
    demo_terrain terrain;
} renderer;

static void usage(FILE *out) {
    fprintf(out, "usage: slopewalk-render [options]\n\n"
                 "Draws the demo's scene offscreen (OSMesa) into PNGs: the level walk beside the walks at\n"
                 "5..30 degrees for an in-set and an out-of-set person, and a contact sheet over hills.\n\n"
                 "  --model FILE    the fitted model               default build/default.swm\n"
                 "  --walk FILE     an in-set person's level walk  default build/default-set/p1_0.bvh\n"
                 "  --other FILE    an out-of-set person's walk    default build/default-set/x1_0.bvh\n"
                 "  --any FILE      also a level walk on another skeleton (CMU, Mixamo, ...) at 0, 10, 20\n"
                 "                  and 30 deg through the model retargeted onto it, at the right-foot\n"
                 "                  contact: slopes-other-skeleton.png\n"
                 "  -o DIR          where the PNGs go              default .\n"
                 "  --phase P       the phase of the figures, [0, 1) default 0.75\n"
                 "  --video N       also write N numbered frames (30 fps) into DIR/frames\n"
                 "  --compat        use a compatibility context (GLSL 120), as without core 3.3\n"
                 "  --help          this text\n");
}

static int begin(renderer *r, int width, int height) {
    if (!OSMesaMakeCurrent(r->ctx, r->big, GL_UNSIGNED_BYTE, width * SS, height * SS)) {
        fprintf(stderr, "slopewalk-render: OSMesaMakeCurrent failed\n");
        return 0;
    }
    glViewport(0, 0, width * SS, height * SS);
    glClearColor(0.13f, 0.15f, 0.19f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    return 1;
}

/* Averages SS x SS blocks of the big buffer into the output and writes it. */
static int finish(renderer *r, int width, int height, const char *path) {
    glFinish();
    for (int y = 0; y < height; y++)
        for (int x = 0; x < width; x++)
            for (int c = 0; c < 4; c++) {
                int sum = 0;
                for (int j = 0; j < SS; j++)
                    for (int i = 0; i < SS; i++) sum += r->big[(((size_t)(y * SS + j) * (size_t)(width * SS)) + (size_t)(x * SS + i)) * 4 + (size_t)c];
                r->small[((size_t)y * (size_t)width + (size_t)x) * 4 + (size_t)c] = (unsigned char)(sum / (SS * SS));
            }
    if (!demo_png_write(path, r->small, width, height)) return 0;
    printf("wrote %s (%d x %d)\n", path, width, height);
    return 1;
}

static const float fig_slopes[DEMO_FIG_COUNT] = {0, 5, 10, 15, 20, 25, 30};
static const float fig_slopes_other[4] = {0, 10, 20, 30};

/* Fig. 12 / 13: `count` figures at one phase, side view (camera on -X, walking to the right),
 * the first at slopes[0] (level) in yellow. The image is as wide as the figures need, at the
 * scale of the seven-figure one. */
static int slopes_figure(renderer *r, const sw_model *model, const demo_person *person, float phase, const float *slopes,
                         int count, const char *title, const char *path) {
    const int w = DEMO_FIG_WIDTH * count / DEMO_FIG_COUNT, h = DEMO_FIG_HEIGHT;
    const float spacing = 125;
    if (!begin(r, w, h)) return 0;
    float z0 = -0.68f * spacing, z1 = ((float)count - 1 + 0.68f) * spacing;
    float yr = (z1 - z0) * (float)h / (float)w, y0 = -0.27f * yr;
    mat4 view, proj, vp;
    glm_lookat((vec3){-1000, 0, 0}, (vec3){0, 0, 0}, (vec3){0, 1, 0}, view);
    glm_ortho(z0, z1, y0, y0 + yr, 1, 2000, proj);
    glm_mat4_mul(proj, view, vp);
    demo_shader_use(&r->shader, vp);
    char label[DEMO_FIG_COUNT][64];
    for (int i = 0; i < count; i++) {
        demo_walker wk;
        demo_walker_options o = {0, 1, phase, slopes[i]};
        if (demo_walker_create(model, person, &o, &wk) != SW_OK) return 0;
        sw_character_state st;
        demo_walker_state(&wk, &st);
        /* The ground: a ramp at the figure's slope through its lowest foot point. */
        const sw_joint_world *root = &wk.world[0];
        float rad = slopes[i] * 3.14159265f / 180.0f, lowest = demo_walker_lowest(&wk, tanf(rad));
        vec3 at = {0, -lowest, (float)i * spacing};
        mat4 m;
        glm_translate_make(m, (vec3){0, -3.0f / cosf(rad), at[2] + root->position[2]});
        glm_rotate_x(m, -rad, m);
        glm_scale(m, (vec3){70, 6, 118});
        const float ramp[3] = {0.50f, 0.52f, 0.56f};
        demo_shader_draw_setup(&r->shader, m, ramp, DEMO_MODE_TERRAIN, 1);
        demo_mesh_draw(&r->shapes.box);
        demo_figure_draw(&r->shader, &r->shapes, &person->bvh.skeleton, wk.world, at, i ? demo_cyan : demo_yellow);
        if (i == 0) snprintf(label[i], sizeof label[i], "level\ncycle %.2f s", (double)st.cycle_duration);
        else snprintf(label[i], sizeof label[i], "%g deg\ncycle %.2f s", (double)slopes[i], (double)st.cycle_duration);
        demo_walker_destroy(&wk);
    }
    const float white[3] = {0.92f, 0.93f, 0.95f};
    for (int i = 0; i < count; i++) {
        float px = ((float)i * spacing - z0) / (z1 - z0) * (float)(w * SS);
        demo_text_draw(&r->text, &r->shader, w * SS, h * SS, px - 34 * SS, (float)(h * SS) - 44 * SS, 2.0f * SS,
                       i ? demo_cyan : demo_yellow, 0, label[i]);
    }
    demo_text_draw(&r->text, &r->shader, w * SS, h * SS, 14 * SS, 12 * SS, 2.0f * SS, white, 0, title);
    return finish(r, w, h, path);
}

/* The close-up of the feet on a 20-degree plane (the plane the runtime stands the pose on,
 * through the character's origin), side view: two phases of the cycle across, the walk as
 * the method makes it above, with the foot IK below. Each walker plays from a little over half
 * a cycle before the phase shown, so the IK's hold on a standing foot is the one it built. */
static int feet_figure(renderer *r, const sw_model *model, const demo_person *person, const char *path) {
    const int tw = DEMO_FEET_TILE_WIDTH, th = DEMO_FEET_TILE_HEIGHT;
    const int w = tw * DEMO_FEET_COLUMNS, h = th * DEMO_FEET_ROWS;
    const float phases[DEMO_FEET_COLUMNS] = {0.1f, 0.35f}, slope = DEMO_FEET_SLOPE;
    const float rad = slope * 3.14159265f / 180.0f, dt = 1.0f / 120.0f;
    const float white[3] = {0.95f, 0.96f, 0.97f}, ramp[3] = {0.50f, 0.52f, 0.56f};
    if (!begin(r, w, h)) return 0;
    for (int row = 0; row < DEMO_FEET_ROWS; row++)
        for (int col = 0; col < DEMO_FEET_COLUMNS; col++) {
            demo_walker wk;
            float start = phases[col] - 0.6f;
            demo_walker_options o = {0, 0, start - floorf(start), slope};
            if (demo_walker_create(model, person, &o, &wk) != SW_OK) return 0;
            demo_ground plane = {NULL, slope, {0, 0, 0}};
            sw_character_state st;
            demo_walker_state(&wk, &st);
            int frames = (int)lroundf(0.6f * st.cycle_duration / dt);
            for (int f = 0; f < frames; f++) {
                float step[3];
                sw_character_root_motion(wk.ch, step);
                for (int k = 0; k < 3; k++) plane.origin[k] += step[k] / (float)person->root_scale;
                demo_walker_update(&wk, dt, slope, row ? &plane : NULL);
            }
            int x = col * tw, y = h - (row + 1) * th;
            glViewport(x * SS, y * SS, tw * SS, th * SS);
            glScissor(x * SS, y * SS, tw * SS, th * SS);
            glEnable(GL_SCISSOR_TEST);
            glClearColor(0.55f, 0.66f, 0.78f, 1);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            /* knee down: 160 cm along the ground around the root, 60 cm up from below the ground */
            float zc = plane.origin[2] + wk.world[0].position[2], yc = plane.origin[1] + (zc - plane.origin[2]) * tanf(rad);
            mat4 view, proj, vp, m;
            glm_lookat((vec3){-1000, yc, zc}, (vec3){0, yc, zc}, (vec3){0, 1, 0}, view);
            glm_ortho(-80, 80, -12, 48, 1, 2000, proj);
            glm_mat4_mul(proj, view, vp);
            demo_shader_use(&r->shader, vp);
            glm_translate_make(m, (vec3){0, yc - 3.0f / cosf(rad), zc});
            glm_rotate_x(m, -rad, m);
            glm_scale(m, (vec3){70, 6, 300});
            demo_shader_draw_setup(&r->shader, m, ramp, DEMO_MODE_TERRAIN, 1);
            demo_mesh_draw(&r->shapes.box);
            demo_figure_draw(&r->shader, &r->shapes, &person->bvh.skeleton, wk.world, plane.origin,
                             row ? demo_cyan : demo_yellow);
            glDisable(GL_SCISSOR_TEST);
            glViewport(0, 0, w * SS, h * SS);
            char label[96];
            snprintf(label, sizeof label, "%s, phase %.2f", row ? "foot IK on" : "no foot IK", (double)phases[col]);
            demo_text_draw(&r->text, &r->shader, w * SS, h * SS, (float)(x + 10) * SS, (float)(h - y - th + 10) * SS,
                           1.8f * SS, white, 1, label);
            demo_walker_destroy(&wk);
        }
    char title[160];
    snprintf(title, sizeof title, "%s at %g deg: the walk as the method makes it (top), its feet planted by the IK (bottom)",
             person->name, (double)slope);
    demo_text_draw(&r->text, &r->shader, w * SS, h * SS, 10 * SS, (float)(h - 28) * SS, 1.8f * SS, white, 1, title);
    return finish(r, w, h, path);
}

/* A perspective view that follows the walkers from their left side, a little ahead. */
static void follow_camera(const demo_scene *sc, float aspect, mat4 out) {
    vec3 a, b, target, eye;
    demo_scene_anchor(sc, 0, a);
    demo_scene_anchor(sc, 1, b);
    glm_vec3_lerp(a, b, 0.5f, target);
    target[1] += 85;
    glm_vec3_add(target, (vec3){-420, 60, 280}, eye);
    mat4 view, proj;
    glm_lookat(eye, target, (vec3){0, 1, 0}, view);
    glm_perspective(glm_rad(38), aspect, 10, 8000, proj);
    glm_mat4_mul(proj, view, out);
}

static void draw_scene_at(renderer *r, const demo_scene *sc, int x, int y, int w, int h) {
    mat4 vp;
    glViewport(x * SS, y * SS, w * SS, h * SS);
    glScissor(x * SS, y * SS, w * SS, h * SS);
    glEnable(GL_SCISSOR_TEST);
    glClearColor(0.55f, 0.66f, 0.78f, 1); /* sky */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    follow_camera(sc, (float)w / (float)h, vp);
    demo_shader_use(&r->shader, vp);
    demo_scene_draw(sc, &r->shader, &r->shapes);
    glDisable(GL_SCISSOR_TEST);
}

static void scene_label(const demo_scene *sc, float t, char *buf, size_t size) {
    sw_character_state st;
    demo_walker_state(&sc->slope, &st);
    snprintf(buf, size, "t %.1f s   slope %.1f deg   feet %s\ncycle %.2f s   phase %.2f", (double)t,
             (double)sc->slope_in, sc->ik ? "IK" : "no IK", (double)st.cycle_duration, (double)st.phase);
}

static int contact_sheet(renderer *r, demo_scene *sc, const char *path) {
    const int tw = DEMO_SHEET_TILE_WIDTH, th = DEMO_SHEET_TILE_HEIGHT;
    const int w = tw * DEMO_SHEET_COLUMNS, h = th * DEMO_SHEET_ROWS, tiles = DEMO_SHEET_COLUMNS * DEMO_SHEET_ROWS;
    const float dt = 1.0f / 60, every = 1.5f;
    const float white[3] = {0.95f, 0.96f, 0.97f};
    if (!begin(r, w, h)) return 0;
    float t = 0;
    for (int k = 0; k < tiles; k++) {
        for (; t < (float)k * every - 1e-4f; t += dt) demo_scene_step(sc, dt);
        int col = k % DEMO_SHEET_COLUMNS, row = k / DEMO_SHEET_COLUMNS;
        int x = col * tw, y = h - (row + 1) * th; /* GL's origin is the bottom left */
        draw_scene_at(r, sc, x + 1, y + 1, tw - 2, th - 2);
        char label[128];
        scene_label(sc, t, label, sizeof label);
        glViewport(0, 0, w * SS, h * SS);
        demo_text_draw(&r->text, &r->shader, w * SS, h * SS, (float)(x + 10) * SS, (float)(h - y - th + 10) * SS,
                       1.6f * SS, white, 1, label);
    }
    return finish(r, w, h, path);
}

static int video(renderer *r, demo_scene *sc, int frames, const char *dir) {
    const int w = 960, h = 540;
    const float white[3] = {0.95f, 0.96f, 0.97f};
    char path[1024], label[128];
    snprintf(path, sizeof path, "%s/frames", dir);
    mkdir(path, 0777);
    for (int f = 0; f < frames; f++) {
        if (!begin(r, w, h)) return 0;
        draw_scene_at(r, sc, 0, 0, w, h);
        scene_label(sc, (float)f / 30, label, sizeof label);
        glViewport(0, 0, w * SS, h * SS);
        demo_text_draw(&r->text, &r->shader, w * SS, h * SS, 12 * SS, 12 * SS, 2.0f * SS, white, 1, label);
        snprintf(path, sizeof path, "%s/frames/frame_%04d.png", dir, f);
        if (!finish(r, w, h, path)) return 0;
        for (int s = 0; s < 2; s++) demo_scene_step(sc, 1.0f / 60);
    }
    printf("make a video: ffmpeg -framerate 30 -i %s/frames/frame_%%04d.png -pix_fmt yuv420p walk.mp4\n", dir);
    return 1;
}

static OSMesaContext create_context(int want_core, int *core) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    OSMesaContext ctx = want_core ? OSMesaCreateContextAttribs(attribs, NULL) : NULL;
    *core = ctx != NULL;
    if (!ctx) ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL); /* a compatibility context */
    return ctx;
}

/* The command line; defaults are the main job's outputs. */
typedef struct render_args {
    const char *model_path, *walk_path, *other_path, *dir, *any_path;
    float phase;
    int frames, want_core;
} render_args;

/* Returns -1 to go on, else the exit status (help shown, or a bad option reported). */
static int parse_args(int argc, char **argv, render_args *out) {
    *out = (render_args){"build/default.swm", "build/default-set/p1_0.bvh", "build/default-set/x1_0.bvh", ".", NULL,
                         0.75f, 0, 1};
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage(stdout);
            return 0;
        } else if (v && strcmp(a, "--model") == 0) out->model_path = argv[++i];
        else if (v && strcmp(a, "--walk") == 0) out->walk_path = argv[++i];
        else if (v && strcmp(a, "--other") == 0) out->other_path = argv[++i];
        else if (v && strcmp(a, "--any") == 0) out->any_path = argv[++i];
        else if (v && strcmp(a, "-o") == 0) out->dir = argv[++i];
        else if (v && strcmp(a, "--phase") == 0) out->phase = strtof(argv[++i], NULL);
        else if (v && strcmp(a, "--video") == 0) out->frames = atoi(argv[++i]);
        else if (strcmp(a, "--compat") == 0) out->want_core = 0;
        else {
            fprintf(stderr, "slopewalk-render: unknown option or missing value '%s'\n", a);
            usage(stderr);
            return 2;
        }
    }
    if (!(out->phase >= 0 && out->phase < 1) || out->frames < 0 || out->frames > 100000) {
        fprintf(stderr, "slopewalk-render: --phase takes [0, 1), --video 0..100000\n");
        return 2;
    }
    return -1;
}

/* The pixel buffers, the OSMesa context and what is drawn; 0 (with a message) when any is
 * missing. */
static int renderer_create(renderer *r, int want_core) {
    size_t pixels = (size_t)DEMO_SHEET_TILE_WIDTH * DEMO_SHEET_COLUMNS * DEMO_SHEET_TILE_HEIGHT * DEMO_SHEET_ROWS;
    r->big = malloc(pixels * 4 * SS * SS);
    r->small = malloc(pixels * 4);
    r->ctx = create_context(want_core, &r->core);
    int ok = r->big && r->small && r->ctx && begin(r, 64, 64);
    ok = ok && demo_shader_create(r->core, &r->shader) && demo_shapes_create(&r->shapes) &&
         demo_text_create(&r->text) && demo_terrain_create(1, &r->terrain);
    if (!ok) fprintf(stderr, "slopewalk-render: cannot set up OSMesa and the scene\n");
    else fprintf(stderr, "slopewalk-render: %s context, %s\n", r->core ? "core 3.3" : "compatibility",
                 (const char *)glGetString(GL_RENDERER));
    return ok;
}

static void renderer_destroy(renderer *r) {
    if (r->ctx) {
        demo_terrain_destroy(&r->terrain);
        demo_text_destroy(&r->text);
        demo_shapes_destroy(&r->shapes);
        demo_shader_destroy(&r->shader);
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0); /* unbind first, or the framebuffer outlives the context */
        OSMesaDestroyContext(r->ctx);
    }
    free(r->big);
    free(r->small);
}

/* The figure of a walk on another skeleton, through the model retargeted onto it. */
static int other_skeleton_figure(renderer *r, const sw_model *model, const render_args *args) {
    demo_person any;
    if (demo_person_load(model, args->any_path, &any) != SW_OK) return 0;
    char path[1024], title[256];
    snprintf(path, sizeof path, "%s/slopes-other-skeleton.png", args->dir);
    snprintf(title, sizeof title, "%s (%d joints): level walk (yellow), at 10-30 deg (cyan), model retargeted", any.name,
             any.bvh.skeleton.joint_count);
    int ok = slopes_figure(r, model, &any, 0.0f, fig_slopes_other, 4, title, path); /* at the right-foot contact */
    demo_person_free(&any);
    return ok;
}

/* The images: both people's slope figures, the contact sheet over the hills and, when asked,
 * the video frames (starting from the beginning of the path again). */
static int render_all(renderer *r, const sw_model *model, const demo_person *in_set, const demo_person *out_of_set,
                      const render_args *args) {
    char path[1024], title[256];
    snprintf(path, sizeof path, "%s/slopes-in-set.png", args->dir);
    snprintf(title, sizeof title, "%s (in the fitted set): level walk (yellow), synthesized at 5-30 deg (cyan)",
             in_set->name);
    int ok = slopes_figure(r, model, in_set, args->phase, fig_slopes, DEMO_FIG_COUNT, title, path);
    snprintf(path, sizeof path, "%s/slopes-out-of-set.png", args->dir);
    snprintf(title, sizeof title, "%s (not in the fitted set): level walk (yellow), synthesized at 5-30 deg (cyan)",
             out_of_set->name);
    ok = ok && slopes_figure(r, model, out_of_set, args->phase, fig_slopes, DEMO_FIG_COUNT, title, path);
    snprintf(path, sizeof path, "%s/feet-20deg.png", args->dir);
    ok = ok && feet_figure(r, model, in_set, path);
    demo_scene sc;
    if (ok && demo_scene_create(model, &r->terrain, in_set, 1, 1, &sc) == SW_OK) {
        snprintf(path, sizeof path, "%s/hills-contact-sheet.png", args->dir);
        ok = contact_sheet(r, &sc, path);
        demo_scene_destroy(&sc);
    } else ok = 0;
    if (ok && args->any_path) ok = other_skeleton_figure(r, model, args);
    if (ok && args->frames > 0) {
        ok = demo_scene_create(model, &r->terrain, in_set, 1, 1, &sc) == SW_OK;
        ok = ok && video(r, &sc, args->frames, args->dir);
        demo_scene_destroy(&sc);
    }
    return ok;
}

int main(int argc, char **argv) {
    render_args args;
    int status = parse_args(argc, argv, &args);
    if (status >= 0) return status;
    mkdir(args.dir, 0777);

    /* Initialise: the model, the two people, the GL context and what is drawn. */
    sw_model *model = NULL;
    sw_result res = sw_model_load_file(args.model_path, NULL, &model);
    if (res != SW_OK) {
        fprintf(stderr, "%s: cannot load the model: %s\n", args.model_path, sw_result_string(res));
        return 1;
    }
    demo_person in_set, out_of_set;
    if (demo_person_load(model, args.walk_path, &in_set) != SW_OK) {
        sw_model_destroy(model);
        return 1;
    }
    if (demo_person_load(model, args.other_path, &out_of_set) != SW_OK) {
        demo_person_free(&in_set);
        sw_model_destroy(model);
        return 1;
    }
    renderer r = {0};
    int ok = renderer_create(&r, args.want_core);

    /* The images. */
    ok = ok && render_all(&r, model, &in_set, &out_of_set, &args);

    /* Shut down. */
    renderer_destroy(&r);
    demo_person_free(&out_of_set);
    demo_person_free(&in_set);
    sw_model_destroy(model);
    return ok ? 0 : 1;
}
