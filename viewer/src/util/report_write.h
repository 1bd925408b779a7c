/* Internal: a report written onto a memory stream by `fill`, then handed to the caller's
 * bv_write_fn in one piece (bv_inspect_report_write, bv_normal_map_reports_write_json). */
#ifndef BV_REPORT_WRITE_H
#define BV_REPORT_WRITE_H

#include "bumpview.h"

#include <stdio.h>

typedef void (*bvi_report_fill_fn)(FILE *out, const void *report);

/* `what` names the report in the out-of-memory message ("x.gltf: writing the report"). */
bv_result bvi_report_write(const char *what, bvi_report_fill_fn fill, const void *report,
                           bv_write_fn write, void *user_data);

#endif
