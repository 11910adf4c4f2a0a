/*
 * slopewalk_offline.h - the offline library: everything that learns a model from captures and
 * checks it, for tools (engines ship the runtime, slopewalk.h, alone). The `slopewalk`
 * command-line tool is a thin layer over these headers and includes nothing else.
 *
 * Recipe:
 *
 *     sw_error err;
 *     sw_bvh bvh;                                           read a clip
 *     if (sw_bvh_read_file("walk.bvh", NULL, &bvh, &err) != SW_OK) sw_error_print(&err, stderr);
 *     ... bvh.values[frame * bvh.skeleton.channel_count + channel] ...
 *     sw_bvh_free(&bvh);
 *
 *     sw_fit fit;                                           fit the set a manifest lists
 *     if (sw_fit_run("set/manifest.tsv", NULL, &fit, &err) != SW_OK) sw_error_print(&err, stderr);
 *     sw_model_data data;
 *     sw_fit_model_data(&fit, &data);
 *     sw_model_write_file(&data, "walk.swm", &err);         what engines load
 *     sw_report_write(&fit, "report", &err);                the paper's figures
 *     sw_fit_free(&fit);
 *
 * One header per area; each includes what it needs and may be included alone:
 *
 *     area    header                       source        what it holds
 *     io      slopewalk/offline/error.h    offline/io    sw_error: file, line, column, reason
 *             slopewalk/offline/bvh.h                    skeletons, BVH data, reader, writer
 *             slopewalk/offline/manifest.h               which file is which person and value
 *             slopewalk/offline/model_write.h            the model file writer
 *             slopewalk/offline/model_check.h            why the runtime refuses a model file
 *             slopewalk/offline/json.h                   JSON string literals
 *             slopewalk/offline/curves.h                 measured gait curves: per-person
 *                                                        (JSON) and pooled (CSV) readers
 *     motion  slopewalk/offline/motion.h   offline/motion  forward kinematics, gait cycles,
 *                                                        cycle preparation, level cycles
 *             slopewalk/offline/convert.h                the up axis, rotation order, units
 *                                                        and frames of a clip changed
 *     retarget slopewalk/offline/retarget.h offline/retarget  joint roles, a model moved onto
 *                                                        another skeleton
 *     gen     slopewalk/offline/gen.h      offline/gen   the synthetic walk generator, walks
 *                                                        from measured curves, its calibration
 *     fit     slopewalk/offline/dtw.h      offline/fit   time alignment of cycles
 *             slopewalk/offline/pca.h                    eigenproblems and PCA
 *             slopewalk/offline/fit.h                    the fit, manifest to model
 *     eval    slopewalk/offline/synth.h    offline/eval  a level walk to a slope walk
 *             slopewalk/offline/derive.h                 slope walks derived from level walks
 *             slopewalk/offline/eval.h                   leave-one-person-out evaluation
 *             slopewalk/offline/stages.h                 where the slope change's structure is lost
 *             slopewalk/offline/realism.h                a model's walks against real curves
 *             slopewalk/offline/feet.h                   the feet against the slope's plane,
 *                                                        without and with the foot IK
 *     report  slopewalk/offline/report.h   offline/report  the fit's figures and numbers, the
 *                                                        realism table's figures
 *
 * The areas depend one way: io <- motion <- retarget <- eval, motion <- fit <- eval, and gen
 * and report on those below.
 *
 * Conventions (besides those of slopewalk.h)
 * - Fallible calls return sw_result and, when the caller passes a non-NULL sw_error, fill it
 *   with the file, line, column and a sentence a person can act on.
 * - Thread-safety: no function here has hidden shared state; calls on different objects may
 *   run in parallel, calls that write the same object may not.
 * - Allocation: with malloc/free. Whatever a call allocates is released by the matching
 *   *_free call, which also accepts a zeroed or already freed object. On failure a call leaves
 *   its output zeroed and owns nothing.
 */
#ifndef SLOPEWALK_OFFLINE_H
#define SLOPEWALK_OFFLINE_H

#include "slopewalk.h"

#include "offline/error.h"
#include "offline/bvh.h"
#include "offline/manifest.h"
#include "offline/model_write.h"
#include "offline/model_check.h"
#include "offline/json.h"
#include "offline/curves.h"
#include "offline/motion.h"
#include "offline/convert.h"
#include "offline/retarget.h"
#include "offline/gen.h"
#include "offline/dtw.h"
#include "offline/pca.h"
#include "offline/fit.h"
#include "offline/synth.h"
#include "offline/derive.h"
#include "offline/eval.h"
#include "offline/stages.h"
#include "offline/realism.h"
#include "offline/feet.h"
#include "offline/report.h"

#endif /* SLOPEWALK_OFFLINE_H */
