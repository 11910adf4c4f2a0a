/* slopewalk-demo - two walkers over hills: the level walk (yellow) and the same walk adapted
 * by the runtime, every frame, to the terrain's slope under it (cyan).
 *
 * Mouse: drag to orbit, wheel to zoom. Keys: Space pause, N single step, [ ] playback speed,
 * Up/Down override the slope (T back to the terrain's), S smoothing, L limits, K the foot IK
 * on and off (both walkers stand on their own feet on the terrain, or are placed by their
 * root over it), P the other person (in the fitted set / not in it), Esc quit. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "demo.h"
#include "gl.h"

typedef struct app {
    float yaw, pitch, distance; /* the orbit camera around the walkers */
    double mouse_x, mouse_y;
    int dragging, paused, steps;
    float speed;
    demo_scene *scene;
    const demo_person *people[2];
    int person;
} app;

static void usage(FILE *out) {
    fprintf(out, "usage: slopewalk-demo [options]\n\n"
                 "  --model FILE    the fitted model                 default build/default.swm\n"
                 "  --walk FILE     a level walk (BVH, any humanoid skeleton) default build/default-set/p1_0.bvh\n"
                 "  --other FILE    a second person (P switches)     default build/default-set/x1_0.bvh\n"
                 "  --frames N      run N frames, then exit (for tests)\n"
                 "  --help          this text\n\n"
                 "mouse: drag to orbit, wheel to zoom\n"
                 "keys:  Space pause   N step   [ ] speed   Up/Down slope by hand   T terrain slope\n"
                 "       S smoothing   L limits   K foot IK   P other person   Esc quit\n");
}

static void on_key(GLFWwindow *win, int key, int scancode, int action, int mods) {
    (void)scancode, (void)mods;
    app *a = glfwGetWindowUserPointer(win);
    if (action == GLFW_RELEASE) return;
    demo_scene *sc = a->scene;
    switch (key) {
    case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(win, 1); break;
    case GLFW_KEY_SPACE: a->paused = !a->paused; break;
    case GLFW_KEY_N: a->steps++; break;
    case GLFW_KEY_LEFT_BRACKET: a->speed = a->speed > 0.125f ? a->speed * 0.5f : a->speed; break;
    case GLFW_KEY_RIGHT_BRACKET: a->speed = a->speed < 4 ? a->speed * 2 : a->speed; break;
    case GLFW_KEY_UP:
    case GLFW_KEY_DOWN:
        if (!sc->manual) sc->manual_slope = (float)(int)sc->slope_in;
        sc->manual = 1;
        sc->manual_slope += key == GLFW_KEY_UP ? 1.0f : -1.0f;
        break;
    case GLFW_KEY_T: sc->manual = 0; break;
    case GLFW_KEY_K: sc->ik = !sc->ik; break;
    case GLFW_KEY_S:
    case GLFW_KEY_L:
    case GLFW_KEY_P:
        if (key == GLFW_KEY_S) sc->smoothing = !sc->smoothing;
        if (key == GLFW_KEY_L) sc->limits = !sc->limits;
        if (key == GLFW_KEY_P && a->people[1]) a->person = !a->person;
        if (demo_scene_rebind(sc, a->people[a->person]) != SW_OK) glfwSetWindowShouldClose(win, 1);
        break;
    default: break;
    }
}

static void on_button(GLFWwindow *win, int button, int action, int mods) {
    (void)mods;
    app *a = glfwGetWindowUserPointer(win);
    if (button == GLFW_MOUSE_BUTTON_LEFT) a->dragging = action == GLFW_PRESS;
    glfwGetCursorPos(win, &a->mouse_x, &a->mouse_y);
}

static void on_cursor(GLFWwindow *win, double x, double y) {
    app *a = glfwGetWindowUserPointer(win);
    if (a->dragging) {
        a->yaw += (float)(x - a->mouse_x) * 0.3f;
        a->pitch += (float)(y - a->mouse_y) * 0.3f;
        a->pitch = glm_clamp(a->pitch, -5.0f, 80.0f);
    }
    a->mouse_x = x, a->mouse_y = y;
}

