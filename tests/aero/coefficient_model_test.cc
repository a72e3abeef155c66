// CoefficientAeroModel: force directions and signs, body/wind equivalence, damping (NESC brick),
// table interpolation, out-of-range reporting, moment transfer, axisymmetric bodies.
#include "decel/aero/coefficient_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>

#include "decel/aero/coefficient.h"

namespace decel::aero {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kFt = 0.3048;
constexpr double kSlugPerFt3 = 14.59390293720636 / (kFt * kFt * kFt);
constexpr double kFtLbf = kFt * 4.4482216152605;  // N·m

AeroInput MakeInput(const Vec3& v_air_B, const Vec3& w_air_B, double density, double mach = 0.5) {
  AeroInput in;
  in.v_air_B = v_air_B;
  in.w_air_B = w_air_B;
  in.density = density;
  in.mach = mach;
  ComputeAirAngles(&in);
  in.qbar = 0.5 * density * in.speed * in.speed;
  return in;
}

void ExpectVecNear(const Vec3& got, const Vec3& want, double tol) {
  EXPECT_NEAR(got.x(), want.x(), tol);
  EXPECT_NEAR(got.y(), want.y(), tol);
  EXPECT_NEAR(got.z(), want.z(), tol);
}

Coefficient Table1(FlowVariable v, std::vector<double> x, std::vector<double> y) {
  return Coefficient({v}, GridTable({std::move(x)}, std::move(y)));
}

// NESC sphere (NASA/TM-2015-218675): S = 0.01824147 m², CD = 0.1. The drag is q̄·S·CD along
// −v_air whatever the attitude; checked in NED after rotating back.
TEST(CoefficientModel, SphereDragOpposesAirVelocityAtAnyAttitude) {
  CoefficientSet set;
  set.drag = Coefficient(0.1);
  const CoefficientAeroModel model(set);
  const AeroReference ref{0.01824147, 0.0, 0.0};
  const Vec3 v_N(120.0, -35.0, 80.0);
  const double rho = 0.4590;
  for (const Euler321 e :
       {Euler321{0.3, -0.7, 2.1}, Euler321{-2.5, 1.2, -0.4}, Euler321{3.0, 0.0, 1.5}}) {
    const Mat3 R_NB = DcmFromEuler321(e);
    const AeroInput in = MakeInput(R_NB.transpose() * v_N, Vec3(0.1, -0.2, 0.3), rho);
    AeroOutput out;
    model.Evaluate(in, ref, &out);
    const double drag = 0.5 * rho * v_N.squaredNorm() * 0.01824147 * 0.1;
    ExpectVecNear(R_NB * out.force_B, -drag * v_N.normalized(), 1e-12 * drag);
    ExpectVecNear(out.moment_B, Vec3::Zero(), 1e-15);
    EXPECT_FALSE(out.out_of_range);
  }
}

// Lift is perpendicular to v_air, in the body x–z plane, toward −z_B ("up") for positive CL:
// at α = 10°, F = q̄·S·CL·(sin α, 0, −cos α).
TEST(CoefficientModel, LiftDirectionAndSign) {
  CoefficientSet set;
  set.lift = Coefficient(0.5);
  const CoefficientAeroModel model(set);
  const AeroReference ref{2.0, 1.0, 1.0};
  const double a = 10.0 * kDeg;
  const AeroInput in =
      MakeInput(Vec3(100.0 * std::cos(a), 0.0, 100.0 * std::sin(a)), Vec3::Zero(), 1.0);
  AeroOutput out;
  model.Evaluate(in, ref, &out);
  const double lift = 0.5 * 1.0 * 1e4 * 2.0 * 0.5;  // 5000 N
  ExpectVecNear(out.force_B, Vec3(lift * 0.17364817766693033, 0.0, -lift * 0.984807753012208),
                1e-9);

  // With sideslip the lift stays in the body x–z plane and perpendicular to v_air.
  const AeroInput in2 = MakeInput(Vec3(80.0, 30.0, -25.0), Vec3::Zero(), 1.0);
  model.Evaluate(in2, ref, &out);
  EXPECT_NEAR(out.force_B.y(), 0.0, 1e-12);
  EXPECT_NEAR(out.force_B.dot(in2.v_air_B), 0.0, 1e-9);
  EXPECT_NEAR(out.force_B.norm(), in2.qbar * 2.0 * 0.5, 1e-9);
  // α < 0 here: the lift (sin α, 0, −cos α) still points toward −z_B and tilts aft.
  EXPECT_LT(out.force_B.z(), 0.0);
  EXPECT_LT(out.force_B.x(), 0.0);
}

// Body and wind sets describe the same force when CA = CD cos α − CL sin α and
// CN = CD sin α + CL cos α (β = 0).
TEST(CoefficientModel, BodyAndWindAxesAgree) {
  const double cd = 0.3, cl = 0.8;
  const AeroReference ref{1.5, 1.0, 1.0};
  for (double a_deg : {-20.0, 0.0, 15.0, 60.0, 120.0}) {
    const double a = a_deg * kDeg;
    CoefficientSet wind;
    wind.drag = Coefficient(cd);
    wind.lift = Coefficient(cl);
    CoefficientSet body;
    body.axes = ForceAxes::kBody;
    body.axial = Coefficient(cd * std::cos(a) - cl * std::sin(a));
    body.normal = Coefficient(cd * std::sin(a) + cl * std::cos(a));
    const AeroInput in =
        MakeInput(Vec3(50.0 * std::cos(a), 0.0, 50.0 * std::sin(a)), Vec3::Zero(), 1.2);
    AeroOutput ow, ob;
    CoefficientAeroModel(wind).Evaluate(in, ref, &ow);
    CoefficientAeroModel(body).Evaluate(in, ref, &ob);
    ExpectVecNear(ow.force_B, ob.force_B, 1e-10);
  }
}

// General α, β with side force: compare with F_B = R_BW·q̄S(−CD, CY, −CL), the wind frame
// reached from the body frame by rotating −α about y then β about z (independent of the code).
TEST(CoefficientModel, WindAxesWithSideslipMatchRotatedWindFrame) {
  CoefficientSet set;
  set.drag = Coefficient(0.9);
  set.side = Coefficient(-0.2);
  set.lift = Coefficient(0.4);
  const CoefficientAeroModel model(set);
  const AeroReference ref{3.0, 1.0, 1.0};
  const double a = 25.0 * kDeg, b = -12.0 * kDeg, V = 70.0;
  const Mat3 R_BW = (Eigen::AngleAxisd(-a, Vec3::UnitY()) * Eigen::AngleAxisd(b, Vec3::UnitZ()))
                        .toRotationMatrix();
  const AeroInput in = MakeInput(R_BW * Vec3(V, 0.0, 0.0), Vec3::Zero(), 0.8);
  EXPECT_NEAR(in.alpha, a, 1e-12);
  EXPECT_NEAR(in.beta, b, 1e-12);
  AeroOutput out;
  model.Evaluate(in, ref, &out);
  const double qs = 0.5 * 0.8 * V * V * 3.0;
  ExpectVecNear(out.force_B, R_BW * Vec3(-0.9 * qs, -0.2 * qs, -0.4 * qs), 1e-9);
}

// NESC case 3 brick: Clp = Cmq = Cnr = −1/rad, S = 0.22222 ft², b = 0.33333 ft,
// c̄ = 0.66667 ft, ρ = 8.906868e-4 slug/ft³, (p, q, r) = (10, 20, 30) deg/s.
// V = 100 ft/s: q̄ = ½ρV² = 4.453434 lbf/ft²,
//   L = q̄·S·b·(−1)·p·b/(2V) = −9.595649e-5 ft·lbf, M = q̄·S·c̄·(−1)·q·c̄/(2V) = −7.676749e-4,
//   N = q̄·S·b·(−1)·r·b/(2V) = −2.878695e-4.
// V = 0.2 ft/s < 0.5 ft/s: V' = 0.5 ft/s, q̄ = 1.7813736e-5 lbf/ft²,
//   L = −7.676519e-8, M = −6.141399e-7, N = −2.302956e-7 ft·lbf.
TEST(CoefficientModel, NescBrickDampingMoment) {
  CoefficientSet set;
  set.roll_damping = Coefficient(-1.0);
  set.pitch_damping = Coefficient(-1.0);
  set.yaw_damping = Coefficient(-1.0);
  const CoefficientAeroModel model(set);
  EXPECT_DOUBLE_EQ(model.coefficients().min_speed, 0.5 * kFt);
  const AeroReference ref{0.22222 * kFt * kFt, 0.66667 * kFt, 0.33333 * kFt};
  const Vec3 w(10.0 * kDeg, 20.0 * kDeg, 30.0 * kDeg);
  const double rho = 8.906868e-4 * kSlugPerFt3;
  AeroOutput out;

  model.Evaluate(MakeInput(Vec3(60.0, 0.0, 80.0) * kFt, w, rho), ref, &out);
  ExpectVecNear(out.moment_B / kFtLbf, Vec3(-9.595649e-5, -7.676749e-4, -2.878695e-4), 1e-10);
  ExpectVecNear(out.force_B, Vec3::Zero(), 1e-15);

  model.Evaluate(MakeInput(Vec3(0.2, 0.0, 0.0) * kFt, w, rho), ref, &out);
  ExpectVecNear(out.moment_B / kFtLbf, Vec3(-7.676519e-8, -6.141399e-7, -2.302956e-7), 1e-13);
}

// Multilinear interpolation reproduces a multilinear function exactly (here affine in three
// variables plus a bilinear mach·α term), on uneven breakpoints; a cell midpoint of arbitrary
// corner values is their mean.
TEST(CoefficientModel, TableInterpolationExactOnMultilinearFunctions) {
  const auto f = [](double m, double a, double b) {
    return 0.7 + 0.3 * m - 1.1 * a + 0.25 * b + 0.4 * m * a;
  };
  const std::vector<double> mach{0.2, 0.8, 1.1, 3.0};
  const std::vector<double> alpha{-0.3, 0.0, 0.1, 0.5};
  const std::vector<double> beta{-0.2, 0.05, 0.2};
  std::vector<double> values;
  for (double m : mach)
    for (double a : alpha)
      for (double b : beta) values.push_back(f(m, a, b));
  const Coefficient c({FlowVariable::kMach, FlowVariable::kAlpha, FlowVariable::kBeta},
                      GridTable({mach, alpha, beta}, values));
  AeroInput in;
  bool oor = false;
  for (const auto& [m, a, b] : {std::array{0.5, -0.1, 0.0}, std::array{2.9, 0.45, 0.19},
                                std::array{1.0, 0.05, -0.15}, std::array{0.2, -0.3, 0.2}}) {
    in.mach = m;
    in.alpha = a;
    in.beta = b;
    EXPECT_NEAR(c.Evaluate(in, &oor), f(m, a, b), 1e-14);
  }
  EXPECT_FALSE(oor);

  // Cell (mach, α) ∈ [0, 1] × [0, 2] with corners 0, 1, 2, 4: centre = 7/4, edge midpoints.
  const Coefficient g({FlowVariable::kMach, FlowVariable::kAlpha},
                      GridTable({{0.0, 1.0}, {0.0, 2.0}}, {0.0, 1.0, 2.0, 4.0}));
  in = AeroInput{};
  in.mach = 0.5;
  in.alpha = 1.0;
  EXPECT_DOUBLE_EQ(g.Evaluate(in, &oor), 1.75);
  in.mach = 1.0;
  EXPECT_DOUBLE_EQ(g.Evaluate(in, &oor), 3.0);
  in.mach = 0.5;
  in.alpha = 0.0;
  EXPECT_DOUBLE_EQ(g.Evaluate(in, &oor), 1.0);
  EXPECT_FALSE(oor);
}

// A table evaluated outside its breakpoints clamps to the edge and reports it.
TEST(CoefficientModel, OutOfRangeIsReported) {
  CoefficientSet set;
  set.lift = Table1(FlowVariable::kAlpha, {0.0, 10.0 * kDeg, 20.0 * kDeg}, {0.0, 0.3, 0.5});
  const CoefficientAeroModel model(set);
  const AeroReference ref{1.0, 1.0, 1.0};
  AeroOutput out;
  const auto at = [](double a_deg) {
    const double a = a_deg * kDeg;
    return MakeInput(Vec3(10.0 * std::cos(a), 0.0, 10.0 * std::sin(a)), Vec3::Zero(), 2.0);
  };
  model.Evaluate(at(15.0), ref, &out);
  EXPECT_FALSE(out.out_of_range);
  EXPECT_NEAR(out.force_B.norm(), 100.0 * 0.4, 1e-10);
  model.Evaluate(at(25.0), ref, &out);
  EXPECT_TRUE(out.out_of_range);
  EXPECT_NEAR(out.force_B.norm(), 100.0 * 0.5, 1e-10);
  model.Evaluate(at(-1.0), ref, &out);
  EXPECT_TRUE(out.out_of_range);
  model.Evaluate(at(0.0), ref, &out);
  EXPECT_FALSE(out.out_of_range);  // the flag is per call
}

// Coefficients given about a point 0.3 m ahead of the CG: M_CG = M_ref + r × F. With
// CN = 0.2 (force toward −z) ahead of the CG, the pitching moment is +0.3·0.2·q̄S (nose up);
// with CY = 0.1 (toward +y) ahead, the yawing moment is +0.3·0.1·q̄S.
TEST(CoefficientModel, MomentReferenceOffset) {
  CoefficientSet set;
  set.axes = ForceAxes::kBody;
  set.axial = Coefficient(0.5);
  set.side = Coefficient(0.1);
  set.normal = Coefficient(0.2);
  set.pitch = Coefficient(-0.05);
  set.moment_reference_B = Vec3(0.3, 0.0, 0.0);
  const CoefficientAeroModel model(set);
  const AeroReference ref{2.0, 0.8, 1.0};
  const AeroInput in = MakeInput(Vec3(30.0, 0.0, 0.0), Vec3::Zero(), 1.0);
  AeroOutput out;
  model.Evaluate(in, ref, &out);
  const double qs = 450.0 * 2.0;
  ExpectVecNear(out.force_B, Vec3(-0.5 * qs, 0.1 * qs, -0.2 * qs), 1e-10);
  ExpectVecNear(out.moment_B, Vec3(0.0, -0.05 * qs * 0.8 + 0.06 * qs, 0.03 * qs), 1e-10);
}

CoefficientSet Capsule(ForceAxes axes) {
  CoefficientSet set;
  set.symmetry = Symmetry::kAxisymmetric;
  set.axes = axes;
  if (axes == ForceAxes::kBody) {
    set.axial = Table1(FlowVariable::kAlphaTotal, {0.0, 20.0 * kDeg}, {1.6, 1.4});
    set.normal = Table1(FlowVariable::kAlphaTotal, {0.0, 20.0 * kDeg}, {0.0, 0.4});
  } else {
    set.drag = Table1(FlowVariable::kAlphaTotal, {0.0, 20.0 * kDeg}, {1.6, 1.4});
    set.lift = Table1(FlowVariable::kAlphaTotal, {0.0, 20.0 * kDeg}, {0.0, -0.4});
  }
  set.pitch = Table1(FlowVariable::kAlphaTotal, {0.0, 20.0 * kDeg}, {0.0, -0.1});
  return set;
}

// Sideslip only (v > 0, w = 0), α_t = 10°: CA = 1.5, CN = 0.2 acts against the crossflow
// (−y_B) and Cm = −0.05 yaws the nose into the wind: N = −q̄Sc̄·Cm = +0.05·q̄Sc̄, no pitch.
TEST(CoefficientModel, AxisymmetricSideslipOnly) {
  const CoefficientAeroModel model(Capsule(ForceAxes::kBody));
  const AeroReference ref{4.0, 2.0, 2.0};
  const double t = 10.0 * kDeg;
  const AeroInput in =
      MakeInput(Vec3(100.0 * std::cos(t), 100.0 * std::sin(t), 0.0), Vec3::Zero(), 0.01);
  AeroOutput out;
  model.Evaluate(in, ref, &out);
  const double qs = 50.0 * 4.0;
  ExpectVecNear(out.force_B, Vec3(-1.5 * qs, -0.2 * qs, 0.0), 1e-10);
  ExpectVecNear(out.moment_B, Vec3(0.0, 0.0, 0.05 * qs * 2.0), 1e-10);
  EXPECT_FALSE(out.out_of_range);
}

// A body of revolution: rolling the flow about x_B by φ rolls force and moment with it, and
// at φ = 0 the result equals the planar (α) body-axis model; wind-axis CD/CL in the α_t plane
// agree with the body set.
TEST(CoefficientModel, AxisymmetricIsRollInvariantAndMatchesPlanar) {
  const CoefficientAeroModel axi(Capsule(ForceAxes::kBody));
  CoefficientSet planar;
  planar.axes = ForceAxes::kBody;
  planar.axial = Table1(FlowVariable::kAlpha, {0.0, 20.0 * kDeg}, {1.6, 1.4});
  planar.normal = Table1(FlowVariable::kAlpha, {0.0, 20.0 * kDeg}, {0.0, 0.4});
  planar.pitch = Table1(FlowVariable::kAlpha, {0.0, 20.0 * kDeg}, {0.0, -0.1});
  const CoefficientAeroModel plane(planar);
  const AeroReference ref{4.0, 2.0, 2.0};
  const double t = 14.0 * kDeg;
  const Vec3 v0(100.0 * std::cos(t), 0.0, 100.0 * std::sin(t));
  AeroOutput o0, op;
  axi.Evaluate(MakeInput(v0, Vec3::Zero(), 0.01), ref, &o0);
  plane.Evaluate(MakeInput(v0, Vec3::Zero(), 0.01), ref, &op);
  ExpectVecNear(o0.force_B, op.force_B, 1e-10);
  ExpectVecNear(o0.moment_B, op.moment_B, 1e-10);
  EXPECT_LT(o0.moment_B.y(), 0.0);  // restoring: α > 0 gives nose-down

  for (double phi_deg : {30.0, 135.0, -100.0}) {
    const Mat3 Rx = Eigen::AngleAxisd(phi_deg * kDeg, Vec3::UnitX()).toRotationMatrix();
    AeroOutput o;
    axi.Evaluate(MakeInput(Rx * v0, Vec3::Zero(), 0.01), ref, &o);
    ExpectVecNear(o.force_B, Rx * o0.force_B, 1e-9);
    ExpectVecNear(o.moment_B, Rx * o0.moment_B, 1e-9);
  }

  // Wind axes: CD, CL with CA = CD cos α_t − CL sin α_t, CN = CD sin α_t + CL cos α_t.
  const double cd = 1.6 + (1.4 - 1.6) * 14.0 / 20.0;
  const double cl = -0.4 * 14.0 / 20.0;
  CoefficientSet wind;
  wind.symmetry = Symmetry::kAxisymmetric;
  wind.drag = Coefficient(cd);
  wind.lift = Coefficient(cl);
  CoefficientSet body;
  body.symmetry = Symmetry::kAxisymmetric;
  body.axes = ForceAxes::kBody;
  body.axial = Coefficient(cd * std::cos(t) - cl * std::sin(t));
  body.normal = Coefficient(cd * std::sin(t) + cl * std::cos(t));
  const Mat3 Rx = Eigen::AngleAxisd(0.7, Vec3::UnitX()).toRotationMatrix();
  AeroOutput ow, ob;
  CoefficientAeroModel(wind).Evaluate(MakeInput(Rx * v0, Vec3::Zero(), 0.01), ref, &ow);
  CoefficientAeroModel(body).Evaluate(MakeInput(Rx * v0, Vec3::Zero(), 0.01), ref, &ob);
  ExpectVecNear(ow.force_B, ob.force_B, 1e-9);
}

TEST(CoefficientModel, ZeroModelAndInvalidSets) {
  const CoefficientAeroModel zero{CoefficientSet{}};
  AeroOutput out;
  zero.Evaluate(MakeInput(Vec3(10.0, 2.0, 3.0), Vec3(1.0, 1.0, 1.0), 1.0), {1.0, 1.0, 1.0}, &out);
  EXPECT_EQ(out.force_B, Vec3::Zero());
  EXPECT_EQ(out.moment_B, Vec3::Zero());
  EXPECT_EQ(zero.name(), "coefficients");

  CoefficientSet mixed;
  mixed.drag = Coefficient(0.1);
  mixed.axial = Coefficient(0.1);
  EXPECT_THROW(CoefficientAeroModel{mixed}, std::invalid_argument);
  mixed.axes = ForceAxes::kBody;
  EXPECT_THROW(CoefficientAeroModel{mixed}, std::invalid_argument);

  CoefficientSet axi = Capsule(ForceAxes::kBody);
  axi.side = Coefficient(0.1);
  EXPECT_THROW(CoefficientAeroModel{axi}, std::invalid_argument);
  axi = Capsule(ForceAxes::kBody);
  axi.pitch = Table1(FlowVariable::kAlpha, {0.0, 1.0}, {0.0, 1.0});
  EXPECT_THROW(CoefficientAeroModel{axi}, std::invalid_argument);

  CoefficientSet slow;
  slow.min_speed = 0.0;
  EXPECT_THROW(CoefficientAeroModel{slow}, std::invalid_argument);
  EXPECT_THROW(Coefficient({FlowVariable::kMach, FlowVariable::kMach},
                           GridTable({{0.0, 1.0}, {0.0, 1.0}}, {0, 0, 0, 0})),
               std::invalid_argument);
}

// A drag-only set takes a shortcut for flow along +x_B (a point mass's): the same bits as the
// general path, signed zeros included. The reference is the same set with its moments referred
// to (−0, 0, 0), which the shortcut does not take and which changes no value.
TEST(CoefficientModel, DragOnlyShortcutGivesTheGeneralPathsBits) {
  for (const bool table : {false, true}) {
    CoefficientSet s;
    s.drag =
        table ? Table1(FlowVariable::kMach, {0.0, 1.0, 2.0}, {0.8, 1.1, -0.3}) : Coefficient(1.3);
    CoefficientSet general = s;
    general.moment_reference_B = Vec3(-0.0, 0.0, 0.0);
    const CoefficientAeroModel fast(s), slow(general);
    AeroReference ref;
    ref.area = 20.0;
    for (const double u : {1e-3, 8.9, 60.0, 340.0, 2000.0}) {
      for (const double mach : {0.2, 1.5, 2.5}) {
        for (const double rho : {0.0, 1e-9, 1.225}) {
          const AeroInput in = MakeInput(Vec3(u, 0.0, 0.0), Vec3::Zero(), rho, mach);
          AeroOutput a, b;
          fast.Evaluate(in, ref, &a);
          slow.Evaluate(in, ref, &b);
          EXPECT_EQ(std::memcmp(&a.force_B, &b.force_B, sizeof a.force_B), 0)
              << u << " " << mach << " " << rho << ": " << a.force_B.transpose() << " vs "
              << b.force_B.transpose();
          EXPECT_EQ(std::memcmp(&a.moment_B, &b.moment_B, sizeof a.moment_B), 0) << u;
          EXPECT_EQ(a.out_of_range, b.out_of_range);
          // CD = 1.3, or the table: linear in Mach, clamped (and reported) past 2.
          const double cd = !table        ? 1.3
                            : mach < 1.0  ? 0.8 + 0.3 * mach
                            : mach <= 2.0 ? 1.1 - 1.4 * (mach - 1.0)
                                          : -0.3;
          EXPECT_NEAR(a.force_B.x(), -cd * in.qbar * 20.0, 1e-12 * in.qbar * 20.0);
          EXPECT_EQ(a.out_of_range, table && mach > 2.0);
        }
      }
    }
  }
}

}  // namespace
}  // namespace decel::aero
