/* Internal: the viewer's input script (bv_viewer_desc.script_path): steps run in order through
 * the same handlers as the keyboard and mouse, for runs that must come out the same every time. */
#ifndef BV_VIEWER_SCRIPT_H
#define BV_VIEWER_SCRIPT_H

#include "bumpview.h"

typedef enum bvi_script_op {
    BVI_SCRIPT_KEY,    /* key CHAR | escape | f1 */
    BVI_SCRIPT_DRAG,   /* drag [shift+|ctrl+|alt+]left|right|middle X0 Y0 X1 Y1 */
    BVI_SCRIPT_SCROLL, /* scroll CLICKS */
    BVI_SCRIPT_DROP,   /* drop PATH */
    BVI_SCRIPT_SHOT,   /* shot PATH */
    BVI_SCRIPT_SLEEP,  /* sleep MS (events and file changes are handled meanwhile) */
    BVI_SCRIPT_QUIT,   /* quit */
} bvi_script_op;

/* Special keys of `key`, beside characters. */
enum { BVI_KEY_ESCAPE = -1, BVI_KEY_F1 = -2 };

/* Modifier bits and buttons: GLFW's values (viewer_run.c checks). */
enum { BVI_MOD_SHIFT = 1, BVI_MOD_CONTROL = 2, BVI_MOD_ALT = 4 };
enum { BVI_BUTTON_LEFT = 0, BVI_BUTTON_RIGHT = 1, BVI_BUTTON_MIDDLE = 2 };

typedef struct bvi_script_step {
    bvi_script_op op;
    int line;
    int key;        /* a character, or BVI_KEY_* */
    int button, mods;
    float from[2], to[2];
    float amount;   /* scroll clicks, sleep milliseconds */
    char *path;     /* drop, shot */
} bvi_script_step;

typedef struct bvi_script {
    bvi_script_step *steps;
    uint32_t count;
} bvi_script;

/* Reads the whole script; a bad line fails naming the file and line (BV_ERROR_INVALID_FILE). */
bv_result bvi_script_read(const char *path, bvi_script *out);
void bvi_script_free(bvi_script *script);

#endif
