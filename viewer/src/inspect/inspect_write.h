/* Internal: the two styles of bv_inspect_report_write, each onto a stdio stream. */
#ifndef BV_INSPECT_WRITE_H
#define BV_INSPECT_WRITE_H

#include "bumpview.h"
#include "inspect_findings.h"

#include <stdio.h>

void bvi_inspect_write_text(FILE *out, const bv_inspect_report *report);
void bvi_inspect_write_json(FILE *out, const bv_inspect_report *report);


#endif
