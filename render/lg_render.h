/* lg_render.h - off-screen frames and plots from the files a run writes.
 *
 * The renderer is a consumer of a run directory (scene.json, states.csv,
 * timeseries.csv); the physics library never depends on it. Frames are drawn
 * with OSMesa (no display needed), overlays and plots with cairo, images are
 * written with libpng. All functions return 0 on success, nonzero with a
 * message in err otherwise. */
#ifndef LG_RENDER_H
#define LG_RENDER_H

#include <stdbool.h>
#include <stddef.h>

typedef struct lgRenderOptions {
    int width_px, height_px;   /* output frame size, default 1280x720 */
    double fps;                /* frames per second of simulated time, default 30 */
    const char *camera;        /* comma separated camera list ("chase,side,gear:nose");
                                  NULL = the cameras listed in scene.json, else chase,side,front */
    bool force_arrows;         /* draw tyre force arrows at the contact points */
    double arrow_m_per_n;      /* arrow length per newton, default 1 m per 20 kN */
    int png_level;             /* zlib level 0..9, default 1 (fast) */
    int png_filter;            /* libpng filter mask (PNG_FILTER_*), default PNG_FILTER_NONE;
                                  -1 = libpng's default choice */
    bool edge_aa;              /* cheap edge-blend antialiasing after the read-back, default true */
    int samples;               /* multisample antialiasing (MSAA) samples, 0/1 = off (default);
                                  4 looks best but llvmpipe then draws ~2.5x slower */
    double fov_deg;            /* override the preset's vertical field of view, 0 = preset */
    bool overlay;              /* draw the text overlay, default true */
    double t_start_s, t_end_s; /* time window; t_end_s < t_start_s = the whole run */
    int max_frames;            /* stop after this many frames per camera, 0 = no limit */
    int threads;               /* frames drawn and encoded in parallel, default 2 */
    const char *out_dir;       /* where frames/ goes, NULL = run_dir */
} lgRenderOptions;

/* 1280x720, 30 fps, edge AA (no MSAA), PNG level 1 filter NONE, 2 threads. */
void lg_render_default_options(lgRenderOptions *o);

/* Writes OUT/frames/<camera>/frame_00000.png ... for every requested camera
 * (":" in a camera name becomes "_" in the directory name). */
int lg_render_run(const char *run_dir, const lgRenderOptions *o, char *err, size_t errlen);

/* Writes DIR/plots/landing.png (wheel height, strut angle, stroke, bearing load
 * per gear vs time) and DIR/plots/tyre_forces.png (normal, longitudinal,
 * lateral tyre force per gear). */
int lg_plot_run(const char *run_dir, char *err, size_t errlen);

/* Plots any recorded channels of DIR/timeseries.csv (or DIR/states.csv) vs
 * time: channels with the same unit share a panel. */
int lg_plot_channels(const char *run_dir, const char *const *channels, int n,
                     const char *out_png, int width_px, int height_px,
                     char *err, size_t errlen);

/* Writes an 8-bit RGBA buffer (top row first, stride w*4) as an RGB PNG.
 * level: zlib 0..9 or -1 for libpng's default; filter: PNG_FILTER_* mask or
 * -1 for libpng's default. */
int lg_render_write_png(const char *path, const unsigned char *rgba, int w, int h,
                        int level, int filter);

#endif
