/*
 * slopewalk/offline/report.h - the fit's report: the paper's figures as SVG, their numbers as
 * JSON, and a page showing them; and the realism table's figures (offline/report).
 *
 * Part of the offline API; slopewalk_offline.h includes every part and states the conventions
 * on errors, threads and allocation that hold here too.
 */
#ifndef SLOPEWALK_OFFLINE_REPORT_H
#define SLOPEWALK_OFFLINE_REPORT_H

#include "error.h"
#include "fit.h"
#include "realism.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Writes the fit's report into dir (created if missing): report.json (eigenvalues, cumulative
 * contribution, r per component, selection, lines, cycle durations, every sample's scores),
 * one SVG per figure of the paper (Fig. 6, 7, 8, 9, 10, 14) and index.html showing them
 * (with a link to realism.html when sw_realism_write_report has written one into dir first).
 * Errors: SW_ERROR_INVALID_ARGUMENT, SW_ERROR_IO, SW_ERROR_OUT_OF_MEMORY. */
sw_result sw_report_write(const sw_fit *fit, const char *dir, sw_error *err);

/* Writes into dir (created if missing) one SVG per condition and joint,
 * realism_<condition>_<joint>.svg (the reference's mean and mean +- SD against the model's
 * curve), and realism.html showing them under the table (sw_realism_print_text).
 * Errors: SW_ERROR_INVALID_ARGUMENT, SW_ERROR_IO, SW_ERROR_OUT_OF_MEMORY. */
sw_result sw_realism_write_report(const sw_realism *realism, const char *dir, sw_error *err);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_REPORT_H */
