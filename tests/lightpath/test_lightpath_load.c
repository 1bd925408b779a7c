/* The light-path layers' parameters as loaded: every property of KHR_materials_transmission,
 * _volume, _dispersion, _iridescence and _anisotropy read from a generated file (textures with
 * their texCoord and KHR_texture_transform), the extensions' defaults where a material gives
 * an empty object, a file that requires all five loads, and a value outside its schema's range
 * refused with the file and the property named.
 * usage: test_lightpath_load WORK_DIR */
#include "check.h"
#include "layer_scene.h"
#include "load/scene.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define ALL_FIVE "\"KHR_materials_transmission\", \"KHR_materials_volume\", \"KHR_materials_dispersion\", " \
                 "\"KHR_materials_iridescence\", \"KHR_materials_anisotropy\", \"KHR_texture_transform\""

static const char *full_material =
    "{\"extensions\": {"
    "\"KHR_materials_transmission\": {\"transmissionFactor\": 0.75, \"transmissionTexture\": {\"index\": 0}},"
    "\"KHR_materials_volume\": {\"thicknessFactor\": 2.5, \"thicknessTexture\": {\"index\": 1, \"texCoord\": 0},"
    " \"attenuationDistance\": 0.125, \"attenuationColor\": [0.9, 0.5, 0.25]},"
    "\"KHR_materials_dispersion\": {\"dispersion\": 0.36},"
    "\"KHR_materials_iridescence\": {\"iridescenceFactor\": 0.5, \"iridescenceTexture\": {\"index\": 2},"
    " \"iridescenceIor\": 1.8, \"iridescenceThicknessMinimum\": 200, \"iridescenceThicknessMaximum\": 800,"
    " \"iridescenceThicknessTexture\": {\"index\": 3}},"
    "\"KHR_materials_anisotropy\": {\"anisotropyStrength\": 0.6, \"anisotropyRotation\": 1.57,"
    " \"anisotropyTexture\": {\"index\": 1, \"extensions\": {\"KHR_texture_transform\": {\"rotation\": 0.5,"
    " \"scale\": [2, 3]}}}}}}";

static const char *empty_material =
    "{\"extensions\": {\"KHR_materials_transmission\": {}, \"KHR_materials_volume\": {},"
    " \"KHR_materials_dispersion\": {}, \"KHR_materials_iridescence\": {}, \"KHR_materials_anisotropy\": {}}}";

static char textures_json[2048];

static const char *textures(void)
{
    int n = snprintf(textures_json, sizeof textures_json, ", \"images\": [{\"uri\": \"%s\"}", ls_png_uri(255, 0, 0));
    n += snprintf(textures_json + n, sizeof textures_json - (size_t)n, ", {\"uri\": \"%s\"}", ls_png_uri(0, 255, 0));
    n += snprintf(textures_json + n, sizeof textures_json - (size_t)n, ", {\"uri\": \"%s\"}], \"textures\": "
                  "[{\"source\": 0}, {\"source\": 1}, {\"source\": 2}, {\"source\": 0}]", ls_png_uri(0, 0, 255));
    return textures_json;
}

static bv_scene *load(const char *path)
{
    bv_scene *scene = NULL;
    bv_result result = bv_scene_create(&(bv_scene_desc){.path = path}, &scene);
    CHECK(result == BV_SUCCESS, "%s: %s", path, bv_last_error());
    return result == BV_SUCCESS ? scene : NULL;
}

static void close_to(float value, float expected, const char *name)
{
    CHECK(fabsf(value - expected) <= 1e-6f * fmaxf(1.0f, fabsf(expected)), "%s: %g, expected %g", name,
          (double)value, (double)expected);
}

static void check_full(const bvi_material *m)
{
    close_to(m->transmission_factor, 0.75f, "transmissionFactor");
    close_to(m->thickness_factor, 2.5f, "thicknessFactor");
    close_to(m->attenuation_distance, 0.125f, "attenuationDistance");
    close_to(m->attenuation_color[0], 0.9f, "attenuationColor[0]");
    close_to(m->attenuation_color[1], 0.5f, "attenuationColor[1]");
    close_to(m->attenuation_color[2], 0.25f, "attenuationColor[2]");
    close_to(m->dispersion, 0.36f, "dispersion");
    close_to(m->iridescence_factor, 0.5f, "iridescenceFactor");
    close_to(m->iridescence_ior, 1.8f, "iridescenceIor");
    close_to(m->iridescence_thickness_min, 200.0f, "iridescenceThicknessMinimum");
    close_to(m->iridescence_thickness_max, 800.0f, "iridescenceThicknessMaximum");
    close_to(m->anisotropy_strength, 0.6f, "anisotropyStrength");
    close_to(m->anisotropy_rotation, 1.57f, "anisotropyRotation");
    /* Textures 0 and 3 share image 0, which is loaded once. */
    int red = m->transmission_texture.image, green = m->thickness_texture.image;
    CHECK(red >= 0 && green >= 0 && red != green, "transmission and thickness images %d, %d", red, green);
    CHECK(m->iridescence_thickness_texture.image == red, "iridescence thickness image %d, expected %d",
          m->iridescence_thickness_texture.image, red);
    CHECK(m->iridescence_texture.image >= 0 && m->iridescence_texture.image != red &&
          m->iridescence_texture.image != green, "iridescence image %d", m->iridescence_texture.image);
    CHECK(m->anisotropy_texture.image == green, "anisotropy image %d, expected %d", m->anisotropy_texture.image, green);
    const bvi_texture_transform *t = &m->anisotropy_texture.transform;
    CHECK(t->present && fabsf(t->rotation - 0.5f) < 1e-6f && t->scale[0] == 2.0f && t->scale[1] == 3.0f,
          "anisotropy texture transform: present %d rotation %g scale %g %g", t->present, (double)t->rotation,
          (double)t->scale[0], (double)t->scale[1]);
}

