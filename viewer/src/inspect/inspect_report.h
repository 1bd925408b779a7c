/* Internal: a bv_inspect_report and everything it points to, owned by one block list so that
 * bv_inspect_report_free frees it in one call. */
#ifndef BV_INSPECT_REPORT_H
#define BV_INSPECT_REPORT_H

#include "bumpview.h"

#include <stddef.h>

typedef struct bvi_block bvi_block;

typedef struct bvi_inspect_owner {
    bv_inspect_report report; /* first: the public pointer is the owner's */
    bvi_block *blocks;        /* every allocation of the report, newest first */
    bool out_of_memory;       /* an allocation failed; the report is not to be handed out */
    uint32_t finding_capacity, message_capacity;
} bvi_inspect_owner;

bvi_inspect_owner *bvi_inspect_owner_create(void);
void bvi_inspect_owner_free(bvi_inspect_owner *owner);

/* Zeroed memory owned by the report; NULL (and out_of_memory set) when there is none. */
void *bvi_inspect_alloc(bvi_inspect_owner *owner, size_t size);
/* A printf-formatted string owned by the report; "" when memory ran out. */
const char *bvi_inspect_printf(bvi_inspect_owner *owner, const char *format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Appends a finding (its message printf-formatted). */
void bvi_inspect_add_finding(bvi_inspect_owner *owner, bv_finding_severity severity,
                             bv_finding_code code, const char *subject, const char *format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;
/* Orders the findings (warnings first, each kind in the order found) and counts them. */
void bvi_inspect_sort_findings(bvi_inspect_owner *owner);

/* Appends one of the loader's messages. */
void bvi_inspect_add_load_message(bvi_inspect_owner *owner, const char *message);

#endif
