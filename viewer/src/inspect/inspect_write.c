/* bv_inspect_report_write: the report is written onto a memory stream in the style asked for,
 * then handed to the caller's function in one piece. */
#include "inspect_write.h"

#include "util/error.h"

#include <stdlib.h>

bv_result bv_inspect_report_write(const bv_inspect_report *report, bv_inspect_style style,
                                  bv_write_fn write, void *user_data)
{
    if (!report || !write || (style != BV_INSPECT_TEXT && style != BV_INSPECT_JSON)) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_inspect_report_write: NULL argument or style %d",
                        (int)style);
    }
    char *text = NULL;
    size_t length = 0;
    FILE *out = open_memstream(&text, &length);
    if (!out) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: writing the report: out of memory", report->path);
    }
    if (style == BV_INSPECT_JSON) {
        bvi_inspect_write_json(out, report);
    } else {
        bvi_inspect_write_text(out, report);
    }
    bool failed = ferror(out) != 0;
    failed |= fclose(out) != 0;
    if (failed) {
        free(text);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: writing the report: out of memory", report->path);
    }
    write(text, length, user_data);
    free(text);
    return BV_SUCCESS;
}
