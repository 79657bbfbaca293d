/* symgait walkers: one compiled stride of a planar walker, batched over rows.
 *
 * Hand-written driver (part of symgait, MIT licence).  It is not compiled on
 * its own: a generated walkers_<model>_stride.c defines, before including it,
 *
 *   WK_N, WK_NP            state and parameter sizes
 *   WK_STAGES              stages of the explicit Runge-Kutta tableau
 *   wk_a[WK_STAGES][WK_STAGES], wk_b[WK_STAGES]   the tableau (wk_a[s][j], j < s)
 *   WK_STRIDES             the name of the exported batch function
 *   static void wk_rhs(const double* x, const double* p, double* xdot);
 *   static void wk_rhs_jac(const double* x, const double* p, double* xdot, double* jac);
 *   static void wk_guard(const double* x, const double* p, double* g);
 *   static void wk_guard_dx(const double* x, const double* p, double* gx);
 *   static void wk_delta(const double* x, const double* p, double* xplus);
 *   static void wk_impact_jac(const double* x, const double* p, double* xplus, double* jac);
 *
 * (jac row-major: jac[i * WK_N + j] = d out_i / d x_j; g[3] = heel-strike function,
 * strike accepted only where g[1] < 0, hip height g[2]; gx = d g[0] / dx).
 *
 * The stride from the state x0 just after heel strike: explicit Runge-Kutta steps
 * of fixed length h from t = 0; after each step the guard g and its rate d = g_x f
 * are evaluated.  A fall is a step that ends with the hip height g[2] <= 0.  A heel
 * strike is the first upward zero of g[0] inside a step ending at t >= t_min (g[0] < 0
 * at its start and >= 0 at its end; or, where the rate changes sign inside the step, at
 * the extremum found by regula falsi on the rate: a peak >= 0 between two ends < 0, both
 * crossings within one step, or a dip < 0 between two ends >= 0, the strike after it),
 * at a time >= t_min with g[1] < 0 there.  It is located by a safeguarded Newton iteration on the length tau
 * of the last, partial step (derivative dg/dtau ~ g_x f; bisection inside the bracket
 * when Newton leaves it), and the impact map is applied.  No strike by t_max: "no
 * strike"; a non-finite state: "diverged".  g_peak records the closest approach of
 * the swing foot (the largest g[0] < 0 inside a step where the guard peaked after
 * t_min), -HUGE_VAL if none: a finite g_peak with no strike is a grazing swing.
 *
 * The exact Jacobian of this discrete stride map is forward-mode differentiation
 * of the Runge-Kutta steps (the sensitivity S = dx/dx0 carried through every
 * stage with the Jacobian of the vector field), of the event time (implicit
 * function theorem: dtau/dx0 = -g_x S / (g_x v), v = d x / d tau of the partial
 * step) and of the impact map.
 *
 * Batch interface (one call, R rows):
 *
 *   int WK_STRIDES(long long R, const double* x0, const double* p, long long p_stride,
 *                  const double* opts, double* x_next, double* T, int* status,
 *                  double* jac, double* flow_jac, double* x_minus, double* info);
 *
 *   x0[R * WK_N]; p: rows of WK_NP (p_stride = WK_NP) or one shared row (p_stride = 0);
 *   opts = {h, t_min, t_max}; x_next[R * WK_N] (NaN unless status 0); T[R] (event time,
 *   or time of the fall / divergence, or t_max); status[R]: 0 strike, 1 fall,
 *   2 no strike, 3 diverged; optional (NULL: not computed): jac[R * WK_N * WK_N]
 *   (dP/dx0), flow_jac[R * WK_N * WK_N] (dx-/dx0 at fixed event time, before the
 *   event-time correction), x_minus[R * WK_N] (state before impact),
 *   info[R * 2] (g_peak, strike rate g_x f at x-).  Returns 0 (a row's failure is
 *   its status), 1 if opts are invalid.
 *
 *   int WK_FLOW(long long R, const double* x0, const double* p, long long p_stride,
 *               const double* h, long long K, double* xs, double* gs);
 *
 *   K steps of length h[r] from each row (no events): xs[(r * K + k) * WK_N + i] is the
 *   state after step k + 1, gs[(r * K + k) * 3 + j] the guard there.  Returns 0.
 */
