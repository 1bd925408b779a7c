/* A context made on one thread and used on another (what the shot command does to overlap the
 * context's creation with the scene's load): while the making thread still holds it, another
 * thread's render fails with a message; after bv_context_detach the render succeeds and gives
 * the bytes of a context made and used on one thread. The built-in sample; no assets needed. */
#include "bumpview.h"
#include "check.h"

#include <pthread.h>
#include <semaphore.h>
#include <stdio.h>
#include <string.h>

typedef struct made {
    bv_context *context;
    bv_target *target;
    bool detach;
    bv_result result;
    sem_t *made, *tried; /* held case: the thread holds the context until the other has tried */
} made;

static void *make(void *user)
{
    made *m = user;
    m->result = bv_context_create(&(bv_context_desc){0}, &m->context);
    if (m->result == BV_SUCCESS) {
        m->result = bv_target_create(m->context, &(bv_target_desc){.width = 96, .height = 64},
                                     &m->target);
    }
    if (m->made) {
        sem_post(m->made);
        sem_wait(m->tried); /* still current here meanwhile */
    }
    if (m->detach) {
        bv_context_detach(m->context);
    }
    return NULL;
}

/* Renders the sample into `m`'s target from this thread. */
static bv_result render(made *m, bv_scene *scene, bv_image *out)
{
    bv_result result = bv_render(m->target, scene, &(bv_view_desc){0});
    return result == BV_SUCCESS ? bv_target_read_image(m->target, out) : result;
}

static made make_on_thread(bool detach)
{
    made m = {.detach = detach};
    pthread_t thread;
    CHECK(pthread_create(&thread, NULL, make, &m) == 0, "no thread");
    pthread_join(thread, NULL);
    CHECK(m.result == BV_SUCCESS, "context on a thread: %s", bv_last_error());
    return m;
}

int main(void)
{
    bv_scene *scene = NULL;
    CHECK(bv_scene_create(&(bv_scene_desc){0}, &scene) == BV_SUCCESS, "sample: %s", bv_last_error());

    made here = {.detach = false};
    make(&here);
    bv_image expected = {0};
    CHECK(here.result == BV_SUCCESS && render(&here, scene, &expected) == BV_SUCCESS,
          "on one thread: %s", bv_last_error());
    bv_scene_destroy(scene);
    scene = NULL;
    bv_target_destroy(here.target);
    bv_context_detach(here.context); /* its thread is this one: let the next context in */
    bv_context_destroy(here.context);

    /* Still current on the thread that made it: this thread cannot take it. */
    sem_t made_sem, tried_sem;
    sem_init(&made_sem, 0, 0);
    sem_init(&tried_sem, 0, 0);
    made held = {.detach = true, .made = &made_sem, .tried = &tried_sem};
    pthread_t holder;
    CHECK(pthread_create(&holder, NULL, make, &held) == 0, "no thread");
    sem_wait(&made_sem);
    CHECK(held.result == BV_SUCCESS, "context on a thread: %s", bv_last_error());
    bv_scene *scene_held = NULL;
    CHECK(bv_scene_create(&(bv_scene_desc){0}, &scene_held) == BV_SUCCESS, "sample: %s", bv_last_error());
    bv_image unused = {0};
    bv_result refused = held.result == BV_SUCCESS ? render(&held, scene_held, &unused) : BV_SUCCESS;
    CHECK(refused != BV_SUCCESS && strlen(bv_last_error()) > 0,
          "a context still current on another thread was taken (result %d)", (int)refused);
    printf("held by another thread: refused (%s)\n", bv_last_error());
    sem_post(&tried_sem);
    pthread_join(holder, NULL); /* detached there: now it can be destroyed from here */
    bv_image_free(&unused);
    bv_scene_destroy(scene_held);
    bv_target_destroy(held.target);
    bv_context_destroy(held.context);
    sem_destroy(&made_sem);
    sem_destroy(&tried_sem);

    made detached = make_on_thread(true);
    CHECK(bv_scene_create(&(bv_scene_desc){0}, &scene) == BV_SUCCESS, "sample: %s", bv_last_error());
    bv_image image = {0};
    CHECK(render(&detached, scene, &image) == BV_SUCCESS, "after bv_context_detach: %s", bv_last_error());
    CHECK(image.pixels && expected.pixels && image.width == expected.width &&
              image.height == expected.height &&
              memcmp(image.pixels, expected.pixels, (size_t)image.width * image.height * 3) == 0,
          "the context made on another thread renders other bytes");
    bv_image_free(&image);
    bv_image_free(&expected);
    bv_scene_destroy(scene);
    bv_target_destroy(detached.target);
    bv_context_destroy(detached.context);
    return check_exit_code();
}
