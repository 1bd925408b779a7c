/* NormalTangentTest and NormalTangentMirrorTest as numbers: in an orthographic front view under
 * a directional light, every normal-mapped cell must shade like its neighbour made of real
 * geometry (a dome). The same measure must catch the classic mistakes, rendered here on purpose:
 * the normal map's green channel flipped, and the supplied (or generated) tangents ignored.
 *
 * Where the cells are: both files are one primitive whose tile quads (0.3 x 0.3) sit on a grid,
 * five rows 0.4 apart and columns at fixed offsets from the left edge of the bounds; that layout
 * was read from the files' POSITION data (see the tables below). The scene's bounds
 * (bv_scene_get_info) and where the foreground lies in a render over a key colour map world
 * x, y to pixels, and the test checks that every tile it expects is really there. Only the
 * dielectric half is compared: its metallic half reflects an environment we do not render.
 *
 * The measure: mean absolute difference (8-bit sRGB, averaged over channels) between the dome
 * disc of the geometry cell and the same disc of each normal-mapped cell, the latter sampled
 * bilinearly at the world offset between the cells; the worst of three light directions, so
 * that a mistake that only mirrors the shading about one axis cannot hide behind a light along
 * that axis.
 *
 * Usage: test_normal_cells normal_tangent|normal_tangent_mirror ASSETS_DIR [OUTPUT_DIR] */
#include "check.h"
#include "render_util.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WIDTH 800
#define HEIGHT 600
#define ROWS 5
#define MAX_COLUMNS 4
#define LIGHT_COUNT 3
#define KEY_TOLERANCE 24

/* Tile side, row pitch and the compared disc (a little wider than the dome, radius ~0.1), in
 * world units as the files have them. */
#define TILE 0.3
#define ROW_PITCH 0.4
#define DISC_RADIUS 0.115

/* Mean absolute difference (8-bit units) that a correct normal map may leave. Measured at
 * 800x600: correct and derivative frames stay at 1.9 to 3.7 on NormalTangentTest and 2.2 to
 * 5.9 on the mirror test (Blinn-Phong's sharper highlight on its mirrored cells is the most:
 * a smooth, symmetric dimming of the highlight, not a misaligned cell; shifting the sampled cell
 * by up to 2 pixels lowers it by 0.5 at most), while every cell a mistake reaches measures 23 or
 * more (flip-green 43 to 78). 8 sits 1.35x above the worst correct cell and 2.9x below the
 * mildest caught mistake. */
#define PASS_THRESHOLD 8.0

typedef struct cell_layout {
    const char *name, *model;
    /* Column centres (x) from the bounds' minimum x; column 0 is the geometry cell. */
    int column_count;
    double column_x[MAX_COLUMNS];
    const char *column_names[MAX_COLUMNS];
    /* How many geometry + normal-map groups of columns the dielectric half has, and the distance
     * from one group to the next. */
    int group_count;
    double group_pitch;
    /* The top row's centre above the bounds' minimum y (the "Front" label's lower edge). */
    double top_row_y;
    bool supplies_tangents;
} cell_layout;

/* NormalTangentTest: three groups of (geometry, normal map) 0.8 apart; the first two are
 * dielectric (rough and glossy), the third metallic. */
static const cell_layout normal_tangent = {
    .name = "normal_tangent",
    .model = "NormalTangentTest",
    .column_count = 2,
    .column_x = {0.15, 0.47},
    .column_names = {"geometry", "normal"},
    .group_count = 2,
    .group_pitch = 0.8,
    .top_row_y = 2.0,
    .supplies_tangents = false,
};

/* NormalTangentMirrorTest: two groups of (geometry, normal map, map mirrored in V, mirrored in
 * U), the left one dielectric. Its columns are not evenly spaced in the file. */
