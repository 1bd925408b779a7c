/* Many renders in one process: one context, each asset loaded once, each environment loaded once
 * and shared by its jobs, one target per size, the shader variants cached by the context; each
 * job's PNG encoding and comparison run on a second thread while the next job renders. The jobs
 * come from a jobs file or from a Render Fidelity config's scenarios (the glue reads both). */
#include "bumpview.h"

#include "util/clock.h"
#include "util/error.h"
#include "glue.h"
#include "util/json_write.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

typedef enum job_status { JOB_SAME = 0, JOB_DIFFERENT, JOB_FAILED } job_status;

typedef struct job_result {
    job_status status;
    double psnr_db;        /* with a reference */
    bool compared;
    char error[512];
    double load_ms, render_ms, read_ms, write_ms, compare_ms;
} job_result;

typedef struct loaded_scene {
    const char *asset; /* NULL: the sample */
    const char *variant; /* NULL: default materials */
    bv_scene *scene;
    double load_ms;
    char error[512];
} loaded_scene;

typedef struct loaded_environment {
    bvi_job_lighting lighting;
    const char *path; /* BVI_LIGHTING_FILE */
    bv_environment *environment;
    bv_result code;
    double load_ms;
    char error[512];
} loaded_environment;

typedef struct sized_target {
    int width, height, samples;
    bv_target *target;
} sized_target;

typedef struct batch_state {
    const bv_batch_desc *desc;
    bvi_batch_file file;
    job_result *results;
    loaded_scene *scenes;
    uint32_t scene_count;
    sized_target *targets;
    uint32_t target_count;
    loaded_environment *environments;
    uint32_t environment_count;
} batch_state;

/* ---- the finishing thread: PNG and comparison ---------------------------------------------------- */

typedef struct finish_work {
    const bvi_batch_job *job;
    job_result *result;
    bv_image image;
    pthread_t thread;
    bool running;
} finish_work;

static void *finish_job(void *argument)
{
    finish_work *work = argument;
    job_result *result = work->result;
    double started = bvi_now_ms();
    bv_result written = bv_image_write(&work->image, work->job->output);
    result->write_ms = bvi_now_ms() - started;
    if (written != BV_SUCCESS) {
        result->status = JOB_FAILED;
        snprintf(result->error, sizeof result->error, "%s", bv_last_error());
    } else if (work->job->reference) {
        started = bvi_now_ms();
        bv_image reference = {0};
        bv_compare_report report;
        if (bv_image_read(work->job->reference, &reference) != BV_SUCCESS ||
            bv_image_compare(&work->image, &reference, &report, NULL) != BV_SUCCESS) {
            result->status = JOB_FAILED;
            snprintf(result->error, sizeof result->error, "reference %s: %s", work->job->reference,
                     bv_last_error());
        } else {
            result->compared = true;
            result->psnr_db = report.psnr_db;
            result->status = report.psnr_db >= work->job->threshold_db ? JOB_SAME : JOB_DIFFERENT;
        }
        bv_image_free(&reference);
        result->compare_ms = bvi_now_ms() - started;
    }
    bv_image_free(&work->image);
    return NULL;
}

static void finish_wait(finish_work *work)
{
    if (work->running) {
        pthread_join(work->thread, NULL);
        work->running = false;
    }
}

/* On its own thread when one can be started, else here. */
static void finish_start(finish_work *work)
{
    work->running = pthread_create(&work->thread, NULL, finish_job, work) == 0;
    if (!work->running) {
        finish_job(work);
    }
}

/* ---- caches ---------------------------------------------------------------------------------------- */

static bool same_asset(const char *a, const char *b)
{
    return (!a && !b) || (a && b && strcmp(a, b) == 0);
}

/* The asset's scene, loaded on first use; *fresh says whether this call loaded it. */
static loaded_scene *scene_for(batch_state *state, const char *asset, const char *variant, bool *fresh)
{
    *fresh = false;
    for (uint32_t i = 0; i < state->scene_count; i++) {
        if (same_asset(state->scenes[i].asset, asset) && same_asset(state->scenes[i].variant, variant)) {
            return &state->scenes[i];
        }
    }
    *fresh = true;
    loaded_scene *loaded = &state->scenes[state->scene_count++];
    *loaded = (loaded_scene){.asset = asset, .variant = variant};
    double started = bvi_now_ms();
    bv_scene_desc desc = {.path = asset, .variant = variant, .log = state->desc->log,
                          .log_user_data = state->desc->log_user_data};
    if (bv_scene_create(&desc, &loaded->scene) != BV_SUCCESS) {
        snprintf(loaded->error, sizeof loaded->error, "%s", bv_last_error());
        loaded->scene = NULL;
    }
    loaded->load_ms = bvi_now_ms() - started;
    return loaded;
}

