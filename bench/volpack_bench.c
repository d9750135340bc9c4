/* volpack_bench: VolPack's shear-warp renderer on an 8-bit volume, ms per frame, for the
 * comparison table of `make bench`. The set-up is the one of VolPack's example
 * (examples/rendervolume.c: normal + density + gradient voxels, vpVolumeNormals, a lookup
 * shader with its material, light and depth cueing, ray opacity 0.95, minimum voxel opacity
 * 0.05), with the opacity of tvr's `ct-bone` transfer function as the density ramp (so that
 * both renderers see the same material) and no gradient ramp. Two paths are timed:
 *   octree        vpRenderRawVolume with a min-max octree (classification per frame)
 *   classified    vpRenderClassifiedVolume on the pre-classified, run-length encoded volume
 * Each frame is vpShadeTable + render, as in the example's loop; the one-off preparation
 * (normals, octree, classification) is printed apart.
 *
 *   volpack_bench VOLUME NX NY NZ [--size N] [--azimuth DEG] [--elevation DEG] [--frames N]
 *                 [--out-prefix PATH]   (writes PATH-octree.pgm and PATH-classified.pgm)
 * Output: one line per path, "volpack <path> ms <best> <median> prep_ms <ms> cpu_ms <best> <median>"
 * (cpu: the process's CPU time per frame, which other programs on the machine do not count in). Exit 1 on a
 * file or VolPack error, 2 on a bad command line. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <volpack.h>

typedef struct {
  short normal;          /* encoded surface normal */
  unsigned char density; /* the voxel value */
  unsigned char gradient;
} RawVoxel;

enum { kNormalField = 0, kDensityField = 1, kGradientField = 2, kDensityParam = 0 };

