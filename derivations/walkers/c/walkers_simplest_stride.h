/* symgait: simplest walker: one compiled stride (event location, impact,
 * optional exact Jacobian), batched over rows; see walkers_stride_driver.h. */
#ifndef WALKERS_SIMPLEST_STRIDE_H
#define WALKERS_SIMPLEST_STRIDE_H
#ifdef __cplusplus
extern "C" {
#endif
#define WALKERS_SIMPLEST_N 4  /* state: theta, phi, thetadot, phidot */
#define WALKERS_SIMPLEST_NP 1  /* parameters: gamma */
#define WALKERS_SIMPLEST_H 0.125  /* default step length */
#define WALKERS_SIMPLEST_T_MIN 0.3  /* strikes before this time are ignored */
#define WALKERS_SIMPLEST_T_MAX 12.0  /* no strike by then: status 2 */
/* status: 0 strike, 1 fall, 2 no strike, 3 diverged; opts = {h, t_min, t_max} */
int walkers_simplest_strides(long long R, const double* x0, const double* p, long long p_stride,
    const double* opts, double* x_next, double* T, int* status, double* jac,
    double* flow_jac, double* x_minus, double* info);
/* K steps of length h[r] from each row, no events: states and guards after each */
int walkers_simplest_flow(long long R, const double* x0, const double* p, long long p_stride,
    const double* h, long long K, double* xs, double* gs);
#ifdef __cplusplus
}
#endif
#endif
