/* The paper's balance scenario (docs/model.md §1-§5: the ideal loop from
 * alpha = 1 rad, FTSMC, Ts = 1 ms, RK4, 10 s) as a plain C loop with the C
 * library's functions and a running sum of |alpha| dt: the speed a scalar
 * simulator of this model can reach, for twbmr bench to be read against.
 * bench/c_loop.sh compiles and runs it. */
#include <math.h>
#include <stdio.h>
#include <time.h>

enum { X, Y, BETA, ALPHA, V, ALPHA_DOT, BETA_DOT, N };

static const double D = 0.6, L = 0.5, R = 0.15, MP = 27, MW = 2, J = 0.0225, K = 0.015, IA = 0.005, IB = 0.005,
                    IC = 0.002, G = 9.81, C = 0.7;
static const double kx = 0.72, kbeta = 3.3, c1 = 0.0125, c2 = 0.012, c3 = 3.4, c4 = 0.0157, c5 = 2.07, k1 = 11.8,
                    k2 = 1.04, k3 = 1.28, k4 = 14.6, gam = 0.138, zeta = 0.14;
static const double Ts = 1e-3, r = 5.0 / 7.0, eps = 1e-3;

/* alpha_ddot = f1 + g1 u1, v_dot = f2 + g2 u1, beta_ddot = f3 + g3 u2 */
static void affine(const double* s, double* f1, double* g1, double* f2, double* g2, double* f3, double* g3) {
  const double sa = sin(s[ALPHA]), ca = cos(s[ALPHA]), E = IC - IA - MP * L * L;
  const double a11 = MP + 2 * MW + 2 * J / (R * R), a12 = MP * L * ca, a22 = IB + MP * L * L;
  const double a33 = IC + 2 * K + MW * D * D / 2 + J * D * D / (2 * R * R) - E * sa * sa;
  const double w = s[ALPHA_DOT], b = s[BETA_DOT], v = s[V];
  const double n1 = -MP * L * sa * (w * w + b * b) + (2 * C / (R * R)) * v - (2 * C / R) * w;
  const double n2 = E * b * b * sa * ca - (2 * C / R) * v + 2 * C * w - MP * G * L * sa;
  const double n3 = MP * L * b * v * sa - 2 * E * w * b * sa * ca + (D * D * C / (2 * R * R)) * b;
  const double det = a11 * a22 - a12 * a12;
  *f1 = (a12 * n1 - a11 * n2) / det;
  *g1 = -(a11 + a12 / R) / det;
  *f2 = (a12 * n2 - a22 * n1) / det;
  *g2 = (a22 / R + a12) / det;
  *f3 = -n3 / a33;
  *g3 = D / (2 * R * a33);
}

static void deriv(const double* s, double u1, double u2, double* ds) {
  double f1, g1, f2, g2, f3, g3;
  affine(s, &f1, &g1, &f2, &g2, &f3, &g3);
  ds[X] = s[V] * cos(s[BETA]);
  ds[Y] = s[V] * sin(s[BETA]);
  ds[BETA] = s[BETA_DOT];
  ds[ALPHA] = s[ALPHA_DOT];
  ds[V] = f2 + g2 * u1;
  ds[ALPHA_DOT] = f1 + g1 * u1;
  ds[BETA_DOT] = f3 + g3 * u2;
}

static double sgn(double e) { return e > 0 ? 1 : (e < 0 ? -1 : 0); }
static double sig(double e) { return sgn(e) * pow(fabs(e), r); }
static double dpow(double e) { return r * pow(fabs(e) > eps ? fabs(e) : eps, r - 1); }

static double run(void) {
  double s[N] = {0}, e_x1 = 0, e_b1 = 0, vr_prev = 0, br_prev = 0, sum = 0;
  s[ALPHA] = 1.0;
  for (int k = 0; k <= 10000; ++k) {
    const double beta = s[BETA], dx = -s[X], dy = -s[Y];
    const double ex = cos(beta) * dx + sin(beta) * dy, ey = -sin(beta) * dx + cos(beta) * dy;
    double eb = remainder(-beta, 2 * M_PI);
    if (eb <= -M_PI) eb += 2 * M_PI;
    const double vr = kx * ex + s[BETA_DOT] * ey, br = kbeta * (eb + atan(0.0));
    const double vr_dot = k ? (vr - vr_prev) / Ts : 0, br_dot = k ? (br - br_prev) / Ts : 0;
    double f1, g1, f2, g2, f3, g3;
    affine(s, &f1, &g1, &f2, &g2, &f3, &g3);
    const double ea = -s[ALPHA], ead = -s[ALPHA_DOT], ex1d = vr - s[V];
    const double S = zeta * (ead + c3 * ea + c4 * sig(ea)) + gam * (ex1d + c1 * e_x1 + c2 * sig(e_x1));
    const double u1 = (zeta * (-f1 + c3 * ead + c4 * dpow(ea) * ead) +
                       gam * (vr_dot - f2 + c1 * ex1d + c2 * dpow(e_x1) * ex1d) + k1 * sgn(S) + k2 * S) /
                      (zeta * g1 + gam * g2);
    const double eb1d = br - s[BETA_DOT], Sb = eb1d + c5 * e_b1;
    const double u2 = (br_dot - f3 + c5 * eb1d + k3 * sgn(Sb) + k4 * Sb) / g3;
    e_x1 += Ts * ex1d;
    e_b1 += Ts * eb1d;
    vr_prev = vr;
    br_prev = br;
    sum += fabs(s[ALPHA]) * Ts;
    double k1s[N], k2s[N], k3s[N], k4s[N], t[N];
    deriv(s, u1, u2, k1s);
    for (int i = 0; i < N; ++i) t[i] = s[i] + 0.5 * Ts * k1s[i];
    deriv(t, u1, u2, k2s);
    for (int i = 0; i < N; ++i) t[i] = s[i] + 0.5 * Ts * k2s[i];
    deriv(t, u1, u2, k3s);
    for (int i = 0; i < N; ++i) t[i] = s[i] + Ts * k3s[i];
    deriv(t, u1, u2, k4s);
    for (int i = 0; i < N; ++i) s[i] += Ts / 6 * (k1s[i] + 2 * k2s[i] + 2 * k3s[i] + k4s[i]);
  }
  return sum;
}

int main(void) {
  const int runs = 200;
  double check = 0;
  struct timespec a, b;
  clock_gettime(CLOCK_MONOTONIC, &a);
  for (int i = 0; i < runs; ++i) check += run();
  clock_gettime(CLOCK_MONOTONIC, &b);
  const double seconds = (b.tv_sec - a.tv_sec) + 1e-9 * (b.tv_nsec - a.tv_nsec);
  printf("runs: %d\nsamples: %d\nseconds: %.4f\nsteps_per_second: %.0f\niae_alpha: %.15g\n", runs, runs * 10001,
         seconds, runs * 10001 / seconds, check / runs);
  return 0;
}
