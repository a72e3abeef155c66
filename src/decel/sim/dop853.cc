#include "decel/sim/dop853.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace decel::sim {

namespace {

// The coefficients of Dormand & Prince's 8(5,3) pair as published with Hairer's DOP853 code
// (Hairer, Nørsett & Wanner, Solving ODEs I, 2nd ed., §II.10, Table 10.x and the code's
// listing). Stages are numbered from 0 here: stage s is evaluated at t + c[s]·h on
// x + h·Σ_j a_sj·k_j; stage 12 is f at the step end (FSAL), stages 13–15 serve only the
// dense output. Each stage lists its non-zero a_sj.
constexpr double kC[16] = {0.0,
                           0.526001519587677318785587544488e-01,
                           0.789002279381515978178381316732e-01,
                           0.118350341907227396726757197510,
                           0.281649658092772603273242802490,
                           0.333333333333333333333333333333,
                           0.25,
                           0.307692307692307692307692307692,
                           0.651282051282051282051282051282,
                           0.6,
                           0.857142857142857142857142857142,
                           1.0,
                           1.0,
                           0.1,
                           0.2,
                           0.777777777777777777777777777778};

constexpr int kJ1[] = {0};
constexpr double kA1[] = {5.26001519587677318785587544488e-2};
constexpr int kJ2[] = {0, 1};
constexpr double kA2[] = {1.97250569845378994544595329183e-2, 5.91751709536136983633785987549e-2};
constexpr int kJ3[] = {0, 2};
constexpr double kA3[] = {2.95875854768068491816892993775e-2, 8.87627564304205475450678981324e-2};
constexpr int kJ4[] = {0, 2, 3};
constexpr double kA4[] = {2.41365134159266685502369798665e-1, -8.84549479328286085344864962717e-1,
                          9.24834003261792003115737966543e-1};
constexpr int kJ5[] = {0, 3, 4};
constexpr double kA5[] = {3.7037037037037037037037037037e-2, 1.70828608729473871279604482173e-1,
                          1.25467687566822425016691814123e-1};
constexpr int kJ6[] = {0, 3, 4, 5};
constexpr double kA6[] = {3.7109375e-2, 1.70252211019544039314978060272e-1,
                          6.02165389804559606850219397283e-2, -1.7578125e-2};
constexpr int kJ7[] = {0, 3, 4, 5, 6};
constexpr double kA7[] = {3.70920001185047927108779319836e-2, 1.70383925712239993810214054705e-1,
                          1.07262030446373284651809199168e-1, -1.53194377486244017527936158236e-2,
                          8.27378916381402288758473766002e-3};
constexpr int kJ8[] = {0, 3, 4, 5, 6, 7};
constexpr double kA8[] = {6.24110958716075717114429577812e-1,  -3.36089262944694129406857109825,
                          -8.68219346841726006818189891453e-1, 2.75920996994467083049415600797e1,
                          2.01540675504778934086186788979e1,   -4.34898841810699588477366255144e1};
constexpr int kJ9[] = {0, 3, 4, 5, 6, 7, 8};
constexpr double kA9[] = {4.77662536438264365890433908527e-1,  -2.48811461997166764192642586468,
                          -5.90290826836842996371446475743e-1, 2.12300514481811942347288949897e1,
                          1.52792336328824235832596922938e1,   -3.32882109689848629194453265587e1,
                          -2.03312017085086261358222928593e-2};
constexpr int kJ10[] = {0, 3, 4, 5, 6, 7, 8, 9};
constexpr double kA10[] = {-9.3714243008598732571704021658e-1, 5.18637242884406370830023853209,
                           1.09143734899672957818500254654,    -8.14978701074692612513997267357,
                           -1.85200656599969598641566180701e1, 2.27394870993505042818970056734e1,
                           2.49360555267965238987089396762,    -3.0467644718982195003823669022};
constexpr int kJ11[] = {0, 3, 4, 5, 6, 7, 8, 9, 10};
constexpr double kA11[] = {2.27331014751653820792359768449,   -1.05344954667372501984066689879e1,
                           -2.00087205822486249909675718444,  -1.79589318631187989172765950534e1,
                           2.79488845294199600508499808837e1, -2.85899827713502369474065508674,
                           -8.87285693353062954433549289258,  1.23605671757943030647266201528e1,
                           6.43392746015763530355970484046e-1};
// The 8th-order weights b (the solution at t + h).
constexpr int kJB[] = {0, 5, 6, 7, 8, 9, 10, 11};
constexpr double kB[] = {5.42937341165687622380535766363e-2, 4.45031289275240888144113950566,
                         1.89151789931450038304281599044,    -5.8012039600105847814672114227,
                         3.1116436695781989440891606237e-1,  -1.52160949662516078556178806805e-1,
                         2.01365400804030348374776537501e-1, 4.47106157277725905176885569043e-2};
// Error estimates: the 5th-order one (b − b̂₅) and the 3rd-order one (b − b̂₃), on the same
// stages as b.
constexpr double kE5[] = {0.1312004499419488073250102996e-1, -0.1225156446376204440720569753e+1,
                          -0.4957589496572501915214079952,   0.1664377182454986536961530415e+1,
                          -0.3503288487499736816886487290,   0.3341791187130174790297318841,
                          0.8192320648511571246570742613e-1, -0.2235530786388629525884427845e-1};
constexpr double kBhh1 = 0.244094488188976377952755905512;     // b̂₃ on stage 0
constexpr double kBhh2 = 0.733846688281611857341361741547;     // on stage 8
constexpr double kBhh3 = 0.220588235294117647058823529412e-1;  // on stage 11
// The extra stages of the continuous extension.
constexpr int kJ13[] = {0, 6, 7, 8, 9, 10, 11, 12};
constexpr double kA13[] = {5.61675022830479523392909219681e-2,  2.53500210216624811088794765333e-1,
                           -2.46239037470802489917441475441e-1, -1.24191423263816360469010140626e-1,
                           1.5329179827876569731206322685e-1,   8.20105229563468988491666602057e-3,
                           7.56789766054569976138603589584e-3,  -8.298e-3};
constexpr int kJ14[] = {0, 5, 6, 7, 10, 11, 12, 13};
constexpr double kA14[] = {3.18346481635021405060768473261e-2,  2.83009096723667755288322961402e-2,
                           5.35419883074385676223797384372e-2,  -5.49237485713909884646569340306e-2,
                           -1.08347328697249322858509316994e-4, 3.82571090835658412954920192323e-4,
                           -3.40465008687404560802977114492e-4, 1.41312443674632500278074618366e-1};
constexpr int kJ15[] = {0, 5, 6, 7, 8, 12, 13, 14};
constexpr double kA15[] = {-4.28896301583791923408573538692e-1, -4.69762141536116384314449447206,
                           7.68342119606259904184240953878,     4.06898981839711007970213554331,
                           3.56727187455281109270669543021e-1,  -1.39902416515901462129418009734e-3,
                           2.9475147891527723389556272149,      -9.15095847217987001081870187138};
// The continuous extension's coefficients d_4 … d_7 (Hairer's D41…D716), on these stages.
constexpr int kJD[] = {0, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
constexpr double kD[4][12] = {
    {-0.84289382761090128651353491142e+1, 0.56671495351937776962531783590,
     -0.30689499459498916912797304727e+1, 0.23846676565120698287728149680e+1,
     0.21170345824450282767155149946e+1, -0.87139158377797299206789907490,
     0.22404374302607882758541771650e+1, 0.63157877876946881815570249290,
     -0.88990336451333310820698117400e-1, 0.18148505520854727256656404962e+2,
     -0.91946323924783554000451984436e+1, -0.44360363875948939664310572000e+1},
    {0.10427508642579134603413151009e+2, 0.24228349177525818288430175319e+3,
     0.16520045171727028198505394887e+3, -0.37454675472269020279518312152e+3,
     -0.22113666853125306036270938578e+2, 0.77334326684722638389603898808e+1,
     -0.30674084731089398182061213626e+2, -0.93321305264302278729567221706e+1,
     0.15697238121770843886131091075e+2, -0.31139403219565177677282850411e+2,
     -0.93529243588444783865713862664e+1, 0.35816841486394083752465898540e+2},
    {0.19985053242002433820987653617e+2, -0.38703730874935176555105901742e+3,
     -0.18917813819516756882830838328e+3, 0.52780815920542364900561016686e+3,
     -0.11573902539959630126141871134e+2, 0.68812326946963000169666922661e+1,
     -0.10006050966910838403183860980e+1, 0.77771377980534432092869265740,
     -0.27782057523535084065932004339e+1, -0.60196695231264120758267380846e+2,
     0.84320405506677161018159903784e+2, 0.11992291136182789328035130030e+2},
    {-0.25693933462703749003312586129e+2, -0.15418974869023643374053993627e+3,
     -0.23152937917604549567536039109e+3, 0.35763911791061412378285349910e+3,
     0.93405324183624310003907691704e+2, -0.37458323136451633156875139351e+2,
     0.10409964950896230045147246184e+3, 0.29840293426660503123344363579e+2,
     -0.43533456590011143754432175058e+2, 0.96324553959188282948394950600e+2,
     -0.39177261675615439165231486172e+2, -0.14972683625798562581422125276e+3}};

// out = x + h·Σ_m a[m]·K[j[m]] (K: stages of n values each).
template <size_t M>
inline void Combine(size_t n, const double* x, double h, const double* K, const int (&j)[M],
                    const double (&a)[M], double* out) {
  for (size_t i = 0; i < n; ++i) {
    double s = 0.0;
    for (size_t m = 0; m < M; ++m) s += a[m] * K[static_cast<size_t>(j[m]) * n + i];
    out[i] = x[i] + h * s;
  }
}

}  // namespace

Dop853::Dop853(size_t n, Dop853Settings s)
    : Integrator(n),
      s_(std::move(s)),
      atol_(s_.atol_state.size() == n ? s_.atol_state : std::vector<double>(n, s_.atol)),
      work_(16 * n),
      accepted_(16 * n),
      tmp_(n),
      r_(8 * n) {}

StepOutcome Dop853::Step(const Rhs& f, double t, const double* x, const double* f0, double h,
                         double* x1, double* f1, bool force_accept) {
  const size_t n = n_;
  double* K = work_.data();
  double* y = tmp_.data();
  auto k = [&](int s) { return K + static_cast<size_t>(s) * n; };
  std::copy(f0, f0 + n, k(0));
  Combine(n, x, h, K, kJ1, kA1, y);
  f.Eval(t + kC[1] * h, y, k(1));
  Combine(n, x, h, K, kJ2, kA2, y);
  f.Eval(t + kC[2] * h, y, k(2));
  Combine(n, x, h, K, kJ3, kA3, y);
  f.Eval(t + kC[3] * h, y, k(3));
  Combine(n, x, h, K, kJ4, kA4, y);
  f.Eval(t + kC[4] * h, y, k(4));
  Combine(n, x, h, K, kJ5, kA5, y);
  f.Eval(t + kC[5] * h, y, k(5));
  Combine(n, x, h, K, kJ6, kA6, y);
  f.Eval(t + kC[6] * h, y, k(6));
  Combine(n, x, h, K, kJ7, kA7, y);
  f.Eval(t + kC[7] * h, y, k(7));
  Combine(n, x, h, K, kJ8, kA8, y);
  f.Eval(t + kC[8] * h, y, k(8));
  Combine(n, x, h, K, kJ9, kA9, y);
  f.Eval(t + kC[9] * h, y, k(9));
  Combine(n, x, h, K, kJ10, kA10, y);
  f.Eval(t + kC[10] * h, y, k(10));
  Combine(n, x, h, K, kJ11, kA11, y);
  f.Eval(t + h, y, k(11));
  Combine(n, x, h, K, kJB, kB, x1);
  f.Eval(t + h, x1, f1);
  std::copy(f1, f1 + n, k(12));
  evaluations_ += 12;

  // Hairer's error norm: the 5th-order estimate, damped by the 3rd-order one where that is
  // the larger (err = |h|·E5² / sqrt(n·(E5² + 0.01·E3²)), each a scaled sum of squares).
  double err5 = 0.0, err3 = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double sc = atol_[i] + s_.rtol * std::max(std::abs(x[i]), std::abs(x1[i]));
    double e5 = 0.0, b = 0.0;
    for (size_t m = 0; m < 8; ++m) {
      const double km = K[static_cast<size_t>(kJB[m]) * n + i];
      e5 += kE5[m] * km;
      b += kB[m] * km;
    }
    const double e3 = b - kBhh1 * K[i] - kBhh2 * K[8 * n + i] - kBhh3 * K[11 * n + i];
    err5 += (e5 / sc) * (e5 / sc);
    err3 += (e3 / sc) * (e3 / sc);
  }
  double deno = err5 + 0.01 * err3;
  if (!(deno > 0.0)) deno = 1.0;
  const double err = std::abs(h) * err5 * std::sqrt(1.0 / (static_cast<double>(n) * deno));
  StepOutcome out;
  out.error = err;
  out.h_taken = h;
  if (!std::isfinite(err)) {
    out.accepted = false;
    out.h_next = h * s_.fac_min;
    last_rejected_ = true;
    return out;
  }
  const double fac = ErrorStepFactor(err, -0.125, s_.safety, s_.fac_min, s_.fac_max);
  out.accepted = err <= 1.0 || force_accept;
  if (!out.accepted) {
    out.h_next = h * std::min(1.0, fac);
    last_rejected_ = true;
    return out;
  }
  // After a rejection the step does not grow (Hairer's codes).
  out.h_next = last_rejected_ ? h * std::min(1.0, fac) : h * fac;
  last_rejected_ = false;
  last_t_ = t;
  last_h_ = h;
  std::swap(work_, accepted_);
  double* r1 = r_.data();
  double* r2 = r1 + n;
  double* r3 = r2 + n;
  double* r4 = r3 + n;
  DenseHermiteTerms(n, h, x, x1, f0, f1, r1, r2, r3, r4);
  dense_rhs_ = &f;
  dense_ready_ = false;
  return out;
}

