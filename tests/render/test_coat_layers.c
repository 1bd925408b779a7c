/* The coat layers against their specs' numbers: each scene is drawn with the layer and with it
 * stripped, under a uniform sky of radiance L (the renderer's ambient), no key light,
 * tone map none, exposure 0, so that a pixel inside the surface is the scene's linear radiance to
 * within an 8-bit sRGB step. The expected values come from the formulas (Schlick's Fresnel with
 * F0 from the ior, the Charlie sheen's albedo integrated here on the CPU), not from the shader.
 *  clearcoat:        over black, facing: + Fc (L - base), Fc = ((1.5 - 1) / (1.5 + 1))^2 = 0.04
 *  clearcoat_normal: a tilted coat normal map raises the coat's Fresnel to Schlick at its N.V,
 *                    in every storage format, and leaves the base's shading normal alone
 *  sheen:            the sheen's albedo E(N.V) added over black, small facing, large grazing
 *  ior:              ior 1 reflects nothing facing, 1.5 reflects 0.04
 *  specular:         specularFactor 0 removes the dielectric specular; specularColorFactor
 *                    scales F0 per channel
 * (coat_layers_test.py draws the shared Khronos assets with and without their layers.)
 * usage: test_coat_layers CASE ASSETS_DIR OUT_DIR */
#include "check.h"
#include "environment/hdr_write.h"

#include "render_util.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SIZE 128
#define PI 3.14159265358979
/* The uniform sky's radiance: the renderer's ambient without an environment (bv_view_desc), which
 * the layers' lighting functions return for every direction (shaders/ibl.glsl). */
#define L 0.25

/* A failure that leaves nothing to test. */
#define REQUIRE(condition, ...)                                                                 \
    do {                                                                                       \
        if (!(condition)) {                                                                    \
            fprintf(stderr, __VA_ARGS__);                                                      \
            fputc('\n', stderr);                                                               \
            exit(1);                                                                           \
        }                                                                                      \
    } while (0)

static const char *out_dir;
static rt_session session;
static bv_environment *white; /* a uniform environment of radiance L (see main) */

/* ---- scenes ------------------------------------------------------------------------------- */

/* A 2 x 2 quad facing +Z, or a unit UV sphere, written as NAME.bin; returns the vertex count
 * and the index count through `indices`. */
static int write_mesh(const char *name, bool is_sphere, int *index_count)
{
    enum { RINGS = 64, SEGMENTS = 128 };
    static float data[(RINGS + 1) * (SEGMENTS + 1) * 8];
    static uint32_t idx[RINGS * SEGMENTS * 6];
    int n = 0, k = 0;
    if (!is_sphere) {
        const float quad[4][8] = {{-1, -1, 0, 0, 0, 1, 0, 1}, {1, -1, 0, 0, 0, 1, 1, 1},
                                  {1, 1, 0, 0, 0, 1, 1, 0}, {-1, 1, 0, 0, 0, 1, 0, 0}};
        memcpy(data, quad, sizeof quad);
        const uint32_t q[6] = {0, 1, 2, 0, 2, 3};
        memcpy(idx, q, sizeof q);
        n = 4, k = 6;
    } else {
        for (int r = 0; r <= RINGS; r++) {
            for (int s = 0; s <= SEGMENTS; s++, n++) {
                double theta = PI * r / RINGS, phi = 2 * PI * s / SEGMENTS;
                float p[3] = {(float)(sin(theta) * sin(phi)), (float)cos(theta), (float)(sin(theta) * cos(phi))};
                float v[8] = {p[0], p[1], p[2], p[0], p[1], p[2], (float)s / SEGMENTS, (float)r / RINGS};
                memcpy(&data[8 * n], v, sizeof v);
            }
        }
        for (int r = 0; r < RINGS; r++) {
            for (int s = 0; s < SEGMENTS; s++) {
                uint32_t a = (uint32_t)(r * (SEGMENTS + 1) + s), b = a + SEGMENTS + 1;
                uint32_t t[6] = {a, b, a + 1, a + 1, b, b + 1};
                memcpy(&idx[k], t, sizeof t);
                k += 6;
            }
        }
    }
    char path[512];
    snprintf(path, sizeof path, "%s/%s.bin", out_dir, name);
    FILE *f = fopen(path, "wb");
    REQUIRE(f != NULL, "cannot write %s", path);
    fwrite(data, sizeof(float) * 8, (size_t)n, f);
    fwrite(idx, sizeof(uint32_t), (size_t)k, f);
    fclose(f);
    *index_count = k;
    return n;
}

