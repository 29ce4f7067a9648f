/* The one entry point of libsolepath_scan, the shared library that turns a point-cloud scan into
 * a triangle mesh with PCL. It is loaded with dlopen by io/src/mesh_import.cpp only when a scan
 * is read, so mesh runs never pay the start-up cost of PCL and VTK (DESIGN.md). Plain C, so the
 * boundary carries no C++ or PCL type; the library copies nothing back that the caller must free:
 * results come through the callbacks while the call runs.
 *
 * Units: `points` (or the file) are in the file's units; every *_mm option and the mesh handed
 * to `mesh` are in millimetres, after the scale chosen from `unit_scales`. */
#ifndef SOLEPATH_SCAN_H
#define SOLEPATH_SCAN_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SOLEPATH_SCAN_ABI 2
#define SOLEPATH_SCAN_ENTRY "solepath_scan_reconstruct"

enum solepath_scan_surface { SOLEPATH_SCAN_GREEDY = 0, SOLEPATH_SCAN_POISSON = 1 };

typedef struct solepath_scan_request {
  uint32_t abi; /* SOLEPATH_SCAN_ABI; a mismatch is refused */

  /* Input: a file the library reads itself (PCD, or XYZ/CSV text: x y z per line, separated
   * by spaces, tabs, commas or semicolons; further columns and a non-numeric header line are
   * ignored), or, when `points` is not NULL, xyz triples already read (PLY point sets). */
  const char* path;
  const double* points;
  size_t point_count;

  /* Units: candidate file-unit -> mm factors in order of preference. The first one for which the
   * cleaned sole's largest extent lies in [min_size_mm, max_size_mm] is used. */
  const double* unit_scales;
  size_t unit_count;
  double min_size_mm, max_size_mm;

  /* Cleaning and reconstruction (see docs/stages/import.md). */
  int outlier_k;            /* neighbours of the statistical outlier filter */
  double outlier_std;       /* points farther than mean + outlier_std * sigma are outliers */
  double voxel_mm;          /* voxel grid leaf: one averaged point per voxel */
  int remove_floor;         /* nonzero: remove the dominant plane under the object */
  double floor_distance_mm; /* points this close to the floor plane belong to it */
  double cluster_mm;        /* points closer than this belong to the same object */
  double smooth_mm;         /* moving least squares radius (0: no smoothing) */
  int surface;              /* enum solepath_scan_surface */
  double max_edge_mm;       /* greedy: search radius (longest triangle edge) */
  int poisson_depth;        /* poisson: octree depth */

  /* Results, delivered while the call runs. `mesh` is called once on success. */
  void* context;
  void (*warning)(void* context, const char* text);
  void (*mesh)(void* context, const double* xyz, size_t vertex_count, const int32_t* triangles,
               size_t triangle_count);
  /* Optional (may be NULL): the clouds of the steps, mm, for the dumps - "object" (the points
   * kept as the sole, no normals) and "cleaned" (after moving least squares, with normals). */
  void (*cloud)(void* context, const char* name, const double* xyz, const double* normals,
                size_t count);

  /* Out. */
  int unit_chosen;       /* index into unit_scales */
  size_t points_read;    /* points in the input */
  size_t points_kept;    /* points of the object that went into the surface */
  size_t points_unusable;  /* not finite, or too far from the median for float arithmetic */
  size_t points_outliers;  /* removed by the statistical outlier filter */
  size_t points_voxels;    /* the cloud after the voxel grid, at the chosen unit */
  size_t points_floor;     /* removed as the floor (and what lies under it) */
  size_t points_strays;    /* lonely points near the object removed */
  size_t points_other_clusters; /* points of the clusters other than the sole */
  double noise_mm;       /* noise estimate: sigma of the points off local planes, mm */
  double spacing_mm;     /* median distance from a point to its nearest neighbour, mm */
  double size_found;     /* largest extent of the object, mm, at the chosen unit (or, on a units
                            failure, in file units at the first candidate's cleaning) */
  char error[512];       /* one line when the call fails */
} solepath_scan_request;

/* Returns 0 on success; 3 when the file is not a usable scan (unreadable, too few points, no
 * unit explains its size, no surface could be made); 4 when processing failed otherwise. */
typedef int (*solepath_scan_function)(solepath_scan_request* request);
int solepath_scan_reconstruct(solepath_scan_request* request);

#ifdef __cplusplus
}
#endif

#endif /* SOLEPATH_SCAN_H */