static void check_defaults(const bvi_material *m)
{
    close_to(m->transmission_factor, 0.0f, "default transmissionFactor");
    close_to(m->thickness_factor, 0.0f, "default thicknessFactor");
    CHECK(isinf(m->attenuation_distance), "default attenuationDistance %g", (double)m->attenuation_distance);
    for (int c = 0; c < 3; c++) {
        close_to(m->attenuation_color[c], 1.0f, "default attenuationColor");
    }
    close_to(m->dispersion, 0.0f, "default dispersion");
    close_to(m->iridescence_factor, 0.0f, "default iridescenceFactor");
    close_to(m->iridescence_ior, 1.3f, "default iridescenceIor");
    close_to(m->iridescence_thickness_min, 100.0f, "default iridescenceThicknessMinimum");
    close_to(m->iridescence_thickness_max, 400.0f, "default iridescenceThicknessMaximum");
    close_to(m->anisotropy_strength, 0.0f, "default anisotropyStrength");
    close_to(m->anisotropy_rotation, 0.0f, "default anisotropyRotation");
    CHECK(m->transmission_texture.image < 0 && m->thickness_texture.image < 0 && m->iridescence_texture.image < 0 &&
          m->iridescence_thickness_texture.image < 0 && m->anisotropy_texture.image < 0,
          "default materials have no layer textures");
}

/* A material whose one property is outside its range: refused, naming the file and property. */
static void check_refused(const char *dir, const char *material, const char *property)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/lightpath_bad_%s.gltf", dir, property);
    ls_object quad = {.shape = LS_QUAD, .material = material};
    ls_scene scene = {.objects = &quad, .object_count = 1, .extensions_used = ALL_FIVE};
    if (!ls_write_gltf(path, &scene)) {
        CHECK(false, "cannot write %s", path);
        return;
    }
    bv_scene *loaded = NULL;
    bv_result result = bv_scene_create(&(bv_scene_desc){.path = path}, &loaded);
    const char *error = bv_last_error();
    CHECK(result == BV_ERROR_INVALID_FILE && strstr(error, path) && strstr(error, property),
          "%s: result %d, error \"%s\"", property, (int)result, error);
    bv_scene_destroy(loaded);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: test_lightpath_load WORK_DIR\n");
        return 2;
    }
    char path[1024];
    snprintf(path, sizeof path, "%s/lightpath_load.gltf", argv[1]);
    ls_object objects[2] = {{.shape = LS_QUAD, .material = full_material},
                            {.shape = LS_QUAD, .translation = {3, 0, 0}, .material = empty_material}};
    ls_scene scene = {.objects = objects, .object_count = 2, .extensions_used = ALL_FIVE,
                      .extensions_required = ALL_FIVE, .images_and_textures = textures()};
    CHECK(ls_write_gltf(path, &scene), "writing %s", path);
    bv_scene *loaded = load(path);
    if (loaded) {
        CHECK(loaded->data.material_count == 2, "%u materials", loaded->data.material_count);
        if (loaded->data.material_count == 2) {
            check_full(&loaded->data.materials[0]);
            check_defaults(&loaded->data.materials[1]);
        }
        bv_scene_destroy(loaded);
    }
    check_refused(argv[1], "{\"extensions\": {\"KHR_materials_volume\": {\"attenuationDistance\": 0}}}",
                  "attenuationDistance");
    check_refused(argv[1], "{\"extensions\": {\"KHR_materials_transmission\": {\"transmissionFactor\": 1.5}}}",
                  "transmissionFactor");
    check_refused(argv[1], "{\"extensions\": {\"KHR_materials_volume\": {\"attenuationColor\": [1, 2]}}}",
                  "attenuationColor");
    check_refused(argv[1], "{\"extensions\": {\"KHR_materials_anisotropy\": {\"anisotropyTexture\": {\"index\": 7}}}}",
                  "anisotropyTexture");
    return check_exit_code();
}
