#include "transmission_pass.h"

#include "gpu/programs.h"
#include "util/error.h"

#include <math.h>

void bvi_transmission_pass_release(bvi_transmission_pass *pass)
{
    glDeleteFramebuffers(1, &pass->framebuffer);
    glDeleteTextures(1, &pass->color);
    glDeleteRenderbuffers(1, &pass->depth);
    *pass = (bvi_transmission_pass){0};
}

static bv_result make(bvi_transmission_pass *pass, int width, int height)
{
    bvi_transmission_pass_release(pass);
    int levels = 1 + (int)floor(log2((double)(width > height ? width : height)));
    glGenTextures(1, &pass->color);
    glActiveTexture(GL_TEXTURE0 + BVI_UNIT_UPLOAD);
    glBindTexture(GL_TEXTURE_2D, pass->color);
    glTexStorage2D(GL_TEXTURE_2D, levels, GL_RGBA16F, width, height);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    glGenRenderbuffers(1, &pass->depth);
    glBindRenderbuffer(GL_RENDERBUFFER, pass->depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glGenFramebuffers(1, &pass->framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, pass->framebuffer);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, pass->color, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, pass->depth);
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        bvi_transmission_pass_release(pass);
        return bvi_fail(BV_ERROR_GL, "transmission pass: framebuffer %dx%d incomplete (0x%x)", width, height,
                        status);
    }
    pass->width = width;
    pass->height = height;
    return BV_SUCCESS;
}

bv_result bvi_transmission_pass_begin(bvi_transmission_pass *pass, int width, int height,
                                      const float clear[4])
{
    if (!pass->framebuffer || pass->width != width || pass->height != height) {
        bv_result result = make(pass, width, height);
        if (result != BV_SUCCESS) {
            return result;
        }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, pass->framebuffer);
    glViewport(0, 0, width, height);
    /* Linear radiance goes in as it is: no sRGB encoding on the way. */
    glDisable(GL_FRAMEBUFFER_SRGB);
    glEnable(GL_DEPTH_TEST);
    glCullFace(GL_BACK);
    glClearColor(clear[0], clear[1], clear[2], clear[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    return BV_SUCCESS;
}

void bvi_transmission_pass_end(bvi_transmission_pass *pass)
{
    glActiveTexture(GL_TEXTURE0 + BVI_UNIT_TRANSMISSION_FRAMEBUFFER);
    glBindTexture(GL_TEXTURE_2D, pass->color);
    glGenerateMipmap(GL_TEXTURE_2D);
    glEnable(GL_FRAMEBUFFER_SRGB);
}

float bvi_transmission_pass_levels(const bvi_transmission_pass *pass)
{
    return pass->width > 0 ? (float)log2((double)pass->width) : 0.0f;
}
