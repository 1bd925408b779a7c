/* Environments on the CPU (environment/): the white furnace through both prefiltered chains and
 * the SH irradiance, the split-sum LUT against brute-force integration written here, the
 * panorama's orientation against the Khronos Sample Viewer's formulas written out again here,
 * the GGX lobe widening with roughness, the cache (hits, identical data, corrupted entries
 * recomputed with a warning) and bad files named in their errors.
 * Usage: test_environment SHARED_ENVIRONMENTS_DIR WORK_DIR */
#include "bumpview.h"

#include "environment/cube_map.h"
#include "environment/environment_data.h"
#include "environment/panorama.h"
#include "environment/prefilter.h"
#include "environment/spherical_harmonics.h"
#include "normalmap/half_float.h"
#include "util/large_alloc.h"

#include "check.h"
#include "hdr_write.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define PI 3.14159265358979323846

static const char *work_dir;

static void work_path(const char *name, char *out, size_t size)
{
    snprintf(out, size, "%s/%s", work_dir, name);
}

/* A panorama from a function of the world direction, through the mapping under test. */
static bvi_panorama panorama_of(int width, void (*radiance)(const float d[3], float out[3]))
{
    bvi_panorama p = {width, width / 2, bvi_large_alloc((size_t)width * (width / 2) * 3 * sizeof(float))};
    for (int y = 0; y < p.height; y++) {
        for (int x = 0; x < width; x++) {
            float d[3];
            bvi_panorama_direction((x + 0.5f) / (float)width, (y + 0.5f) / (float)p.height, d);
            radiance(d, p.rgb + ((size_t)y * width + x) * 3);
        }
    }
    return p;
}

static void free_environment(bv_environment *e)
{
    bvi_cube_chain_free(&e->specular);
    bvi_cube_chain_free(&e->sheen);
}

static void white(const float d[3], float out[3])
{
    (void)d;
    out[0] = out[1] = out[2] = 1.0f;
}

static double chain_worst(const bvi_cube_chain *chain, double expected)
{
    double worst = 0.0;
    for (int l = 0; l < chain->levels; l++) {
        size_t count = bvi_cube_level_bytes(chain->edge, l) / sizeof(uint16_t);
        for (size_t i = 0; i < count; i++) {
            double error = fabs(bvi_half_to_float(chain->level[l][i]) - expected) / expected;
            worst = error > worst ? error : worst;
        }
    }
    return worst;
}

static void test_furnace(void)
{
    bvi_panorama p = panorama_of(256, white);
    bv_environment e;
    memset(&e, 0, sizeof e);
    CHECK(bvi_environment_prefilter(&p, 128, &e) == BV_SUCCESS, "%s", bv_last_error());
    double specular = chain_worst(&e.specular, 1.0), sheen = chain_worst(&e.sheen, 1.0);
    double sh_worst = 0.0;
    for (int i = 0; i < 2000; i++) { /* a Fibonacci sphere of normals */
        double z = 1.0 - (2.0 * i + 1.0) / 2000.0, r = sqrt(1.0 - z * z), phi = i * 2.399963229728653;
        float n[3] = {(float)(r * cos(phi)), (float)z, (float)(r * sin(phi))}, out[3];
        bvi_sh_evaluate(e.sh, n, out);
        for (int c = 0; c < 3; c++) {
            sh_worst = fabs(out[c] - 1.0) > sh_worst ? fabs(out[c] - 1.0) : sh_worst;
        }
    }
    printf("furnace: worst relative error, GGX chain %.5f%% (%d levels), sheen chain %.5f%% (%d levels), "
           "SH irradiance %.5f%%\n", 100 * specular, e.specular.levels, 100 * sheen, e.sheen.levels,
           100 * sh_worst);
    CHECK(e.specular.levels == 5 && e.sheen.levels == 3, "%d %d levels", e.specular.levels, e.sheen.levels);
    CHECK(specular < 0.005, "GGX chain off by %g", specular);
    CHECK(sheen < 0.005, "sheen chain off by %g", sheen);
    CHECK(sh_worst < 0.005, "SH irradiance off by %g", sh_worst);
    free_environment(&e);
    bvi_panorama_free(&p);
}

