/* bv_inspect_report_write: the report is written onto a memory stream in the style asked for,
 * then handed to the caller's function in one piece. */
#include "inspect_write.h"

#include "util/error.h"
#include "util/report_write.h"

#include <stdio.h>

static void fill_json(FILE *out, const void *report)
{
    bvi_inspect_write_json(out, report);
}

static void fill_text(FILE *out, const void *report)
{
    bvi_inspect_write_text(out, report);
}

bv_result bv_inspect_report_write(const bv_inspect_report *report, bv_inspect_style style,
                                  bv_write_fn write, void *user_data)
{
    if (!report || !write || (style != BV_INSPECT_TEXT && style != BV_INSPECT_JSON)) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_inspect_report_write: NULL argument or style %d",
                        (int)style);
    }
    char what[1024];
    snprintf(what, sizeof what, "%s: writing the report", report->path);
    return bvi_report_write(what, style == BV_INSPECT_JSON ? fill_json : fill_text, report, write,
                            user_data);
}