#include <math.h>
#include <string.h>

#define WK_STRIKE 0
#define WK_FALL 1
#define WK_NO_STRIKE 2
#define WK_DIVERGED 3
#define WK_NEWTON_MAX 60

static int wk_finite(const double* v, int n) {
  int i;
  for (i = 0; i < n; ++i) {
    if (!isfinite(v[i])) return 0;
  }
  return 1;
}

/* one step of length h: out = x + h sum_s b_s K_s; f0 = f(x) (the first stage) */
static void wk_step(const double* x, const double* f0, double h, const double* p, double* out) {
  double K[WK_STAGES][WK_N], X[WK_N];
  int s, j, i;
  memcpy(K[0], f0, sizeof X);
  for (s = 1; s < WK_STAGES; ++s) {
    for (i = 0; i < WK_N; ++i) X[i] = x[i];
    for (j = 0; j < s; ++j) {
      const double a = h * wk_a[s][j];
      if (a == 0.0) continue;
      for (i = 0; i < WK_N; ++i) X[i] += a * K[j][i];
    }
    wk_rhs(X, p, K[s]);
  }
  for (i = 0; i < WK_N; ++i) out[i] = x[i];
  for (s = 0; s < WK_STAGES; ++s) {
    const double b = h * wk_b[s];
    if (b == 0.0) continue;
    for (i = 0; i < WK_N; ++i) out[i] += b * K[s][i];
  }
}

/* one step with its forward derivatives: Sout = d out / dx S (S row-major N x N),
 * and, if v is not NULL, v = d out / dh */
static void wk_step_sens(const double* x, double h, const double* p, const double* S,
                         double* out, double* Sout, double* v) {
  double K[WK_STAGES][WK_N], dK[WK_STAGES][WK_N * WK_N], vK[WK_STAGES][WK_N];
  double X[WK_N], dX[WK_N * WK_N], vX[WK_N], J[WK_N * WK_N];
  int s, j, i, k, c;
  for (s = 0; s < WK_STAGES; ++s) {
    memcpy(X, x, sizeof X);
    memcpy(dX, S, sizeof dX);
    for (i = 0; i < WK_N; ++i) vX[i] = 0.0;
    for (j = 0; j < s; ++j) {
      const double aj = wk_a[s][j], a = h * aj;
      if (aj == 0.0) continue;
      for (i = 0; i < WK_N; ++i) X[i] += a * K[j][i];
      for (i = 0; i < WK_N * WK_N; ++i) dX[i] += a * dK[j][i];
      if (v) {
        for (i = 0; i < WK_N; ++i) vX[i] += aj * K[j][i] + a * vK[j][i];
      }
    }
    wk_rhs_jac(X, p, K[s], J);
    for (i = 0; i < WK_N; ++i) {
      double* row = dK[s] + i * WK_N;
      for (c = 0; c < WK_N; ++c) row[c] = 0.0;
      for (k = 0; k < WK_N; ++k) {
        const double jik = J[i * WK_N + k];
        if (jik == 0.0) continue;
        for (c = 0; c < WK_N; ++c) row[c] += jik * dX[k * WK_N + c];
      }
      if (v) {
        double acc = 0.0;
        for (k = 0; k < WK_N; ++k) acc += J[i * WK_N + k] * vX[k];
        vK[s][i] = acc;
      }
    }
  }
  memcpy(out, x, sizeof X);
  memcpy(Sout, S, sizeof dX);
  if (v) {
    for (i = 0; i < WK_N; ++i) v[i] = 0.0;
  }
  for (s = 0; s < WK_STAGES; ++s) {
    const double bs = wk_b[s], b = h * bs;
    if (bs == 0.0) continue;
    for (i = 0; i < WK_N; ++i) out[i] += b * K[s][i];
    for (i = 0; i < WK_N * WK_N; ++i) Sout[i] += b * dK[s][i];
    if (v) {
      for (i = 0; i < WK_N; ++i) v[i] += bs * K[s][i] + b * vK[s][i];
    }
  }
}