/* The job's environment (not BVI_LIGHTING_NONE), loaded on first use and shared by every job
 * that names the same one; *load_ms is the load's time when this call loaded it. */
static loaded_environment *environment_for(batch_state *state, const bvi_batch_job *job, double *load_ms)
{
    *load_ms = 0.0;
    for (uint32_t i = 0; i < state->environment_count; i++) {
        loaded_environment *e = &state->environments[i];
        if (e->lighting == job->lighting &&
            (job->lighting != BVI_LIGHTING_FILE || strcmp(e->path, job->environment) == 0)) {
            return e;
        }
    }
    loaded_environment *loaded = &state->environments[state->environment_count++];
    *loaded = (loaded_environment){.lighting = job->lighting, .path = job->environment};
    double started = bvi_now_ms();
    bv_environment_desc desc = {.path = job->lighting == BVI_LIGHTING_FILE ? job->environment : NULL,
                                .log = state->desc->log, .log_user_data = state->desc->log_user_data};
    loaded->code = bv_environment_load(&desc, &loaded->environment);
    if (loaded->code != BV_SUCCESS) {
        snprintf(loaded->error, sizeof loaded->error, "environment %s: %s", desc.path ? desc.path : "neutral",
                 bv_last_error());
        loaded->environment = NULL;
    }
    loaded->load_ms = bvi_now_ms() - started;
    *load_ms = loaded->load_ms;
    return loaded;
}

/* The job's view with its environment; false (the result failed) when it cannot be loaded. */
static bool lit_view(batch_state *state, const bvi_batch_job *job, bv_view_desc *view, job_result *result)
{
    *view = job->view;
    if (job->lighting == BVI_LIGHTING_NONE) {
        return true;
    }
    double load_ms;
    loaded_environment *loaded = environment_for(state, job, &load_ms);
    result->load_ms += load_ms;
    view->environment = loaded->environment;
    if (!loaded->environment) {
        result->status = JOB_FAILED;
        snprintf(result->error, sizeof result->error, "%s", loaded->error);
        return false;
    }
    return true;
}

static bv_target *target_for(batch_state *state, const bvi_batch_job *job, char *error, size_t size)
{
    for (uint32_t i = 0; i < state->target_count; i++) {
        const sized_target *t = &state->targets[i];
        if (t->width == job->width && t->height == job->height && t->samples == job->samples) {
            return t->target;
        }
    }
    sized_target *t = &state->targets[state->target_count];
    *t = (sized_target){job->width, job->height, job->samples, NULL};
    bv_target_desc desc = {.width = job->width, .height = job->height, .samples = job->samples};
    if (bv_target_create(state->desc->context, &desc, &t->target) != BV_SUCCESS) {
        snprintf(error, size, "%s", bv_last_error());
        return NULL;
    }
    state->target_count++;
    return t->target;
}

/* The folders of an output path, made where missing (mkdir -p), so that a batch can be pointed
 * at a fresh output folder. Failures surface when the image is written. */
static void make_parent_folders(const char *path)
{
    char folder[4096];
    snprintf(folder, sizeof folder, "%s", path);
    char *slash = strrchr(folder, '/');
    if (!slash) {
        return;
    }
    *slash = '\0';
    for (char *at = folder + 1; *at; at++) {
        if (*at == '/') {
            *at = '\0';
            mkdir(folder, 0777);
            *at = '/';
        }
    }
    mkdir(folder, 0777);
}

/* ---- running ---------------------------------------------------------------------------------------- */

