/*
 * A fuzz target without libFuzzer: runs its LLVMFuzzerTestOneInput once on every file named
 * on the command line, or in the directories named there. CTest replays each target over its
 * seed corpus (tests/fuzz/corpus/TARGET) and over the inputs that once failed
 * (tests/data/fuzz/TARGET), under the sanitizers in the ASan build, so every past finding
 * stays a regression test. A target reports a bad result by aborting.
 *   fuzz_replay_TARGET PATH...
 */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int replay_file(const char *path) {
    FILE *f = fopen(path, "rb");
    if (!f) {
        fprintf(stderr, "replay: cannot open %s\n", path);
        return 0;
    }
    uint8_t *data = NULL;
    size_t size = 0, cap = 0, got;
    do {
        if (cap - size < 65536) {
            cap = cap ? cap * 2 : 65536;
            uint8_t *grown = realloc(data, cap);
            if (!grown) {
                free(data);
                fclose(f);
                fprintf(stderr, "replay: out of memory for %s\n", path);
                return 0;
            }
            data = grown;
        }
        got = fread(data + size, 1, cap - size, f);
        size += got;
    } while (got > 0);
    fclose(f);
    LLVMFuzzerTestOneInput(data, size);
    free(data);
    return 1;
}

int main(int argc, char **argv) {
    int inputs = 0, ok = 1;
    for (int i = 1; i < argc; i++) {
        struct stat st;
        if (stat(argv[i], &st) != 0) {
            fprintf(stderr, "replay: %s is missing\n", argv[i]);
            ok = 0;
            continue;
        }
        if (!S_ISDIR(st.st_mode)) {
            ok &= replay_file(argv[i]);
            inputs++;
            continue;
        }
        DIR *d = opendir(argv[i]);
        struct dirent *e;
        while (d && (e = readdir(d))) {
            if (e->d_name[0] == '.') continue;
            char path[4096];
            snprintf(path, sizeof path, "%s/%s", argv[i], e->d_name);
            if (stat(path, &st) != 0 || !S_ISREG(st.st_mode)) continue;
            ok &= replay_file(path);
            inputs++;
        }
        if (d) closedir(d);
    }
    printf("replayed %d inputs\n", inputs);
    return ok && inputs > 0 ? 0 : 1;
}
