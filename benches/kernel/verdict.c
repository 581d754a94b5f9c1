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
 * fallbacks, the rows whose fingers share an edge): a floor for the cost of the arithmetic.
 * Built and called by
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

#define LANES 8

/*
 * vertices: n x 2 (counter-clockwise); edges, s, mu: rows x 3; out: rows (1 closure, 0 none, -2
 * undecided). The moments are taken about `center` and divided by `rho`. Each edge's start,
 * vector, unit normal and tangent are found once; the rows go by blocks of LANES, every step a
 * loop over the block's rows (structure of arrays), which the compiler vectorizes.
 */
void verdicts(const double *vertices, int64_t n, const int64_t *edges, const double *s,
              const double *mu, int64_t rows, double cx, double cy, double rho, int8_t *out) {
    if (!ready) tabulate();
    const double tol = 1e-12, inv = 1.0 / rho;
    double *table = malloc(sizeof(double) * 8 * (size_t)n);
    for (int64_t e = 0; e < n; e++) {
        const double *a = vertices + 2 * e, *b = vertices + 2 * ((e + 1) % n);
        double ux = b[0] - a[0], uy = b[1] - a[1], len = sqrt(ux * ux + uy * uy);
        double *t = table + 8 * e;
        t[0] = a[0]; t[1] = a[1]; t[2] = ux; t[3] = uy;
        t[4] = -uy / len; t[5] = ux / len; t[6] = ux / len; t[7] = uy / len;
    }
    int64_t r0 = 0;
    for (; r0 + LANES <= rows; r0 += LANES) {
        double wx[6][LANES], wy[6][LANES], wz[6][LANES];
        for (int j = 0; j < 3; j++) {
            double ax[LANES], ay[LANES], ux[LANES], uy[LANES], nx[LANES], ny[LANES], tx[LANES], ty[LANES];
            for (int l = 0; l < LANES; l++) {
                const double *t = table + 8 * edges[(r0 + l) * 3 + j];
                ax[l] = t[0]; ay[l] = t[1]; ux[l] = t[2]; uy[l] = t[3];
                nx[l] = t[4]; ny[l] = t[5]; tx[l] = t[6]; ty[l] = t[7];
            }
            for (int l = 0; l < LANES; l++) {
                double t = s[(r0 + l) * 3 + j], m = mu[(r0 + l) * 3 + j];
                double px = ax[l] + ux[l] * t - cx, py = ay[l] + uy[l] * t - cy;
                double fx = nx[l] + m * tx[l], fy = ny[l] + m * ty[l];
                double gx = nx[l] - m * tx[l], gy = ny[l] - m * ty[l];
                wx[2 * j][l] = fx; wy[2 * j][l] = fy; wz[2 * j][l] = (px * fy - py * fx) * inv;
                wx[2 * j + 1][l] = gx; wy[2 * j + 1][l] = gy; wz[2 * j + 1][l] = (px * gy - py * gx) * inv;
            }
        }
        double bound[LANES];
        for (int l = 0; l < LANES; l++) {
            double q = 0.0;
            for (int w = 0; w < 6; w++) {
                double v = wx[w][l] * wx[w][l] + wy[w][l] * wy[w][l] + wz[w][l] * wz[w][l];
                q = v > q ? v : q;
            }
            bound[l] = tol * q * sqrt(q);
        }
        double cross[6][6][LANES];
        for (int b = 0; b < 6; b++)
            for (int c = b + 1; c < 6; c++)
                for (int l = 0; l < LANES; l++)
                    cross[b][c][l] = wx[b][l] * wy[c][l] - wy[b][l] * wx[c][l];
        uint32_t negative[LANES] = {0}, weak[LANES] = {0};
        int t = 0;
        for (int c = 2; c < 6; c++)
            for (int b = 1; b < c; b++)
                for (int a = 0; a < b; a++, t++)
                    for (int l = 0; l < LANES; l++) {
                        double d = wz[a][l] * cross[b][c][l] - wz[b][l] * cross[a][c][l]
                                 + wz[c][l] * cross[a][b][l];
                        negative[l] |= (uint32_t)(d < 0.0) << t;
                        weak[l] |= (uint32_t)(!(fabs(d) > bound[l])) << t;
                    }
        for (int l = 0; l < LANES; l++) {
            uint32_t p = negative[l];
            out[r0 + l] = weak[l] ? -2 : (int8_t)((spans6[p >> 6] >> (p & 63)) & 1);
        }
    }
    for (; r0 < rows; r0++) out[r0] = -2; /* the tail: left undecided */
    free(table);
}