/* Renders one job and reads it back into work->image; false (with the result failed) on error. */
static bool render_job(batch_state *state, uint32_t index, finish_work *work)
{
    const bvi_batch_job *job = &state->file.jobs[index];
    job_result *result = &state->results[index];
    if (job->error) {
        result->status = JOB_FAILED;
        snprintf(result->error, sizeof result->error, "%s", job->error);
        return false;
    }
    bool first_load;
    loaded_scene *loaded = scene_for(state, job->asset, job->variant, &first_load);
    result->load_ms = first_load ? loaded->load_ms : 0.0;
    if (!loaded->scene) {
        result->status = JOB_FAILED;
        snprintf(result->error, sizeof result->error, "%s", loaded->error);
        return false;
    }
    bv_view_desc view;
    if (!lit_view(state, job, &view, result)) {
        return false;
    }
    bv_target *target = target_for(state, job, result->error, sizeof result->error);
    if (!target) {
        result->status = JOB_FAILED;
        return false;
    }
    /* A scene is shared by the jobs of its asset: each poses it its own way. */
    bv_result r = bv_scene_pose(loaded->scene, job->timed ? &(bv_pose_desc){job->time, job->animation} : NULL);
    if (r != BV_SUCCESS) {
        result->status = JOB_FAILED;
        snprintf(result->error, sizeof result->error, "%s", bv_last_error());
        return false;
    }
    make_parent_folders(job->output);
    double started = bvi_now_ms();
    r = bv_render(target, loaded->scene, &view);
    result->render_ms = bvi_now_ms() - started;
    if (r == BV_SUCCESS) {
        started = bvi_now_ms();
        r = bv_target_read_image(target, &work->image);
        result->read_ms = bvi_now_ms() - started;
    }
    if (r != BV_SUCCESS) {
        result->status = JOB_FAILED;
        snprintf(result->error, sizeof result->error, "%s", bv_last_error());
        return false;
    }
    return true;
}

static void run_jobs(batch_state *state)
{
    finish_work works[2] = {{0}, {0}};
    for (uint32_t i = 0; i < state->file.job_count; i++) {
        finish_work *work = &works[i & 1];
        finish_wait(work); /* the job before the previous one is done with this slot */
        *work = (finish_work){.job = &state->file.jobs[i], .result = &state->results[i]};
        if (render_job(state, i, work)) {
            finish_start(work);
        }
    }
    finish_wait(&works[0]);
    finish_wait(&works[1]);
}

/* ---- summary ----------------------------------------------------------------------------------------- */

static const char *status_name(job_status status)
{
    return status == JOB_SAME ? "ok" : status == JOB_DIFFERENT ? "different" : "error";
}

static bv_result write_summary(const batch_state *state, const char *path, const bv_batch_report *report)
{
    make_parent_folders(path);
    FILE *out = fopen(path, "w");
    if (!out) {
        return bvi_fail(BV_ERROR_IO, "%s: cannot write the summary", path);
    }
    fprintf(out, "{\n  \"jobs\": [\n");
    for (uint32_t i = 0; i < state->file.job_count; i++) {
        const bvi_batch_job *job = &state->file.jobs[i];
        const job_result *r = &state->results[i];
        fprintf(out, "    {\"name\": ");
        bvi_json_string(out, job->name);
        fprintf(out, ", \"asset\": ");
        bvi_json_string(out, job->asset ? job->asset : "(built-in sample)");
        fprintf(out, ", \"output\": ");
        bvi_json_string(out, job->output);
        fprintf(out, ", \"environment\": ");
        bvi_json_string(out, job->lighting == BVI_LIGHTING_NONE      ? "none"
                             : job->lighting == BVI_LIGHTING_NEUTRAL ? "neutral"
                                                                     : job->environment);
        fprintf(out, ", \"status\": \"%s\"", status_name(r->status));
        if (r->compared) {
            fprintf(out, ", \"reference\": ");
            bvi_json_string(out, job->reference);
            if (isinf(r->psnr_db)) {
                fprintf(out, ", \"psnr_db\": null, \"identical\": true");
            } else {
                fprintf(out, ", \"psnr_db\": %.3f, \"identical\": false", r->psnr_db);
            }
            fprintf(out, ", \"threshold_db\": %.3f", job->threshold_db);
        }
        if (r->status == JOB_FAILED) {
            fprintf(out, ", \"error\": ");
            bvi_json_string(out, r->error);
        }
        fprintf(out, ", \"ms\": {\"load\": %.3f, \"render\": %.3f, \"read\": %.3f, \"write\": %.3f, "
                     "\"compare\": %.3f}}%s\n",
                r->load_ms, r->render_ms, r->read_ms, r->write_ms, r->compare_ms,
                i + 1 < state->file.job_count ? "," : "");
    }
    fprintf(out, "  ],\n  \"skipped\": [");
    for (uint32_t i = 0; i < state->file.skipped_count; i++) {
        fprintf(out, "%s\n    {\"name\": ", i ? "," : "");
        bvi_json_string(out, state->file.skipped[i].name);
        fprintf(out, ", \"reason\": ");
        bvi_json_string(out, state->file.skipped[i].reason);
        fprintf(out, "}");
    }
    fprintf(out, "%s],\n  \"total\": %u, \"ok\": %u, \"different\": %u, \"failed\": %u, "
                 "\"skipped_count\": %u, \"ms\": %.3f\n}\n",
            state->file.skipped_count ? "\n  " : "", report->jobs, report->passed, report->different,
            report->failed, report->skipped, report->total_ms);
    bool ok = fclose(out) == 0;
    return ok ? BV_SUCCESS : bvi_fail(BV_ERROR_IO, "%s: cannot write the summary", path);
}

