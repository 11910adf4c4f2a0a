/* Prints the individual-differences study (individual_study.h) on a curves file:
 *   build/tests/study_individual ../shared/data/camargo2021/people.json
 * as the Markdown table docs/evaluation.md quotes (scripts/eval-tables.sh runs it). */
#include <stdio.h>

#include "individual_study.h"
#include "slopewalk/offline/curves.h"

int main(int argc, char **argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: study_individual PEOPLE.json\n");
        return 2;
    }
    sw_gait_curves c;
    sw_error err;
    if (sw_gait_curves_read_file(argv[1], &c, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        return 1;
    }
    sw_study_result r;
    if (!sw_study_run(&c, &r)) {
        fprintf(stderr, "study_individual: the study needs 4 to 64 people\n");
        sw_gait_curves_free(&c);
        return 1;
    }
    printf("| predictor (leave one of %d people out) | incline: RMS deg / x floor | decline: RMS deg / x floor |\n"
           "|---|---|---|\n",
           r.people);
    for (int k = 0; k < SW_STUDY_PREDICTOR_COUNT; k++)
        printf("| %s | %.2f / %.2f | %.2f / %.2f |\n", sw_study_predictor_name(k), r.rms[0][k],
               r.rms[0][k] / r.rms[0][0], r.rms[1][k], r.rms[1][k] / r.rms[1][0]);
    printf("| stride: the others' mean ratio (floor) | %.1f %% | %.1f %% |\n", r.cycle_floor_pct[0], r.cycle_floor_pct[1]);
    printf("| stride: a line of the ratio on the level stride | %.1f %% | %.1f %% |\n", r.cycle_line_pct[0],
           r.cycle_line_pct[1]);
    printf("\nRMS over hip, knee and ankle flexion and the stride, mean over the left-out people, in curve space\n"
           "(perfect alignment); stride: mean |error| of the predicted stride duration.\n");
    sw_gait_curves_free(&c);
    return 0;
}
