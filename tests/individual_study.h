/* Individual differences: can a person's own response to a ramp be
 * predicted from their level walk better than by the others' mean difference? Leave one
 * person out over the people of a curves file, in curve space (the curves themselves, perfect
 * alignment), each predictor against that mean-difference floor. The study program
 * (study_individual.c) prints the table; tests/check_realdata.c holds its findings. */
#ifndef SW_TEST_INDIVIDUAL_STUDY_H
#define SW_TEST_INDIVIDUAL_STUDY_H

#include "slopewalk/slopewalk_offline.h"

enum {
    SW_STUDY_FLOOR = 0,     /* the others' mean (slope - level), added to the level curves */
    SW_STUDY_PERSISTENCE,   /* the others' mean slope curve plus beta x the person's own level
                               deviation from the others' mean level, beta per joint fitted on
                               the others (how much of a level style survives on the ramp) */
    SW_STUDY_RANGE,         /* the floor's change scaled per joint by the person's range of
                               motion over the others' mean range */
    SW_STUDY_REGRESSION,    /* the change's deviation from the mean regressed (ridge) on the
                               first principal component score of the level curves */
    SW_STUDY_NEIGHBOURS,    /* the others' changes weighted by how alike their level walks are
                               (Gaussian in the RMS distance, scale the median distance) */
    SW_STUDY_PREDICTOR_COUNT
};

/* The predictor's name as the table prints it. */
const char *sw_study_predictor_name(int predictor);

typedef struct sw_study_result {
    int people;
    /* mean over the left-out people of the RMS over the three joints and the stride, deg */
    double rms[2][SW_STUDY_PREDICTOR_COUNT]; /* [0] incline, [1] decline */
    /* stride: the mean |error| in % of the others' mean ratio, and of a line of the ratio on
     * the level stride fitted on the others */
    double cycle_floor_pct[2], cycle_line_pct[2];
} sw_study_result;

/* Runs the study on curves with all three conditions (at least 4 people). Returns 0 on bad
 * input or out of memory. */
int sw_study_run(const sw_gait_curves *curves, sw_study_result *out);

#endif