static void on_scroll(GLFWwindow *win, double dx, double dy) {
    (void)dx;
    app *a = glfwGetWindowUserPointer(win);
    a->distance = glm_clamp(a->distance * (dy > 0 ? 0.9f : 1.1f), 150.0f, 3000.0f);
}

static void camera(const app *a, float aspect, mat4 out) {
    vec3 p0, p1, target, eye;
    demo_scene_anchor(a->scene, 0, p0);
    demo_scene_anchor(a->scene, 1, p1);
    glm_vec3_lerp(p0, p1, 0.5f, target);
    target[1] += 85;
    float yaw = glm_rad(a->yaw), pitch = glm_rad(a->pitch);
    eye[0] = target[0] - a->distance * cosf(pitch) * cosf(yaw);
    eye[1] = target[1] + a->distance * sinf(pitch);
    eye[2] = target[2] + a->distance * cosf(pitch) * sinf(yaw);
    mat4 view, proj;
    glm_lookat(eye, target, (vec3){0, 1, 0}, view);
    glm_perspective(glm_rad(45), aspect, 10, 10000, proj);
    glm_mat4_mul(proj, view, out);
}

/* The command line; defaults are the main job's outputs. */
typedef struct demo_args {
    const char *model_path, *walk_path, *other_path;
    long frames; /* -1: until the window closes */
} demo_args;

/* Returns -1 to go on, else the exit status (help shown, or a bad option reported). */
static int parse_args(int argc, char **argv, demo_args *out) {
    *out = (demo_args){"build/default.swm", "build/default-set/p1_0.bvh", "build/default-set/x1_0.bvh", -1};
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage(stdout);
            return 0;
        } else if (v && strcmp(a, "--model") == 0) out->model_path = argv[++i];
        else if (v && strcmp(a, "--walk") == 0) out->walk_path = argv[++i];
        else if (v && strcmp(a, "--other") == 0) out->other_path = argv[++i];
        else if (v && strcmp(a, "--frames") == 0) out->frames = strtol(argv[++i], NULL, 10);
        else {
            fprintf(stderr, "slopewalk-demo: unknown option or missing value '%s'\n", a);
            usage(stderr);
            return 2;
        }
    }
    return -1;
}

/* What the window draws with, created once the context is current. */
typedef struct gfx {
    demo_shader shader;
    demo_shapes shapes;
    demo_text text;
    demo_terrain terrain;
} gfx;

/* A 1280 x 720 window with an OpenGL 3.3 core context, current and synchronised to the
 * display; NULL when there is none. */
static GLFWwindow *open_window(void) {
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 4);
    GLFWwindow *win = glfwCreateWindow(1280, 720, "slopewalk-demo", NULL, NULL);
    if (!win) return NULL;
    glfwMakeContextCurrent(win);
    glfwSwapInterval(1);
    return win;
}

