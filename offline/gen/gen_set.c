/* The generator's set writer: every person at every slope as BVH files, manifests, and the
 * true contacts beside each file. Calls the walk generator (gen_walk.c), never the reverse. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/gen.h"
#include "io/atomic_file.h"
#include "io/error_internal.h"
#include "io/fs.h"
#include "gen/gen_internal.h"

/* "5", "-10", "12.5": integral slopes without a decimal point, others with the shortest
 * %g form that reads back the same. */
static void slope_text(double s, char *buf, size_t size) {
    if (s == floor(s)) {
        snprintf(buf, size, "%d", (int)s);
        return;
    }
    for (int digits = 1; digits <= 17; digits++) {
        snprintf(buf, size, "%.*g", digits, s);
        if (strtod(buf, NULL) == s) return;
    }
}

typedef struct contacts_file {
    const sw_gen_contacts *contacts;
    double fps;
} contacts_file;

/* sw__write_file's writer of <path>.contacts: a comment line, then one frame index per line. */
static sw_result write_contacts(FILE *f, const void *context, sw_error *err) {
    (void)err;
    const contacts_file *c = context;
    fprintf(f, "# true right-foot contact (heel strike) frames, 0-based, at %g fps (synthetic walk)\n", c->fps);
    for (int i = 0; i < c->contacts->count; i++) fprintf(f, "%d\n", c->contacts->frames[i]);
    return SW_OK;
}

static sw_result write_contacts_file(const char *bvh_path, const sw_gen_contacts *contacts, double fps,
                                     sw_error *err) {
    char path[4096];
    if (snprintf(path, sizeof path, "%s.contacts", bvh_path) >= (int)sizeof path) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, bvh_path, 0, 0, "the path is too long");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    contacts_file c = {contacts, fps};
    return sw__write_file(path, write_contacts, &c, err);
}

/* Generates one walk and writes its file (and contacts); adds its manifest row. */
static sw_result write_one(const sw_gen_desc *desc, const sw__gen_resolved *rd, int person,
                           const char *name_prefix, int subject, double slope, const char *out_dir,
                           FILE *manifest, FILE *progress, sw_error *err) {
    char st[32], name[96], path[4096];
    slope_text(slope, st, sizeof st);
    snprintf(name, sizeof name, "%s%d_%s.bvh", name_prefix, subject, st);
    if (!sw__path_join(path, sizeof path, out_dir, name)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, out_dir, 0, 0, "the output path is too long");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    sw_bvh bvh;
    sw_gen_contacts contacts;
    sw_result r = sw_gen_walk(desc, person, slope, &bvh, rd->write_contacts ? &contacts : NULL);
    if (r != SW_OK) {
        sw__error_set(err, r, path, 0, 0, "cannot generate the walk: %s", sw_result_string(r));
        return r;
    }
    r = sw_bvh_write_file(&bvh, path, NULL, err);
    sw_bvh_free(&bvh);
    if (r == SW_OK && rd->write_contacts) r = write_contacts_file(path, &contacts, rd->fps, err);
    if (rd->write_contacts) sw_gen_contacts_free(&contacts);
    if (r != SW_OK) return r;
    fprintf(manifest, "%s%d\t%s\t%s\n", name_prefix, subject, st, name);
    if (progress) fprintf(progress, "wrote %s\n", path);
    return SW_OK;
}

/* Starts a manifest in memory with its two header lines; the file is written after the
 * files it lists. */
static int manifest_open(sw__text_file *m, const sw__gen_resolved *rd, const char *what, sw_error *err) {
    if (!sw__text_open(m, err)) return 0;
    fprintf(m->f, "# %s: synthetic treadmill walks made by slopewalk %s's built-in generator, seed %llu "
                  "(not captured data; see docs/generator.md)\n",
            what, sw_version_string(), (unsigned long long)rd->seed);
    fprintf(m->f, "subject\tslope_deg\tpath\n");
    return 1;
}

/* The manifests' paths; 0 when out_dir is too long. */
static int manifest_paths(const char *out_dir, char *set, char *extra, size_t size, sw_error *err) {
    if (sw__path_join(set, size, out_dir, "manifest.tsv") && sw__path_join(extra, size, out_dir, "extra.tsv")) return 1;
    sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, out_dir, 0, 0, "the output path is too long");
    return 0;
}

sw_result sw_gen_write_set(const sw_gen_desc *desc, const char *out_dir, FILE *progress, sw_error *err) {
    sw__error_clear(err);
    sw__gen_resolved rd;
    sw_result r = sw__gen_resolve(desc, &rd, err);
    if (r != SW_OK) return r;
    if (!out_dir || !*out_dir) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "", 0, 0, "out_dir: no output directory given");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    r = sw__mkdir_p(out_dir, err);
    if (r != SW_OK) return r;

    /* Order: the old manifests go first, every walk is written (each file atomically), then
     * extra.tsv and manifest.tsv last, so a directory with a manifest.tsv holds a whole set. */
    char set_path[4096], extra_path[4096];
    if (!manifest_paths(out_dir, set_path, extra_path, sizeof set_path, err)) return SW_ERROR_INVALID_ARGUMENT;
    r = sw__remove_if_present(set_path, err);
    if (r == SW_OK) r = sw__remove_if_present(extra_path, err);
    if (r != SW_OK) return r;
    sw__text_file set, extra = {0};
    if (!manifest_open(&set, &rd, "the set", err)) return SW_ERROR_OUT_OF_MEMORY;
    for (int p = 0; r == SW_OK && p < rd.people; p++)
        for (int s = 0; r == SW_OK && s < rd.slope_count; s++)
            r = write_one(desc, &rd, p, "p", p + 1, rd.slopes[s], out_dir, set.f, progress, err);
    /* extra people: person indices past the set, so nobody in the set is among them */
    if (r == SW_OK && rd.extra_people > 0) {
        if (!manifest_open(&extra, &rd, "people outside the set", err)) r = SW_ERROR_OUT_OF_MEMORY;
        for (int x = 0; r == SW_OK && x < rd.extra_people; x++)
            r = write_one(desc, &rd, rd.people + x, "x", x + 1, 0.0, out_dir, extra.f, progress, err);
        if (extra.f) r = sw__text_commit(&extra, extra_path, r, err);
    }
    return sw__text_commit(&set, set_path, r, err);
}