static double wk_dot(const double* a, const double* b) {
  double acc = 0.0;
  int i;
  for (i = 0; i < WK_N; ++i) acc += a[i] * b[i];
  return acc;
}

/* guard and its rate g_x f at x (f = f(x) given) */
static double wk_rate(const double* x, const double* f, const double* p) {
  double gx[WK_N];
  wk_guard_dx(x, p, gx);
  return wk_dot(gx, f);
}

/* Zero of g[0] along a partial step from xk (f0 = f(xk)) in (a, b]: g = ga < 0 at tau = a,
 * gb >= 0 at tau = b.  Safeguarded Newton on tau with the rate g_x f (bisection when Newton
 * leaves the bracket).  Writes tau, the state xe, f(xe) and the rate at xe. */
static void wk_locate(const double* xk, const double* f0, double a, double b, double ga,
                      double gb, const double* p, double* tau_out, double* xe, double* fe,
                      double* rate) {
  double tau = a + (b - a) * ga / (ga - gb), g3[3];
  const double scale = b;
  int it;
  for (it = 0; it < WK_NEWTON_MAX; ++it) {
    double next;
    wk_step(xk, f0, tau, p, xe);
    wk_guard(xe, p, g3);
    wk_rhs(xe, p, fe);
    *rate = wk_rate(xe, fe, p);
    if (g3[0] == 0.0) break;
    if (g3[0] < 0.0) a = tau; else b = tau;
    next = *rate > 0.0 ? tau - g3[0] / *rate : 0.5 * (a + b);
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    if (fabs(next - tau) <= 1e-15 * scale || b - a <= 1e-15 * scale) break;
    tau = next;
  }
  *tau_out = tau;
}

/* An extremum of g[0] inside a step: its rate is d0 at the start and d1 at the end, of
 * opposite signs (sign = +1: a maximum, d0 > 0 > d1; -1: a minimum, d0 < 0 < d1).  Regula
 * falsi (Illinois) on the rate, stopping as soon as g has the sign that matters (>= 0 at a
 * maximum: a strike inside the step, both crossings within it; < 0 at a minimum: the foot
 * went below the ground and a strike follows in the step).  Writes the tau and g of the
 * most extreme value found. */
static void wk_extremum(const double* xk, const double* f0, double h, double d0, double d1,
                        double sign, const double* p, double* tau_out, double* g_out) {
  double a = 0.0, b = h, da = d0, db = d1, x[WK_N], f[WK_N], g3[3];
  int it, side = 0;
  *g_out = sign > 0 ? -HUGE_VAL : HUGE_VAL;
  *tau_out = 0.0;
  for (it = 0; it < 8; ++it) {
    const double tau = (a * db - b * da) / (db - da);
    double d;
    wk_step(xk, f0, tau, p, x);
    wk_guard(x, p, g3);
    if (sign * g3[0] > sign * *g_out) { *g_out = g3[0]; *tau_out = tau; }
    if (sign > 0 ? g3[0] >= 0.0 : g3[0] < 0.0) return;
    wk_rhs(x, p, f);
    d = wk_rate(x, f, p);
    if (sign * d > 0.0) {
      a = tau; da = d;
      if (side == 1) db *= 0.5;
      side = 1;
    } else {
      b = tau; db = d;
      if (side == -1) da *= 0.5;
      side = -1;
    }
    if (b - a <= 1e-9 * h) return;
  }
}

