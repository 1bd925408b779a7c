/* Reading the viewer's input script: one step a line; a line starting with '#' is a comment. */
#include "viewer_script.h"

#include "util/error.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_LINE 4096

static char *trim(char *text)
{
    while (isspace((unsigned char)*text)) {
        text++;
    }
    char *end = text + strlen(text);
    while (end > text && isspace((unsigned char)end[-1])) {
        *--end = '\0';
    }
    return text;
}

static bool parse_key(const char *text, int *key)
{
    if (strcmp(text, "escape") == 0) {
        *key = BVI_KEY_ESCAPE;
    } else if (strcmp(text, "f1") == 0) {
        *key = BVI_KEY_F1;
    } else if (strcmp(text, "space") == 0) {
        *key = ' ';
    } else if (strlen(text) == 1 && isgraph((unsigned char)text[0])) {
        *key = (unsigned char)text[0];
    } else {
        return false;
    }
    return true;
}

static bool parse_button(const char *text, int *button, int *mods)
{
    *mods = 0;
    static const struct {
        const char *prefix;
        int mod;
    } prefixes[] = {{"shift+", BVI_MOD_SHIFT}, {"ctrl+", BVI_MOD_CONTROL}, {"alt+", BVI_MOD_ALT}};
    for (bool found = true; found;) {
        found = false;
        for (size_t i = 0; i < sizeof prefixes / sizeof prefixes[0]; i++) {
            size_t n = strlen(prefixes[i].prefix);
            if (strncmp(text, prefixes[i].prefix, n) == 0) {
                *mods |= prefixes[i].mod;
                text += n;
                found = true;
            }
        }
    }
    if (strcmp(text, "left") == 0) {
        *button = BVI_BUTTON_LEFT;
    } else if (strcmp(text, "right") == 0) {
        *button = BVI_BUTTON_RIGHT;
    } else if (strcmp(text, "middle") == 0) {
        *button = BVI_BUTTON_MIDDLE;
    } else {
        return false;
    }
    return true;
}

static bool parse_number(const char *text, float *out)
{
    char *end = NULL;
    errno = 0;
    double value = strtod(text, &end);
    if (end == text || *end != '\0' || errno != 0 || !isfinite(value)) {
        return false;
    }
    *out = (float)value;
    return true;
}

/* One line's step; false with `why` for a bad one. */
static bool parse_step(char *line, bvi_script_step *step, const char **why)
{
    char *rest = line;
    char *word = rest;
    while (*rest && !isspace((unsigned char)*rest)) {
        rest++;
    }
    if (*rest) {
        *rest++ = '\0';
    }
    rest = trim(rest);
    if (strcmp(word, "key") == 0) {
        step->op = BVI_SCRIPT_KEY;
        *why = "key: expected one character, space, escape or f1";
        return parse_key(rest, &step->key);
    }
    if (strcmp(word, "drag") == 0) {
        step->op = BVI_SCRIPT_DRAG;
        *why = "drag: expected [shift+|ctrl+|alt+]left|right|middle X0 Y0 X1 Y1";
        char button[64], extra[2];
        float v[4];
        if (sscanf(rest, "%63s %f %f %f %f %1s", button, &v[0], &v[1], &v[2], &v[3], extra) != 5 ||
            !parse_button(button, &step->button, &step->mods)) {
            return false;
        }
        for (int i = 0; i < 4; i++) {
            if (!isfinite(v[i])) {
                return false;
            }
        }
        step->from[0] = v[0], step->from[1] = v[1], step->to[0] = v[2], step->to[1] = v[3];
        return true;
    }
    if (strcmp(word, "scroll") == 0 || strcmp(word, "sleep") == 0) {
        bool scroll = word[1] == 'c';
        step->op = scroll ? BVI_SCRIPT_SCROLL : BVI_SCRIPT_SLEEP;
        *why = scroll ? "scroll: expected a number of clicks" : "sleep: expected milliseconds from 0 to 600000";
        return parse_number(rest, &step->amount) &&
               (scroll || (step->amount >= 0.0f && step->amount <= 600000.0f));
    }
    if (strcmp(word, "drop") == 0 || strcmp(word, "shot") == 0) {
        step->op = word[0] == 'd' ? BVI_SCRIPT_DROP : BVI_SCRIPT_SHOT;
        *why = "expected a path";
        if (!*rest || !(step->path = strdup(rest))) {
            return false;
        }
        return true;
    }
    if (strcmp(word, "quit") == 0) {
        step->op = BVI_SCRIPT_QUIT;
        *why = "quit takes nothing";
        return *rest == '\0';
    }
    *why = "unknown step (key, drag, scroll, drop, shot, sleep, quit)";
    return false;
}

static bv_result add_step(bvi_script *script, uint32_t *capacity, const bvi_script_step *step)
{
    if (script->count == *capacity) {
        uint32_t grown = *capacity ? 2 * *capacity : 16;
        bvi_script_step *steps = realloc(script->steps, grown * sizeof *steps);
        if (!steps) {
            return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "script: out of memory");
        }
        script->steps = steps;
        *capacity = grown;
    }
    script->steps[script->count++] = *step;
    return BV_SUCCESS;
}

bv_result bvi_script_read(const char *path, bvi_script *out)
{
    *out = (bvi_script){0};
    FILE *file = fopen(path, "r");
    if (!file) {
        return bvi_fail(BV_ERROR_INVALID_FILE, "%s: cannot read the script: %s", path, strerror(errno));
    }
    char line[MAX_LINE];
    uint32_t capacity = 0;
    bv_result result = BV_SUCCESS;
    for (int number = 1; result == BV_SUCCESS && fgets(line, sizeof line, file); number++) {
        if (!strchr(line, '\n') && !feof(file)) {
            result = bvi_fail(BV_ERROR_INVALID_FILE, "%s:%d: line longer than %d characters", path,
                              number, MAX_LINE - 2);
            break;
        }
        char *text = trim(line);
        if (!*text || *text == '#') {
            continue;
        }
        bvi_script_step step = {.line = number};
        const char *why = "";
        if (!parse_step(text, &step, &why)) {
            free(step.path);
            result = bvi_fail(BV_ERROR_INVALID_FILE, "%s:%d: %s", path, number, why);
        } else if ((result = add_step(out, &capacity, &step)) != BV_SUCCESS) {
            free(step.path);
        }
    }
    if (result == BV_SUCCESS && ferror(file)) {
        result = bvi_fail(BV_ERROR_INVALID_FILE, "%s: cannot read the script", path);
    }
    fclose(file);
    if (result != BV_SUCCESS) {
        bvi_script_free(out);
    }
    return result;
}

void bvi_script_free(bvi_script *script)
{
    for (uint32_t i = 0; i < script->count; i++) {
        free(script->steps[i].path);
    }
    free(script->steps);
    *script = (bvi_script){0};
}