/* NAME.gltf: the mesh with one material whose JSON is `material`; `images`: a JSON list of
 * image URIs, one texture each ("" for none). */
static bv_scene *scene_of(const char *name, bool is_sphere, const char *material, const char *images)
{
    int indices = 0, n = write_mesh(name, is_sphere, &indices);
    char path[512];
    snprintf(path, sizeof path, "%s/%s.gltf", out_dir, name);
    FILE *f = fopen(path, "w");
    REQUIRE(f != NULL, "cannot write %s", path);
    fprintf(f,
            "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0}],"
            "\"extensionsUsed\":[\"KHR_materials_clearcoat\",\"KHR_materials_sheen\",\"KHR_materials_ior\","
            "\"KHR_materials_specular\"],"
            "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0,\"NORMAL\":1,\"TEXCOORD_0\":2},"
            "\"indices\":3,\"material\":0}]}],\"materials\":[%s],"
            "\"buffers\":[{\"uri\":\"%s.bin\",\"byteLength\":%d}],"
            "\"bufferViews\":[{\"buffer\":0,\"byteLength\":%d,\"byteStride\":32},"
            "{\"buffer\":0,\"byteOffset\":%d,\"byteLength\":%d}],"
            "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":%d,\"type\":\"VEC3\","
            "\"min\":[-1,-1,%d],\"max\":[1,1,%d]},"
            "{\"bufferView\":0,\"byteOffset\":12,\"componentType\":5126,\"count\":%d,\"type\":\"VEC3\"},"
            "{\"bufferView\":0,\"byteOffset\":24,\"componentType\":5126,\"count\":%d,\"type\":\"VEC2\"},"
            "{\"bufferView\":1,\"componentType\":5125,\"count\":%d,\"type\":\"SCALAR\"}]",
            material, name, 32 * n + 4 * indices, 32 * n, 32 * n, 4 * indices, n, is_sphere ? -1 : 0,
            is_sphere ? 1 : 0, n, n, indices);
    if (images[0]) {
        fprintf(f, ",\"images\":%s,\"textures\":[{\"source\":0},{\"source\":1},{\"source\":2}]", images);
    }
    fprintf(f, "}\n");
    fclose(f);
    bv_scene *scene = rt_scene_load(path);
    REQUIRE(scene != NULL, "%s does not load", path);
    return scene;
}

/* A flat 4x4 RGB PNG of one colour (uncompressed deflate blocks, computed CRCs). */
static uint32_t crc32_of(const uint8_t *p, size_t n, uint32_t crc)
{
    crc = ~crc;
    for (size_t i = 0; i < n; i++) {
        crc ^= p[i];
        for (int b = 0; b < 8; b++) {
            crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
        }
    }
    return ~crc;
}

static void put32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v >> 24), p[1] = (uint8_t)(v >> 16), p[2] = (uint8_t)(v >> 8), p[3] = (uint8_t)v;
}

static void write_chunk(FILE *f, const char *type, const uint8_t *data, uint32_t n)
{
    uint8_t head[8];
    put32(head, n);
    memcpy(head + 4, type, 4);
    fwrite(head, 1, 8, f);
    if (n > 0) { /* IEND has no data (and data may be NULL) */
        fwrite(data, 1, n, f);
    }
    uint32_t crc = crc32_of(data, n, crc32_of((const uint8_t *)type, 4, 0));
    uint8_t tail[4];
    put32(tail, crc);
    fwrite(tail, 1, 4, f);
}