/* The LUT's three integrals by the midpoint rule over the hemisphere of L, from the formulas of
 * the glTF specification's appendix B (GGX D, height-correlated Smith V, Schlick's Fresnel) and
 * of Estevez and Kulla (Charlie D) with Ashikhmin's V: no importance sampling. */
static void brute_force_lut(double n_dot_v, double roughness, double out[3])
{
    const int steps = 700;
    double alpha = roughness * roughness, a2 = alpha * alpha;
    double v[3] = {sqrt(1.0 - n_dot_v * n_dot_v), 0.0, n_dot_v};
    double a = 0.0, b = 0.0, sheen = 0.0;
    for (int ti = 0; ti < steps; ti++) {
        double theta = (ti + 0.5) * (PI / 2) / steps, st = sin(theta), ct = cos(theta);
        for (int pi = 0; pi < 2 * steps; pi++) {
            double phi = (pi + 0.5) * PI / steps;
            double l[3] = {st * cos(phi), st * sin(phi), ct};
            double h[3] = {l[0] + v[0], l[1] + v[1], l[2] + v[2]};
            double hl = sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
            double n_dot_h = h[2] / hl, v_dot_h = (v[0] * h[0] + v[2] * h[2]) / hl;
            double dw = st * ((PI / 2) / steps) * (PI / steps);
            double denominator = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
            double d = a2 / (PI * denominator * denominator);
            double vis = 0.5 / (ct * sqrt(n_dot_v * n_dot_v * (1.0 - a2) + a2) +
                                n_dot_v * sqrt(ct * ct * (1.0 - a2) + a2));
            double fc = pow(1.0 - v_dot_h, 5.0);
            a += (1.0 - fc) * d * vis * ct * dw;
            b += fc * d * vis * ct * dw;
            double sin2_h = 1.0 - n_dot_h * n_dot_h;
            double charlie = (2.0 + 1.0 / alpha) * pow(sin2_h, 0.5 / alpha) / (2.0 * PI);
            double ashikhmin = 1.0 / (4.0 * (ct + n_dot_v - ct * n_dot_v));
            sheen += charlie * (ashikhmin > 1.0 ? 1.0 : ashikhmin) * ct * dw;
        }
    }
    out[0] = a;
    out[1] = b;
    out[2] = sheen;
}

static void test_lut(void)
{
    const bvi_brdf_lut *lut = bvi_brdf_lut_get();
    CHECK(lut && lut->size == 128 && lut->texels, "no LUT");
    if (!lut || !lut->texels) {
        return;
    }
    int n = lut->size;
    static const int columns[] = {25, 64, 115}, rows[] = {38, 77, 115};
    double worst = 0.0;
    for (int ci = 0; ci < 3; ci++) {
        for (int ri = 0; ri < 3; ri++) {
            int i = columns[ci], j = rows[ri];
            double expected[3];
            brute_force_lut((i + 0.5) / n, (j + 0.5) / n, expected);
            for (int c = 0; c < 3; c++) {
                double got = bvi_half_to_float(lut->texels[((size_t)j * n + i) * 3 + c]);
                double error = fabs(got - expected[c]);
                worst = error > worst ? error : worst;
                CHECK(error < 0.01, "LUT (N.V %.3f, roughness %.3f) channel %d: %.4f, brute force %.4f",
                      (i + 0.5) / n, (j + 0.5) / n, c, got, expected[c]);
            }
        }
    }
    printf("LUT: worst difference from brute-force integration at 9 points: %.5f\n", worst);
    const uint16_t *smooth = lut->texels + ((size_t)0 * n + (n - 1)) * 3; /* N.V ~ 1, roughness ~ 0 */
    double sum = bvi_half_to_float(smooth[0]) + bvi_half_to_float(smooth[1]);
    CHECK(sum > 0.98 && sum < 1.005, "A + B at roughness 0, N.V 1: %.4f", sum);
    bool in_range = true;
    for (int k = 0; k < n * n; k++) {
        float r = bvi_half_to_float(lut->texels[k * 3]), g = bvi_half_to_float(lut->texels[k * 3 + 1]);
        float s = bvi_half_to_float(lut->texels[k * 3 + 2]);
        in_range = in_range && r >= 0.0f && g >= 0.0f && r + g <= 1.01f && s >= 0.0f && s <= 1.0f;
    }
    CHECK(in_range, "LUT values out of range (A, B >= 0, A + B <= 1, sheen albedo in [0, 1])");
}

