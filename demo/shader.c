/* shader.c - the demo's one GLSL program. Three modes: lit solid colour (the limbs), lit
 * terrain with a world-space grid (so the slope reads at a glance), and flat colour (text,
 * panels). The same source compiles as GLSL 330 core or GLSL 120 (compatibility contexts):
 * only a few keywords differ, and a prelude defines them. */
#include <stdio.h>

#include "demo.h"
#include "gl.h"

static const char *const vs_body =
    "ATTR vec3 a_pos;\n"
    "ATTR vec3 a_normal;\n"
    "uniform mat4 u_view_proj;\n"
    "uniform mat4 u_model;\n"
    "VARY vec3 v_normal;\n"
    "VARY vec3 v_world;\n"
    "void main() {\n"
    "    vec4 w = u_model * vec4(a_pos, 1.0);\n"
    "    v_world = w.xyz;\n"
    "    v_normal = mat3(u_model) * a_normal;\n"
    "    gl_Position = u_view_proj * w;\n"
    "}\n";

static const char *const fs_body =
    "uniform vec3 u_color;\n"
    "uniform float u_alpha;\n"
    "uniform int u_mode;\n"
    "uniform vec3 u_light;\n"
    "VARY vec3 v_normal;\n"
    "VARY vec3 v_world;\n"
    "void main() {\n"
    "    vec3 c = u_color;\n"
    "    if (u_mode == 2) { FRAG = vec4(c, u_alpha); return; }\n"
    "    vec3 n = normalize(v_normal);\n"
    "    if (u_mode == 1) {\n"
    "        vec2 p = v_world.xz / 50.0;\n"             /* a line every 50 units (cm) */
    "        vec2 d = abs(fract(p - 0.5) - 0.5) / max(fwidth(p), vec2(1e-4));\n"
    "        float line = 1.0 - min(min(d.x, d.y), 1.0);\n"
    "        vec2 q = v_world.xz / 250.0;\n"            /* a stronger one every 2.5 m */
    "        vec2 e = abs(fract(q - 0.5) - 0.5) / max(fwidth(q), vec2(1e-4));\n"
    "        float major = 1.0 - min(min(e.x, e.y) * 0.7, 1.0);\n"
    "        c = mix(c, c * 0.62, max(line * 0.6, major));\n"
    "    }\n"
    "    float diffuse = max(dot(n, normalize(u_light)), 0.0);\n"
    "    float sky = 0.5 + 0.5 * n.y;\n"
    "    FRAG = vec4(c * (0.22 + 0.23 * sky + 0.7 * diffuse), u_alpha);\n"
    "}\n";

static unsigned compile(unsigned type, const char *prelude, const char *body) {
    unsigned sh = glCreateShader(type);
    const char *src[2] = {prelude, body};
    glShaderSource(sh, 2, src, NULL);
    glCompileShader(sh);
    int ok = 0;
    glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(sh, (int)sizeof log, NULL, log);
        fprintf(stderr, "slopewalk demo: shader compile error:\n%s\n", log);
        glDeleteShader(sh);
        return 0;
    }
    return sh;
}

int demo_shader_create(int core, demo_shader *out) {
    const char *vs_prelude = core ? "#version 330 core\n#define ATTR in\n#define VARY out\n"
                                  : "#version 120\n#define ATTR attribute\n#define VARY varying\n";
    const char *fs_prelude = core ? "#version 330 core\n#define VARY in\nout vec4 frag_color;\n#define FRAG frag_color\n"
                                  : "#version 120\n#define VARY varying\n#define FRAG gl_FragColor\n";
    unsigned vs = compile(GL_VERTEX_SHADER, vs_prelude, vs_body);
    unsigned fs = compile(GL_FRAGMENT_SHADER, fs_prelude, fs_body);
    if (!vs || !fs) {
        if (vs) glDeleteShader(vs);
        if (fs) glDeleteShader(fs);
        return 0;
    }
    unsigned p = glCreateProgram();
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glBindAttribLocation(p, 0, "a_pos");
    glBindAttribLocation(p, 1, "a_normal");
    glLinkProgram(p);
    glDeleteShader(vs);
    glDeleteShader(fs);
    int ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetProgramInfoLog(p, (int)sizeof log, NULL, log);
        fprintf(stderr, "slopewalk demo: shader link error:\n%s\n", log);
        glDeleteProgram(p);
        return 0;
    }
    out->program = p;
    out->u_view_proj = glGetUniformLocation(p, "u_view_proj");
    out->u_model = glGetUniformLocation(p, "u_model");
    out->u_color = glGetUniformLocation(p, "u_color");
    out->u_alpha = glGetUniformLocation(p, "u_alpha");
    out->u_mode = glGetUniformLocation(p, "u_mode");
    out->u_light = glGetUniformLocation(p, "u_light");
    return 1;
}

void demo_shader_destroy(demo_shader *s) {
    if (s->program) glDeleteProgram(s->program);
    s->program = 0;
}

void demo_shader_use(const demo_shader *s, mat4 view_proj) {
    glUseProgram(s->program);
    glUniformMatrix4fv(s->u_view_proj, 1, GL_FALSE, (const float *)view_proj);
    glUniform3f(s->u_light, -0.55f, 0.75f, 0.35f); /* from above, ahead, on the cameras' side (-X) */
}

void demo_shader_draw_setup(const demo_shader *s, mat4 model, const float color[3], demo_mode mode,
                            float alpha) {
    glUniformMatrix4fv(s->u_model, 1, GL_FALSE, (const float *)model);
    glUniform3fv(s->u_color, 1, color);
    glUniform1f(s->u_alpha, alpha);
    glUniform1i(s->u_mode, (int)mode);
}
