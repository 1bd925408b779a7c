/* `bumpview view [FILE] [options]` (and `bumpview FILE`): the interactive window. */
#ifndef BV_CLI_VIEW_COMMAND_H
#define BV_CLI_VIEW_COMMAND_H

#include <stdbool.h>

int run_view(int argc, char **argv);
/* Whether `bumpview ARG ...` means `bumpview view ARG ...`: ARG is no command but a file that
 * exists or is named .gltf / .glb. */
bool is_view_shortcut(const char *arg);

#endif