/* The Sample Viewer's chain, written out step by step (not through our mapping): a file pixel's
 * texture coordinate (its loader keeps the top row first and uploads without a flip), the
 * direction its panorama_to_cubemap.frag writes it to (dirToUV inverted, then its y flip), and
 * the world direction its ibl.glsl shows it at (u_EnvRotation, rotateY(90 degrees) by default). */
static void sample_viewer_world_direction(double s, double t, double r[3])
{
    double phi = (s - 0.5) * 2.0 * PI, theta = (1.0 - t) * PI; /* dirToUV: s, t */
    double flipped[3] = {sin(theta) * cos(phi), cos(theta), sin(theta) * sin(phi)};
    double g[3] = {flipped[0], -flipped[1], flipped[2]};       /* the cube's direction */
    /* g = rotateY(90) r = (r.z, r.y, -r.x), so r = (-g.z, g.y, g.x). */
    r[0] = -g[2];
    r[1] = g[1];
    r[2] = g[0];
}

static const float axis_colour[6][3] = {{1, 0, 0}, {0, 1, 1}, {0, 1, 0}, {1, 0, 1}, {0, 0, 1}, {1, 1, 0}};
static const float axis_direction[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};

static int nearest_axis(const double r[3])
{
    int a = fabs(r[0]) >= fabs(r[1]) && fabs(r[0]) >= fabs(r[2]) ? 0 : fabs(r[1]) >= fabs(r[2]) ? 1 : 2;
    return 2 * a + (r[a] >= 0.0 ? 0 : 1);
}

static void test_mapping_function(void)
{
    for (int k = 0; k < 6; k++) {
        float u, v;
        bvi_panorama_uv(axis_direction[k], &u, &v);
        /* Search the Sample Viewer's chain for where this axis comes from. */
        double best = 1e9, bs = 0, bt = 0;
        for (int y = 0; y <= 512; y++) {
            for (int x = 0; x < 1024; x++) {
                double r[3], s = x / 1024.0, t = y / 512.0;
                sample_viewer_world_direction(s, t, r);
                double e = acos(fmin(1.0, r[0] * axis_direction[k][0] + r[1] * axis_direction[k][1] +
                                              r[2] * axis_direction[k][2]));
                if (e < best) {
                    best = e, bs = s, bt = t;
                }
            }
        }
        double du = fabs(u - bs);
        du = du > 0.5 ? 1.0 - du : du;
        bool pole = k == 2 || k == 3;
        CHECK((pole || du < 0.002) && fabs(v - bt) < 0.003,
              "axis %d at (%.4f, %.4f), the Sample Viewer's at (%.4f, %.4f)", k, u, v, bs, bt);
    }
}