static const cell_layout normal_tangent_mirror = {
    .name = "normal_tangent_mirror",
    .model = "NormalTangentMirrorTest",
    .column_count = 4,
    .column_x = {0.1496, 0.4696, 0.7956, 1.1336},
    .column_names = {"geometry", "normal", "v-mirror", "u-mirror"},
    .group_count = 1,
    .group_pitch = 0.0,
    .top_row_y = 2.0,
    .supplies_tangents = true,
};

/* Toward the light, world space (the view looks down -Z): upper left, right and low, below. */
static const float lights[LIGHT_COUNT][3] = {
    {-0.6f, 0.6f, 0.55f},
    {0.8f, 0.15f, 0.6f},
    {0.1f, -0.75f, 0.65f},
};

static const uint8_t key_color[3] = {255, 0, 255};

typedef enum variant {
    VARIANT_CORRECT,      /* the file's tangents, else MikkTSpace */
    VARIANT_DERIVATIVE,   /* per-pixel frame from screen-space derivatives: must pass too */
    VARIANT_FLIP_GREEN,   /* a map read in the other convention: must be caught */
    VARIANT_IGNORE_TANGENTS, /* a constant tangent instead of the vertex tangents: caught */
    VARIANT_COUNT
} variant;

static const char *const variant_names[VARIANT_COUNT] = {
    "correct", "derivative", "flip-green", "ignore-tangents",
};

typedef struct cell_pair {
    int group, row, column; /* column >= 1: the normal-mapped cell */
    double geometry_x, normal_x, y; /* world centres */
} cell_pair;

typedef struct test_state {
    const cell_layout *layout;
    rt_session session;
    bv_scene *scene;
    bv_scene_info info;
    rt_front_frame frame;
    cell_pair pairs[16];
    int pair_count;
    const char *output_dir;
} test_state;

static bv_view_desc make_view(bv_shading shading, variant v, int light)
{
    bv_view_desc view = {
        .camera = {.orthographic = true},
        .shading = shading,
        .derivative_tangents = v == VARIANT_DERIVATIVE,
        .flip_green = v == VARIANT_FLIP_GREEN,
        .ignore_tangents = v == VARIANT_IGNORE_TANGENTS,
        .custom_background = true,
        .background = {key_color[0] / 255.0f, key_color[1] / 255.0f, key_color[2] / 255.0f},
    };
    memcpy(view.light_direction, lights[light], sizeof view.light_direction);
    return view;
}

static void collect_pairs(test_state *t)
{
    const cell_layout *l = t->layout;
    for (int g = 0; g < l->group_count; g++) {
        for (int r = 0; r < ROWS; r++) {
            for (int c = 1; c < l->column_count; c++) {
                double left = t->info.bounds_min[0] + g * l->group_pitch;
                t->pairs[t->pair_count++] = (cell_pair){
                    .group = g, .row = r, .column = c,
                    .geometry_x = left + l->column_x[0],
                    .normal_x = left + l->column_x[c],
                    .y = t->info.bounds_min[1] + l->top_row_y - r * ROW_PITCH,
                };
            }
        }
    }
}

/* Every tile of the layout must be foreground at its centre and near its four corners; the
 * point between a group's last tile and the next group's first must be background. */
static void check_layout(const test_state *t, const bv_image *image)
{
    const cell_layout *l = t->layout;
    double inset = 0.5 * TILE - 0.03;
    for (int g = 0; g < l->group_count; g++) {
        for (int r = 0; r < ROWS; r++) {
            for (int c = 0; c < l->column_count; c++) {
                double cx = t->info.bounds_min[0] + g * l->group_pitch + l->column_x[c];
                double cy = t->info.bounds_min[1] + l->top_row_y - r * ROW_PITCH;
                int covered = 0;
                for (int k = 0; k < 5; k++) {
                    double dx = k == 0 ? 0 : (k & 1 ? -inset : inset);
                    double dy = k == 0 ? 0 : (k & 2 ? -inset : inset);
                    double px, py;
                    rt_front_to_pixel(&t->frame, cx + dx, cy + dy, &px, &py);
                    covered += !rt_is_key(image, (int)px, (int)py, key_color, KEY_TOLERANCE);
                }
                CHECK(covered == 5, "%s: tile group %d row %d column %s: %d of 5 points covered",
                      l->model, g, r, l->column_names[c], covered);
            }
            double px, py;
            rt_front_to_pixel(&t->frame, t->info.bounds_min[0] + l->column_x[0] - 0.5 * TILE - 0.005,
                              t->info.bounds_min[1] + l->top_row_y - r * ROW_PITCH, &px, &py);
            CHECK(px < 0 || rt_is_key(image, (int)px, (int)py, key_color, KEY_TOLERANCE),
                  "%s: row %d: left of the first tile is not background", l->model, r);
        }
    }
}

