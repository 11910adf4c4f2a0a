/* scene.c - the demo's scene: two walkers side by side on the terrain. The yellow one plays
 * the person's level walk unmodified (the runtime at slope 0); the cyan one gets the
 * terrain's slope under it every frame and walks it. Both follow the ground: each is placed at
 * the terrain's height under the walker and, with the foot IK on (the default), stands on its
 * own feet, each foot on the terrain where it falls (without, the pose keeps its own root
 * height over that one point, and its feet float or sink where the hill curves). Both advance
 * along +Z at the cyan walker's root speed (its stride by the model's stride line, so it
 * slows on a climb as its cycle lengthens). */
#include <math.h>

#include "demo.h"

const float demo_yellow[3] = {1.0f, 0.80f, 0.08f};
const float demo_cyan[3] = {0.05f, 0.82f, 1.0f};

static sw_result bind(demo_scene *sc, const demo_person *person, float level_phase, float slope_phase,
                      float slope) {
    demo_walker_options lo = {0, sc->limits, level_phase, 0};
    demo_walker_options so = {sc->smoothing ? 0.35f : 0.0f, sc->limits, slope_phase, slope};
    sc->person = person;
    sw_result r = demo_walker_create(sc->model, person, &lo, &sc->level);
    if (r == SW_OK) r = demo_walker_create(sc->model, person, &so, &sc->slope);
    if (r != SW_OK) demo_walker_destroy(&sc->level);
    return r;
}

sw_result demo_scene_create(const sw_model *model, const demo_terrain *terrain, const demo_person *person,
                            int smoothing, int limits, demo_scene *out) {
    *out = (demo_scene){0};
    out->model = model;
    out->terrain = terrain;
    out->lane = 50;
    out->smoothing = smoothing;
    out->limits = limits;
    out->z = 100;
    out->ik = 1;
    out->slope_in = demo_terrain_slope(terrain, out->z);
    return bind(out, person, 0, 0, out->slope_in);
}

sw_result demo_scene_rebind(demo_scene *sc, const demo_person *person) {
    sw_character_state ls, ss;
    demo_walker_state(&sc->level, &ls);
    demo_walker_state(&sc->slope, &ss);
    demo_walker_destroy(&sc->level);
    demo_walker_destroy(&sc->slope);
    return bind(sc, person, ls.phase, ss.phase, ss.slope);
}

void demo_scene_destroy(demo_scene *sc) {
    demo_walker_destroy(&sc->level);
    demo_walker_destroy(&sc->slope);
}

void demo_scene_step(demo_scene *sc, float dt) {
    sc->slope_in = sc->manual ? sc->manual_slope : demo_terrain_slope(sc->terrain, sc->z);
    demo_ground ground[2] = {{sc->terrain, 0, {0, 0, 0}}, {sc->terrain, 0, {0, 0, 0}}};
    demo_scene_anchor(sc, 0, ground[0].origin);
    demo_scene_anchor(sc, 1, ground[1].origin);
    demo_walker_update(&sc->level, dt, 0, sc->ik ? &ground[0] : NULL);
    demo_walker_update(&sc->slope, dt, sc->slope_in, sc->ik ? &ground[1] : NULL);
    sw_character_state st;
    demo_walker_state(&sc->slope, &st);
    float speed = st.root_speed > 0 ? st.root_speed : 120.0f; /* unknown ground speed: 1.2 m/s */
    /* The speed is over the ground along the path, so the horizontal advance is shorter on
     * a slope by cos(terrain slope). */
    float terrain_slope = demo_terrain_slope(sc->terrain, sc->z) * 3.14159265f / 180.0f;
    sc->z += speed * cosf(terrain_slope) * dt;
}

void demo_scene_anchor(const demo_scene *sc, int which, vec3 out) {
    float x = which ? -sc->lane : sc->lane; /* facing +Z, the cyan walker is on the left of the view */
    out[0] = x;
    out[1] = demo_terrain_height(sc->terrain, x, sc->z);
    out[2] = sc->z;
}

void demo_scene_draw(const demo_scene *sc, const demo_shader *s, const demo_shapes *shapes) {
    demo_terrain_draw(sc->terrain, s, sc->z - 3000, sc->z + 3000);
    vec3 a;
    demo_scene_anchor(sc, 0, a);
    demo_figure_draw(s, shapes, &sc->person->bvh.skeleton, sc->level.world, a, demo_yellow);
    demo_scene_anchor(sc, 1, a);
    demo_figure_draw(s, shapes, &sc->person->bvh.skeleton, sc->slope.world, a, demo_cyan);
}
