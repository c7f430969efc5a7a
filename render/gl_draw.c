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
    GLuint fbo_ms, rb_ms_color, rb_ms_depth;   /* multisampled target, resolved into osbuf */
    GLuint ground_tex;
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
    case lgr_shape_cylinder: lgr_mesh_cylinder(&m, b->radius_m, b->length_m, 20, rgb); break;
    case lgr_shape_box: lgr_mesh_box(&m, b->size_m, rgb); break;
    case lgr_shape_wheel: lgr_mesh_wheel(&m, b->radius_m, b->width_m, 40); break;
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

static GLuint ground_texture(void)
{
    /* 4 m x 4 m repeat: 2 m checker of two asphalt shades and a faint joint
     * line; flat shades on purpose (grain would cost PNG time for nothing).
     * Modulated by the vertex colour. */
    enum { N = 64 };
    static unsigned char img[N * N];
    for (int y = 0; y < N; y++)
        for (int x = 0; x < N; x++) {
            int v = (((x / (N / 2)) ^ (y / (N / 2))) & 1) ? 235 : 210;
            if (x % (N / 2) == 0 || y % (N / 2) == 0) v = 180;
            img[y * N + x] = (unsigned char)v;
        }
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, N, N, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, img);
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glBindTexture(GL_TEXTURE_2D, 0);
    return t;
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
    g->ground_tex = ground_texture();
    return g;
}

void lgr_gl_destroy(lgrGL *g)
{
    if (!g)
        return;
    if (g->ctx) {
        if (g->osbuf && g->body && OSMesaMakeCurrent(g->ctx, g->osbuf, GL_UNSIGNED_BYTE, g->w, g->h)) {
            /* the context owns these, but free them explicitly for tidiness */
            glDeleteTextures(1, &g->ground_tex);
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
    glTexCoord2d(x0 / 4, y0 / 4); glVertex3d(x0, y0, z);
    glTexCoord2d(x1 / 4, y0 / 4); glVertex3d(x1, y0, z);
    glTexCoord2d(x1 / 4, y1 / 4); glVertex3d(x1, y1, z);
    glTexCoord2d(x0 / 4, y1 / 4); glVertex3d(x0, y1, z);
}

/* Surface plane z = height_m around the camera target; drawn without depth
 * (nothing is under it) so markings and shadows need no polygon offset. */
static void draw_ground(const lgrGL *g, const lgrScene *s, const lgrCamera *cam)
{
    double z = s->surface_height_m, R = 1500;
    double cx = floor(cam->target[0] / 4) * 4, cy = floor(cam->target[1] / 4) * 4;
    bool deck = strcmp(s->surface_kind, "deck") == 0 || strcmp(s->surface_kind, "ship") == 0;
    double half = deck ? 15.0 : 22.5;   /* runway 45 m wide, deck 30 m */
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, g->ground_tex);
    /* fixed-function fog is per vertex: tessellate so the haze grades smoothly */
    glBegin(GL_QUADS);
    double cell = 60;
    for (double x = cx - R; x < cx + R; x += cell)
        for (double y = cy - R; y < cy + R; y += cell) {
            double ya = y, yb = y + cell;
            if (yb <= -half || ya >= half) {   /* wholly off the runway */
                if (deck) glColor3f(0.10f, 0.22f, 0.35f); else glColor3f(0.36f, 0.52f, 0.27f);   /* sea / grass */
                quad_xy(x, ya, x + cell, yb, z);
                continue;
            }
            /* a cell crossing the runway: split into off / on / off strips */
            double ra = fmax(ya, -half), rb = fmin(yb, half);
            if (deck) glColor3f(0.10f, 0.22f, 0.35f); else glColor3f(0.36f, 0.52f, 0.27f);
            if (ya < ra) quad_xy(x, ya, x + cell, ra, z);
            if (rb < yb) quad_xy(x, rb, x + cell, yb, z);
            if (deck) glColor3f(0.46f, 0.48f, 0.50f); else glColor3f(0.40f, 0.40f, 0.42f);
            quad_xy(x, ra, x + cell, rb, z);
        }
    glEnd();
    glDisable(GL_TEXTURE_2D);
    /* markings: edge lines, dashed centreline, transverse ticks every 10 m */
    glBegin(GL_QUADS);
    if (deck) glColor3f(0.95f, 0.80f, 0.15f); else glColor3f(0.93f, 0.93f, 0.90f);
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

static void draw_sky(void)
{
    glMatrixMode(GL_PROJECTION); glLoadIdentity();
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glBegin(GL_QUADS);
    glColor3fv(sky_horizon); glVertex2f(-1, -1); glVertex2f(1, -1);
    glColor3fv(sky_top); glVertex2f(1, 1); glVertex2f(-1, 1);
    glEnd();
}

void lgr_gl_draw(lgrGL *g, const lgrScene *s, const lgrFrame *f, const lgrCamera *cam,
                 const lgRenderOptions *o, unsigned char *bgra_out)
{
    OSMesaMakeCurrent(g->ctx, bgra_out, GL_UNSIGNED_BYTE, g->w, g->h);
    glBindFramebuffer(GL_FRAMEBUFFER, g->fbo_ms);
    glViewport(0, 0, g->w, g->h);
    glClearColor(sky_horizon[0], sky_horizon[1], sky_horizon[2], 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glDisable(GL_LIGHTING);
    draw_sky();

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
    draw_ground(g, s, cam);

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
    if (o->force_arrows)
        draw_arrows(g, s, f, o->arrow_m_per_n);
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
    /* OSMesa copies the finished image into the bound user buffer (BGRA,
     * bottom row first): cheaper than glReadPixels' format conversion */
    glFinish();
}
    glReadPixels(0, 0, g->w, g->h, GL_BGRA, GL_UNSIGNED_BYTE, bgra_out);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}
