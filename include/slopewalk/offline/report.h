/*
 * slopewalk/offline/report.h - the fit's report: the paper's figures as SVG, their numbers as
 * JSON, and a page showing them (offline/report).
 *
 * Part of the offline API; slopewalk_offline.h includes every part and states the conventions
 * on errors, threads and allocation that hold here too.
 */
#ifndef SLOPEWALK_OFFLINE_REPORT_H
#define SLOPEWALK_OFFLINE_REPORT_H

#include "error.h"
#include "fit.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Writes the fit's report into dir (created if missing): report.json (eigenvalues, cumulative
 * contribution, r per component, selection, lines, cycle durations, every sample's scores),
 * one SVG per figure of the paper (Fig. 6, 7, 8, 9, 10, 14) and index.html showing them.
 * Errors: SW_ERROR_INVALID_ARGUMENT, SW_ERROR_IO, SW_ERROR_OUT_OF_MEMORY. */
sw_result sw_report_write(const sw_fit *fit, const char *dir, sw_error *err);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_REPORT_H */