static void write_flat_png(const char *name, const uint8_t rgb[3])
{
    enum { W = 4, ROW = 1 + 3 * W, RAW = ROW * W };
    uint8_t raw[RAW];
    for (int y = 0; y < W; y++) {
        raw[y * ROW] = 0;
        for (int x = 0; x < W; x++) {
            memcpy(&raw[y * ROW + 1 + 3 * x], rgb, 3);
        }
    }
    uint8_t z[2 + 5 + RAW + 4] = {0x78, 0x01, 0x01, RAW & 0xff, RAW >> 8, (uint8_t)~RAW, (uint8_t)(~RAW >> 8)};
    memcpy(z + 7, raw, RAW);
    uint32_t a = 1, b = 0; /* Adler-32 */
    for (int i = 0; i < RAW; i++) {
        a = (a + raw[i]) % 65521, b = (b + a) % 65521;
    }
    put32(z + 7 + RAW, (b << 16) | a);
    uint8_t ihdr[13] = {0};
    put32(ihdr, W), put32(ihdr + 4, W), ihdr[8] = 8, ihdr[9] = 2;
    char path[512];
    snprintf(path, sizeof path, "%s/%s", out_dir, name);
    FILE *f = fopen(path, "wb");
    REQUIRE(f != NULL, "cannot write %s", path);
    fwrite("\x89PNG\r\n\x1a\n", 1, 8, f);
    write_chunk(f, "IHDR", ihdr, 13);
    write_chunk(f, "IDAT", z, sizeof z);
    write_chunk(f, "IEND", NULL, 0);
    fclose(f);
}

/* ---- rendering ---------------------------------------------------------------------------- */

static void render(bv_scene *scene, bv_normal_format format, bv_debug_view view, bool ortho, bv_image *out)
{
    bv_view_desc desc = {.environment = white, .no_key_light = true, .tone_map = BV_TONE_MAP_NONE,
                         .normal_format = format, .view = view, .camera.orthographic = ortho,
                         .custom_background = true, .background = {1.0f, 0.0f, 1.0f}};
    REQUIRE(rt_render(&session, scene, &desc, out), "render failed");
}

/* The linear value of channel c at the image's centre (a 2x2 mean). */
static double centre(const bv_image *image, int c)
{
    double sum = 0.0;
    for (int y = SIZE / 2 - 1; y <= SIZE / 2; y++) {
        for (int x = SIZE / 2 - 1; x <= SIZE / 2; x++) {
            sum += rt_srgb_to_linear(image->pixels[3 * (y * SIZE + x) + c] / 255.0);
        }
    }
    return sum / 4.0;
}

static double schlick(double f0, double cos_theta)
{
    return f0 + (1.0 - f0) * pow(1.0 - cos_theta, 5.0);
}

static void check_near(double got, double want, double tolerance, const char *what)
{
    printf("  %-58s %.4f (expected %.4f +- %.4f)\n", what, got, want, tolerance);
    CHECK(fabs(got - want) <= tolerance, "%s: %.4f, expected %.4f", what, got, want);
}

#define BLACK_BASE "\"pbrMetallicRoughness\":{\"baseColorFactor\":[0,0,0,1],\"metallicFactor\":0,\"roughnessFactor\":0.05}"

/* ---- cases -------------------------------------------------------------------------------- */

static void case_clearcoat(void)
{
    bv_scene *coated = scene_of("coat", false, "{" BLACK_BASE ",\"extensions\":{\"KHR_materials_clearcoat\":"
                                "{\"clearcoatFactor\":1,\"clearcoatRoughnessFactor\":0}}}", "");
    bv_scene *bare = scene_of("coat-stripped", false, "{" BLACK_BASE "}", "");
    bv_image with = {0}, without = {0};
    render(coated, BV_NORMAL_FORMAT_RGB8, BV_VIEW_LIT, false, &with);
    render(bare, BV_NORMAL_FORMAT_RGB8, BV_VIEW_LIT, false, &without);
    rt_save(&with, out_dir, "coat.png");
    double base = centre(&without, 1), fc = pow(0.5 / 2.5, 2.0);
    check_near(base, L * 0.04, 0.0015, "black dielectric alone, facing (F0 0.04)");
    check_near(centre(&with, 1) - base, fc * (L - base), 0.0015, "clearcoat 1 adds Fc (L - base)");
    bv_image_free(&with), bv_image_free(&without);
    bv_scene_destroy(coated), bv_scene_destroy(bare);
}

