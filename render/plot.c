/* plot.c - time-history figures with cairo. */
#include <string.h>

#include "lg_render_internal.h"

void lgr_gear_colour(const char *gear, int index, double rgb[3])
{
    /* the paper's colours: left main green, right main blue, nose red */
    static const double pal[6][3] = { { 0.90, 0.50, 0.05 }, { 0.55, 0.20, 0.70 }, { 0.10, 0.65, 0.70 },
                                      { 0.45, 0.30, 0.15 }, { 0.85, 0.30, 0.60 }, { 0.40, 0.40, 0.40 } };
    const double *c = pal[index % 6];
    static const double green[3] = { 0.0, 0.62, 0.0 }, blue[3] = { 0.0, 0.25, 0.95 }, red[3] = { 0.90, 0.0, 0.0 };
    if (strstr(gear, "left")) c = green;
    else if (strstr(gear, "right")) c = blue;
    else if (strstr(gear, "nose")) c = red;
    memcpy(rgb, c, 3 * sizeof *rgb);
}