static void wk_fill(double* v, int n, double value) {
  int i;
  for (i = 0; i < n; ++i) v[i] = value;
}

/* the strike found in a step: Jacobian, impact and outputs; returns the status */
static int wk_strike(const double* x, const double* S, double tau, const double* xe,
                     const double* p, double* x_next, double* jac, double* flow_jac) {
  double Se[WK_N * WK_N], v[WK_N], xe2[WK_N], gx[WK_N], gS[WK_N], D[WK_N * WK_N];
  double dxe[WK_N * WK_N], gv;
  int r, c, i;
  if (!S) {
    wk_delta(xe, p, x_next);
    return wk_finite(x_next, WK_N) ? WK_STRIKE : WK_DIVERGED;
  }
  /* the partial step again, with derivatives (xe2 equals xe up to rounding) */
  wk_step_sens(x, tau, p, S, xe2, Se, v);
  wk_guard_dx(xe, p, gx);
  gv = wk_dot(gx, v);
  for (c = 0; c < WK_N; ++c) {
    double acc = 0.0;
    for (r = 0; r < WK_N; ++r) acc += gx[r] * Se[r * WK_N + c];
    gS[c] = acc;
  }
  for (r = 0; r < WK_N; ++r) {
    for (c = 0; c < WK_N; ++c) dxe[r * WK_N + c] = Se[r * WK_N + c] - v[r] * gS[c] / gv;
  }
  if (flow_jac) memcpy(flow_jac, Se, sizeof Se);
  wk_impact_jac(xe, p, x_next, D);
  if (jac) {
    for (r = 0; r < WK_N; ++r) {
      for (c = 0; c < WK_N; ++c) {
        double acc = 0.0;
        for (i = 0; i < WK_N; ++i) acc += D[r * WK_N + i] * dxe[i * WK_N + c];
        jac[r * WK_N + c] = acc;
      }
    }
  }
  return wk_finite(x_next, WK_N) ? WK_STRIKE : WK_DIVERGED;
}

