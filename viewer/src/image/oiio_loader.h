/* Internal: the OpenImageIO module, loaded on first use (oiio_loader.c). */
#ifndef BV_OIIO_LOADER_H
#define BV_OIIO_LOADER_H

#include "bumpview.h"
#include "oiio_module.h"

/* The module, loaded on the first call; else an error naming `path`, the file that needed it. */
bv_result bvi_oiio_get(const char *path, const bvi_oiio_module **out);

#endif
