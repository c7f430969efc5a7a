/* render.c - lg_render_run: sample states.csv at the requested fps, draw
 * each frame with OSMesa on this thread and hand it to PNG encoder threads
 * (overlay + flip + deflate), so drawing and encoding overlap. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <png.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "lg_render_internal.h"
#include <time.h>
static double nowp(void){struct timespec t;clock_gettime(CLOCK_MONOTONIC,&t);return t.tv_sec+1e-9*t.tv_nsec;}
static double T_wait, T_draw;

void lg_render_default_options(lgRenderOptions *o)
{
    memset(o, 0, sizeof *o);
    o->width_px = 1280;
    o->height_px = 720;
    o->fps = 30;
    o->camera = NULL;
    o->force_arrows = false;
    o->arrow_m_per_n = 1.0 / 20000.0;
    o->png_level = 1;
    o->png_filter = PNG_FILTER_NONE;
    o->samples = 0;
    o->edge_aa = true;
    o->overlay = true;
    o->t_start_s = 0;
    o->t_end_s = -1;
    o->png_threads = 2;
}

/* ---- encoder pool: a ring of slots, filled in order, encoded by any worker */
typedef struct Slot {
    unsigned char *px;      /* BGRA, bottom row first (as read back) */
    char path[4096];
    char camera[LGR_NAME];
    lgrFrame frame;         /* copy for the overlay */
    bool full;
} Slot;

typedef struct Pool {
    pthread_mutex_t mu;
    pthread_cond_t cv_full, cv_free;
    Slot *slots;
    int nslots, head, tail, count;   /* queue of full slots: [head, head+count) */
    bool quit;
    int failed;
    char fail_path[4096];
    const lgrScene *scene;
    const lgRenderOptions *opt;
    int w, h;
} Pool;

static void *worker(void *arg)
{
    Pool *p = arg;
    size_t stride = (size_t)p->w * 4;
    unsigned char *img = malloc(stride * (size_t)p->h);
    unsigned char *luma = malloc((size_t)p->w * (size_t)p->h);
    for (;;) {
        pthread_mutex_lock(&p->mu);
        while (p->count == 0 && !p->quit)
            pthread_cond_wait(&p->cv_full, &p->mu);
        if (p->count == 0 && p->quit) {
            pthread_mutex_unlock(&p->mu);
            break;
        }
        Slot *s = &p->slots[p->head];
        p->head = (p->head + 1) % p->nslots;
        p->count--;
        pthread_mutex_unlock(&p->mu);

        int rc = -1;
        if (img && luma) {
            /* GL is bottom-up; cairo and PNG want top-down */
            lgr_flip_aa(s->px, img, p->w, p->h, (int)stride, luma, p->opt->edge_aa);
            if (p->opt->overlay)
                lgr_overlay_draw(img, p->w, p->h, (int)stride, p->scene, &s->frame, s->camera);
            rc = lgr_png_write(s->path, img, p->w, p->h, (int)stride, true, false,
                               p->opt->png_level, p->opt->png_filter);
        }
        pthread_mutex_lock(&p->mu);
        if (rc != 0 && !p->failed) {
            p->failed = 1;
            snprintf(p->fail_path, sizeof p->fail_path, "%s", s->path);
        }
        s->full = false;
        pthread_cond_broadcast(&p->cv_free);
        pthread_mutex_unlock(&p->mu);
    }
    free(img);
    free(luma);
    return NULL;
}

static void copy_frame(const lgrScene *s, const lgrFrame *src, lgrFrame *dst)
{
    dst->t_s = src->t_s;
    memcpy(dst->pose, src->pose, (size_t)s->nbodies * sizeof *dst->pose);
    memcpy(dst->gear, src->gear, (size_t)s->ngears * sizeof *dst->gear);
}

/* Split "a,b,c" into up to max names. */
static int split_cameras(const char *list, char names[][LGR_NAME], int max)
{
    int n = 0;
    const char *p = list;
    while (*p && n < max) {
        const char *e = strchr(p, ',');
        size_t len = e ? (size_t)(e - p) : strlen(p);
        while (len && *p == ' ') { p++; len--; }
        while (len && p[len - 1] == ' ') len--;
        if (len && len < LGR_NAME) {
            memcpy(names[n], p, len);
            names[n][len] = '\0';
            n++;
        }
        if (!e) break;
        p = e + 1;
    }
    return n;
}

#define MAX_CAMERAS 16

