/*
 * A plain C reference kernel of the closure verdict's fast path, for comparison with polygrasp's
 * check_batch (issue #29): three frictional contacts on one polygon per row, the six primitive
 * wrenches (n +- mu t, moments about the frame's origin over its scale), the 15 planar crosses
 * of their force parts, the 20 determinants along the moment row, their sign bits and the band
 * (|d| > tol q^(3/2)), and the verdict from the sign pattern by the pairwise rule (every pair of
 * wrenches sees both signs), tabulated for the 2^20 patterns. Rows with a determinant in the
 * band get -2 (undecided: polygrasp's exact path decides those).
 *
 * It is the same decision as polygrasp's fast path without what makes that exact on the input
 * (the contact points' rounding bound, a frame whose scale is a power of two, the errors and
 * fallbacks): a floor for the cost of the arithmetic. Built and called by
 * python/benches/check_batch.py --c-kernel:
 *
 *     cc -O3 -march=native -shared -fPIC benches/kernel/verdict.c -o verdict.so
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

static uint64_t spans6[1 << 14];
static int ready = 0;

/* Bit of sorted triple (a, b, c), a < b < c: C(c, 3) + C(b, 2) + a. */
static int bit_of(int a, int b, int c) {
    return c * (c - 1) * (c - 2) / 6 + b * (b - 1) / 2 + a;
}

static int spans_by_pairs(uint32_t negative) {
    for (int j = 0; j < 6; j++)
        for (int k = j + 1; k < 6; k++) {
            int pos = 0, neg = 0;
            for (int l = 0; l < 6; l++) {
                if (l == j || l == k) continue;
                int a = j, b = k, c = l, flip = 0;
                /* sort (j, k, l), counting swaps */
                if (a > b) { int t = a; a = b; b = t; flip ^= 1; }
                if (b > c) { int t = b; b = c; c = t; flip ^= 1; }
                if (a > b) { int t = a; a = b; b = t; flip ^= 1; }
                int n = (negative >> bit_of(a, b, c)) & 1;
                if (n ^ flip) neg = 1; else pos = 1;
            }
            if (!(pos && neg)) return 0;
        }
    return 1;
}

static void tabulate(void) {
    for (uint32_t p = 0; p < (1u << 20); p++)
        if (spans_by_pairs(p)) spans6[p >> 6] |= 1ull << (p & 63);
    ready = 1;
}

/*
 * vertices: n x 2 (counter-clockwise); edges, s, mu: rows x 3; out: rows (1 closure, 0 none, -2
 * undecided). The moments are taken about `center` and divided by `rho`.
 */
void verdicts(const double *vertices, int64_t n, const int64_t *edges, const double *s,
              const double *mu, int64_t rows, double cx, double cy, double rho, int8_t *out) {
    if (!ready) tabulate();
    const double tol = 1e-12, inv = 1.0 / rho;
    for (int64_t r = 0; r < rows; r++) {
        double wx[6], wy[6], wz[6];
        for (int j = 0; j < 3; j++) {
            int64_t e = edges[r * 3 + j];
            const double *a = vertices + 2 * e, *b = vertices + 2 * ((e + 1) % n);
            double ux = b[0] - a[0], uy = b[1] - a[1];
            double len = sqrt(ux * ux + uy * uy);
            double tx = ux / len, ty = uy / len, nx = -ty, ny = tx;
            double t = s[r * 3 + j], m = mu[r * 3 + j];
            double px = a[0] + ux * t - cx, py = a[1] + uy * t - cy;
            double fx = nx + m * tx, fy = ny + m * ty, gx = nx - m * tx, gy = ny - m * ty;
            wx[2 * j] = fx; wy[2 * j] = fy; wz[2 * j] = (px * fy - py * fx) * inv;
            wx[2 * j + 1] = gx; wy[2 * j + 1] = gy; wz[2 * j + 1] = (px * gy - py * gx) * inv;
        }
        double q = 0.0;
        for (int w = 0; w < 6; w++) {
            double v = wx[w] * wx[w] + wy[w] * wy[w] + wz[w] * wz[w];
            q = v > q ? v : q;
        }
        double bound = tol * q * sqrt(q);
        double cross[6][6];
        for (int b = 0; b < 6; b++)
            for (int c = b + 1; c < 6; c++) cross[b][c] = wx[b] * wy[c] - wy[b] * wx[c];
        uint32_t negative = 0, weak = 0;
        int t = 0;
        for (int c = 2; c < 6; c++)
            for (int b = 1; b < c; b++)
                for (int a = 0; a < b; a++, t++) {
                    double d = wz[a] * cross[b][c] - wz[b] * cross[a][c] + wz[c] * cross[a][b];
                    negative |= (uint32_t)(d < 0.0) << t;
                    weak |= (uint32_t)(!(fabs(d) > bound)) << t;
                }
        out[r] = weak ? -2 : (int8_t)((spans6[negative >> 6] >> (negative & 63)) & 1);
    }
}
