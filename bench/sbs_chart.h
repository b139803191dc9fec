/* SPDX-License-Identifier: MIT */
/*
 * sbs_chart.h - what the side-by-side bench and the scaling sweep measure,
 * and their charts (sbs_chart.c), drawn with libirisgl (chartkit.h).
 */
#ifndef SBS_CHART_H
#define SBS_CHART_H

#include "sbs.h"

#define SBS_N_SCENES 5
enum sbs_engine { SBS_IRIS_1, SBS_IRIS_N, SBS_MESA, SBS_N_ENGINES };

const char *sbs_engine_name(int e);

struct sbs_result {
    int threads, measured;
    int same_as_one;            /* SBS_IRIS_N: pixels as on one thread */
    double ms_med, ms_min, ms_max;      /* wall ms per frame */
    double polys_s;             /* at the median */
    double cpu_ms_med;          /* CPU ms per frame, all its threads */
    double psnr, off;           /* SBS_MESA: against libirisgl's frame */
};

/* Polygons/s of every scene and engine (log scale) with the ratio to
 * llvmpipe over each libirisgl bar and the IRIS's 5,500 polys/s line. */
int sbs_chart_sidebyside(const struct sbs_scene *scenes,
                         const struct sbs_result res[][SBS_N_ENGINES],
                         const char *path);

/* The scaling sweep: one axis varied, the rest fixed. */
enum sbs_axis { SWEEP_POLYGONS, SWEEP_PIXELS, SWEEP_THREADS, SWEEP_N_AXES };

struct sbs_point {
    int axis;
    int mesa;                   /* 0 libirisgl, 1 llvmpipe */
    int threads;                /* that the engine drew on */
    double x;                   /* polygons, pixels or threads */
    int width, height;
    double ms_med, ms_min, ms_max;
};

/* Frame time against each axis (log-log; threads linear across), a line
 * per engine, with the line of proportional growth (1/n for threads)
 * from libirisgl's first point. */
int sbs_chart_sweep(const struct sbs_point *pts, int n, const char *title,
                    const char *path);

#endif
