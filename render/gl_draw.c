/* gl_draw.c - OSMesa context and the scene: sky, runway, planar shadows,
 * bodies, actuators and force arrows, in legacy fixed-function GL with VBOs
 * (llvmpipe runs it fast and no shaders are needed). Antialiasing is a
 * multisampled FBO resolved with glBlitFramebuffer. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lg_render_internal.h"

typedef struct Vbo { GLuint id; int n; } Vbo;

struct lgrGL {
    OSMesaContext ctx;
    unsigned char *osbuf;
    int w, h, samples;
    GLuint fbo_ms, rb_ms_color, rb_ms_depth;   /* multisampled target, resolved into the OSMesa buffer */
    Vbo *body;                                 /* one per scene body */
    Vbo unit_cyl, cone;                        /* actuators, arrows */
};

static const float sky_top[3] = { 0.42f, 0.60f, 0.84f }, sky_horizon[3] = { 0.80f, 0.86f, 0.93f };
/* sun direction (from the sun into the scene), world axes z down:
 * sun behind-left and high, so the left side and the top are lit */
static const double sun_dir[3] = { 0.35, 0.45, 1.0 };

static Vbo upload(lgrMesh *m)
{
    Vbo v = { 0, m->n };
    glGenBuffers(1, &v.id);
    glBindBuffer(GL_ARRAY_BUFFER, v.id);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)((size_t)m->n * 9 * sizeof(float)), m->v, GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    lgr_mesh_free(m);
    return v;
}

static void role_colour(const lgrBody *b, float rgb[3])
{
    static const float strut[3] = { 0.55f, 0.58f, 0.63f }, piston[3] = { 0.88f, 0.88f, 0.92f };
    static const float link[3] = { 0.30f, 0.36f, 0.48f }, other[3] = { 0.75f, 0.55f, 0.25f };
    const float *c = other;
    if (strcmp(b->role, "strut") == 0 || strcmp(b->role, "cylinder") == 0) c = strut;
    else if (strcmp(b->role, "piston") == 0) c = piston;
    else if (strcmp(b->role, "link") == 0 || strcmp(b->role, "stay") == 0) c = link;
    memcpy(rgb, c, 3 * sizeof *rgb);
}

static Vbo body_mesh(const lgrScene *s, const lgrBody *b)
{
    lgrMesh m = { 0, 0, NULL };
    float rgb[3];
    role_colour(b, rgb);
    switch (b->shape) {
    case lgr_shape_airframe:
        lgr_mesh_airframe(&m, s->af_length_m, s->af_span_m, s->af_height_m, s->af_nose_x_m);
        return upload(&m);   /* already in body axes */
    case lgr_shape_cylinder: lgr_mesh_cylinder(&m, b->radius_m, b->length_m, 16, rgb); break;
    case lgr_shape_box: lgr_mesh_box(&m, b->size_m, rgb); break;
    case lgr_shape_wheel: lgr_mesh_wheel(&m, b->radius_m, b->width_m, 30); break;
    case lgr_shape_sphere: lgr_mesh_sphere(&m, b->radius_m, 16, rgb); return upload(&m);
    case lgr_shape_none: return (Vbo){ 0, 0 };
    }
    lgr_mesh_align_z(&m, b->axis);
    return upload(&m);
}

static void make_cone(lgrMesh *m, const float rgb[3])
{
    int seg = 16;
    for (int j = 0; j < seg; j++) {   /* unit cone: base radius 1 at z=0, tip at z=1 */
        double a0 = 2 * M_PI * j / seg, a1 = 2 * M_PI * (j + 1) / seg;
        double tip[3] = { 0, 0, 1 }, b0[3] = { cos(a0), sin(a0), 0 }, b1[3] = { cos(a1), sin(a1), 0 };
        double c[3] = { 0, 0, 0 };
        lgr_mesh_tri(m, b0, b1, tip, rgb);
        lgr_mesh_tri(m, c, b1, b0, rgb);
    }
}

