#include "decel/dynamics/system.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "decel/dynamics/body_loads.h"

namespace decel::dynamics {

std::vector<std::shared_ptr<Element>> StandardElements(std::vector<std::shared_ptr<Element>> more) {
  std::vector<std::shared_ptr<Element>> all = {std::make_shared<AerodynamicLoads>(),
                                               std::make_shared<ActuatorTorques>()};
  for (auto& e : more) all.push_back(std::move(e));
  return all;
}

System::System(Environment env, std::vector<Body> bodies,
               std::vector<std::shared_ptr<Element>> elements, PlanarConstraint planar)
    : env_(std::move(env)), bodies_(std::move(bodies)), planar_(planar) {
  for (const auto& b : bodies_) {
    offsets_.push_back(state_size_);
    state_size_ += b.state_size();
  }
  // Each element's continuous states after the bodies', and its discrete block where its
  // InitializeModes puts it: run once here on the body-level initial state to find the offsets.
  DiscreteState d = InitialDiscreteState(0);
  for (size_t e = 0; e < elements.size(); ++e) {
    elements[e]->Attach({e, state_size_, d.modes.size()});
    state_size_ += elements[e]->state_count();
    elements_.push_back(elements[e]);
    elements[e]->InitializeModes(*this, d);
    if (elements[e]->ReadsAccelerations()) acceleration_readers_.push_back(e);
    inertia_changes_ = inertia_changes_ || elements[e]->ChangesInertia();
  }
}

int System::FindBody(const std::string& name) const {
  for (size_t i = 0; i < bodies_.size(); ++i) {
    if (bodies_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

const Element* System::FindElement(const std::string& name) const {
  for (const auto& e : elements_) {
    if (e->name() == name) return e.get();
  }
  return nullptr;
}

void System::SizeWorkspace(const DiscreteState& d) const {
  Workspace& w = d.work;
  const size_t nb = bodies_.size();
  if (w.samples.size() < nb) w.samples.resize(nb);
  if (w.motions.size() < nb) w.motions.resize(nb);
  if (w.force_I.size() < nb) w.force_I.resize(nb);
  if (w.moment_B.size() < nb) w.moment_B.resize(nb);
  if (w.inertial_mass.size() < nb) w.inertial_mass.resize(nb);
  if (w.gravity_mass.size() < nb) w.gravity_mass.resize(nb);
  if (w.xdot.size() < state_size_) w.xdot.resize(state_size_);
  if (w.acc_I.size() < nb) w.acc_I.resize(nb);
}

DiscreteState System::InitialDiscreteState(size_t event_count, size_t spin_controllers) const {
  DiscreteState d;
  d.command_torque_B.assign(bodies_.size(), Vec3::Zero());
  d.spin_control.assign(spin_controllers, SpinControlMode{});
  for (const auto& b : bodies_) {
    d.mass.push_back(b.mass);
    d.active.push_back(b.starts_inactive ? 0 : 1);
  }
  d.event_times.assign(event_count, std::numeric_limits<double>::quiet_NaN());
  d.aero_config.assign(bodies_.size(), -1);
  for (const auto& e : elements_) e->InitializeModes(*this, d);
  SizeWorkspace(d);
  return d;
}

void System::PlaceInitialState(double t, double* x) const {
  for (const auto& e : elements_) e->PlaceInitialState(*this, t, x);
}

double System::BodyMass(size_t i, const double* x, const DiscreteState& d) const {
  double m = d.mass[i].mass;
  for (const auto& e : elements_) e->AddBodyMass(i, x, d, &m);
  return m;
}

Mat3 System::BodyInertia(size_t i, const double* x, const DiscreteState& d) const {
  Mat3 inertia = d.mass[i].inertia;
  for (const auto& e : elements_) e->AddBodyInertia(i, x, d, &inertia);
  return inertia;
}

Vec3 System::SensedAcceleration(size_t i, double t, const double* x, const DiscreteState& d) const {
  if (!d.active[i]) return Vec3::Zero();
  SizeWorkspace(d);
  double* xdot = d.work.xdot.data();
  Derivatives(t, x, d, xdot);
  const double* f = xdot + offsets_[i] + slot::kVelocity;
  const double* xb = x + offsets_[i];
  const Mat3 R_IF = env_.planet.FixedToInertial(t);
  const Vec3 p_I(xb[slot::kPosition], xb[slot::kPosition + 1], xb[slot::kPosition + 2]);
  const Vec3 g_I = R_IF * env_.planet.gravity->Acceleration(R_IF.transpose() * p_I);
  return Vec3(f[0], f[1], f[2]) - g_I;
}

bool System::StateInert(size_t j, const DiscreteState& d) const {
  for (size_t i = 0; i < bodies_.size(); ++i) {
    if (j < offsets_[i] || j >= offsets_[i] + bodies_[i].state_size()) continue;
    if (d.active[i]) return false;
    for (const auto& e : elements_) {
      if (e->MovesBody(i, d)) return false;
    }
    return true;
  }
  for (const auto& e : elements_) {
    const size_t o = e->layout().state_offset;
    if (j >= o && j < o + e->state_count()) return e->StateInert(j - o, d);
  }
  return false;
}

StateKind System::state_kind(size_t j) const {
  for (size_t i = 0; i < bodies_.size(); ++i) {
    if (j < offsets_[i] || j >= offsets_[i] + bodies_[i].state_size()) continue;
    const size_t k = j - offsets_[i];
    return k < slot::kVelocity     ? StateKind::kPosition
           : k < slot::kQuaternion ? StateKind::kVelocity
           : k < slot::kRate       ? StateKind::kAttitude
                                   : StateKind::kRate;
  }
  for (const auto& e : elements_) {
    const size_t o = e->layout().state_offset;
    if (j >= o && j < o + e->state_count()) return e->state_kind(j - o);
  }
  return StateKind::kPosition;
}

void System::CompleteSample(size_t i, double t, BodySample* s) const {
  const env::Planet& planet = env_.planet;
  if (planet.shape != env::PlanetShape::kFlat) s->geodetic = planet.FixedToGeodetic(s->p_F);
  if (bodies_[i].kind != BodyKind::kRigid6Dof) return;
  const Mat3 R_IN =
      planet.shape == env::PlanetShape::kFlat
          ? Mat3::Identity()
          : Mat3(planet.FixedToInertial(t) * planet.NedToFixedAt(s->p_F, s->geodetic));
  s->euler = Euler321FromDcm(R_IN.transpose() * s->R_IB);
}

Motion System::MotionOf(size_t i, const double* x) const {
  const double* xb = x + offsets_[i];
  Motion m;
  m.p_I = Vec3(xb[slot::kPosition], xb[slot::kPosition + 1], xb[slot::kPosition + 2]);
  m.v_I = Vec3(xb[slot::kVelocity], xb[slot::kVelocity + 1], xb[slot::kVelocity + 2]);
  if (bodies_[i].kind == BodyKind::kRigid6Dof) {
    m.R_IB = DcmFromQuatArray(xb + slot::kQuaternion);
    m.w_IB_B = Vec3(xb[slot::kRate], xb[slot::kRate + 1], xb[slot::kRate + 2]);
  }
  return m;
}

env::Geodetic System::Geodetic(size_t i, double t, const double* x) const {
  const double* xb = x + offsets_[i] + slot::kPosition;
  const Vec3 p_I(xb[0], xb[1], xb[2]);
  if (env_.planet.shape == env::PlanetShape::kFlat) return env_.planet.FixedToGeodetic(p_I);
  return env_.planet.FixedToGeodetic(env_.planet.FixedToInertial(t).transpose() * p_I);
}

void System::Sample(size_t i, double t, const double* x, const DiscreteState& d, BodySample* s,
                    bool with_euler) const {
  SampleWith(i, t, env_.planet.FixedToInertial(t), x, d, s, with_euler);
}

void System::SampleWith(size_t i, double t, const Mat3& R_IF, const double* x,
                        const DiscreteState& d, BodySample* s, bool with_euler) const {
  const Body& b = bodies_[i];
  const double* xb = x + offsets_[i];
  const env::Planet& planet = env_.planet;
  s->mass = BodyMass(i, x, d);
  s->p_I = Vec3(xb[slot::kPosition], xb[slot::kPosition + 1], xb[slot::kPosition + 2]);
  s->v_I = Vec3(xb[slot::kVelocity], xb[slot::kVelocity + 1], xb[slot::kVelocity + 2]);

  // Planet-fixed position and the local frame. A flat planet's F is the NED frame of its
  // origin and I = F (no rotation): R_IF = R_FN = 1 and ω = 0, so the products below are
  // identities and are skipped.
  const bool flat = planet.shape == env::PlanetShape::kFlat;
  const Vec3 omega_I = planet.AngularVelocity();
  s->p_F = flat ? s->p_I : Vec3(R_IF.transpose() * s->p_I);
  const bool ellipsoid = planet.shape == env::PlanetShape::kEllipsoid;
  Mat3 R_FN;
  if (ellipsoid) {
    // One inversion gives the height and the NED frame; the angles only for the outputs.
    s->geodetic = planet.FixedToGeodeticAndNed(s->p_F, &R_FN, with_euler);
  } else if (with_euler || planet.shape != env::PlanetShape::kSphere ||
             (s->p_F.x() == 0.0 && s->p_F.y() == 0.0)) {
    s->geodetic = planet.FixedToGeodetic(s->p_F);
  } else {
    // Nothing but the outputs reads the latitude and longitude on a sphere (the NED frame
    // comes from p_F): the height alone, without two atan2 calls.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s->geodetic.latitude = s->geodetic.longitude = nan;
    s->geodetic.altitude = planet.SphereAltitude(s->p_F);
  }
  const Mat3 R_IN = flat        ? Mat3::Identity()
                    : ellipsoid ? Mat3(R_IF * R_FN)
                                : Mat3(R_IF * planet.NedToFixedAt(s->p_F, s->geodetic));

  // Planet-relative velocity: v_F = v_I − ω × p_I (in I components), then NED.
  const Vec3 v_rel_I = flat ? s->v_I : Vec3(s->v_I - omega_I.cross(s->p_I));
  s->v_N = flat ? v_rel_I : Vec3(R_IN.transpose() * v_rel_I);

  // Environment at geometric height.
  s->atmosphere_out_of_range = false;
  s->wind_out_of_range = false;
  if (d.host_air.on) {
    s->air = d.host_air.air;
    s->wind_N = d.host_air.wind_N;
  } else {
    s->air = env_.atmosphere->Evaluate(s->geodetic.altitude, &s->atmosphere_out_of_range);
    s->wind_N = env_.wind->VelocityNed(s->geodetic.altitude, t, &s->wind_out_of_range);
  }
  s->gravity_I = flat ? planet.gravity->Acceleration(s->p_F)
                      : Vec3(R_IF * planet.gravity->Acceleration(s->p_F));

  s->v_air_I = flat ? Vec3(v_rel_I - s->wind_N) : Vec3(v_rel_I - R_IN * s->wind_N);
  const Vec3& v_air_I = s->v_air_I;
  aero::AeroInput& in = s->aero_in;
  in.density = s->air.density;
  if (b.kind == BodyKind::kRigid6Dof) {
    s->R_IB = DcmFromQuatArray(xb + slot::kQuaternion);
    s->w_IB_B = Vec3(xb[slot::kRate], xb[slot::kRate + 1], xb[slot::kRate + 2]);
    if (with_euler) {
      s->euler = Euler321FromDcm(R_IN.transpose() * s->R_IB);
    } else {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      s->euler = Euler321{nan, nan, nan};
    }
    in.v_air_B = s->R_IB.transpose() * v_air_I;
    in.w_air_B = s->w_IB_B - s->R_IB.transpose() * omega_I;
  } else {
    // A point mass has no attitude: its aerodynamic frame has x along the air-relative
    // velocity, so only drag (and any axial force) acts.
    const double v = v_air_I.norm();
    s->R_IB = Mat3::Identity();
    s->w_IB_B.setZero();
    in.v_air_B = Vec3(v, 0.0, 0.0);
    in.w_air_B.setZero();
  }
  if (b.kind == BodyKind::kRigid6Dof) {
    aero::ComputeAirAngles(&in);
  } else {
    // Flow along +x: what ComputeAirAngles gives, without its atan2, asin and acos
    // (atan2(0, v) = asin(0) = acos(v/v) = 0). |(v, 0, 0)| = sqrt(v²) is v exactly (correct
    // rounding) while v² is a normal number or v = 0, so it is not recomputed then.
    const double v = in.v_air_B.x();
    const double v2 = v * v;
    const bool exact = v == 0.0 || (v2 >= std::numeric_limits<double>::min() &&
                                    v2 <= std::numeric_limits<double>::max());
    in.speed = exact ? v : in.v_air_B.norm();
    in.alpha = in.beta = in.alpha_total = 0.0;
  }
  in.qbar = 0.5 * in.density * in.speed * in.speed;
  in.mach = s->air.speed_of_sound > 0.0 ? in.speed / s->air.speed_of_sound : 0.0;
  s->aero_out = aero::AeroOutput{};
  const int cfg = d.aero_config.empty() ? -1 : d.aero_config[i];
  if (cfg >= 0) {
    const AeroConfiguration& ac = b.configurations[static_cast<size_t>(cfg)];
    ac.aero->Evaluate(in, ac.reference, &s->aero_out);
  } else {
    b.aero->Evaluate(in, b.reference, &s->aero_out);
  }
}

void System::Derivatives(double t, const double* x, const DiscreteState& d, double* xdot) const {
  const size_t nb = bodies_.size();
  SizeWorkspace(d);
  Workspace& w = d.work;
  const Mat3 R_IF = env_.planet.FixedToInertial(t);  // once for all bodies
  for (size_t i = 0; i < nb; ++i) {
    w.force_I[i].setZero();
    w.moment_B[i].setZero();
    if (!d.active[i]) continue;
    SampleWith(i, t, R_IF, x, d, &w.samples[i], false);
    w.inertial_mass[i] = w.gravity_mass[i] = w.samples[i].mass;
  }
  // The elements' loads, in order: aerodynamics, actuator torques, then the deck's (parachute
  // connectors and canopies, deployment, added masses: DCLDYN eqs. 1-6; Huygens paper §III.A).
  const EvalContext ctx{*this, t, x, d, w.samples.data()};
  BodyLoads loads{w.force_I.data(), w.moment_B.data(), w.inertial_mass.data()};
  for (const auto& e : elements_) e->AddLoads(ctx, loads, xdot);
  for (size_t i = 0; i < nb; ++i) {
    const Body& b = bodies_[i];
    const size_t o = offsets_[i];
    double* f = xdot + o;
    if (!d.active[i]) {
      for (size_t k = 0; k < b.state_size(); ++k) f[k] = 0.0;
      w.acc_I[i].setZero();
      continue;
    }
    const BodySample& s = w.samples[i];
    if (!d.prescribed.empty() && d.prescribed[i].on) {
      // A host prescribes this body's motion (docs/coupling.md): its loads stay in w.
      const PrescribedMotion& pm = d.prescribed[i];
      w.acc_I[i] = pm.acc_I;
      for (int k = 0; k < 3; ++k) {
        f[slot::kPosition + k] = s.v_I[k];
        f[slot::kVelocity + k] = pm.acc_I[k];
      }
      if (b.kind == BodyKind::kRigid6Dof) {
        QuatDerivative(x + o + slot::kQuaternion, s.w_IB_B, f + slot::kQuaternion);
        for (int k = 0; k < 3; ++k) f[slot::kRate + k] = pm.alpha_B[k];
      }
      continue;
    }
    const double m_inertial = w.inertial_mass[i];
    Vec3 acc = s.gravity_I * (w.gravity_mass[i] / m_inertial) + w.force_I[i] / m_inertial;
    if (planar_.enabled) acc -= acc.dot(planar_.normal_I) * planar_.normal_I;
    w.acc_I[i] = acc;
    for (int k = 0; k < 3; ++k) {
      f[slot::kPosition + k] = s.v_I[k];
      f[slot::kVelocity + k] = acc[k];
    }
    if (b.kind == BodyKind::kRigid6Dof) {
      const MassProperties& mp = d.mass[i];
      const Vec3& wb = s.w_IB_B;
      const Vec3& moment = w.moment_B[i];
      // Euler's equations with the full inertia tensor: constant between events unless an
      // element changes it (a motor burning propellant; the rate of change of the inertia
      // itself is left out, docs/crew_escape.md).
      Mat3 inertia_now;
      if (inertia_changes_) inertia_now = BodyInertia(i, x, d);
      const Mat3& inertia = inertia_changes_ ? inertia_now : mp.inertia;
      Vec3 wdot;
      if (planar_.enabled) {
        // Rotation about the plane normal only: I_nn·ω̇ = M·n (w ∥ n, so w × I·w has no n part).
        const Vec3 n_B = s.R_IB.transpose() * planar_.normal_I;
        wdot = (moment.dot(n_B) / n_B.dot(inertia * n_B)) * n_B;
      } else if (inertia_changes_) {
        wdot = inertia.inverse() * (moment - wb.cross(inertia * wb));
      } else {
        wdot = mp.inertia_inv * (moment - wb.cross(mp.inertia * wb));
      }
      QuatDerivative(x + o + slot::kQuaternion, wb, f + slot::kQuaternion);
      for (int k = 0; k < 3; ++k) f[slot::kRate + k] = wdot[k];
    }
  }
  // The rates that depend on the bodies' accelerations (an occupant's dynamic response).
  for (size_t e : acceleration_readers_) elements_[e]->AccelerationRates(ctx, w.acc_I.data(), xdot);
}

bool System::StiffDerivatives(double t, const double* x, const DiscreteState& d,
                              double* xdot) const {
  if (planar_.enabled) return false;
  SizeWorkspace(d);
  Workspace& w = d.work;
  std::fill(xdot, xdot + state_size_, 0.0);
  const size_t nb = bodies_.size();
  // Kinematics only: no environment, aerodynamics or gravity.
  for (size_t i = 0; i < nb; ++i) {
    w.force_I[i].setZero();
    w.moment_B[i].setZero();
    if (d.active[i]) w.motions[i] = MotionOf(i, x);
  }
  const StiffContext ctx{*this, t, x, d, w.motions.data()};
  BodyLoads loads{w.force_I.data(), w.moment_B.data(), w.inertial_mass.data()};
  for (const auto& e : elements_) e->AddStiffLoads(ctx, loads);
  for (size_t i = 0; i < nb; ++i) {
    if (!d.active[i]) continue;
    double* f = xdot + offsets_[i];
    const Motion& m = w.motions[i];
    const Vec3 acc = w.force_I[i] / BodyMass(i, x, d);
    for (int k = 0; k < 3; ++k) {
      f[slot::kPosition + k] = m.v_I[k];
      f[slot::kVelocity + k] = acc[k];
    }
    if (bodies_[i].kind == BodyKind::kRigid6Dof) {
      QuatDerivative(x + offsets_[i] + slot::kQuaternion, m.w_IB_B, f + slot::kQuaternion);
      const Vec3 wdot = d.mass[i].inertia_inv * w.moment_B[i];
      for (int k = 0; k < 3; ++k) f[slot::kRate + k] = wdot[k];
    }
  }
  return true;
}

bool System::StiffJacobian(double t, const double* x, const DiscreteState& d, const int* compact,
                           size_t k, double* J) const {
  if (planar_.enabled) return false;
  for (const auto& e : elements_) {
    if (!e->StiffJacobianCovered(d)) return false;
  }
  std::fill(J, J + k * k, 0.0);
  auto add = [&](size_t row, size_t col, double value) {
    const int r = compact[row], cc = compact[col];
    if (r >= 0 && cc >= 0) J[static_cast<size_t>(cc) * k + static_cast<size_t>(r)] += value;
  };
  // Kinematics: ṗ = v, q̇ = ½ q ⊗ (0, ω) (QuatDerivative).
  for (size_t i = 0; i < bodies_.size(); ++i) {
    if (!d.active[i]) continue;
    const size_t o = offsets_[i];
    for (size_t a = 0; a < 3; ++a) add(o + slot::kPosition + a, o + slot::kVelocity + a, 1.0);
    if (bodies_[i].kind != BodyKind::kRigid6Dof) continue;
    const double* q = x + o + slot::kQuaternion;
    const double* w = x + o + slot::kRate;
    const double dq_dq[4][4] = {{0.0, -w[0], -w[1], -w[2]},
                                {w[0], 0.0, w[2], -w[1]},
                                {w[1], -w[2], 0.0, w[0]},
                                {w[2], w[1], -w[0], 0.0}};
    const double dq_dw[4][3] = {
        {-q[1], -q[2], -q[3]}, {q[0], -q[3], q[2]}, {q[3], q[0], -q[1]}, {-q[2], q[1], q[0]}};
    for (size_t r = 0; r < 4; ++r) {
      for (size_t c = 0; c < 4; ++c) {
        add(o + slot::kQuaternion + r, o + slot::kQuaternion + c, 0.5 * dq_dq[r][c]);
      }
      for (size_t c = 0; c < 3; ++c) {
        add(o + slot::kQuaternion + r, o + slot::kRate + c, 0.5 * dq_dw[r][c]);
      }
    }
  }
  const JacobianContext ctx{*this, t, x, d, compact, k, J};
  for (const auto& e : elements_) e->AddStiffJacobian(ctx);
  return true;
}

void System::Normalize(double* x) const {
  for (size_t i = 0; i < bodies_.size(); ++i) {
    if (bodies_[i].kind != BodyKind::kRigid6Dof) continue;
    double* q = x + offsets_[i] + slot::kQuaternion;
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (n > 0.0 && std::isfinite(n)) {
      for (int k = 0; k < 4; ++k) q[k] /= n;
    }
  }
}

void System::SeparateBody(size_t body, size_t from, const Vec3& offset_B, const Vec3& dv_B,
                          double t, double* x, DiscreteState& d) const {
  BodySample f;
  Sample(from, t, x, d, &f);
  double* xb = x + offsets_[body];
  const double* xf = x + offsets_[from];
  const Vec3 p = f.p_I + f.R_IB * offset_B;
  const Vec3 v = f.v_I + f.R_IB * (f.w_IB_B.cross(offset_B) + dv_B);
  for (int k = 0; k < 3; ++k) {
    xb[slot::kPosition + k] = p[k];
    xb[slot::kVelocity + k] = v[k];
  }
  if (bodies_[body].kind == BodyKind::kRigid6Dof) {
    if (bodies_[from].kind == BodyKind::kRigid6Dof) {
      for (int k = 0; k < 4; ++k) xb[slot::kQuaternion + k] = xf[slot::kQuaternion + k];
      for (int k = 0; k < 3; ++k) xb[slot::kRate + k] = xf[slot::kRate + k];
    } else {
      StoreQuat(Quat::Identity(), xb + slot::kQuaternion);
    }
  }
  d.active[body] = 1;
}

}  // namespace decel::dynamics
