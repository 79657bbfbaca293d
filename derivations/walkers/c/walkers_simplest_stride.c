/* symgait: simplest walker: one compiled stride, batched (see walkers_stride_driver.h). */
#include "walkers_simplest_stride.h"
#include "walkers_simplest_rhs.h"
#include "walkers_simplest_dynamics.h"
#include "walkers_simplest_guard.h"
#include "walkers_simplest_guard_dx.h"
#include "walkers_simplest_delta.h"
#include "walkers_simplest_impact.h"

#define WK_N 4
#define WK_NP 1
#define WK_STRIDES walkers_simplest_strides
#define WK_FLOW walkers_simplest_flow
#define WK_STAGES 12
/* Dormand-Prince RK8(7)13M, 8th-order weights (Hairer's DOP853 coefficients) */
static const double wk_a[WK_STAGES][WK_STAGES] = {
  {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.05260015195876773, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.0197250569845379, 0.0591751709536137, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.02958758547680685, 0.0, 0.08876275643042054, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.2413651341592667, 0.0, -0.8845494793282861, 0.924834003261792, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.037037037037037035, 0.0, 0.0, 0.17082860872947386, 0.12546768756682242, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.037109375, 0.0, 0.0, 0.17025221101954405, 0.06021653898045596, -0.017578125, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.03709200011850479, 0.0, 0.0, 0.17038392571223998, 0.10726203044637328, -0.015319437748624402, 0.008273789163814023, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.6241109587160757, 0.0, 0.0, -3.3608926294469414, -0.868219346841726, 27.59209969944671, 20.154067550477894, -43.48988418106996, 0.0, 0.0, 0.0, 0.0},
  {0.47766253643826434, 0.0, 0.0, -2.4881146199716677, -0.590290826836843, 21.230051448181193, 15.279233632882423, -33.28821096898486, -0.020331201708508627, 0.0, 0.0, 0.0},
  {-0.9371424300859873, 0.0, 0.0, 5.186372428844064, 1.0914373489967295, -8.149787010746927, -18.52006565999696, 22.739487099350505, 2.4936055526796523, -3.0467644718982196, 0.0, 0.0},
  {2.273310147516538, 0.0, 0.0, -10.53449546673725, -2.0008720582248625, -17.9589318631188, 27.94888452941996, -2.8589982771350235, -8.87285693353063, 12.360567175794303, 0.6433927460157636, 0.0}
};
static const double wk_b[WK_STAGES] = {0.054293734116568765, 0.0, 0.0, 0.0, 0.0, 4.450312892752409, 1.8915178993145003, -5.801203960010585, 0.3111643669578199, -0.1521609496625161, 0.20136540080403034, 0.04471061572777259};

static void wk_rhs(const double* x, const double* p, double* xdot) {
  const double* arg[2];
  double* res[1];
  long long int iw[1];
  double w[4];
  arg[0] = x;
  arg[1] = p;
  res[0] = xdot;
  walkers_simplest_rhs(arg, res, iw, w, 0);
}

static void wk_rhs_jac(const double* x, const double* p, double* xdot, double* jac) {
  const double* arg[2];
  double* res[2];
  long long int iw[1];
  double w[8];
  arg[0] = x;
  arg[1] = p;
  res[0] = xdot;
  res[1] = jac;
  walkers_simplest_dynamics(arg, res, iw, w, 0);
}

static void wk_guard(const double* x, const double* p, double* g) {
  const double* arg[2];
  double* res[1];
  long long int iw[1];
  double w[3];
  arg[0] = x;
  arg[1] = p;
  res[0] = g;
  walkers_simplest_guard(arg, res, iw, w, 0);
}

static void wk_guard_dx(const double* x, const double* p, double* gx) {
  const double* arg[2];
  double* res[1];
  long long int iw[1];
  double w[1];
  arg[0] = x;
  arg[1] = p;
  res[0] = gx;
  walkers_simplest_guard_dx(arg, res, iw, w, 0);
}

static void wk_delta(const double* x, const double* p, double* xplus) {
  const double* arg[2];
  double* res[1];
  long long int iw[1];
  double w[3];
  arg[0] = x;
  arg[1] = p;
  res[0] = xplus;
  walkers_simplest_delta(arg, res, iw, w, 0);
}

static void wk_impact_jac(const double* x, const double* p, double* xplus, double* jac) {
  const double* arg[2];
  double* res[2];
  long long int iw[1];
  double w[7];
  arg[0] = x;
  arg[1] = p;
  res[0] = xplus;
  res[1] = jac;
  walkers_simplest_impact(arg, res, iw, w, 0);
}

#include "walkers_stride_driver.h"