static int make_fbos(lgrGL *g)
{
    GLint max_samples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    if (g->samples > max_samples)
        g->samples = max_samples;
    if (g->samples <= 1) {
        g->samples = 1;
        return 0;   /* draw straight into the OSMesa buffer */
    }
    glGenRenderbuffers(1, &g->rb_ms_color);
    glBindRenderbuffer(GL_RENDERBUFFER, g->rb_ms_color);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, g->samples, GL_RGBA8, g->w, g->h);
    glGenRenderbuffers(1, &g->rb_ms_depth);
    glBindRenderbuffer(GL_RENDERBUFFER, g->rb_ms_depth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, g->samples, GL_DEPTH24_STENCIL8, g->w, g->h);
    glGenFramebuffers(1, &g->fbo_ms);
    glBindFramebuffer(GL_FRAMEBUFFER, g->fbo_ms);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g->rb_ms_color);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, g->rb_ms_depth);
    int ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (!ok) {   /* fall back to no antialiasing rather than failing */
        glDeleteFramebuffers(1, &g->fbo_ms);
        glDeleteRenderbuffers(1, &g->rb_ms_color);
        glDeleteRenderbuffers(1, &g->rb_ms_depth);
        g->fbo_ms = 0;
        g->samples = 1;
    }
    return 0;
}

lgrGL *lgr_gl_create(const lgrScene *s, int width, int height, int samples,
                     char *err, size_t errlen)
{
    lgrGL *g = calloc(1, sizeof *g);
    if (!g) {
        lgr_seterr(err, errlen, "out of memory");
        return NULL;
    }
    g->w = width;
    g->h = height;
    g->samples = samples;
    g->ctx = OSMesaCreateContextExt(OSMESA_BGRA, 24, 8, 0, NULL);
    g->osbuf = malloc((size_t)width * (size_t)height * 4);
    g->body = calloc((size_t)(s->nbodies + 1), sizeof *g->body);
    if (!g->ctx || !g->osbuf || !g->body ||
        !OSMesaMakeCurrent(g->ctx, g->osbuf, GL_UNSIGNED_BYTE, width, height)) {
        lgr_seterr(err, errlen, "OSMesa: cannot create a %dx%d context", width, height);
        lgr_gl_destroy(g);
        return NULL;
    }
    make_fbos(g);
    for (int i = 0; i < s->nbodies; i++)
        g->body[i] = body_mesh(s, &s->bodies[i]);
    static const float act_col[3] = { 0.95f, 0.70f, 0.10f }, arrow_col[3] = { 0.85f, 0.10f, 0.75f };
    lgrMesh m = { 0, 0, NULL };
    lgr_mesh_cylinder(&m, 1.0, 1.0, 12, act_col);
    g->unit_cyl = upload(&m);
    make_cone(&m, arrow_col);
    g->cone = upload(&m);
    return g;
}

void lgr_gl_destroy(lgrGL *g)
{
    if (!g)
        return;
    if (g->ctx) {
        if (g->osbuf && g->body && OSMesaMakeCurrent(g->ctx, g->osbuf, GL_UNSIGNED_BYTE, g->w, g->h)) {
            /* the context owns these, but free them explicitly for tidiness */
            glDeleteFramebuffers(1, &g->fbo_ms);
            glDeleteRenderbuffers(1, &g->rb_ms_color);
            glDeleteRenderbuffers(1, &g->rb_ms_depth);
        }
        OSMesaDestroyContext(g->ctx);
    }
    free(g->osbuf);
    free(g->body);
    free(g);
}

static void draw_vbo(Vbo v, bool with_colour)
{
    if (!v.id || v.n == 0)
        return;
    glBindBuffer(GL_ARRAY_BUFFER, v.id);
    glVertexPointer(3, GL_FLOAT, 36, (const void *)0);
    glNormalPointer(GL_FLOAT, 36, (const void *)12);
    if (with_colour)
        glColorPointer(3, GL_FLOAT, 36, (const void *)24);
    glDrawArrays(GL_TRIANGLES, 0, v.n);
}