/* Mean absolute difference over the dome disc between the geometry cell and a normal cell. */
static double pair_difference(const test_state *t, const bv_image *image, const cell_pair *p)
{
    double gx, gy, nx, ny;
    rt_front_to_pixel(&t->frame, p->geometry_x, p->y, &gx, &gy);
    rt_front_to_pixel(&t->frame, p->normal_x, p->y, &nx, &ny);
    double radius = DISC_RADIUS * t->frame.scale;
    double sum = 0.0;
    int count = 0;
    for (int y = (int)(gy - radius); y <= (int)(gy + radius) + 1; y++) {
        for (int x = (int)(gx - radius); x <= (int)(gx + radius) + 1; x++) {
            double dx = x + 0.5 - gx, dy = y + 0.5 - gy;
            if (dx * dx + dy * dy > radius * radius) {
                continue;
            }
            for (int c = 0; c < 3; c++) {
                double geometry = image->pixels[3 * ((size_t)y * image->width + x) + c];
                double mapped = rt_sample(image, nx + dx, ny + dy, c);
                sum += fabs(geometry - mapped);
            }
            count += 3;
        }
    }
    return count ? sum / count : 1e9;
}

/* The worst over the lights of each pair's difference, for one shading and variant. */
static bool measure(test_state *t, bv_shading shading, variant v, double *worst)
{
    bv_image image = {0};
    for (int p = 0; p < t->pair_count; p++) {
        worst[p] = 0.0;
    }
    for (int light = 0; light < LIGHT_COUNT; light++) {
        bv_view_desc view = make_view(shading, v, light);
        if (!rt_render(&t->session, t->scene, &view, &image)) {
            return false;
        }
        if (light == 0) {
            char name[256];
            snprintf(name, sizeof name, "%s_%s_%s.png", t->layout->name,
                     shading == BV_SHADING_PBR ? "pbr" : "phong", variant_names[v]);
            rt_save(&image, t->output_dir, name);
        }
        for (int p = 0; p < t->pair_count; p++) {
            double d = pair_difference(t, &image, &t->pairs[p]);
            worst[p] = d > worst[p] ? d : worst[p];
        }
    }
    bv_image_free(&image);
    return true;
}

static void print_row(const test_state *t, const char *shading, variant v, const double *worst,
                      int caught)
{
    printf("%-6s %-16s", shading, variant_names[v]);
    double max = 0.0;
    for (int p = 0; p < t->pair_count; p++) {
        printf(" %5.1f", worst[p]);
        max = worst[p] > max ? worst[p] : max;
    }
    printf("  | max %5.2f, cells over %.1f: %d of %d\n", max, PASS_THRESHOLD, caught, t->pair_count);
}