static void case_clearcoat_normal(void)
{
    /* A coat normal tilted 60 degrees about +Y: stored as 8 bits, decoded as glTF says. */
    const uint8_t texel[3] = {238, 128, 191};
    write_flat_png("tilted.png", texel);
    double n[3];
    for (int c = 0; c < 3; c++) {
        n[c] = texel[c] / 255.0 * 2.0 - 1.0;
    }
    double cos_v = n[2] / sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const char *images = "[{\"uri\":\"tilted.png\"},{\"uri\":\"tilted.png\"},{\"uri\":\"tilted.png\"}]";
    bv_scene *mapped = scene_of("coat-normal", false, "{" BLACK_BASE ",\"extensions\":{\"KHR_materials_clearcoat\":"
                                "{\"clearcoatFactor\":1,\"clearcoatNormalTexture\":{\"index\":0}}}}", images);
    bv_scene *flat = scene_of("coat-flat", false, "{" BLACK_BASE ",\"extensions\":{\"KHR_materials_clearcoat\":"
                              "{\"clearcoatFactor\":1}}}", "");
    bv_image image = {0}, flat_image = {0}, normals = {0}, flat_normals = {0};
    render(flat, BV_NORMAL_FORMAT_RGB8, BV_VIEW_LIT, false, &flat_image);
    bv_scene *bare = scene_of("coat-normal-stripped", false, "{" BLACK_BASE "}", "");
    bv_image bare_image = {0};
    render(bare, BV_NORMAL_FORMAT_RGB8, BV_VIEW_LIT, false, &bare_image);
    double base = centre(&bare_image, 1);
    const bv_normal_format formats[] = {BV_NORMAL_FORMAT_RGB8, BV_NORMAL_FORMAT_RG8, BV_NORMAL_FORMAT_OCT8,
                                        BV_NORMAL_FORMAT_RGB16F};
    for (size_t i = 0; i < sizeof formats / sizeof formats[0]; i++) {
        render(mapped, formats[i], BV_VIEW_LIT, false, &image);
        char what[96];
        snprintf(what, sizeof what, "coat normal at N.V %.3f (%s): Fc (L - base)", cos_v,
                 bv_normal_format_name(formats[i]));
        check_near(centre(&image, 1) - base, schlick(0.04, cos_v) * (L - base), 0.002, what);
        bv_image_free(&image);
    }
    check_near(centre(&flat_image, 1) - base, schlick(0.04, 1.0) * (L - base), 0.0015, "flat coat: Fc (L - base)");
    /* The base's shading normal (the normal view) is the geometric one with or without the map. */
    render(mapped, BV_NORMAL_FORMAT_RGB8, BV_VIEW_NORMAL, false, &normals);
    render(flat, BV_NORMAL_FORMAT_RGB8, BV_VIEW_NORMAL, false, &flat_normals);
    CHECK(memcmp(normals.pixels, flat_normals.pixels, (size_t)SIZE * SIZE * 3) == 0,
          "the coat's normal map moved the base's shading normal");
    printf("  the normal view (the base's shading normal) is unchanged by the coat's map\n");
    bv_image_free(&flat_image), bv_image_free(&bare_image), bv_image_free(&normals), bv_image_free(&flat_normals);
    bv_scene_destroy(mapped), bv_scene_destroy(flat), bv_scene_destroy(bare);
}

/* Charlie sheen's directional albedo E(N.V) = integral of D V (N.L) over the hemisphere, with the
 * distribution and the visibility of Estevez and Kulla 2017, integrated here by midpoint rule. */
static double lambda_fit(double x, double alpha)
{
    double t = (1.0 - alpha) * (1.0 - alpha);
    double a = 21.5473 + (25.3245 - 21.5473) * t, b = 3.82987 + (3.32435 - 3.82987) * t;
    double c = 0.19823 + (0.16801 - 0.19823) * t, d = -1.97760 + (-1.27393 + 1.97760) * t;
    double e = -4.32054 + (-4.85967 + 4.32054) * t;
    return a / (1.0 + b * pow(x, c)) + d * x + e;
}

static double lambda(double cos_theta, double alpha)
{
    return cos_theta < 0.5 ? exp(lambda_fit(cos_theta, alpha))
                           : exp(2.0 * lambda_fit(0.5, alpha) - lambda_fit(1.0 - cos_theta, alpha));
}