/* Model matrix putting the unit z segment [0,1] (cylinder centred: [-.5,.5]) on a->b. */
static void segment_matrix(const double a[3], const double b[3], double radius, bool centred, double m[16])
{
    double d[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    double len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    double z[3] = { 0, 0, 1 };
    if (len > 1e-12) for (int i = 0; i < 3; i++) z[i] = d[i] / len;
    double t[3] = { 1, 0, 0 };
    if (fabs(z[0]) > 0.9) { t[0] = 0; t[1] = 1; }
    double x[3] = { t[1] * z[2] - t[2] * z[1], t[2] * z[0] - t[0] * z[2], t[0] * z[1] - t[1] * z[0] };
    double xn = sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    for (int i = 0; i < 3; i++) x[i] /= xn;
    double y[3] = { z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0] };
    for (int i = 0; i < 3; i++) {
        m[i] = x[i] * radius;
        m[4 + i] = y[i] * radius;
        m[8 + i] = z[i] * len;
        m[12 + i] = centred ? 0.5 * (a[i] + b[i]) : a[i];
    }
    m[3] = m[7] = m[11] = 0;
    m[15] = 1;
}

/* Draws everything that casts a shadow (bodies, actuators, arrows excluded). */
static void draw_casters(const lgrGL *g, const lgrScene *s, const lgrFrame *f, bool colour)
{
    double m[16];
    for (int i = 0; i < s->nbodies; i++) {
        if (!f->pose[i].valid || !g->body[i].id)
            continue;
        lgr_pose_matrix(f->pose[i].p, f->pose[i].q, m);
        glPushMatrix();
        glMultMatrixd(m);
        draw_vbo(g->body[i], colour);
        glPopMatrix();
    }
    if (colour)
        glEnable(GL_NORMALIZE);   /* the scaled unit cylinder needs renormalised normals */
    for (int i = 0; i < s->ngears; i++) {
        if (!f->gear[i].has_act)
            continue;
        segment_matrix(f->gear[i].act_a, f->gear[i].act_b, 0.03, true, m);
        glPushMatrix();
        glMultMatrixd(m);
        draw_vbo(g->unit_cyl, colour);
        glPopMatrix();
    }
    glDisable(GL_NORMALIZE);
}

static void draw_arrows(const lgrGL *g, const lgrScene *s, const lgrFrame *f, double m_per_n)
{
    glEnable(GL_NORMALIZE);
    double m[16];
    for (int i = 0; i < s->ngears; i++) {
        const lgrGearState *gs = &f->gear[i];
        if (!gs->has_force || !gs->has_contact)
            continue;
        double F = sqrt(gs->force[0] * gs->force[0] + gs->force[1] * gs->force[1] + gs->force[2] * gs->force[2]);
        double len = F * m_per_n;
        if (len < 0.02)
            continue;
        double head = fmin(0.25, 0.3 * len), tip[3], neck[3];
        for (int k = 0; k < 3; k++) {
            tip[k] = gs->contact[k] + gs->force[k] / F * len;
            neck[k] = tip[k] - gs->force[k] / F * head;
        }
        segment_matrix(gs->contact, neck, 0.025, true, m);
        glPushMatrix(); glMultMatrixd(m);
        glColor3f(0.85f, 0.10f, 0.75f);
        glDisableClientState(GL_COLOR_ARRAY);
        draw_vbo(g->unit_cyl, false);
        glEnableClientState(GL_COLOR_ARRAY);
        glPopMatrix();
        segment_matrix(neck, tip, 0.07, false, m);
        glPushMatrix(); glMultMatrixd(m);
        draw_vbo(g->cone, true);
        glPopMatrix();
    }
    glDisable(GL_NORMALIZE);
}

static void quad_xy(double x0, double y0, double x1, double y1, double z)
{
    glVertex3d(x0, y0, z);
    glVertex3d(x1, y0, z);
    glVertex3d(x1, y1, z);
    glVertex3d(x0, y1, z);
}

typedef struct SurfaceColours { float off[3], on[3], mark[3]; double half_width; } SurfaceColours;