/* one stride; outputs as in the batch interface, for one row */
static int wk_stride(const double* x0, const double* p, double h, double t_min, double t_max,
                     double* x_next, double* T, double* jac, double* flow_jac,
                     double* x_minus, double* info) {
  const int want_jac = jac != 0 || flow_jac != 0;
  const long long n_steps = (long long)ceil(t_max / h);
  double x[WK_N], xn[WK_N], f[WK_N], fn[WK_N], g[3], gn[3], d, dn, g_peak = -HUGE_VAL;
  double S[WK_N * WK_N], Sn[WK_N * WK_N];
  long long k;
  int i;
  memcpy(x, x0, sizeof x);
  if (want_jac) {
    wk_fill(S, WK_N * WK_N, 0.0);
    for (i = 0; i < WK_N; ++i) S[i * WK_N + i] = 1.0;
  }
  wk_fill(x_next, WK_N, NAN);
  if (x_minus) wk_fill(x_minus, WK_N, NAN);
  if (jac) wk_fill(jac, WK_N * WK_N, NAN);
  if (flow_jac) wk_fill(flow_jac, WK_N * WK_N, NAN);
  if (info) { info[0] = -HUGE_VAL; info[1] = NAN; }
  *T = 0.0;
  if (!wk_finite(x, WK_N)) return WK_DIVERGED;
  wk_rhs(x, p, f);
  wk_guard(x, p, g);
  d = wk_rate(x, f, p);
  for (k = 0; k < n_steps; ++k) {
    const double t0 = (double)k * h, t1 = (double)(k + 1) * h;
    double a = 0.0, b = 0.0, ga = 0.0, gb = 0.0;
    if (want_jac) wk_step_sens(x, h, p, S, xn, Sn, 0);
    else wk_step(x, f, h, p, xn);
    *T = t1;
    if (!wk_finite(xn, WK_N)) break;
    wk_rhs(xn, p, fn);
    wk_guard(xn, p, gn);
    dn = wk_rate(xn, fn, p);
    if (!wk_finite(fn, WK_N) || !wk_finite(gn, 3) || !isfinite(dn)) break;
    if (gn[2] <= 0.0) { if (info) info[0] = g_peak; return WK_FALL; }
    if (t1 >= t_min) {
      if (g[0] < 0.0 && gn[0] >= 0.0) {
        b = h; gb = gn[0]; ga = g[0];
      } else if (g[0] < 0.0 && gn[0] < 0.0 && d > 0.0 && dn < 0.0) {  /* a peak inside */
        double tau_pk, g_pk;
        wk_extremum(x, f, h, d, dn, 1.0, p, &tau_pk, &g_pk);
        if (g_pk >= 0.0) { b = tau_pk; gb = g_pk; ga = g[0]; }
        else if (t0 + tau_pk >= t_min && g_pk > g_peak) g_peak = g_pk;
      } else if (g[0] >= 0.0 && gn[0] >= 0.0 && d < 0.0 && dn > 0.0) {  /* a dip inside */
        double tau_dp, g_dp;
        wk_extremum(x, f, h, d, dn, -1.0, p, &tau_dp, &g_dp);
        if (g_dp < 0.0) { a = tau_dp; ga = g_dp; b = h; gb = gn[0]; }
      }
    }
    if (b > 0.0) {
      double tau, xe[WK_N], fe[WK_N], rate, ge[3];
      wk_locate(x, f, a, b, ga, gb, p, &tau, xe, fe, &rate);
      wk_guard(xe, p, ge);
      if (t0 + tau >= t_min && ge[1] < 0.0) {
        *T = t0 + tau;
        if (x_minus) memcpy(x_minus, xe, sizeof xe);
        if (info) { info[0] = g_peak; info[1] = rate; }
        return wk_strike(x, want_jac ? S : 0, tau, xe, p, x_next, jac, flow_jac);
      }
    }
    memcpy(x, xn, sizeof x);
    memcpy(f, fn, sizeof f);
    memcpy(g, gn, sizeof g);
    d = dn;
    if (want_jac) memcpy(S, Sn, sizeof S);
  }
  if (info) info[0] = g_peak;
  if (k < n_steps) return WK_DIVERGED;
  *T = t_max;
  return WK_NO_STRIKE;
}

int WK_STRIDES(long long R, const double* x0, const double* p, long long p_stride,
               const double* opts, double* x_next, double* T, int* status, double* jac,
               double* flow_jac, double* x_minus, double* info) {
  const double h = opts[0], t_min = opts[1], t_max = opts[2];
  long long r;
  if (!(h > 0.0) || !(t_max > 0.0) || !(t_max / h < 1e9) || !isfinite(t_min)) return 1;
  for (r = 0; r < R; ++r) {
    const long long nn = WK_N * WK_N;
    status[r] = wk_stride(x0 + r * WK_N, p + r * p_stride, h, t_min, t_max, x_next + r * WK_N,
                          T + r, jac ? jac + r * nn : 0, flow_jac ? flow_jac + r * nn : 0,
                          x_minus ? x_minus + r * WK_N : 0, info ? info + 2 * r : 0);
  }
  return 0;
}

int WK_FLOW(long long R, const double* x0, const double* p, long long p_stride,
            const double* h, long long K, double* xs, double* gs) {
  long long r, k;
  for (r = 0; r < R; ++r) {
    const double* pr = p + r * p_stride;
    double x[WK_N], f[WK_N];
    memcpy(x, x0 + r * WK_N, sizeof x);
    for (k = 0; k < K; ++k) {
      double* out = xs + (r * K + k) * WK_N;
      wk_rhs(x, pr, f);
      wk_step(x, f, h[r], pr, out);
      wk_guard(out, pr, gs + (r * K + k) * 3);
      memcpy(x, out, sizeof x);
    }
  }
  return 0;
}