static void test_orientation(void)
{
    test_mapping_function();
    int w = 256, h = 128;
    float *rgb = malloc((size_t)w * h * 3 * sizeof(float));
    for (int y = 0; y < h; y++) {
        for (int x = 0; x < w; x++) {
            double r[3];
            sample_viewer_world_direction((x + 0.5) / w, (y + 0.5) / h, r);
            memcpy(rgb + ((size_t)y * w + x) * 3, axis_colour[nearest_axis(r)], sizeof(float) * 3);
        }
    }
    char path[4096];
    work_path("axes.hdr", path, sizeof path);
    CHECK(hdr_write(path, w, h, rgb), "cannot write %s", path);
    free(rgb);
    bv_environment *e = NULL;
    bv_environment_desc desc = {.path = path, .cache_dir = "", .specular_size = 32};
    CHECK(bv_environment_load(&desc, &e) == BV_SUCCESS, "%s", bv_last_error());
    if (!e) {
        return;
    }
    int edge = e->specular.edge, wrong = 0;
    static const float spots[5][2] = {{0.5f, 0.5f}, {0.25f, 0.25f}, {0.75f, 0.25f}, {0.25f, 0.75f}, {0.75f, 0.75f}};
    for (int face = 0; face < 6; face++) {
        for (int k = 0; k < 5; k++) {
            int i = (int)(spots[k][0] * edge), j = (int)(spots[k][1] * edge);
            const uint16_t *t = e->specular.level[0] + (((size_t)face * edge + j) * edge + i) * 3;
            for (int c = 0; c < 3; c++) {
                float got = bvi_half_to_float(t[c]);
                if (fabsf(got - axis_colour[face][c]) > 0.1f) {
                    wrong++;
                    fprintf(stderr, "face %d texel (%d, %d) channel %d: %.3f, not %.0f\n", face, i, j,
                            c, got, axis_colour[face][c]);
                }
            }
        }
    }
    CHECK(wrong == 0, "%d channels of the axis colours on the wrong faces", wrong);
    bv_environment_destroy(e);
}

static void bright_spot(const float d[3], float out[3])
{
    float v = d[2] > cosf(3.0f * (float)PI / 180.0f) ? 100.0f : 0.001f;
    out[0] = out[1] = out[2] = v;
}

/* The radiance-weighted mean angle from +Z of one level: the lobe's width. */
static double lobe_width(const bvi_cube_chain *chain, int level)
{
    int e = bvi_cube_level_edge(chain->edge, level);
    double sum = 0.0, weight = 0.0;
    for (int f = 0; f < 6; f++) {
        for (int j = 0; j < e; j++) {
            for (int i = 0; i < e; i++) {
                float d[3];
                bvi_cube_direction(f, (i + 0.5f) / e, (j + 0.5f) / e, d);
                double w = bvi_half_to_float(chain->level[level][(((size_t)f * e + j) * e + i) * 3]) *
                           bvi_cube_texel_solid_angle(e, i, j);
                sum += w * acos(d[2] > 1.0f ? 1.0 : d[2]);
                weight += w;
            }
        }
    }
    return sum / weight * 180.0 / PI;
}

static void test_lobe_width(void)
{
    bvi_panorama p = panorama_of(512, bright_spot);
    bv_environment e;
    memset(&e, 0, sizeof e);
    CHECK(bvi_environment_prefilter(&p, 64, &e) == BV_SUCCESS, "%s", bv_last_error());
    double previous = 0.0;
    printf("GGX lobe width (radiance-weighted mean angle from a 3 degree spot):");
    for (int l = 0; l < e.specular.levels; l++) {
        double width = lobe_width(&e.specular, l);
        printf(" roughness %.2f: %.1f deg;", (double)l / (e.specular.levels - 1), width);
        CHECK(width > previous + 0.5, "level %d's lobe (%.2f deg) no wider than level %d's (%.2f)", l,
              width, l - 1, previous);
        previous = width;
    }
    printf("\n");
    free_environment(&e);
    bvi_panorama_free(&p);
}

static char logged[8192];

static void capture(bv_log_level level, const char *message, void *user)
{
    (void)level;
    (void)user;
    strncat(logged, message, sizeof logged - strlen(logged) - 2);
    strcat(logged, "\n");
}

static bool same_data(const bv_environment *a, const bv_environment *b)
{
    if (memcmp(a->sh, b->sh, sizeof a->sh) != 0 || a->specular.levels != b->specular.levels ||
        a->sheen.levels != b->sheen.levels || a->specular.edge != b->specular.edge) {
        return false;
    }
    for (int l = 0; l < a->specular.levels; l++) {
        if (memcmp(a->specular.level[l], b->specular.level[l], bvi_cube_level_bytes(a->specular.edge, l))) {
            return false;
        }
    }
    for (int l = 0; l < a->sheen.levels; l++) {
        if (memcmp(a->sheen.level[l], b->sheen.level[l], bvi_cube_level_bytes(a->sheen.edge, l))) {
            return false;
        }
    }
    return true;
}

