#include "inspect_report.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct bvi_block {
    bvi_block *next;
    max_align_t data[]; /* aligned for anything */
};

bvi_inspect_owner *bvi_inspect_owner_create(void)
{
    return calloc(1, sizeof(bvi_inspect_owner));
}

void bvi_inspect_owner_free(bvi_inspect_owner *owner)
{
    if (!owner) {
        return;
    }
    for (bvi_block *block = owner->blocks; block;) {
        bvi_block *next = block->next;
        free(block);
        block = next;
    }
    free(owner->report.findings);
    free(owner->report.load_messages);
    free(owner);
}

void *bvi_inspect_alloc(bvi_inspect_owner *owner, size_t size)
{
    bvi_block *block = calloc(1, sizeof(bvi_block) + (size ? size : 1));
    if (!block) {
        owner->out_of_memory = true;
        return NULL;
    }
    block->next = owner->blocks;
    owner->blocks = block;
    return block->data;
}

static const char *format_string(bvi_inspect_owner *owner, const char *format, va_list args)
{
    va_list copy;
    va_copy(copy, args);
    int length = vsnprintf(NULL, 0, format, copy);
    va_end(copy);
    char *text = length >= 0 ? bvi_inspect_alloc(owner, (size_t)length + 1) : NULL;
    if (!text) {
        return "";
    }
    vsnprintf(text, (size_t)length + 1, format, args);
    return text;
}

const char *bvi_inspect_printf(bvi_inspect_owner *owner, const char *format, ...)
{
    va_list args;
    va_start(args, format);
    const char *text = format_string(owner, format, args);
    va_end(args);
    return text;
}

/* Room for one more element of a growing array; false (out_of_memory set) when there is none. */
static bool grow(bvi_inspect_owner *owner, void **array, uint32_t count, uint32_t *capacity, size_t size)
{
    if (count < *capacity) {
        return true;
    }
    uint32_t wanted = *capacity ? 2 * *capacity : 16;
    void *grown = realloc(*array, (size_t)wanted * size);
    if (!grown) {
        owner->out_of_memory = true;
        return false;
    }
    *array = grown;
    *capacity = wanted;
    return true;
}

void bvi_inspect_add_finding(bvi_inspect_owner *owner, bv_finding_severity severity,
                             bv_finding_code code, const char *subject, const char *format, ...)
{
    bv_inspect_report *r = &owner->report;
    if (!grow(owner, (void **)&r->findings, r->finding_count, &owner->finding_capacity, sizeof *r->findings)) {
        return;
    }
    va_list args;
    va_start(args, format);
    const char *message = format_string(owner, format, args);
    va_end(args);
    r->findings[r->finding_count++] = (bv_finding){
        .severity = severity,
        .code = code,
        .subject = bvi_inspect_printf(owner, "%s", subject),
        .message = message,
    };
}

void bvi_inspect_sort_findings(bvi_inspect_owner *owner)
{
    bv_inspect_report *r = &owner->report;
    /* A stable partition: warnings in their order, then notes in theirs. */
    bv_finding *sorted = malloc(((size_t)r->finding_count + 1) * sizeof *sorted);
    if (!sorted) {
        owner->out_of_memory = true;
        return;
    }
    uint32_t n = 0;
    for (int pass = 0; pass < 2; pass++) {
        bv_finding_severity wanted = pass == 0 ? BV_FINDING_WARNING : BV_FINDING_NOTE;
        for (uint32_t i = 0; i < r->finding_count; i++) {
            if (r->findings[i].severity == wanted) {
                sorted[n++] = r->findings[i];
            }
        }
        if (pass == 0) {
            r->warning_count = n;
        }
    }
    r->note_count = n - r->warning_count;
    if (n > 0) {
        memcpy(r->findings, sorted, (size_t)n * sizeof *sorted);
    }
    free(sorted);
}

void bvi_inspect_add_load_message(bvi_inspect_owner *owner, const char *message)
{
    bv_inspect_report *r = &owner->report;
    if (grow(owner, (void **)&r->load_messages, r->load_message_count, &owner->message_capacity,
             sizeof *r->load_messages)) {
        r->load_messages[r->load_message_count++] = bvi_inspect_printf(owner, "%s", message);
    }
}