static double now_ms(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

static void check(vpContext* vpc, vpResult r, const char* what) {
  if (r != VP_OK) {
    fprintf(stderr, "volpack_bench: %s: %s\n", what, vpGetErrorString(vpGetError(vpc)));
    exit(1);
  }
}

static double cpu_ms(void) {
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

static int cmp_double(const void* a, const void* b) {
  const double x = *(const double*)a, y = *(const double*)b;
  return x < y ? -1 : x > y;
}

static void usage(const char* msg) {
  fprintf(stderr, "volpack_bench: %s\nusage: volpack_bench VOLUME NX NY NZ [--size N] [--azimuth DEG] "
                  "[--elevation DEG] [--frames N] [--out-prefix PATH]\n", msg);
  exit(2);
}

static long parse_long(const char* s, long lo, long hi, const char* what) {
  char* end;
  const long v = strtol(s, &end, 10);
  if (*s == '\0' || *end != '\0' || v < lo || v > hi) usage(what);
  return v;
}

static double parse_double(const char* s, const char* what) {
  char* end;
  const double v = strtod(s, &end);
  if (*s == '\0' || *end != '\0' || !isfinite(v)) usage(what);
  return v;
}

/* tvr's ct-bone preset (ref/src/host/tf.cpp, ref/tf/ct-bone.tf): density -> alpha / 255. */
static void ct_bone_opacity(float* ramp) {
  static int x[] = {0, 90, 110, 140, 200, 255};
  static float y[] = {0.0f, 0.0f, 6 / 255.0f, 60 / 255.0f, 180 / 255.0f, 230 / 255.0f};
  vpRamp(ramp, sizeof(float), 6, x, y);
}

static void store_pgm(const unsigned char* img, int w, int h, const char* path) {
  FILE* f = fopen(path, "wb");
  if (!f) {
    fprintf(stderr, "volpack_bench: cannot write %s\n", path);
    exit(1);
  }
  fprintf(f, "P5\n%d %d\n255\n", w, h);
  for (int y = h - 1; y >= 0; --y) fwrite(img + (size_t)y * w, 1, (size_t)w, f); /* VolPack: row 0 at the bottom */
  fclose(f);
}

/* The example's shading, view and image set-up on a context whose volume is loaded. */
static void setup_render(vpContext* vpc, float* shade_table, size_t shade_size, unsigned char* image, int size,
                         double azimuth, double elevation) {
  vpSetLookupShader(vpc, 1, 1, kNormalField, shade_table, (int)shade_size, 0, NULL, 0);
  vpSetMaterial(vpc, VP_MATERIAL0, VP_AMBIENT, VP_BOTH_SIDES, 0.18, 0.18, 0.18);
  vpSetMaterial(vpc, VP_MATERIAL0, VP_DIFFUSE, VP_BOTH_SIDES, 0.35, 0.35, 0.35);
  vpSetMaterial(vpc, VP_MATERIAL0, VP_SPECULAR, VP_BOTH_SIDES, 0.39, 0.39, 0.39);
  vpSetMaterial(vpc, VP_MATERIAL0, VP_SHINYNESS, VP_BOTH_SIDES, 10.0, 0.0, 0.0);
  vpSetLight(vpc, VP_LIGHT0, VP_DIRECTION, 0.3, 0.3, 1.0);
  vpSetLight(vpc, VP_LIGHT0, VP_COLOR, 1.0, 1.0, 1.0);
  vpEnable(vpc, VP_LIGHT0, 1);
  vpSetDepthCueing(vpc, 1.4, 1.5);
  vpEnable(vpc, VP_DEPTH_CUE, 1);
  /* The view of tvr's --azimuth/--elevation: about +y, then towards +y. */
  vpSeti(vpc, VP_CONCAT_MODE, VP_CONCAT_LEFT);
  vpCurrentMatrix(vpc, VP_MODEL);
  vpIdentityMatrix(vpc);
  vpRotate(vpc, VP_Y_AXIS, -azimuth);
  vpRotate(vpc, VP_X_AXIS, elevation);
  vpCurrentMatrix(vpc, VP_PROJECT);
  vpIdentityMatrix(vpc);
  vpWindow(vpc, VP_PARALLEL, -0.5, 0.5, -0.5, 0.5, -0.5, 0.5);
  vpCurrentMatrix(vpc, VP_MODEL);
  check(vpc, vpSetImage(vpc, image, size, size, size, VP_LUMINANCE), "vpSetImage");
  vpSetd(vpc, VP_MAX_RAY_OPACITY, 0.95);
}

/* Renders `frames` frames after one warm-up; prints the best and the median. */
static void time_frames(vpContext* vpc, int classified, int frames, const char* name, double prep_ms) {
  double* ms = malloc(sizeof(double) * (size_t)frames);
  double* cpu = malloc(sizeof(double) * (size_t)frames);
  if (!ms || !cpu) exit(1);
  for (int f = -1; f < frames; ++f) {
    const double t0 = now_ms(), c0 = cpu_ms();
    check(vpc, vpShadeTable(vpc), "vpShadeTable");
    check(vpc, classified ? vpRenderClassifiedVolume(vpc) : vpRenderRawVolume(vpc), "render");
    if (f >= 0) {
      ms[f] = now_ms() - t0;
      cpu[f] = cpu_ms() - c0;
    }
  }
  qsort(ms, (size_t)frames, sizeof(double), cmp_double);
  qsort(cpu, (size_t)frames, sizeof(double), cmp_double);
  printf("volpack %-10s ms %.2f %.2f prep_ms %.1f cpu_ms %.2f %.2f\n", name, ms[0], ms[frames / 2], prep_ms, cpu[0],
         cpu[frames / 2]);
  free(ms);
  free(cpu);
}

int main(int argc, char** argv) {
  if (argc < 5) usage("missing arguments");
  const char* path = argv[1];
  const int nx = (int)parse_long(argv[2], 1, 4096, "bad NX"), ny = (int)parse_long(argv[3], 1, 4096, "bad NY"),
            nz = (int)parse_long(argv[4], 1, 4096, "bad NZ");
  int size = 512, frames = 10;
  double azimuth = 40, elevation = 25;
  const char* prefix = NULL;
  for (int i = 5; i < argc; ++i) {
    if (i + 1 >= argc) usage("a flag without its value");
    if (!strcmp(argv[i], "--size")) size = (int)parse_long(argv[++i], 1, 4096, "bad --size");
    else if (!strcmp(argv[i], "--frames")) frames = (int)parse_long(argv[++i], 1, 100000, "bad --frames");
    else if (!strcmp(argv[i], "--azimuth")) azimuth = parse_double(argv[++i], "bad --azimuth");
    else if (!strcmp(argv[i], "--elevation")) elevation = parse_double(argv[++i], "bad --elevation");
    else if (!strcmp(argv[i], "--out-prefix")) prefix = argv[++i];
    else usage("unknown flag");
  }

  const size_t n = (size_t)nx * ny * nz;
  unsigned char* density = malloc(n);
  RawVoxel* voxels = malloc(n * sizeof(RawVoxel));
  unsigned char* image = malloc((size_t)size * size);
  if (!density || !voxels || !image) {
    fprintf(stderr, "volpack_bench: out of memory\n");
    return 1;
  }
  FILE* f = fopen(path, "rb");
  if (!f || fread(density, 1, n, f) != n) {
    fprintf(stderr, "volpack_bench: cannot read %zu bytes from %s\n", n, path);
    return 1;
  }
  fclose(f);

  static float density_ramp[256];
  static float shade_table[VP_NORM_MAX + 1];
  ct_bone_opacity(density_ramp);
  RawVoxel* dummy = NULL;
  const char* names[2] = {"octree", "classified"};
  for (int classified = 0; classified <= 1; ++classified) {
    vpContext* vpc = vpCreateContext();
    const double t0 = now_ms();
    vpSetVolumeSize(vpc, nx, ny, nz);
    vpSetVoxelSize(vpc, sizeof(RawVoxel), 3, 2, 1);
    vpSetVoxelField(vpc, kNormalField, sizeof(short), vpFieldOffset(dummy, normal), VP_NORM_MAX);
    vpSetVoxelField(vpc, kDensityField, 1, vpFieldOffset(dummy, density), 255);
    vpSetVoxelField(vpc, kGradientField, 1, vpFieldOffset(dummy, gradient), VP_GRAD_MAX);
    check(vpc, vpSetRawVoxels(vpc, voxels, (int)(n * sizeof(RawVoxel)), sizeof(RawVoxel), nx * (int)sizeof(RawVoxel),
                              nx * ny * (int)sizeof(RawVoxel)), "vpSetRawVoxels");
    check(vpc, vpVolumeNormals(vpc, density, (int)n, kDensityField, kGradientField, kNormalField), "vpVolumeNormals");
    check(vpc, vpSetClassifierTable(vpc, kDensityParam, kDensityField, density_ramp, sizeof(density_ramp)),
          "vpSetClassifierTable");
    vpSetd(vpc, VP_MIN_VOXEL_OPACITY, 0.05);
    if (!classified) {
      /* The example's octree: threshold 4 on the parameter, base nodes of 4 voxels. */
      check(vpc, vpMinMaxOctreeThreshold(vpc, kDensityParam, 4), "vpMinMaxOctreeThreshold");
      check(vpc, vpCreateMinMaxOctree(vpc, 0, 4), "vpCreateMinMaxOctree");
    } else {
      check(vpc, vpClassifyVolume(vpc), "vpClassifyVolume");
    }
    const double prep = now_ms() - t0;
    setup_render(vpc, shade_table, sizeof(shade_table), image, size, azimuth, elevation);
    time_frames(vpc, classified, frames, names[classified], prep);
    if (prefix) {
      char out[4096];
      snprintf(out, sizeof out, "%s-%s.pgm", prefix, names[classified]);
      store_pgm(image, size, size, out);
    }
    vpDestroyContext(vpc);
  }
  free(density);
  free(voxels);
  free(image);
  return 0;
}
