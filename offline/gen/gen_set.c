/* The generator's set writer: every person at every slope as BVH files, manifests, and the
 * true contacts beside each file. Calls the walk generator (gen_walk.c), never the reverse;
 * its one-walk and manifest steps also write the walks from measured curves (gen_curves.c). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/gen.h"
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

/* Writes <path>.contacts: a comment line, then one frame index per line. */
static sw_result write_contacts(const char *bvh_path, const sw_gen_contacts *c, double fps,
                                sw_error *err) {
    char path[4096];
    if (snprintf(path, sizeof path, "%s.contacts", bvh_path) >= (int)sizeof path) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, bvh_path, 0, 0, "the path is too long");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    FILE *f = fopen(path, "w");
    if (!f) {
        sw__error_set(err, SW_ERROR_IO, path, 0, 0, "cannot create the file");
        return SW_ERROR_IO;
    }
    fprintf(f, "# true right-foot contact (heel strike) frames, 0-based, at %g fps (synthetic walk)\n", fps);
    for (int i = 0; i < c->count; i++) fprintf(f, "%d\n", c->frames[i]);
    int bad = ferror(f);
    if (fclose(f) != 0) bad = 1;
    if (bad) {
        sw__error_set(err, SW_ERROR_IO, path, 0, 0, "cannot write the file");
        return SW_ERROR_IO;
    }
    return SW_OK;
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

FILE *sw__gen_manifest_open(const char *out_dir, const char *file, const char *comment, char *path, size_t size,
                            sw_error *err) {
    if (!sw__path_join(path, size, out_dir, file)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, out_dir, 0, 0, "the output path is too long");
        return NULL;
    }
    FILE *f = fopen(path, "w");
    if (!f) {
        sw__error_set(err, SW_ERROR_IO, path, 0, 0, "cannot create the file");
        return NULL;
    }
    fprintf(f, "# %s\n", comment);
    fprintf(f, "subject\tslope_deg\tpath\n");
    return f;
}

/* Opens a manifest of generated walks and writes its two header lines. */
static FILE *manifest_open(const char *out_dir, const char *file, const sw__gen_resolved *rd, const char *what,
                           char *path, size_t size, sw_error *err) {
    char comment[512];
    snprintf(comment, sizeof comment,
             "%s: synthetic treadmill walks made by slopewalk %s's built-in generator, seed %llu "
             "(not captured data; see docs/generator.md)",
             what, sw_version_string(), (unsigned long long)rd->seed);
    return sw__gen_manifest_open(out_dir, file, comment, path, size, err);
}

sw_result sw__gen_manifest_close(FILE *f, const char *path, sw_result r, sw_error *err) {
    int bad = ferror(f);
    if (fclose(f) != 0) bad = 1;
    if (r == SW_OK && bad) {
        sw__error_set(err, SW_ERROR_IO, path, 0, 0, "cannot write the file");
        return SW_ERROR_IO;
    }
    return r;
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

    char path[4096];
    FILE *m = manifest_open(out_dir, "manifest.tsv", &rd, "the set", path, sizeof path, err);
    if (!m) return err ? err->result : SW_ERROR_IO;
    for (int p = 0; r == SW_OK && p < rd.people; p++)
        for (int s = 0; r == SW_OK && s < rd.slope_count; s++)
            r = write_one(desc, &rd, p, "p", p + 1, rd.slopes[s], out_dir, m, progress, err);
    r = sw__gen_manifest_close(m, path, r, err);
    if (r != SW_OK || rd.extra_people == 0) return r;

    /* extra people: person indices past the set, so nobody in the set is among them */
    m = manifest_open(out_dir, "extra.tsv", &rd, "people outside the set", path, sizeof path, err);
    if (!m) return err ? err->result : SW_ERROR_IO;
    for (int x = 0; r == SW_OK && x < rd.extra_people; x++)
        r = write_one(desc, &rd, rd.people + x, "x", x + 1, 0.0, out_dir, m, progress, err);
    return sw__gen_manifest_close(m, path, r, err);
}
