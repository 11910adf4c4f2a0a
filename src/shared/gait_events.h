/* Private: gait events of one level cycle and the time maps built on them (docs/alignment.md),
 * shared by the runtime's binding and the offline fit, so both register a walk the same way.
 * libc and libm only; no allocation. */
#ifndef SW_GAIT_EVENTS_H
#define SW_GAIT_EVENTS_H

#include <stddef.h>

/* The events a cycle's time map is built on, as phases of the cycle in (0, 1). The right heel
 * strike is phase 0 (and 1) by the cycle's definition. In walking: 0 < left toe-off < left
 * heel strike < right toe-off < 1. */
enum { SW__EVENT_LEFT_TOE_OFF = 0, SW__EVENT_LEFT_HEEL_STRIKE, SW__EVENT_RIGHT_TOE_OFF, SW__EVENT_COUNT };

/* The smallest gap between two events (and between an event and the cycle's ends), as a phase:
 * a cycle whose events come closer is not a walk the registration can use. */
#define SW__EVENT_MIN_GAP 0.02

/* Joints from the root (entry 0) down to a foot and on to its toe tip (the last entry), as far
 * as the forward kinematics needs them: the offset and the channels. The toe tip is the end of
 * the foot's first descendants (the generator's Toe joint and its End Site; the CMU foot's own
 * End Site): an entry with no channels when it is an End Site. */
#define SW__CHAIN_MAX 32
typedef struct sw__chain_joint {
    double offset[3];
    int channel_count;
    unsigned char channels[6]; /* 0..5: X/Y/Z position, X/Y/Z rotation, in the file's order */
    int first_channel;
} sw__chain_joint;

typedef struct sw__chain {
    int count; /* 2..SW__CHAIN_MAX */
    int foot;  /* the foot joint's entry, 1..count-1 */
    sw__chain_joint joints[SW__CHAIN_MAX];
} sw__chain;

/* The forward position (+Z, the walking direction of a prepared cycle) of chain entry `entry`
 * relative to the root, in the root's units, at one frame of channel values. */
double sw__chain_forward(const sw__chain *chain, const double *frame, int entry);

/* One joint of a skeleton as both sides know it, for building chains. */
typedef struct sw__skeleton_joint {
    int parent;
    double offset[3];
    int channel_count;
    unsigned char channels[6];
    int first_channel;
    int has_end_site;
    double end_site[3];
} sw__skeleton_joint;

/* Reads joint j of a caller's skeleton. */
typedef void (*sw__joint_reader)(const void *skeleton, int j, sw__skeleton_joint *out);

/* The chain from the root down to `foot` and its toe tip (see sw__chain). Returns 0 when it is
 * longer than SW__CHAIN_MAX entries. The skeleton must be valid (parents before children). */
int sw__chain_build(const void *skeleton, sw__joint_reader read, int joint_count, int foot, sw__chain *out);

/* Detects the events of a prepared cycle (N x C doubles, frame-major, from a right heel strike to
 * the next one inclusive, the walk facing +Z): the heel strike of a foot where the foot joint is
 * furthest forward of the root, its toe-off where the toe tip is furthest behind (Zeni et al.
 * 2008: heel and toe markers against the sacrum), each refined
 * to a fraction of a frame by a parabola through the extreme frame and its neighbours, the cycle
 * taken as periodic. signal: scratch of N doubles. out: SW__EVENT_COUNT phases.
 * Returns 1 when the events are in walking order with SW__EVENT_MIN_GAP between them, else 0. */
int sw__gait_events_detect(const sw__chain *right, const sw__chain *left, const double *cycle, int N, int C,
                           double *signal, double out[SW__EVENT_COUNT]);

/* 1 when the phases are in walking order within (0, 1) with SW__EVENT_MIN_GAP gaps. */
int sw__gait_events_valid(const double events[SW__EVENT_COUNT]);

/* The time map of landmark registration: tau(m), m = 0..M-1, the sample frame (0..N-1) that
 * reference frame m stands for, through the monotone cubic (Fritsch-Carlson, PCHIP slopes,
 * periodic at the cycle's ends) that takes the reference's events to the sample's. Strictly
 * increasing, tau(0) = 0, tau(M-1) = N-1. Both event sets must be valid. */
void sw__event_time_map(const double ref_events[SW__EVENT_COUNT], const double sample_events[SW__EVENT_COUNT], int M,
                        int N, double *tau);

/* Smooths a time map in place with `passes` passes of the [1 2 1]/4 kernel over its interior,
 * the ends kept: a monotone map stays monotone. Then spreads any step below min_step (sample
 * frames) so the map rises strictly. scratch: M doubles. */
void sw__time_map_smooth(double *tau, int M, int passes, double min_step, double *scratch);

#endif
