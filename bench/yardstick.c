/*
 * The C yardstick (issue 13, item 1): the influence and stretch stages' inner loops,
 * ported line for line from src/core/particles/influence.ts (addVelocities), stretch.ts
 * (applyStretch), strokeMesh.ts (stretchMesh) and bend.ts (applyBend), run on the
 * scene data that bench/yardstick.ts writes from a live world. Same arithmetic in the
 * same order, so with -ffp-contract=off only exp() may differ from V8's (by an ulp).
 *
 *   cc -O3 -march=native -ffp-contract=off -o yardstick bench/yardstick.c -lm
 *   ./yardstick in.f64 out.f64 repeats   → prints "influence_ms stretch_ms", a line a run
 *
 * in.f64 is doubles only (counts too), in the order bench/yardstick.ts writes them.
 * out.f64: every stroke's velocities, then every stroke's stretched positions.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

enum { X, Y, INV_SIZE, DX, DY, GAIN, KIND, INDEX, STRIDE };
enum { WIND, SWIRL_CW, SWIRL_CCW, SMOKE, CUSTOM };

typedef struct {
  int kind, closed, count, outline, nEdges;
  double *xy, *skip, *rest, *bend, *edges, *edgeRest;
  double *vel, *work; /* outputs: velocities; positions being stretched */
} Stroke;

typedef struct {
  double minX, minY, invCell;
  int cols, rows, items, iterations, nStrokes;
  double *start, *data, *gridRef, *gridN;
  Stroke *strokes;
} Layer;

static double *pool;
static const double *in;

static double next(void) { return *in++; }
static double *take(size_t n) {
  double *p = (double *)in;
  in += n;
  return p;
}

static void gridField(const double *g, int n, double x, double y, double *ox, double *oy) {
  if (x * x + y * y >= 1) {
    *ox = *oy = 0;
    return;
  }
  double gx = ((x + 1) * (n - 1)) / 2, gy = ((y + 1) * (n - 1)) / 2;
  double fi = floor(gx), fj = floor(gy);
  int i = (int)fmin(n - 2, fmax(0, fi)), j = (int)fmin(n - 2, fmax(0, fj));
  double tx = gx - i, ty = gy - j;
  int a = (j * n + i) * 2, b = a + 2, c = a + 2 * n, d = c + 2;
  double w00 = (1 - tx) * (1 - ty), w10 = tx * (1 - ty), w01 = (1 - tx) * ty, w11 = tx * ty;
  *ox = w00 * g[a] + w10 * g[b] + w01 * g[c] + w11 * g[d];
  *oy = w00 * g[a + 1] + w10 * g[b + 1] + w01 * g[c + 1] + w11 * g[d + 1];
}

static void addVelocities(const Layer *L, const double *xy, const double *skip, int count,
                          double *vel) {
  if (L->cols == 0) return;
  const double *data = L->data;
  for (int s = 0; s < count; s++) {
    if (skip[s] != 0) continue;
    double x = xy[s * 2], y = xy[s * 2 + 1];
    double col = floor((x - L->minX) * L->invCell), row = floor((y - L->minY) * L->invCell);
    if (col < 0 || row < 0 || col >= L->cols || row >= L->rows) continue;
    int c = (int)row * L->cols + (int)col;
    int end = (int)L->start[c + 1] * STRIDE;
    double vx = vel[s * 2], vy = vel[s * 2 + 1];
    for (int o = (int)L->start[c] * STRIDE; o < end; o += STRIDE) {
      double inv = data[o + INV_SIZE];
      double rx = (x - data[o + X]) * inv, ry = (y - data[o + Y]) * inv;
      if (rx * rx + ry * ry >= 1) continue;
      double dx = data[o + DX], dy = data[o + DY];
      double lx = rx * dy - ry * dx, ly = rx * dx + ry * dy;
      double fx = 0, fy = 0;
      int kind = (int)data[o + KIND];
      if (kind == SMOKE) {
        double r2 = lx * lx + ly * ly;
        if (r2 < 1) {
          double gs = exp(-r2), w = 1 - r2;
          fx = 4 * lx * ly * gs * w * (3 - r2);
          fy = 2 * gs * w * (w * (1 - 2 * lx * lx) - 4 * lx * lx);
        }
      } else if (kind == WIND) {
        double r = sqrt(lx * lx + ly * ly);
        fy = r < 1 ? 1 - r : 0;
      } else if (kind == SWIRL_CW || kind == SWIRL_CCW) {
        double r = sqrt(lx * lx + ly * ly);
        if (r < 1 && r != 0) {
          double k = ((kind == SWIRL_CW ? -1 : 1) * (1 - r)) / r;
          fx = k * ly;
          fy = -k * lx;
        }
      } else {
        int item = o / STRIDE;
        if (L->gridRef[item] < 0) continue;
        gridField(pool + (size_t)L->gridRef[item], (int)L->gridN[item], lx, ly, &fx, &fy);
      }
      double e = data[o + GAIN];
      vx += e * (fx * dy + fy * dx);
      vy += e * (-fx * dx + fy * dy);
    }
    vel[s * 2] = vx;
    vel[s * 2 + 1] = vy;
  }
}