static double sheen_albedo(double n_dot_v, double roughness)
{
    double alpha = roughness * roughness, sum = 0.0;
    double v[3] = {sqrt(1.0 - n_dot_v * n_dot_v), 0.0, n_dot_v};
    enum { T = 256, P = 512 };
    for (int i = 0; i < T; i++) {
        double theta = (i + 0.5) / T * PI / 2, st = sin(theta), ct = cos(theta);
        for (int j = 0; j < P; j++) {
            double phi = (j + 0.5) / P * 2 * PI;
            double l[3] = {st * cos(phi), st * sin(phi), ct}, h[3];
            double len = 0.0;
            for (int k = 0; k < 3; k++) {
                h[k] = l[k] + v[k], len += h[k] * h[k];
            }
            double n_dot_h = h[2] / sqrt(len), sin2 = 1.0 - n_dot_h * n_dot_h;
            double dist = (2.0 + 1.0 / alpha) * pow(sin2, 0.5 / alpha) / (2.0 * PI);
            double vis = 1.0 / ((1.0 + lambda(n_dot_v, alpha) + lambda(ct, alpha)) * 4.0 * n_dot_v * ct);
            sum += dist * fmin(vis, 1.0) * ct * st * (PI / 2 / T) * (2 * PI / P);
        }
    }
    return sum;
}

/* Along the centre row of an orthographic view of the unit sphere: the linear green at the
 * pixel nearest N.V = `cos_v`, and that pixel's actual N.V. */
static double sphere_at(const bv_image *image, double cos_v, double *actual)
{
    int y = SIZE / 2, left = -1, right = -1;
    for (int x = 0; x < SIZE; x++) {
        const uint8_t *p = &image->pixels[3 * (y * SIZE + x)];
        bool key = p[0] == 255 && p[1] == 0 && p[2] == 255;
        if (!key && left < 0) {
            left = x;
        }
        if (!key) {
            right = x;
        }
    }
    double cx = (left + right + 1) / 2.0, radius = (right + 1 - left) / 2.0;
    int x = (int)floor(cx + radius * sqrt(1.0 - cos_v * cos_v));
    double r = (x + 0.5 - cx) / radius;
    *actual = sqrt(fmax(0.0, 1.0 - r * r));
    return rt_srgb_to_linear(image->pixels[3 * (y * SIZE + x) + 1] / 255.0);
}

static void case_sheen(void)
{
    const double roughness = 0.5;
    bv_scene *sheen = scene_of("sheen", true, "{" BLACK_BASE ",\"extensions\":{\"KHR_materials_sheen\":"
                               "{\"sheenColorFactor\":[0,1,0],\"sheenRoughnessFactor\":0.5}}}", "");
    bv_scene *bare = scene_of("sheen-stripped", true, "{" BLACK_BASE "}", "");
    bv_image with = {0}, without = {0};
    render(sheen, BV_NORMAL_FORMAT_RGB8, BV_VIEW_LIT, true, &with);
    render(bare, BV_NORMAL_FORMAT_RGB8, BV_VIEW_LIT, true, &without);
    rt_save(&with, out_dir, "sheen.png");
    double added[2];
    const double where[2] = {1.0, 0.25};
    for (int i = 0; i < 2; i++) {
        double cos_v, cos_v2;
        double g = sphere_at(&with, where[i], &cos_v), g0 = sphere_at(&without, where[i], &cos_v2);
        double e = sheen_albedo(fmax(cos_v, 0.02), roughness);
        char what[96];
        snprintf(what, sizeof what, "sheen over black at N.V %.2f: L E + base (1 - E)", cos_v);
        /* N.V changes fast across a grazing pixel: 15% more leeway for where the pixel samples. */
        check_near(g, L * e + g0 * (1.0 - e), 0.006 + 0.15 * (L * e + g0 * (1.0 - e)), what);
        added[i] = g - g0;
    }
    printf("  sheen added: %.4f facing, %.4f grazing\n", added[0], added[1]);
    CHECK(added[1] > 2.0 * added[0] && added[1] > 0.025, "the sheen does not rise toward grazing angles");
    bv_image_free(&with), bv_image_free(&without);
    bv_scene_destroy(sheen), bv_scene_destroy(bare);
}