int lg_render_run(const char *run_dir, const lgRenderOptions *opt, char *err, size_t errlen)
{
    lgRenderOptions o;
    if (opt) o = *opt; else lg_render_default_options(&o);
    if (o.width_px <= 0 || o.height_px <= 0 || o.width_px > 8192 || o.height_px > 8192 || !(o.fps > 0)) {
        lgr_seterr(err, errlen, "bad frame size %dx%d or fps %g", o.width_px, o.height_px, o.fps);
        return -1;
    }
    if (o.png_threads < 1) o.png_threads = 1;
    if (o.png_threads > 8) o.png_threads = 8;

    lgrScene sc;
    if (lgr_scene_load(run_dir, &sc, err, errlen))
        return -1;

    char cams[MAX_CAMERAS][LGR_NAME];
    int ncam = 0;
    if (o.camera && *o.camera)
        ncam = split_cameras(o.camera, cams, MAX_CAMERAS);
    else if (sc.ncameras > 0)
        for (int i = 0; i < sc.ncameras && ncam < MAX_CAMERAS; i++)
            snprintf(cams[ncam++], LGR_NAME, "%s", sc.cameras[i].name);
    else
        ncam = split_cameras("chase,side,front", cams, MAX_CAMERAS);

    const lgCsv *st = sc.states;
    double t_first = lg_csv_at(st, 0, 0), t_last = lg_csv_at(st, st->nrows - 1, 0);
    double t0 = fmax(t_first, o.t_start_s), t1 = o.t_end_s >= o.t_start_s ? fmin(t_last, o.t_end_s) : t_last;
    int nframes = t1 >= t0 ? (int)floor((t1 - t0) * o.fps + 1e-6) + 1 : 0;
    if (o.max_frames > 0 && nframes > o.max_frames)
        nframes = o.max_frames;

    /* check all cameras before drawing anything */
    lgrFrame fr;
    if (lgr_frame_alloc(&sc, &fr)) {
        lgr_scene_free(&sc);
        lgr_seterr(err, errlen, "out of memory");
        return -1;
    }
    lgr_frame_sample(&sc, t0, &fr);
    lgrCamera cam;
    for (int c = 0; c < ncam; c++)
        if (lgr_camera_setup(&sc, &fr, cams[c], o.width_px, o.height_px, o.fov_deg, &cam, err, errlen)) {
            lgr_frame_free(&fr);
            lgr_scene_free(&sc);
            return -1;
        }

    lgrGL *gl = lgr_gl_create(&sc, o.width_px, o.height_px, o.samples, err, errlen);
    if (!gl) {
        lgr_frame_free(&fr);
        lgr_scene_free(&sc);
        return -1;
    }

    Pool pool;
    memset(&pool, 0, sizeof pool);
    pthread_mutex_init(&pool.mu, NULL);
    pthread_cond_init(&pool.cv_full, NULL);
    pthread_cond_init(&pool.cv_free, NULL);
    pool.scene = &sc;
    pool.opt = &o;
    pool.w = o.width_px;
    pool.h = o.height_px;
    pool.nslots = o.png_threads + 2;   /* workers busy + one queued + one drawing */
    pool.slots = calloc((size_t)pool.nslots, sizeof *pool.slots);
    int rc = pool.slots ? 0 : -1;
    for (int i = 0; rc == 0 && i < pool.nslots; i++) {
        pool.slots[i].px = malloc((size_t)o.width_px * (size_t)o.height_px * 4);
        if (!pool.slots[i].px || lgr_frame_alloc(&sc, &pool.slots[i].frame))
            rc = -1;
    }
    pthread_t th[8];
    int nth = 0;
    if (rc == 0)
        for (; nth < o.png_threads; nth++)
            if (pthread_create(&th[nth], NULL, worker, &pool) != 0)
                break;
    if (rc != 0 || nth == 0) {
        lgr_seterr(err, errlen, "out of memory or no threads");
        rc = -1;
    }

    const char *out = o.out_dir ? o.out_dir : run_dir;
    int next = 0;   /* ring position of the next slot to fill */
    for (int c = 0; rc == 0 && c < ncam; c++) {
        char dir[3800], camdir[LGR_NAME];
        snprintf(camdir, sizeof camdir, "%s", cams[c]);
        for (char *q = camdir; *q; q++)
            if (*q == ':' || *q == '/') *q = '_';
        snprintf(dir, sizeof dir, "%s/frames/%s", out, camdir);
        if (lgr_mkdirs(dir)) {
            lgr_seterr(err, errlen, "%s: cannot create directory", dir);
            rc = -1;
            break;
        }
        for (int k = 0; k < nframes; k++) {
            Slot *s = &pool.slots[next];
            double tw0 = nowp();
            pthread_mutex_lock(&pool.mu);
            while (s->full)
                pthread_cond_wait(&pool.cv_free, &pool.mu);
            bool failed = pool.failed;
            pthread_mutex_unlock(&pool.mu);
            if (failed)
                break;
            double tw1 = nowp(); T_wait += tw1 - tw0;
            lgr_frame_sample(&sc, t0 + k / o.fps, &fr);
            lgr_camera_setup(&sc, &fr, cams[c], o.width_px, o.height_px, o.fov_deg, &cam, NULL, 0);
            lgr_gl_draw(gl, &sc, &fr, &cam, &o, s->px);
            T_draw += nowp() - tw1;
            copy_frame(&sc, &fr, &s->frame);
            snprintf(s->path, sizeof s->path, "%s/frame_%05d.png", dir, k);
            snprintf(s->camera, sizeof s->camera, "%s", cams[c]);
            pthread_mutex_lock(&pool.mu);
            s->full = true;
            /* slots are filled in ring order, so the queue tail is `next` */
            pool.count++;
            pthread_cond_signal(&pool.cv_full);
            pthread_mutex_unlock(&pool.mu);
            next = (next + 1) % pool.nslots;
        }
    }
    pthread_mutex_lock(&pool.mu);
    pool.quit = true;
    pthread_cond_broadcast(&pool.cv_full);
    pthread_mutex_unlock(&pool.mu);
    for (int i = 0; i < nth; i++)
        pthread_join(th[i], NULL);
    if (rc == 0 && pool.failed) {
        lgr_seterr(err, errlen, "%s: cannot write PNG", pool.fail_path);
        rc = -1;
    }
    for (int i = 0; pool.slots && i < pool.nslots; i++) {
        free(pool.slots[i].px);
        lgr_frame_free(&pool.slots[i].frame);
    }
    free(pool.slots);
    pthread_cond_destroy(&pool.cv_full);
    pthread_cond_destroy(&pool.cv_free);
    pthread_mutex_destroy(&pool.mu);
    fprintf(stderr, "wait %.3f draw %.3f\n", T_wait, T_draw);
    lgr_gl_destroy(gl);
    lgr_frame_free(&fr);
    lgr_scene_free(&sc);
    return rc;
}