static void correct(double *xy, const double *anch, int i, int j, double r) {
  double wi = anch[i] != 0 ? 0 : 1, wj = anch[j] != 0 ? 0 : 1, w = wi + wj;
  if (w == 0) return;
  double dx = xy[j * 2] - xy[i * 2], dy = xy[j * 2 + 1] - xy[i * 2 + 1];
  double d = sqrt(dx * dx + dy * dy);
  if (d < 1e-12) return;
  double c = (d - r) / (d * w);
  xy[i * 2] += dx * c * wi;
  xy[i * 2 + 1] += dy * c * wi;
  xy[j * 2] -= dx * c * wj;
  xy[j * 2 + 1] -= dy * c * wj;
}

static double *scratch;

static void applyBend(double *xy, const double *bend, const double *anch, int n, int closed) {
  if (n < 3) return;
  memset(scratch, 0, sizeof(double) * 2 * n);
  double *out = scratch;
  int first = closed ? 0 : 1, last = closed ? n - 1 : n - 2;
  for (int i = first; i <= last; i++) {
    int a = i == 0 ? n - 1 : i - 1, b = i == n - 1 ? 0 : i + 1;
    double wi = anch[i] != 0 ? 0 : 1, wa = anch[a] != 0 ? 0 : 1, wb = anch[b] != 0 ? 0 : 1;
    double w = (4 * wi + wa + wb) / 9;
    if (w == 0) continue;
    double dx = xy[i * 2] - (xy[a * 2] + xy[i * 2] + xy[b * 2]) / 3;
    double dy = xy[i * 2 + 1] - (xy[a * 2 + 1] + xy[i * 2 + 1] + xy[b * 2 + 1]) / 3;
    double d = sqrt(dx * dx + dy * dy);
    if (d < 1e-12) continue;
    double k = (0.5 * (d - bend[i])) / (w * d), mi = (wi * k * 2) / 3, mn = k / 3;
    out[i * 2] -= mi * dx;
    out[i * 2 + 1] -= mi * dy;
    out[a * 2] += wa * mn * dx;
    out[a * 2 + 1] += wa * mn * dy;
    out[b * 2] += wb * mn * dx;
    out[b * 2 + 1] += wb * mn * dy;
  }
  for (int k = 0; k < n * 2; k++) xy[k] += out[k];
}

static void stretchStroke(const Stroke *s, int iterations) {
  double *xy = s->work;
  if (s->kind == 1) {
    for (int it = 0; it < iterations; it++)
      for (int e = 0; e < s->nEdges; e++)
        correct(xy, s->skip, (int)s->edges[e * 2], (int)s->edges[e * 2 + 1], s->edgeRest[e]);
    applyBend(xy, s->bend, s->skip, s->outline, s->closed);
    return;
  }
  int n = s->count;
  if (n < 2) return;
  int pairs = s->closed ? n : n - 1;
  for (int it = 0; it < iterations; it++) {
    for (int par = 0; par < 2; par++)
      for (int k = par; k < pairs; k += 2) {
        int j = k + 1 == n ? 0 : k + 1;
        correct(xy, s->skip, k, j, s->rest[j]);
      }
    applyBend(xy, s->bend, s->skip, n, s->closed);
  }
}

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t); /* CPU time, as the JS side */
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

