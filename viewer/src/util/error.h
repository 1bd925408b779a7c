/* Internal: recording the message that bv_last_error() returns. Callable from the C++ glue. */
#ifndef BV_ERROR_H
#define BV_ERROR_H

#include "bumpview.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Records a printf-style message for bv_last_error() and returns `result`, so that a failing
 * path reads `return bvi_fail(BV_ERROR_IO, "%s: cannot write: %s", path, why);`. */
#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
bv_result bvi_fail(bv_result result, const char *format, ...);

#ifdef __cplusplus
}
#endif

#endif
