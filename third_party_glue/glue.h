/* The C face of the C++ glue (tinygltf, Draco; OpenImageIO is a module of its own,
 * oiio_module.h). Only plain C types of the core
 * cross it; every function catches its C++ exceptions and reports through bvi_fail. */
#ifndef BV_GLUE_H
#define BV_GLUE_H

#include "bumpview.h"
#include "model/gltf_facts.h"
#include "model/scene_data.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct bvi_load_options {
    const char *path;
    int scene; /* -1: the file's default scene (else 0) */
    bool allow_outside_uris;
    uint64_t max_buffer_bytes;
    uint32_t max_image_side;
    bv_log_fn log; /* warnings; NULL: stderr */
    void *log_user_data;
    bvi_gltf_facts *facts; /* NULL: none gathered; else filled on success (bv_inspect_file) */
    /* Decode only the images used as normal maps; of the others read the size alone
     * (bv_inspect_file measures normal maps only: the rest would be decoded for nothing). */
    bool normal_map_pixels_only;
    /* Keep each image's encoded bytes (bvi_image.encoded), so that its pixels can be dropped
     * after an upload and decoded again if needed (bv_scene_desc.drop_decoded_images). */
    bool keep_encoded_images;
    const char *variant; /* KHR_materials_variants: a name or index; NULL: default materials */
} bvi_load_options;

/* Loads a .gltf or .glb file (gltf_load.cpp) into `out`, converting only what the drawn scene
 * reaches and decoding only the images its materials use. */
bv_result bvi_glue_load_gltf(const bvi_load_options *options, bvi_scene_data *out,
                             bv_load_report *report);

/* A scene as binary glTF through tinygltf (gltf_write.cpp); images embedded as PNG. Tangents we
 * generated are written only with `generated_tangents`. */
bv_result bvi_glue_write_glb(const bvi_scene_data *data, bool generated_tangents, const char *path);

/* A job's image-based lighting, loaded by the batch once per distinct value and shared. */
typedef enum bvi_job_lighting {
    BVI_LIGHTING_NEUTRAL = 0, /* the built-in studio (bv_environment_desc.path NULL) */
    BVI_LIGHTING_NONE,        /* no environment: the lighting before environments */
    BVI_LIGHTING_FILE         /* bvi_batch_job.environment */
} bvi_job_lighting;

/* One job of a batch file, with its lists expanded (batch_jobs.cpp), or one scenario of a Render
 * Fidelity config (scenario_jobs.cpp). Paths are resolved against the jobs file's folder;
 * strings are owned by the bvi_batch_file. */
typedef struct bvi_batch_job {
    char *name;      /* for the summary and the default output name */
    char *asset;     /* NULL: the built-in sample */
    char *output;    /* the PNG to write */
    char *reference; /* NULL: none */
    double threshold_db;
    int width, height;
    int samples; /* MSAA samples; 0: the default (4) */
    bv_view_desc view; /* view.environment is set by the batch from `lighting` */
    bvi_job_lighting lighting;
    char *environment; /* BVI_LIGHTING_FILE: the file */
    char *error;       /* not NULL: the job fails with this, unrendered (a missing model) */
    bool timed;        /* "time" or "animation" given: posed (bv_scene_pose), else as authored */
    float time;
    char *animation;   /* NULL: all */
    char *variant;     /* KHR_materials_variants, a name or index; NULL: default materials */
} bvi_batch_job;

/* A scenario that was not turned into a job, and why (a model not at hand). */
typedef struct bvi_skipped_job {
    char *name;
    char *reason;
} bvi_skipped_job;

typedef struct bvi_batch_file {
    bvi_batch_job *jobs;
    uint32_t job_count;
    bvi_skipped_job *skipped;
    uint32_t skipped_count;
} bvi_batch_file;

/* `output_dir`: NULL for the file's "output_dir" (relative to the file), else this folder. */
bv_result bvi_glue_read_batch(const char *path, const char *output_dir, bvi_batch_file *out);
void bvi_batch_file_free(bvi_batch_file *file);

/* A Khronos Render Fidelity config's scenarios as batch jobs (scenario_jobs.cpp); see
 * bv_batch_desc for the fields. */
bv_result bvi_glue_read_scenarios(const bv_batch_desc *desc, bvi_batch_file *out);

#ifdef __cplusplus
}
#endif

#endif