int main(int argc, char **argv) {
  if (argc < 4) return fprintf(stderr, "usage: yardstick in.f64 out.f64 repeats\n"), 2;
  FILE *f = fopen(argv[1], "rb");
  if (!f) return perror(argv[1]), 1;
  fseek(f, 0, SEEK_END);
  long size = ftell(f);
  fseek(f, 0, SEEK_SET);
  double *buf = malloc(size);
  if (fread(buf, 1, size, f) != (size_t)size) return fprintf(stderr, "short read\n"), 1;
  fclose(f);
  in = buf;
  int repeats = atoi(argv[3]);
  pool = take((size_t)next());
  int nLayers = (int)next(), maxCount = 3;
  Layer *layers = calloc(nLayers, sizeof(Layer));
  for (int l = 0; l < nLayers; l++) {
    Layer *L = &layers[l];
    L->minX = next(), L->minY = next(), L->invCell = next();
    L->cols = (int)next(), L->rows = (int)next(), L->items = (int)next();
    L->iterations = (int)next();
    L->start = take(L->cols * L->rows + 1);
    L->data = take((size_t)L->items * STRIDE);
    L->gridRef = take(L->items);
    L->gridN = take(L->items);
    L->nStrokes = (int)next();
    L->strokes = calloc(L->nStrokes, sizeof(Stroke));
    for (int k = 0; k < L->nStrokes; k++) {
      Stroke *s = &L->strokes[k];
      s->kind = (int)next(), s->closed = (int)next(), s->count = (int)next();
      s->outline = (int)next();
      s->xy = take(s->count * 2), s->skip = take(s->count);
      s->rest = take(s->outline), s->bend = take(s->outline);
      if (s->kind == 1) {
        s->nEdges = (int)next();
        s->edges = take(s->nEdges * 2), s->edgeRest = take(s->nEdges);
      }
      s->vel = calloc(s->count * 2, sizeof(double));
      s->work = malloc(sizeof(double) * s->count * 2);
      if (s->count > maxCount) maxCount = s->count;
    }
  }
  scratch = malloc(sizeof(double) * 2 * maxCount);
  double *ti = malloc(sizeof(double) * repeats), *ts = malloc(sizeof(double) * repeats);
  for (int r = 0; r < repeats; r++) {
    for (int l = 0; l < nLayers; l++)
      for (int k = 0; k < layers[l].nStrokes; k++)
        memset(layers[l].strokes[k].vel, 0, sizeof(double) * 2 * layers[l].strokes[k].count);
    double t0 = now();
    for (int l = 0; l < nLayers; l++)
      for (int k = 0; k < layers[l].nStrokes; k++) {
        Stroke *s = &layers[l].strokes[k];
        addVelocities(&layers[l], s->xy, s->skip, s->count, s->vel);
      }
    ti[r] = now() - t0;
    for (int l = 0; l < nLayers; l++)
      for (int k = 0; k < layers[l].nStrokes; k++)
        memcpy(layers[l].strokes[k].work, layers[l].strokes[k].xy,
               sizeof(double) * 2 * layers[l].strokes[k].count);
    t0 = now();
    for (int l = 0; l < nLayers; l++)
      if (layers[l].iterations > 0)
        for (int k = 0; k < layers[l].nStrokes; k++)
          stretchStroke(&layers[l].strokes[k], layers[l].iterations);
    ts[r] = now() - t0;
  }
  FILE *o = fopen(argv[2], "wb");
  if (!o) return perror(argv[2]), 1;
  for (int pass = 0; pass < 2; pass++)
    for (int l = 0; l < nLayers; l++)
      for (int k = 0; k < layers[l].nStrokes; k++) {
        Stroke *s = &layers[l].strokes[k];
        fwrite(pass == 0 ? s->vel : s->work, sizeof(double), s->count * 2, o);
      }
  fclose(o);
  for (int r = 0; r < repeats; r++) printf("%.6f %.6f\n", ti[r], ts[r]);
  return 0;
}
