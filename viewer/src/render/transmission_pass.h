/* Internal: the opaque scene behind transmissive surfaces, drawn first into a texture of the
 * target's size with a full mip chain, which those surfaces then sample at their refracted
 * screen position, blurrier (a coarser level) the rougher they are (the Khronos Sample
 * Viewer's approach). Made on the first render that needs it and kept with the target. */
#ifndef BV_TRANSMISSION_PASS_H
#define BV_TRANSMISSION_PASS_H

#include "bumpview.h"
#include "gpu/gl.h"

typedef struct bvi_transmission_pass {
    GLuint framebuffer, color, depth; /* color: RGBA16F, linear radiance, mipmapped */
    int width, height;
} bvi_transmission_pass;

/* Binds the pass's framebuffer (made or remade at width x height), cleared to `clear` (linear
 * RGBA), for the opaque draws. */
bv_result bvi_transmission_pass_begin(bvi_transmission_pass *pass, int width, int height,
                                      const float clear[4]);
/* Makes the mip chain and binds the texture to BVI_UNIT_TRANSMISSION_FRAMEBUFFER for the
 * transmissive draws; the caller binds its own framebuffer again. */
void bvi_transmission_pass_end(bvi_transmission_pass *pass);
/* log2 of the width: the level at which roughness 1 samples (the Sample Viewer's scale). */
float bvi_transmission_pass_levels(const bvi_transmission_pass *pass);
/* Deletes its GL objects (the target's context current). */
void bvi_transmission_pass_release(bvi_transmission_pass *pass);

#endif
