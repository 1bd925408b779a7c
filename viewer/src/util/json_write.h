/* Internal: the pieces of JSON output that several writers share. */
#ifndef BV_JSON_WRITE_H
#define BV_JSON_WRITE_H

#include <stdbool.h>
#include <stdio.h>

/* `text` as a JSON string, quotes included (NULL as ""); control bytes as \u00XX. */
void bvi_json_string(FILE *out, const char *text);
/* "true" or "false". */
const char *bvi_json_bool(bool value);

#endif