static void case_ior(void)
{
    bv_scene *one = scene_of("ior-1", false, "{" BLACK_BASE ",\"extensions\":{\"KHR_materials_ior\":{\"ior\":1.0}}}", "");
    bv_scene *two = scene_of("ior-2", false, "{" BLACK_BASE ",\"extensions\":{\"KHR_materials_ior\":{\"ior\":2.0}}}", "");
    bv_scene *bare = scene_of("ior-stripped", false, "{" BLACK_BASE "}", "");
    bv_image a = {0}, b = {0}, c = {0};
    render(one, BV_NORMAL_FORMAT_RGB8, BV_VIEW_LIT, false, &a);
    render(two, BV_NORMAL_FORMAT_RGB8, BV_VIEW_LIT, false, &b);
    render(bare, BV_NORMAL_FORMAT_RGB8, BV_VIEW_LIT, false, &c);
    check_near(centre(&a, 1), 0.0, 0.001, "ior 1.0, facing: F0 0");
    check_near(centre(&c, 1), L * pow(0.5 / 2.5, 2.0), 0.0015, "stripped (ior 1.5), facing: L F0, F0 0.04");
    check_near(centre(&b, 1), L * pow(1.0 / 3.0, 2.0), 0.002, "ior 2.0, facing: L F0, F0 1/9");
    bv_image_free(&a), bv_image_free(&b), bv_image_free(&c);
    bv_scene_destroy(one), bv_scene_destroy(two), bv_scene_destroy(bare);
}

static void case_specular(void)
{
    bv_scene *off = scene_of("specular-0", false, "{" BLACK_BASE ",\"extensions\":{\"KHR_materials_specular\":"
                             "{\"specularFactor\":0}}}", "");
    bv_scene *tinted = scene_of("specular-tint", false, "{" BLACK_BASE ",\"extensions\":{\"KHR_materials_specular\":"
                                "{\"specularColorFactor\":[0.5,1,1]}}}", "");
    bv_scene *bare = scene_of("specular-stripped", false, "{" BLACK_BASE "}", "");
    bv_image a = {0}, b = {0}, c = {0};
    render(off, BV_NORMAL_FORMAT_RGB8, BV_VIEW_LIT, false, &a);
    render(tinted, BV_NORMAL_FORMAT_RGB8, BV_VIEW_LIT, false, &b);
    render(bare, BV_NORMAL_FORMAT_RGB8, BV_VIEW_LIT, false, &c);
    check_near(centre(&a, 1), 0.0, 0.001, "specularFactor 0, facing: no reflection");
    check_near(centre(&c, 1), L * 0.04, 0.0015, "stripped, facing: L 0.04");
    check_near(centre(&b, 0), L * 0.02, 0.0015, "specularColorFactor red 0.5: L F0, F0 0.02");
    check_near(centre(&b, 1), L * 0.04, 0.0015, "specularColorFactor green 1: L F0, F0 0.04");
    bv_image_free(&a), bv_image_free(&b), bv_image_free(&c);
    bv_scene_destroy(off), bv_scene_destroy(tinted), bv_scene_destroy(bare);
}

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: test_coat_layers CASE ASSETS_DIR OUT_DIR\n");
        return 2;
    }
    out_dir = argv[3];
    REQUIRE(rt_session_open(&session, SIZE, SIZE), "no context");
    /* The sky: a uniform white environment of radiance L, through the same .hdr read, prefilter
     * and IBL lookups as a user's file. */
    static float sky[64 * 32 * 3];
    for (size_t i = 0; i < sizeof sky / sizeof sky[0]; i++) {
        sky[i] = (float)L;
    }
    char sky_path[1024];
    snprintf(sky_path, sizeof sky_path, "%s/coat-white-sky.hdr", out_dir);
    REQUIRE(hdr_write(sky_path, 64, 32, sky), "%s: cannot be written", sky_path);
    REQUIRE(bv_environment_load(&(bv_environment_desc){.path = sky_path, .cache_dir = "",
                                                       .specular_size = 64},
                                &white) == BV_SUCCESS,
            "%s: %s", sky_path, bv_last_error());
    const char *name = argv[1];
    printf("%s:\n", name);
    if (!strcmp(name, "clearcoat")) {
        case_clearcoat();
    } else if (!strcmp(name, "clearcoat_normal")) {
        case_clearcoat_normal();
    } else if (!strcmp(name, "sheen")) {
        case_sheen();
    } else if (!strcmp(name, "ior")) {
        case_ior();
    } else if (!strcmp(name, "specular")) {
        case_specular();
    } else {
        fprintf(stderr, "unknown case %s\n", name);
        return 2;
    }
    rt_session_close(&session);
    bv_environment_destroy(white);
    return check_exit_code();
}