void Dop853::PrepareDense() const {
  const size_t n = n_;
  const double h = last_h_, t = last_t_;
  double* K = accepted_.data();
  double* y = tmp_.data();
  const double* x0 = r_.data();
  Combine(n, x0, h, K, kJ13, kA13, y);
  dense_rhs_->Eval(t + kC[13] * h, y, K + 13 * n);
  Combine(n, x0, h, K, kJ14, kA14, y);
  dense_rhs_->Eval(t + kC[14] * h, y, K + 14 * n);
  Combine(n, x0, h, K, kJ15, kA15, y);
  dense_rhs_->Eval(t + kC[15] * h, y, K + 15 * n);
  // The counter is part of the integrator's bookkeeping, not of the dense output's value.
  const_cast<Dop853*>(this)->evaluations_ += 3;
  for (size_t r = 0; r < 4; ++r) {
    double* out = r_.data() + (4 + r) * n;
    for (size_t i = 0; i < n; ++i) {
      double s = 0.0;
      for (size_t m = 0; m < 12; ++m) s += kD[r][m] * K[static_cast<size_t>(kJD[m]) * n + i];
      out[i] = h * s;
    }
  }
  dense_ready_ = true;
}

void Dop853::Dense(double th, double* out) const {
  if (!dense_ready_) PrepareDense();
  const size_t n = n_;
  const double* r = r_.data();
  const double th1 = 1.0 - th;
  for (size_t i = 0; i < n; ++i) {
    const double conpar =
        r[4 * n + i] + th * (r[5 * n + i] + th1 * (r[6 * n + i] + th * r[7 * n + i]));
    out[i] = r[i] + th * (r[n + i] + th1 * (r[2 * n + i] + th * (r[3 * n + i] + th1 * conpar)));
  }
}

double Dop853::InitialStep(const Rhs& f, double t, const double* x, const double* f0,
                           double h_max) {
  return HairerInitialStep(f, t, x, f0, n_, atol_.data(), s_.rtol, h_max, order(), tmp_.data(),
                           work_.data() + n_, &evaluations_);
}

}  // namespace decel::sim