static SurfaceColours surface_colours(const lgrScene *s)
{
    bool deck = strcmp(s->surface_kind, "deck") == 0 || strcmp(s->surface_kind, "ship") == 0;
    if (deck)   /* ship deck: steel, yellow lines, sea around a 30 m deck */
        return (SurfaceColours){ { 0.10f, 0.22f, 0.35f }, { 0.46f, 0.48f, 0.50f }, { 0.95f, 0.80f, 0.15f }, 15.0 };
    return (SurfaceColours){ { 0.36f, 0.52f, 0.27f }, { 0.40f, 0.40f, 0.42f }, { 0.93f, 0.93f, 0.90f }, 22.5 };
}

/* One ground rectangle; within the runway/deck band the 2 m checker tiles
 * near the camera target make motion read, fading out with distance. */
static void ground_rect(double x0, double y0, double x1, double y1, double z, const float rgb[3])
{
    glColor3fv(rgb);
    quad_xy(x0, y0, x1, y1, z);
}

/* Surface plane z = height_m around the camera target; drawn without depth
 * (nothing is under it) so markings and shadows need no polygon offset.
 * Untextured on purpose: texturing the whole plane costs llvmpipe ~3 ms. */
static void draw_ground(const lgrScene *s, const lgrCamera *cam)
{
    SurfaceColours sc = surface_colours(s);
    double z = s->surface_height_m, R = 1400, half = sc.half_width;
    double cx = floor(cam->target[0] / 100) * 100, cy = floor(cam->target[1] / 100) * 100;
    /* fixed-function fog is per vertex: 100 m cells so the haze grades smoothly */
    glBegin(GL_QUADS);
    double cell = 100;
    for (double x = cx - R; x < cx + R; x += cell)
        for (double y = cy - R; y < cy + R; y += cell) {
            double ya = y, yb = y + cell;
            if (yb <= -half || ya >= half) {   /* wholly off the runway */
                ground_rect(x, ya, x + cell, yb, z, sc.off);
                continue;
            }
            double ra = fmax(ya, -half), rb = fmin(yb, half);
            if (ya < ra) ground_rect(x, ya, x + cell, ra, z, sc.off);
            if (rb < yb) ground_rect(x, rb, x + cell, yb, z, sc.off);
            ground_rect(x, ra, x + cell, rb, z, sc.on);
        }
    /* checker tiles over the band, +-30 m around the target */
    double tx = floor(cam->target[0] / 2) * 2, T = 30;
    for (double x = tx - T; x < tx + T; x += 2)
        for (double y = -half; y < half; y += 2) {
            int odd = ((int)floor(x / 2) + (int)floor(y / 2)) & 1;
            if (!odd)
                continue;
            double fade = 1.0 - fabs(x + 1 - cam->target[0]) / T;   /* 1 at the target, 0 at the edge */
            float k = (float)(1.0 + 0.12 * fade);
            float c[3] = { sc.on[0] * k, sc.on[1] * k, sc.on[2] * k };
            ground_rect(x, y, x + 2, fmin(y + 2, half), z, c);
        }
    /* markings: edge lines, dashed centreline, transverse ticks every 10 m */
    glColor3fv(sc.mark);
    double x0 = floor((cx - R) / 50) * 50, x1 = cx + R;
    for (double x = x0; x < x1; x += 50) {
        quad_xy(x, -half + 0.5, x + 50, -half + 1.4, z);
        quad_xy(x, half - 1.4, x + 50, half - 0.5, z);
        quad_xy(x, -0.45, x + 30, 0.45, z);
    }
    double t0 = floor((cam->target[0] - 300) / 10) * 10;
    for (double x = t0; x < cam->target[0] + 300; x += 10) {
        quad_xy(x, -half + 1.4, x + 0.4, -half + 4.0, z);
        quad_xy(x, half - 4.0, x + 0.4, half - 1.4, z);
    }
    glEnd();
}