static bool setup(test_state *t, const char *assets)
{
    char path[4096];
    rt_model_path(path, sizeof path, assets, t->layout->model, "glTF-Binary", "glb");
    if (!rt_require_file(path)) {
        exit(RT_SKIP);
    }
    if (!rt_session_open(&t->session, WIDTH, HEIGHT) || !(t->scene = rt_scene_load(path))) {
        return false;
    }
    bv_scene_get_info(t->scene, &t->info);
    bv_image image = {0};
    bv_view_desc view = make_view(BV_SHADING_PBR, VARIANT_CORRECT, 0);
    if (!rt_render(&t->session, t->scene, &view, &image) ||
        !rt_front_frame_measure(&image, key_color, KEY_TOLERANCE, &t->info, &t->frame)) {
        bv_image_free(&image);
        return false;
    }
    /* The foreground's width and height must give one scale: the bounds are what is drawn. */
    CHECK(fabs(t->frame.scale_x / t->frame.scale_y - 1.0) < 0.01,
          "scales from the bounds disagree: %.2f and %.2f pixels per unit", t->frame.scale_x,
          t->frame.scale_y);
    printf("%s: bounds x %.3f..%.3f, y %.3f..%.3f; %.1f pixels per unit (x %.2f, y %.2f)\n",
           t->layout->model, t->info.bounds_min[0], t->info.bounds_max[0], t->info.bounds_min[1],
           t->info.bounds_max[1], t->frame.scale, t->frame.scale_x, t->frame.scale_y);
    collect_pairs(t);
    check_layout(t, &image);
    bv_image_free(&image);
    return true;
}

static int count_over(const double *worst, int n)
{
    int over = 0;
    for (int p = 0; p < n; p++) {
        over += worst[p] > PASS_THRESHOLD;
    }
    return over;
}

static void run_shading(test_state *t, bv_shading shading)
{
    const char *name = shading == BV_SHADING_PBR ? "pbr" : "phong";
    for (int v = 0; v < VARIANT_COUNT; v++) {
        double worst[16];
        if (!measure(t, shading, (variant)v, worst)) {
            CHECK(false, "%s %s: rendering failed", name, variant_names[v]);
            continue;
        }
        int over = count_over(worst, t->pair_count);
        print_row(t, name, (variant)v, worst, over);
        switch ((variant)v) {
        case VARIANT_CORRECT:
        case VARIANT_DERIVATIVE:
            CHECK(over == 0, "%s %s: %d cells shade unlike their geometry", name, variant_names[v], over);
            break;
        case VARIANT_FLIP_GREEN:
            /* Every map cell's dome is mirrored about its tangent axis: all must be caught. */
            CHECK(over == t->pair_count, "%s flip-green: only %d of %d cells caught", name, over,
                  t->pair_count);
            break;
        case VARIANT_IGNORE_TANGENTS:
            /* A constant tangent (1, 0, 0) is right only where the UVs are not turned or mirrored
             * (the top row's plain cells); every other cell must be caught. */
            CHECK(over >= t->pair_count - t->layout->group_count,
                  "%s ignore-tangents: only %d of %d cells caught", name, over, t->pair_count);
            break;
        case VARIANT_COUNT:
            break;
        }
    }
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s normal_tangent|normal_tangent_mirror ASSETS_DIR [OUTPUT_DIR]\n", argv[0]);
        return 2;
    }
    test_state t = {.output_dir = argc > 3 ? argv[3] : NULL};
    t.layout = strcmp(argv[1], "normal_tangent") == 0          ? &normal_tangent
               : strcmp(argv[1], "normal_tangent_mirror") == 0 ? &normal_tangent_mirror
                                                               : NULL;
    if (!t.layout) {
        fprintf(stderr, "unknown case %s\n", argv[1]);
        return 2;
    }
    if (setup(&t, argv[2])) {
        printf("worst over %d lights of the mean absolute difference (8-bit) per cell pair; "
               "pass: <= %.1f\n", LIGHT_COUNT, PASS_THRESHOLD);
        printf("cells:");
        for (int p = 0; p < t.pair_count; p++) {
            printf(" g%dr%d%c", t.pairs[p].group, t.pairs[p].row,
                   t.layout->column_names[t.pairs[p].column][0]);
        }
        printf("\n");
        run_shading(&t, BV_SHADING_PBR);
        run_shading(&t, BV_SHADING_PHONG);
    } else {
        CHECK(false, "set-up failed");
    }
    bv_scene_destroy(t.scene);
    rt_session_close(&t.session);
    return check_exit_code();
}
