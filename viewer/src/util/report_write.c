#include "report_write.h"

#include "error.h"

#include <stdlib.h>

bv_result bvi_report_write(const char *what, bvi_report_fill_fn fill, const void *report,
                           bv_write_fn write, void *user_data)
{
    char *text = NULL;
    size_t length = 0;
    FILE *out = open_memstream(&text, &length);
    if (!out) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: out of memory", what);
    }
    fill(out, report);
    bool failed = ferror(out) != 0;
    failed |= fclose(out) != 0;
    if (failed) {
        free(text);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: out of memory", what);
    }
    write(text, length, user_data);
    free(text);
    return BV_SUCCESS;
}
