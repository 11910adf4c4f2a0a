/* The generator's set writer: every person at every slope as BVH files, manifests, and the
 * true contacts beside each file. Calls the walk generator (gen_walk.c), never the reverse;
 * its one-walk and manifest steps also write the walks from measured curves (gen_curves.c). */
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
static sw_result write_contacts_lines(FILE *f, const void *context, sw_error *err) {
    (void)err;
    const contacts_file *c = context;
    fprintf(f, "# true right-foot contact (heel strike) frames, 0-based, at %g fps (synthetic walk)\n", c->fps);
    for (int i = 0; i < c->contacts->count; i++) fprintf(f, "%d\n", c->contacts->frames[i]);
    return SW_OK;
}

static sw_result write_contacts(const char *bvh_path, const sw_gen_contacts *contacts, double fps, sw_error *err) {
    char path[4096];
    if (snprintf(path, sizeof path, "%s.contacts", bvh_path) >= (int)sizeof path) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, bvh_path, 0, 0, "the path is too long");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    contacts_file c = {contacts, fps};
    return sw__write_file(path, write_contacts_lines, &c, err);
}

/* The built-in generator as a walk maker for sw__gen_write_walk. */
static sw_result make_generated(const void *context, int person, double slope, sw_bvh *out, sw_gen_contacts *contacts) {
    return sw_gen_walk((const sw_gen_desc *)context, person, slope, out, contacts);
}

sw_result sw__gen_write_walk(sw__gen_walk_fn make, const void *context, int person, const char *subject, double slope,
                             double fps, int with_contacts, const char *out_dir, FILE *manifest, FILE *progress,
                             sw_error *err) {
    char st[32], name[96], path[4096];
    slope_text(slope, st, sizeof st);
    snprintf(name, sizeof name, "%s_%s.bvh", subject, st);
    if (!sw__path_join(path, sizeof path, out_dir, name)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, out_dir, 0, 0, "the output path is too long");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    sw_bvh bvh;
    sw_gen_contacts contacts;
    sw_result r = make(context, person, slope, &bvh, with_contacts ? &contacts : NULL);
    if (r != SW_OK) {
        sw__error_set(err, r, path, 0, 0, "cannot generate the walk: %s", sw_result_string(r));
        return r;
    }
    r = sw_bvh_write_file(&bvh, path, NULL, err);
    sw_bvh_free(&bvh);
    if (r == SW_OK && with_contacts) r = write_contacts(path, &contacts, fps, err);
    if (with_contacts) sw_gen_contacts_free(&contacts);
    if (r != SW_OK) return r;
    fprintf(manifest, "%s\t%s\t%s\n", subject, st, name);
    if (progress) fprintf(progress, "wrote %s\n", path);
    return SW_OK;
}

/* One generated walk of person `person` (subject name_prefix + subject). */
static sw_result write_one(const sw_gen_desc *desc, const sw__gen_resolved *rd, int person, const char *name_prefix,
                           int subject, double slope, const char *out_dir, FILE *manifest, FILE *progress,
                           sw_error *err) {
    char who[32];
    snprintf(who, sizeof who, "%s%d", name_prefix, subject);
    return sw__gen_write_walk(make_generated, desc, person, who, slope, rd->fps, rd->write_contacts, out_dir, manifest,
                              progress, err);
}

int sw__gen_manifest_open(sw__gen_manifest *m, const char *out_dir, const char *file, const char *comment,
                          sw_error *err) {
    memset(m, 0, sizeof *m);
    if (!sw__path_join(m->path, sizeof m->path, out_dir, file)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, out_dir, 0, 0, "the output path is too long");
        return 0;
    }
    if (sw__remove_if_present(m->path, err) != SW_OK || !sw__text_open(&m->text, err)) return 0;
    fprintf(m->text.f, "# %s\n", comment);
    fprintf(m->text.f, "subject\tslope_deg\tpath\n");
    return 1;
}

/* Starts a manifest of generated walks with its two header lines. */
static int manifest_open(sw__gen_manifest *m, const char *out_dir, const char *file, const sw__gen_resolved *rd,
                         const char *what, sw_error *err) {
    char comment[512];
    snprintf(comment, sizeof comment,
             "%s: synthetic treadmill walks made by slopewalk %s's built-in generator, seed %llu "
             "(not captured data; see docs/generator.md)",
             what, sw_version_string(), (unsigned long long)rd->seed);
    return sw__gen_manifest_open(m, out_dir, file, comment, err);
}

sw_result sw__gen_manifest_close(sw__gen_manifest *m, sw_result r, sw_error *err) {
    if (!m->text.f) return r;
    return sw__text_commit(&m->text, m->path, r, err);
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
    char extra_path[4096];
    if (!sw__path_join(extra_path, sizeof extra_path, out_dir, "extra.tsv")) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, out_dir, 0, 0, "the output path is too long");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    r = sw__remove_if_present(extra_path, err);
    if (r != SW_OK) return r;
    sw__gen_manifest set, extra;
    if (!manifest_open(&set, out_dir, "manifest.tsv", &rd, "the set", err)) return err ? err->result : SW_ERROR_IO;
    for (int p = 0; r == SW_OK && p < rd.people; p++)
        for (int s = 0; r == SW_OK && s < rd.slope_count; s++)
            r = write_one(desc, &rd, p, "p", p + 1, rd.slopes[s], out_dir, set.text.f, progress, err);
    /* extra people: person indices past the set, so nobody in the set is among them */
    if (r == SW_OK && rd.extra_people > 0) {
        if (!manifest_open(&extra, out_dir, "extra.tsv", &rd, "people outside the set", err)) {
            r = err ? err->result : SW_ERROR_IO;
        } else {
            for (int x = 0; r == SW_OK && x < rd.extra_people; x++)
                r = write_one(desc, &rd, rd.people + x, "x", x + 1, 0.0, out_dir, extra.text.f, progress, err);
            r = sw__gen_manifest_close(&extra, r, err);
        }
    }
    return sw__gen_manifest_close(&set, r, err);
}
