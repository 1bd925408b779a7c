/* The shared library's own translation unit: its code is the static core's, taken whole at link
 * time (cmake/install.cmake). Compiling the public header here alone, with the project's warnings,
 * checks that bumpview.h stands on its own as users include it. */
#include "bumpview.h"