/* One frame: the scene from the orbit camera, then the overlay of both walkers' state. */
static void draw_frame(const app *a, gfx *g, int w, int h, double frame_ms) {
    const demo_scene *sc = a->scene;
    glViewport(0, 0, w, h);
    glClearColor(0.55f, 0.66f, 0.78f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    mat4 vp;
    camera(a, h > 0 ? (float)w / (float)h : 1, vp);
    demo_shader_use(&g->shader, vp);
    demo_scene_draw(sc, &g->shader, &g->shapes);

    sw_character_state st, lst;
    demo_walker_state(&sc->slope, &st);
    demo_walker_state(&sc->level, &lst);
    char overlay[768];
    snprintf(overlay, sizeof overlay,
             "%s   slope %+.1f deg (%s%s)   in use %+.1f deg\n"
             "cyan:   cycle %.3f s   phase %.2f   speed %.2f m/s\n"
             "yellow: cycle %.3f s   phase %.2f   (level walk, unchanged)\n"
             "feet: %s   smoothing %s   limits %s   playback x%.3g%s   frame %.1f ms\n"
             "[Space] pause [N] step [ ] speed [Up/Down] slope [T] terrain [S] smooth [L] limits [K] feet IK [P] person",
             sc->person->name, (double)sc->slope_in, sc->manual ? "by hand" : "terrain",
             st.clamped ? ", clamped" : "", (double)st.slope, (double)st.cycle_duration, (double)st.phase,
             (double)st.root_speed / 100, (double)lst.cycle_duration, (double)lst.phase,
             sc->ik ? "IK on (planted on the terrain)" : "IK off (placed by the root)", sc->smoothing ? "on" : "off", sc->limits ? "on" : "off", (double)a->speed,
             a->paused ? " (paused)" : "", frame_ms);
    const float white[3] = {0.95f, 0.96f, 0.97f};
    demo_text_draw(&g->text, &g->shader, w, h, 12, 12, 2, white, 1, overlay);
}

int main(int argc, char **argv) {
    demo_args args;
    int status = parse_args(argc, argv, &args);
    if (status >= 0) return status;

    /* Initialise: the model and people, the window, what is drawn. */
    sw_model *model = NULL;
    sw_result r = sw_model_load_file(args.model_path, NULL, &model);
    if (r != SW_OK) {
        fprintf(stderr, "%s: cannot load the model: %s (make one: see README, \"Demo\")\n", args.model_path,
                sw_result_string(r));
        return 1;
    }
    demo_person people[2];
    if (demo_person_load(model, args.walk_path, &people[0]) != SW_OK) {
        sw_model_destroy(model);
        return 1;
    }
    int have_other = demo_person_load(model, args.other_path, &people[1]) == SW_OK;
    if (!have_other) fprintf(stderr, "slopewalk-demo: no second person; P does nothing\n");
    if (!glfwInit()) {
        fprintf(stderr, "slopewalk-demo: cannot initialise GLFW (no display?)\n");
        if (have_other) demo_person_free(&people[1]);
        demo_person_free(&people[0]);
        sw_model_destroy(model);
        return 1;
    }
    GLFWwindow *win = open_window();
    gfx g = {0};
    demo_scene scene = {0};
    int ok = win && demo_shader_create(1, &g.shader) && demo_shapes_create(&g.shapes) && demo_text_create(&g.text) &&
             demo_terrain_create(1, &g.terrain) && demo_scene_create(model, &g.terrain, &people[0], 1, 1, &scene) == SW_OK;
    if (!ok) fprintf(stderr, "slopewalk-demo: cannot open a window with OpenGL 3.3 core\n");
    app a = {.yaw = 34, .pitch = 8, .distance = 520, .speed = 1, .scene = &scene};
    a.people[0] = &people[0];
    a.people[1] = have_other ? &people[1] : NULL;
    if (ok) {
        glfwSetWindowUserPointer(win, &a);
        glfwSetKeyCallback(win, on_key);
        glfwSetMouseButtonCallback(win, on_button);
        glfwSetCursorPosCallback(win, on_cursor);
        glfwSetScrollCallback(win, on_scroll);
    }

    /* Loop: update, then draw. */
    double last = ok ? glfwGetTime() : 0, frame_ms = 0;
    for (long frame = 0; ok && !glfwWindowShouldClose(win) && frame != args.frames; frame++) {
        double now = glfwGetTime();
        float dt = (float)(now - last);
        frame_ms = 0.9 * frame_ms + 0.1 * (now - last) * 1000;
        last = now;
        if (dt > 0.1f) dt = 0.1f;
        if (!a.paused) demo_scene_step(&scene, dt * a.speed);
        else if (a.steps > 0) demo_scene_step(&scene, 1.0f / 60), a.steps--;
        int w, h;
        glfwGetFramebufferSize(win, &w, &h);
        draw_frame(&a, &g, w, h, frame_ms);
        glfwSwapBuffers(win);
        glfwPollEvents();
    }

    /* Shut down. */
    demo_scene_destroy(&scene);
    demo_terrain_destroy(&g.terrain);
    demo_text_destroy(&g.text);
    demo_shapes_destroy(&g.shapes);
    demo_shader_destroy(&g.shader);
    if (win) glfwDestroyWindow(win);
    glfwTerminate();
    if (have_other) demo_person_free(&people[1]);
    demo_person_free(&people[0]);
    sw_model_destroy(model);
    return ok ? 0 : 1;
}