static void free_state(batch_state *state)
{
    for (uint32_t i = 0; i < state->scene_count; i++) {
        bv_scene_destroy(state->scenes[i].scene);
    }
    for (uint32_t i = 0; i < state->target_count; i++) {
        bv_target_destroy(state->targets[i].target);
    }
    for (uint32_t i = 0; i < state->environment_count; i++) {
        bv_environment_destroy(state->environments[i].environment);
    }
    free(state->environments);
    free(state->scenes);
    free(state->targets);
    free(state->results);
    bvi_batch_file_free(&state->file);
}

bv_result bv_batch_run(const bv_batch_desc *desc, bv_batch_report *out_report)
{
    if (!desc || (!desc->jobs_path == !desc->scenarios_path) || !desc->context || !out_report) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_batch_run: needs a jobs file or a scenarios file, "
                                                   "and a context");
    }
    double started = bvi_now_ms();
    batch_state state = {.desc = desc};
    const char *path = desc->jobs_path ? desc->jobs_path : desc->scenarios_path;
    bv_result result = desc->jobs_path ? bvi_glue_read_batch(desc->jobs_path, desc->output_dir, &state.file)
                                       : bvi_glue_read_scenarios(desc, &state.file);
    if (result != BV_SUCCESS) {
        return result;
    }
    uint32_t n = state.file.job_count ? state.file.job_count : 1;
    state.results = calloc(n, sizeof *state.results);
    state.scenes = calloc(n, sizeof *state.scenes);
    state.targets = calloc(n, sizeof *state.targets);
    state.environments = calloc(n, sizeof *state.environments);
    if (!state.results || !state.scenes || !state.targets || !state.environments) {
        free_state(&state);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: out of memory", path);
    }
    run_jobs(&state);
    bv_batch_report report = {.jobs = state.file.job_count, .skipped = state.file.skipped_count};
    for (uint32_t i = 0; i < state.file.job_count; i++) {
        job_result *r = &state.results[i];
        report.passed += r->status == JOB_SAME;
        report.different += r->status == JOB_DIFFERENT;
        report.failed += r->status == JOB_FAILED;
        if (desc->log && r->status != JOB_SAME) {
            char line[768];
            snprintf(line, sizeof line, "batch job %s: %s%s%s", state.file.jobs[i].name,
                     status_name(r->status), r->status == JOB_FAILED ? ": " : "",
                     r->status == JOB_FAILED ? r->error : "");
            desc->log(BV_LOG_WARNING, line, desc->log_user_data);
        }
    }
    for (uint32_t i = 0; desc->log && i < state.file.skipped_count; i++) {
        char line[768];
        snprintf(line, sizeof line, "batch scenario %s: skipped: %s", state.file.skipped[i].name,
                 state.file.skipped[i].reason);
        desc->log(BV_LOG_WARNING, line, desc->log_user_data);
    }
    report.total_ms = bvi_now_ms() - started;
    if (desc->summary_path) {
        result = write_summary(&state, desc->summary_path, &report);
    }
    free_state(&state);
    *out_report = report;
    return result;
}