/* The one entry in the cache folder. */
static bool entry_file(const char *dir, char *out, size_t size)
{
    char command[4200];
    snprintf(command, sizeof command, "ls %s/*.bvenv 2>/dev/null", dir);
    FILE *list = popen(command, "r");
    bool found = list && fgets(out, (int)size, list) != NULL;
    if (list) {
        pclose(list);
    }
    if (found) {
        out[strcspn(out, "\n")] = '\0';
    }
    return found;
}

static bv_environment *load(const char *path, const char *cache)
{
    logged[0] = '\0';
    bv_environment *e = NULL;
    bv_environment_desc desc = {.path = path, .cache_dir = cache, .log = capture};
    CHECK(bv_environment_load(&desc, &e) == BV_SUCCESS, "%s: %s", path, bv_last_error());
    return e;
}

static void damage(const char *entry, bool truncate_it)
{
    struct stat info;
    stat(entry, &info);
    if (truncate_it) {
        CHECK(truncate(entry, info.st_size / 2) == 0, "cannot truncate %s", entry);
        return;
    }
    FILE *file = fopen(entry, "r+b");
    fseek(file, info.st_size - 1000, SEEK_SET);
    int byte = fgetc(file);
    fseek(file, info.st_size - 1000, SEEK_SET);
    fputc(byte ^ 0x5a, file);
    fclose(file);
}

static void test_cache(const char *hdr)
{
    char cache[4096], entry[4096];
    work_path("cache", cache, sizeof cache);
    char command[4200];
    snprintf(command, sizeof command, "rm -rf %s", cache);
    CHECK(system(command) == 0, "cannot clear %s", cache);
    bv_environment *first = load(hdr, cache);
    bv_environment *second = load(hdr, cache);
    if (!first || !second) {
        return;
    }
    CHECK(!first->stats.from_cache && first->stats.prefilter_ms > 0.0, "the first load was not prefiltered");
    CHECK(second->stats.from_cache && second->stats.prefilter_ms == 0.0, "the second load was not cached");
    CHECK(same_data(first, second), "the cached environment differs from the prefiltered one");
    CHECK(second->stats.source_width == 1024 && second->stats.source_height == 512, "source %dx%d",
          second->stats.source_width, second->stats.source_height);
    printf("cache: first load %.1f ms read, %.1f ms prefilter, %.1f ms cache write; second %.1f ms read, "
           "%.1f ms cache read\n", first->stats.read_ms, first->stats.prefilter_ms, first->stats.cache_ms,
           second->stats.read_ms, second->stats.cache_ms);
    for (int truncated = 0; truncated < 2; truncated++) {
        CHECK(entry_file(cache, entry, sizeof entry), "no entry in %s", cache);
        damage(entry, truncated);
        bv_environment *again = load(hdr, cache);
        CHECK(again && !again->stats.from_cache && strstr(logged, "cache entry not used"),
              "a %s entry was used (log: %s)", truncated ? "truncated" : "corrupted", logged);
        CHECK(again && same_data(first, again), "the recomputed environment differs");
        bv_environment_destroy(again);
    }
    bv_environment *healed = load(hdr, cache);
    CHECK(healed && healed->stats.from_cache && logged[0] == '\0', "the rewritten entry is not used");
    bv_environment_destroy(healed);
    bv_environment_destroy(first);
    bv_environment_destroy(second);
}

static void expect_refused(const char *path, const char *why)
{
    bv_environment *e = NULL;
    bv_environment_desc desc = {.path = path, .cache_dir = "", .log = capture};
    bv_result result = bv_environment_load(&desc, &e);
    CHECK(result != BV_SUCCESS && !e, "%s (%s) was loaded", path, why);
    CHECK(strstr(bv_last_error(), path) != NULL, "the error for %s (%s) does not name it: %s", why,
          path, bv_last_error());
    printf("refused, %s: %s\n", why, bv_last_error());
}