/* Sky gradient above the horizon only (a full-screen quad costs ~3 ms). */
static void draw_sky(const lgrCamera *cam)
{
    double m[16], c[4], d[3] = { cam->target[0] - cam->eye[0], cam->target[1] - cam->eye[1], 0 };
    double n = sqrt(d[0] * d[0] + d[1] * d[1]);
    double horizon = -1;   /* NDC y of the horizon, conservative */
    if (n > 1e-9) {
        double p[3] = { cam->eye[0] + d[0] / n * 1000, cam->eye[1] + d[1] / n * 1000, cam->eye[2] };
        lgr_mat_mul(m, cam->proj, cam->view);
        for (int r = 0; r < 4; r++)
            c[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r];
        if (c[3] > 0)
            horizon = fmax(-1.0, fmin(1.0, c[1] / c[3] - 0.3));   /* margin below: the fog haze */
    }
    glMatrixMode(GL_PROJECTION); glLoadIdentity();
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glBegin(GL_QUADS);
    glColor3fv(sky_horizon); glVertex2d(-1, horizon); glVertex2d(1, horizon);
    glColor3fv(sky_top); glVertex2d(1, 1); glVertex2d(-1, 1);
    glEnd();
}

void lgr_gl_draw(lgrGL *g, const lgrScene *s, const lgrFrame *f, const lgrCamera *cam,
                 const lgRenderOptions *o, unsigned char *bgra_out)
{
    glBindFramebuffer(GL_FRAMEBUFFER, g->fbo_ms);
    glViewport(0, 0, g->w, g->h);
    glClearColor(sky_horizon[0], sky_horizon[1], sky_horizon[2], 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glDisable(GL_LIGHTING);
    draw_sky(cam);

    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(cam->proj);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(cam->view);
    /* haze towards the horizon hides the far texture and the plane's edge */
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 150.0f);
    glFogf(GL_FOG_END, 1400.0f);
    glFogfv(GL_FOG_COLOR, (const float[4]){ sky_horizon[0], sky_horizon[1], sky_horizon[2], 1 });
    draw_ground(s, cam);

    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    /* planar shadow: project the casters along the sun onto the surface; the
     * stencil lets each pixel darken only once */
    double h = s->surface_height_m, d[3] = { sun_dir[0], sun_dir[1], sun_dir[2] };
    double sm[16] = { 1, 0, 0, 0,  0, 1, 0, 0,  -d[0] / d[2], -d[1] / d[2], 0, 0,
                      d[0] / d[2] * h, d[1] / d[2] * h, h, 1 };
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glColor4f(0.0f, 0.0f, 0.02f, 0.42f);
    glPushMatrix();
    glMultMatrixd(sm);
    draw_casters(g, s, f, false);
    glPopMatrix();
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);

    /* lit bodies */
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    float pos[4] = { (float)-sun_dir[0], (float)-sun_dir[1], (float)-sun_dir[2], 0 };
    glLightfv(GL_LIGHT0, GL_POSITION, pos);   /* after the view matrix: a world direction */
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (const float[4]){ 0.75f, 0.75f, 0.72f, 1 });
    glLightfv(GL_LIGHT0, GL_AMBIENT, (const float[4]){ 0, 0, 0, 1 });
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (const float[4]){ 0.38f, 0.40f, 0.44f, 1 });
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnableClientState(GL_COLOR_ARRAY);
    draw_casters(g, s, f, true);
    if (o->force_arrows) {   /* on top of everything: the arrow starts inside the tyre */
        glDisable(GL_DEPTH_TEST);
        draw_arrows(g, s, f, o->arrow_m_per_n);
        glEnable(GL_DEPTH_TEST);
    }
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
    glDisable(GL_FOG);

    if (g->fbo_ms) {   /* resolve the samples into the OSMesa buffer */
        glBindFramebuffer(GL_READ_FRAMEBUFFER, g->fbo_ms);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
        glBlitFramebuffer(0, 0, g->w, g->h, 0, 0, g->w, g->h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, g->w, g->h, GL_BGRA, GL_UNSIGNED_BYTE, bgra_out);   /* native format: ~1 ms */
}