static void test_bad_files(const char *hdr)
{
    char path[4096];
    work_path("missing.hdr", path, sizeof path);
    expect_refused(path, "missing");
    work_path("not_an_image.hdr", path, sizeof path);
    FILE *file = fopen(path, "w");
    fputs("this is not a Radiance file\n", file);
    fclose(file);
    expect_refused(path, "not an image");
    float wide[3 * 16385];
    for (int i = 0; i < 3 * 16385; i++) {
        wide[i] = 0.5f;
    }
    work_path("too_wide.hdr", path, sizeof path);
    hdr_write(path, 16385, 1, wide);
    expect_refused(path, "over the size limit");
    if (hdr) { /* the first 100 KB of a real file */
        work_path("truncated.hdr", path, sizeof path);
        FILE *in = fopen(hdr, "rb"), *out = fopen(path, "wb");
        static unsigned char bytes[100000];
        size_t got = fread(bytes, 1, sizeof bytes, in);
        fwrite(bytes, 1, got, out);
        fclose(in);
        fclose(out);
        expect_refused(path, "truncated");
    }
    work_path("square.hdr", path, sizeof path);
    hdr_write(path, 64, 64, wide);
    bv_environment *square = load(path, "");
    CHECK(square && strstr(logged, "2:1"), "a 1:1 panorama gave no warning (log: %s)", logged);
    bv_environment_destroy(square);
    bv_environment_desc odd = {.path = path, .cache_dir = "", .specular_size = 100};
    bv_environment *e = NULL;
    CHECK(bv_environment_load(&odd, &e) == BV_ERROR_INVALID_ARGUMENT, "specular size 100 accepted");
}

static void test_neutral(void)
{
    bv_environment *e = NULL;
    CHECK(bv_environment_load(NULL, &e) == BV_SUCCESS, "%s", bv_last_error());
    if (!e) {
        return;
    }
    bv_environment_stats stats;
    CHECK(bv_environment_get_stats(e, &stats) == BV_SUCCESS, "no stats");
    CHECK(stats.prefilter_ms == 0.0 && !stats.from_cache && stats.bytes > 0, "the neutral was computed");
    CHECK(e->specular.edge == 128 && e->specular.levels == 5, "neutral %d x %d levels", e->specular.edge,
          e->specular.levels);
    /* Mean radiance 1: the SH's constant term is the mean irradiance / pi over the sphere. */
    double mean = e->sh[0][0] * 0.282095;
    float up[3] = {0, 1, 0}, down[3] = {0, -1, 0}, top[3], bottom[3];
    bvi_sh_evaluate(e->sh, up, top);
    bvi_sh_evaluate(e->sh, down, bottom);
    printf("neutral: %d bytes, mean radiance %.3f, irradiance / pi up %.3f, down %.3f\n", (int)stats.bytes,
           mean, top[0], bottom[0]);
    CHECK(fabs(mean - 1.0) < 0.02, "neutral mean radiance %.3f", mean);
    CHECK(top[0] > bottom[0], "the neutral studio is not lit from above");
    bv_environment_destroy(e);
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: test_environment SHARED_ENVIRONMENTS_DIR WORK_DIR\n");
        return 2;
    }
    work_dir = argv[2];
    mkdir(work_dir, 0777);
    char hdr[4096];
    snprintf(hdr, sizeof hdr, "%s/chinese_garden_1k.hdr", argv[1]);
    bool have_hdr = access(hdr, R_OK) == 0;
    test_furnace();
    test_lut();
    test_orientation();
    test_lobe_width();
    test_neutral();
    test_bad_files(have_hdr ? hdr : NULL);
    if (have_hdr) {
        test_cache(hdr);
    }
    int code = check_exit_code();
    if (!have_hdr && code == 0) {
        printf("skipped: the cache test needs %s\n", hdr);
        return 77;
    }
    return code;
}
