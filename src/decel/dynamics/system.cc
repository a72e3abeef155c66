#include "decel/dynamics/system.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "decel/decelerator/added_mass.h"

namespace decel::dynamics {

namespace {

// A 6-DOF canopy body's attitude and rate at line stretch: its x axis along `x_axis_I` (from
// the canopy towards the vehicle), y and z completed from the vehicle's body axes (y, or z when
// y is nearly along x), turning with the inertial rate `w_I` of the vehicle. Writes the
// quaternion and rate slots of the canopy's state block `xc`.
void StartCanopyAttitude(const Vec3& x_axis_I, const Mat3& R_IB, const Vec3& w_I, double* xc) {
  Vec3 ref = R_IB.col(1);
  if (std::abs(ref.dot(x_axis_I)) > 0.9) ref = R_IB.col(2);
  const Vec3 z_axis = x_axis_I.cross(ref).normalized();
  Mat3 R_IC;
  R_IC.col(0) = x_axis_I;
  R_IC.col(1) = z_axis.cross(x_axis_I);
  R_IC.col(2) = z_axis;
  StoreQuat(Quat(R_IC), xc + slot::kQuaternion);
  const Vec3 w_C = R_IC.transpose() * w_I;
  for (int k = 0; k < 3; ++k) xc[slot::kRate + k] = w_C[k];
}

// The pack leaves the vehicle's mass for the parachute body's (deployment).
void TransferPack(const decelerator::Parachute& c, DiscreteState& d) {
  d.mass[c.vehicle].mass -= c.pack_mass;
  d.mass[c.body].mass = c.pack_mass;
}

// Stage k starts at time t from drag area `cds_now` (capped at the stage's), with its fill time:
// the stage's timer, or t_f = n·D0/V for the vehicle's airspeed V now (0 without one), and the
// canopy travel `distance` [m] at its start.
void BeginStage(const decelerator::Parachute& c, int k, double t, double cds_now, double airspeed,
                double distance, decelerator::ParachuteMode& mode) {
  const decelerator::Stage& st = c.stages[static_cast<size_t>(k)];
  mode.stage = k;
  mode.stage_start = t;
  mode.stage_cds_start = std::min(cds_now, st.drag_area);
  mode.stage_fill_time =
      st.inflation.fill_time > 0.0
          ? st.inflation.fill_time
          : (airspeed > 0.0 ? st.inflation.fill_constant * c.diameter / airspeed : 0.0);
  mode.stage_distance_start = distance;
}

// The kinematics of a body, all that the connector loads read: position and velocity [m, m/s],
// attitude and inertial body rate [rad/s] (identity and zero for a point mass).
struct Motion {
  Vec3 p_I = Vec3::Zero();
  Vec3 v_I = Vec3::Zero();
  Mat3 R_IB = Mat3::Identity();
  Vec3 w_IB_B = Vec3::Zero();
};
Motion MotionOf(const BodySample& s) { return {s.p_I, s.v_I, s.R_IB, s.w_IB_B}; }
// ... straight from a body's states `xb` (what Sample puts in the same fields).
Motion MotionOf(const Body& body, const double* xb) {
  Motion m;
  m.p_I = Vec3(xb[slot::kPosition], xb[slot::kPosition + 1], xb[slot::kPosition + 2]);
  m.v_I = Vec3(xb[slot::kVelocity], xb[slot::kVelocity + 1], xb[slot::kVelocity + 2]);
  if (body.kind == BodyKind::kRigid6Dof) {
    m.R_IB = DcmFromQuatArray(xb + slot::kQuaternion);
    m.w_IB_B = Vec3(xb[slot::kRate], xb[slot::kRate + 1], xb[slot::kRate + 2]);
  }
  return m;
}

// A parachute's attachment point on its vehicle (the two-body riser's end, the multi-body
// nominal confluence point, where the pack leaves) and that point's inertial velocity.
struct Attachment {
  Vec3 p_I = Vec3::Zero();  ///< [m]
  Vec3 v_I = Vec3::Zero();  ///< [m/s]
};
Attachment AttachmentOf(const decelerator::Parachute& c, bool rigid_vehicle, const Motion& v) {
  Vec3 r_att = Vec3::Zero(), v_att = v.v_I;
  if (rigid_vehicle) {
    r_att = v.R_IB * c.attach_B;
    v_att += v.R_IB * v.w_IB_B.cross(c.attach_B);
  }
  return {v.p_I + r_att, v_att};
}

// The two-body riser's tension [N] between the vehicle's attachment `att` and the canopy `b`,
// with the hysteresis state e_max, and its direction `u` (from the canopy to the attachment),
// as SampleParachute's two-body branch has them. False (nothing written) when the two points
// nearly coincide, where SampleParachute takes the direction from the relative velocity.
bool RiserTension(const decelerator::Parachute& c, const Attachment& att, const Motion& b,
                  double e_max, Vec3* u, double* tension) {
  const Vec3 dvec = att.p_I - b.p_I;
  const double sep = dvec.norm();
  if (!(sep > 1e-9 * std::max(1.0, c.line_length))) return false;
  *u = dvec / sep;
  *tension = c.connector.Force(sep - c.line_length, u->dot(att.v_I - b.v_I), e_max);
  return true;
}

// True while parachute `c` (mode `m`) is inflating with both its vehicle and its body simulated:
// its connector (bridle legs or riser) carries load between them.
bool ConnectorAttached(const decelerator::Parachute& c, const decelerator::ParachuteMode& m,
                       const DiscreteState& d) {
  return m.phase == decelerator::ParachutePhase::kInflating && d.active[c.vehicle] &&
         d.active[c.body];
}

struct BridleLoads {
  Vec3 on_canopy_I = Vec3::Zero();          ///< at the confluence point [N]
  Vec3 on_vehicle_I = Vec3::Zero();         ///< [N]
  Vec3 moment_on_canopy_B = Vec3::Zero();   ///< about the canopy CG, canopy axes [N·m]
  Vec3 moment_on_vehicle_B = Vec3::Zero();  ///< about the vehicle CG, vehicle axes [N·m]
};

// A bridle's confluence point, at `line_length` along the canopy's x axis, and its velocity.
struct Confluence {
  Vec3 p_I = Vec3::Zero();  ///< [m]
  Vec3 v_I = Vec3::Zero();  ///< [m/s]
};
Confluence ConfluenceOf(const decelerator::Parachute& c, const Motion& b) {
  const Vec3 r_conf_C(c.line_length, 0.0, 0.0);
  return {b.p_I + b.R_IB * r_conf_C, b.v_I + b.R_IB * b.w_IB_B.cross(r_conf_C)};
}

// Leg i of a bridle: from its point on the vehicle to the confluence point `cf`.
struct Leg {
  Vec3 dl = Vec3::Zero();  ///< vehicle point → confluence point [m]
  Vec3 u = Vec3::Zero();   ///< its direction (zero at zero length)
  Vec3 w = Vec3::Zero();   ///< velocity of the confluence point relative to the vehicle point
  double len = 0.0;        ///< [m]
  double e = 0.0;          ///< elongation beyond the rest length [m]
  double e_rate = 0.0;     ///< [m/s]
};
Leg LegOf(const decelerator::Parachute& c, size_t i, bool rigid_vehicle, const Motion& v,
          const Confluence& cf) {
  const Vec3& r_i = c.legs[i].vehicle_point_B;
  const Vec3 p_i = v.p_I + (rigid_vehicle ? Vec3(v.R_IB * r_i) : Vec3::Zero());
  const Vec3 v_i = v.v_I + (rigid_vehicle ? Vec3(v.R_IB * v.w_IB_B.cross(r_i)) : Vec3::Zero());
  Leg l;
  l.dl = cf.p_I - p_i;
  l.len = l.dl.norm();
  l.u = l.len > 0.0 ? Vec3(l.dl / l.len) : Vec3::Zero();
  l.w = cf.v_I - v_i;
  l.e = l.len - c.legs[i].rest_length;
  l.e_rate = l.u.dot(l.w);
  return l;
}

// The multi-body bridle's loads (Huygens paper §III.A, eq. 1): tension-only legs from the
// vehicle's points to the canopy's confluence point, at `line_length` along the canopy's x
// axis, and the swivel's damping, from the two bodies' kinematics alone (System::
// StiffDerivatives has no environment). Fills the per-leg outputs of `o` when it is not null.
BridleLoads EvaluateBridle(const decelerator::Parachute& c, bool rigid_vehicle, const Motion& v,
                           const Motion& b, ParachuteSample* o) {
  BridleLoads r;
  const Vec3 r_conf_C(c.line_length, 0.0, 0.0);
  const Confluence cf = ConfluenceOf(c, b);
  Vec3 on_conf = Vec3::Zero();
  double e_sum = 0.0, tension = 0.0;
  for (size_t i = 0; i < c.legs.size(); ++i) {
    const Vec3& r_i = c.legs[i].vehicle_point_B;
    const Leg leg = LegOf(c, i, rigid_vehicle, v, cf);
    const Vec3& u = leg.u;
    const double e = leg.e;
    const double f = c.leg_law.Force(e, leg.e_rate, e);
    if (o) {
      o->leg_force[i] = f;
      o->leg_slack[i] = !(f > 0.0);
    }
    tension += f;
    e_sum += e;
    on_conf -= f * u;
    r.on_vehicle_I += f * u;
    if (rigid_vehicle) r.moment_on_vehicle_B += r_i.cross(Vec3(v.R_IB.transpose() * (f * u)));
  }
  r.on_canopy_I = on_conf;
  r.moment_on_canopy_B += r_conf_C.cross(Vec3(b.R_IB.transpose() * on_conf));
  if (!c.swivel && c.swivel_damping > 0.0) {
    // No swivel: the riser resists relative spin about the canopy axis.
    const Vec3 axis = b.R_IB.col(0);
    const double rel = (b.R_IB * b.w_IB_B - v.R_IB * v.w_IB_B).dot(axis);
    const Vec3 torque_I = -c.swivel_damping * rel * axis;
    r.moment_on_canopy_B += b.R_IB.transpose() * torque_I;
    if (rigid_vehicle) r.moment_on_vehicle_B -= v.R_IB.transpose() * torque_I;
  }
  if (o) {
    o->leg_count = c.legs.size();
    o->confluence_I = cf.p_I;
    o->tension = tension;
    o->elongation = c.legs.empty() ? 0.0 : e_sum / static_cast<double>(c.legs.size());
  }
  return r;
}

}  // namespace

System::System(Environment env, std::vector<Body> bodies,
               std::vector<decelerator::Parachute> parachutes, PlanarConstraint planar)
    : env_(std::move(env)),
      bodies_(std::move(bodies)),
      parachutes_(std::move(parachutes)),
      planar_(planar) {
  if (bodies_.size() > kMaxBodies) {
    throw std::invalid_argument("at most " + std::to_string(kMaxBodies) + " bodies");
  }
  for (const auto& b : bodies_) {
    offsets_.push_back(state_size_);
    state_size_ += b.state_size();
  }
  for (size_t p = 0; p < parachutes_.size(); ++p) {
    chute_offsets_.push_back(state_size_);
    state_size_ += kParachuteStates;
  }
}

int System::FindBody(const std::string& name) const {
  for (size_t i = 0; i < bodies_.size(); ++i) {
    if (bodies_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

DiscreteState System::InitialDiscreteState(size_t event_count, size_t spin_controllers) const {
  DiscreteState d;
  d.command_torque_B.assign(bodies_.size(), Vec3::Zero());
  d.spin_control.assign(spin_controllers, SpinControlMode{});
  for (const auto& b : bodies_) {
    d.mass.push_back(b.mass);
    d.active.push_back(1);
  }
  d.event_times.assign(event_count, std::numeric_limits<double>::quiet_NaN());
  d.chutes.assign(parachutes_.size(), decelerator::ParachuteMode{});
  d.aero_config.assign(bodies_.size(), -1);
  for (size_t i = 0; i < bodies_.size(); ++i) {
    if (bodies_[i].starts_inactive) d.active[i] = 0;
  }
  // A stowed parachute's body is inactive; its pack mass is part of the vehicle's.
  for (const auto& p : parachutes_) d.active[p.body] = 0;
  // A parachute deployed at the start is at line stretch at t = 0 (the discrete part of
  // DeployParachute + LineStretch + StartStage(0) — the same TransferPack and BeginStage —
  // without the ejection and the snatch; its continuous state is written by
  // PlaceDeployedParachutes).
  for (size_t p = 0; p < parachutes_.size(); ++p) {
    const decelerator::Parachute& c = parachutes_[p];
    if (!c.deployed_at_start || c.stages.empty()) continue;
    decelerator::ParachuteMode& mode = d.chutes[p];
    TransferPack(c, d);
    d.active[c.body] = c.model == decelerator::ParachuteModel::kSimple ? 0 : 1;
    mode.phase = decelerator::ParachutePhase::kInflating;
    mode.deploy_time = mode.line_stretch_time = 0.0;
    // Not known without the continuous state; no snatch.
    mode.line_stretch_speed = std::numeric_limits<double>::quiet_NaN();
    mode.line_stretch_altitude = std::numeric_limits<double>::quiet_NaN();
    mode.snatch_energy = 0.0;
    // Stage 0 from the pack's drag area, on its timer (the deck requires one for growth).
    BeginStage(c, 0, 0.0, c.deployment.pack_drag_area, 0.0, 0.0, mode);
  }
  return d;
}

double System::BodyMass(size_t i, const double* x, const DiscreteState& d) const {
  double m = d.mass[i].mass;
  for (size_t p = 0; p < parachutes_.size(); ++p) {
    const auto& chute = parachutes_[p];
    const auto phase = d.chutes[p].phase;
    if (phase != decelerator::ParachutePhase::kDeploying &&
        phase != decelerator::ParachutePhase::kInflating) {
      continue;
    }
    const double paid = chute.deployment.MassDeployed(x[chute_offsets_[p]]);
    if (chute.vehicle == i) m += paid;
    if (chute.body == i) m -= paid;
    // Simple model: the open canopy rides with the vehicle (until it is released).
    if (chute.vehicle == i && chute.model == decelerator::ParachuteModel::kSimple &&
        phase == decelerator::ParachutePhase::kInflating) {
      m += chute.pack_mass - paid;
    }
  }
  return m;
}

Vec3 System::SensedAcceleration(size_t i, double t, const double* x,
                                 const DiscreteState& d) const {
  // The state holds at most kMaxBodies rigid bodies plus one parachute (3 states) per body.
  constexpr size_t kMaxState = kMaxBodies * (kRigidStateSize + kParachuteStates);
  std::array<double, kMaxState> xdot;
  if (state_size_ > kMaxState || !d.active[i]) return Vec3::Zero();
  Derivatives(t, x, d, xdot.data());
  const double* f = xdot.data() + offsets_[i] + slot::kVelocity;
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
    for (size_t p = 0; p < parachutes_.size(); ++p) {
      const auto phase = d.chutes[p].phase;
      if (parachutes_[p].body == i && (phase == decelerator::ParachutePhase::kDeploying ||
                                       phase == decelerator::ParachutePhase::kInflating)) {
        return false;
      }
    }
    return true;
  }
  // A parachute's own states (deployed length, largest elongation, travel): each is inert
  // while Derivatives gives it no rate, and then stays at its value.
  for (size_t p = 0; p < parachutes_.size(); ++p) {
    if (j < chute_offsets_[p] || j >= chute_offsets_[p] + kParachuteStates) continue;
    const size_t k = j - chute_offsets_[p];
    switch (d.chutes[p].phase) {
      case decelerator::ParachutePhase::kDeploying: return k != 0;
      case decelerator::ParachutePhase::kInflating:
        return k == 0 || (k == 1 && parachutes_[p].model != decelerator::ParachuteModel::kTwoBody);
      default: return true;  // stowed or released
    }
  }
  return false;
}

env::Geodetic System::Geodetic(size_t i, double t, const double* x) const {
  const double* xb = x + offsets_[i] + slot::kPosition;
  const Vec3 p_I(xb[0], xb[1], xb[2]);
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

  // Planet-fixed position and the local frame.
  const Vec3 omega_I = planet.AngularVelocity();
  s->p_F = R_IF.transpose() * s->p_I;
  if (with_euler || planet.shape != env::PlanetShape::kSphere ||
      (s->p_F.x() == 0.0 && s->p_F.y() == 0.0)) {
    s->geodetic = planet.FixedToGeodetic(s->p_F);
  } else {
    // Nothing but the outputs reads the latitude and longitude on a sphere (the NED frame
    // comes from p_F): the height alone, without two atan2 calls.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s->geodetic.latitude = s->geodetic.longitude = nan;
    s->geodetic.altitude = planet.SphereAltitude(s->p_F);
  }
  const Mat3 R_FN = planet.NedToFixedAt(s->p_F, s->geodetic);
  const Mat3 R_IN = R_IF * R_FN;

  // Planet-relative velocity: v_F = v_I − ω × p_I (in I components), then NED.
  const Vec3 v_rel_I = s->v_I - omega_I.cross(s->p_I);
  s->v_N = R_IN.transpose() * v_rel_I;

  // Environment at geometric height.
  s->atmosphere_out_of_range = false;
  s->wind_out_of_range = false;
  s->air = env_.atmosphere->Evaluate(s->geodetic.altitude, &s->atmosphere_out_of_range);
  s->wind_N = env_.wind->VelocityNed(s->geodetic.altitude, t, &s->wind_out_of_range);
  s->gravity_I = R_IF * planet.gravity->Acceleration(s->p_F);

  s->v_air_I = v_rel_I - R_IN * s->wind_N;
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
  aero::ComputeAirAngles(&in);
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

Vec3 System::DeploymentDirection(const decelerator::Parachute& c, const BodySample& v) const {
  // A rigid vehicle ejects along a body axis (mortar tube); a point mass has no axes, so its
  // pack leaves straight aft, against the air-relative velocity.
  if (bodies_[c.vehicle].kind == BodyKind::kRigid6Dof) return v.R_IB * c.deployment.direction_B;
  const double speed = v.v_air_I.norm();
  return speed > 0.0 ? Vec3(-v.v_air_I / speed) : Vec3(0.0, 0.0, -1.0);
}

void System::SampleParachute(size_t p, double t, const double* x, const DiscreteState& d,
                             ParachuteSample* out) const {
  SampleParachute(p, t, x, d, nullptr, nullptr, out);
}

void System::SampleParachute(size_t p, double t, const double* x, const DiscreteState& d,
                             const BodySample* vehicle, const BodySample* canopy,
                             ParachuteSample* out) const {
  using decelerator::ParachuteModel;
  using decelerator::ParachutePhase;
  const decelerator::Parachute& c = parachutes_[p];
  const decelerator::ParachuteMode& mode = d.chutes[p];
  const double* xs = x + chute_offsets_[p];
  ParachuteSample& o = *out;
  o = ParachuteSample{};
  o.deployed_length = xs[0];
  if (mode.phase == ParachutePhase::kStowed) return;
  const bool rigid_vehicle = bodies_[c.vehicle].kind == BodyKind::kRigid6Dof;
  BodySample vs, bs;
  if (!vehicle) Sample(c.vehicle, t, x, d, &vs, false);
  if (!canopy) Sample(c.body, t, x, d, &bs, false);
  const BodySample& v = vehicle ? *vehicle : vs;
  const BodySample& b = canopy ? *canopy : bs;
  o.parachute_mass = b.mass;
  // The vehicle's attachment (two-body riser) or nominal confluence point, and its velocity.
  const Attachment att = AttachmentOf(c, rigid_vehicle, MotionOf(v));
  const Vec3& v_att = att.v_I;
  o.attach_I = att.p_I;
  const bool simple_open =
      c.model == ParachuteModel::kSimple && mode.phase == ParachutePhase::kInflating;
  const Vec3 dvec = o.attach_I - b.p_I;
  o.separation = simple_open ? c.line_length : dvec.norm();
  if (o.separation > 1e-9 * std::max(1.0, c.line_length)) {
    o.tension_dir_I = dvec / dvec.norm();
  } else {
    // At the attachment point (the instant of deployment) the line lies along the pack's
    // motion relative to the vehicle.
    const Vec3 rel = v_att - b.v_I;
    o.tension_dir_I = rel.norm() > 0.0 ? Vec3(rel / rel.norm()) : Vec3::Zero();
  }
  o.separation_rate = simple_open ? 0.0 : o.tension_dir_I.dot(v_att - b.v_I);
  // The canopy's air: its own body, or (simple model) the vehicle's confluence point.
  Vec3 v_air = b.v_air_I;
  double density = b.air.density, mach = b.aero_in.mach;
  if (simple_open) {
    v_air = v.v_air_I + (rigid_vehicle ? Vec3(v.R_IB * v.w_IB_B.cross(c.attach_B)) : Vec3::Zero());
    density = v.air.density;
    mach = v.air.speed_of_sound > 0.0 ? v_air.norm() / v.air.speed_of_sound : 0.0;
  }
  o.airspeed = v_air.norm();
  const Vec3 air_dir = o.airspeed > 0.0 ? Vec3(v_air / o.airspeed) : Vec3::Zero();
  const double qbar = 0.5 * density * o.airspeed * o.airspeed;
  const double full_area = c.stages.empty() ? 0.0 : c.stages.back().drag_area;
  Vec3 on_chute = Vec3::Zero(), on_vehicle = Vec3::Zero();
  Vec3 m_vehicle = Vec3::Zero(), m_canopy = Vec3::Zero();
  auto push_vehicle = [&](const Vec3& f_I, const Vec3& point_B) {
    on_vehicle += f_I;
    if (rigid_vehicle) m_vehicle += point_B.cross(Vec3(v.R_IB.transpose() * f_I));
  };

  if (mode.phase == ParachutePhase::kDeploying) {
    // Spring–slider in series: lines pay out (slider slips) at the minimum extraction force.
    o.inflation_scale = 0.0;  // the bag has no canopy aerodynamics
    o.elongation = o.separation - o.deployed_length;
    o.tension = c.connector.Force(o.elongation, 0.0, o.elongation);
    o.min_extraction = c.deployment.min_extraction.empty()
                           ? 0.0
                           : c.deployment.min_extraction.Evaluate(o.deployed_length);
    const bool slipping = o.tension >= o.min_extraction && o.separation_rate > 0.0 &&
                          o.deployed_length < c.line_length;
    // While the slider slips the lines carry exactly the extraction force, and any elastic
    // stretch beyond it relaxes (in kTau) so none is left when the payout stops.
    constexpr double kTau = 0.01;  // s
    if (slipping) {
      const double e_slip = c.connector.k > 0.0 ? o.min_extraction / c.connector.k : 0.0;
      o.deploy_rate = o.separation_rate + std::max(0.0, o.elongation - e_slip) / kTau;
      o.tension = o.min_extraction;
    } else {
      o.deploy_rate = 0.0;
    }
    o.momentum_flux_rate = c.deployment.MassPerLength(o.deployed_length) * o.deploy_rate;
    const double kw = c.deployment.wake_factor.empty()
                          ? 1.0
                          : c.deployment.wake_factor.Evaluate(o.deployed_length);
    o.drag_area = kw * c.deployment.pack_drag_area;
    const double since = t - mode.deploy_time;
    if (!c.deployment.force_history.empty() && since <= c.deployment.force_history.x().back()) {
      o.deploy_force_I = c.deployment.force_history.Evaluate(since) * DeploymentDirection(c, v);
    }
    o.drag = qbar * o.drag_area;
    on_chute = o.tension * o.tension_dir_I - o.drag * air_dir + o.deploy_force_I;
    push_vehicle(-o.tension * o.tension_dir_I - o.deploy_force_I, c.attach_B);
    // Paid-out material joins the vehicle at the pack's velocity (momentum conserved).
    on_vehicle += o.momentum_flux_rate * (b.v_I - v.v_I);
  } else if (mode.phase == ParachutePhase::kInflating) {
    const decelerator::Stage& st = c.stages[static_cast<size_t>(mode.stage)];
    const decelerator::InflationSample inf = decelerator::EvaluateInflation(
        st.inflation, t - mode.stage_start, xs[2] - mode.stage_distance_start,
        mode.stage_cds_start, st.drag_area, mode.stage_fill_time, c.diameter, o.airspeed);
    o.drag_area = inf.drag_area;
    if (!c.drag_mach_factor.empty()) o.drag_area *= c.drag_mach_factor.Evaluate(mach);
    o.inflation_scale = full_area > 0.0 ? o.drag_area / full_area : 1.0;
    o.drag = qbar * o.drag_area;
    if (c.model != ParachuteModel::kSimple) {
      if (st.inflation.kind == decelerator::InflationLaw::Kind::kDcldyn) {
        // DCLDYN eqs. 24–30 (two-body and multi-body canopies). ṁ_A from the derivatives of
        // the same interpolants, ρ frozen over the instant as in eq. 29.
        const auto am = decelerator::CanopyAddedMass(density, inf.volume, inf.radius);
        o.included_mass = am.included;
        o.apparent_mass = am.apparent;
        if (inf.volume > 0.0 && inf.radius > 0.0) {
          constexpr double kPi = std::numbers::pi;
          const double R = inf.radius, V = inf.volume;
          const double ratio = 3.0 * V / (4.0 * kPi * R * R * R);  // a/b
          const double dratio = 3.0 / (4.0 * kPi) *
                                (inf.volume_rate / (R * R * R) -
                                 3.0 * V * inf.radius_rate / (R * R * R * R));
          const double h = 1e-6 * ratio;
          const double dk = (decelerator::LambAxialCoefficient(ratio + h, 1.0) -
                             decelerator::LambAxialCoefficient(ratio - h, 1.0)) /
                            (2.0 * h);
          const double k = decelerator::LambAxialCoefficient(ratio, 1.0);
          o.added_mass_rate = density * (inf.volume_rate * (1.0 + k) + V * dk * dratio);
        }
      }
    }
    if (c.model == ParachuteModel::kTwoBody) {
      o.elongation = o.separation - c.line_length;
      o.tension = c.connector.Force(o.elongation, o.separation_rate, xs[1]);
      on_chute = o.tension * o.tension_dir_I - o.drag * air_dir;
      // DCLDYN eq. 6 lift, in the plane of the relative wind and the riser.
      const double cos_a = std::clamp(air_dir.dot(o.tension_dir_I), -1.0, 1.0);
      o.angle_of_attack = std::acos(cos_a);
      if (!c.lift_to_drag.empty()) {
        const Vec3 side = o.tension_dir_I - cos_a * air_dir;
        const double n = side.norm();
        if (n > 1e-12) {
          o.lift = o.drag * c.lift_to_drag.Evaluate(o.angle_of_attack);
          on_chute += o.lift * side / n;
        }
      }
      push_vehicle(-o.tension * o.tension_dir_I, c.attach_B);
    } else if (c.model == ParachuteModel::kMultiBody) {
      // POST2 multi-body (Huygens paper §III.A): tension-only legs from the vehicle's points
      // to the canopy's confluence point, eq. 1.
      const BridleLoads bl = EvaluateBridle(c, rigid_vehicle, MotionOf(v), MotionOf(b), &o);
      on_vehicle += bl.on_vehicle_I;
      m_vehicle += bl.moment_on_vehicle_B;
      on_chute = bl.on_canopy_I;
      m_canopy += bl.moment_on_canopy_B;
    } else {
      // Simple model: the canopy's drag acts on the vehicle at the confluence point.
      o.tension = o.drag;
      push_vehicle(-o.drag * air_dir, c.attach_B);
    }
  } else {
    // Released: flies free with the aerodynamics of its last stage.
    o.drag_area = full_area;
    o.inflation_scale = 1.0;
    o.drag = qbar * o.drag_area;
    if (c.model == ParachuteModel::kTwoBody) on_chute = -o.drag * air_dir;
  }
  // POST2 apparent mass as a force opposing gravity (Huygens paper eqs. 2–3).
  if (c.buoyancy.enabled && mode.phase != ParachutePhase::kDeploying) {
    constexpr double kPi = std::numbers::pi;
    const double ma = c.buoyancy.ka * kPi * density * c.diameter * c.diameter * c.diameter *
                      (mode.phase == ParachutePhase::kInflating ? o.inflation_scale : 1.0);
    const Vec3 g = simple_open ? v.gravity_I : b.gravity_I;
    o.buoyancy = ma * g.norm();
    if (simple_open) push_vehicle(-ma * g, c.attach_B);
    else on_chute -= ma * g;
  }
  o.slack = !(o.tension > 0.0);
  o.force_on_parachute_I = on_chute;
  o.force_on_vehicle_I = on_vehicle;
  o.moment_on_vehicle_B = m_vehicle;
  o.moment_on_canopy_B = m_canopy;
  // Pull angle: the canopy CG off the vehicle's aft axis, seen from the attachment point.
  if (rigid_vehicle && !simple_open) {
    const Vec3 to_canopy = b.p_I - o.attach_I;
    const double n = to_canopy.norm();
    if (n > 0.0) {
      const double cosang = std::clamp(to_canopy.dot(-v.R_IB.col(0)) / n, -1.0, 1.0);
      o.pull_angle = std::acos(cosang);
    }
  }
}

void System::Derivatives(double t, const double* x, const DiscreteState& d, double* xdot) const {
  const size_t nb = bodies_.size();
  std::array<BodySample, kMaxBodies> s;
  std::array<Vec3, kMaxBodies> force_I, moment_B;
  std::array<double, kMaxBodies> m_inertial{}, m_gravity{};
  const Mat3 R_IF = env_.planet.FixedToInertial(t);  // once for all bodies
  for (size_t i = 0; i < nb; ++i) {
    const Body& b = bodies_[i];
    force_I[i].setZero();
    moment_B[i].setZero();
    if (!d.active[i]) continue;
    SampleWith(i, t, R_IF, x, d, &s[i], false);
    m_inertial[i] = m_gravity[i] = s[i].mass;
    if (b.kind == BodyKind::kRigid6Dof) {
      force_I[i] = s[i].R_IB * s[i].aero_out.force_B;
      moment_B[i] = s[i].aero_out.moment_B;
      // Flight-software actuator torque (despin rotors), held between ticks.
      if (!d.command_torque_B.empty()) moment_B[i] += d.command_torque_B[i];
    } else {
      // Aerodynamic x axis along the air-relative velocity (see Sample).
      const double v = s[i].v_air_I.norm();
      if (v > 0.0) force_I[i] = s[i].aero_out.force_B.x() * s[i].v_air_I / v;
    }
  }
  // Parachutes: connector or bridle forces, canopy drag, deployment, added mass (DCLDYN eqs.
  // 1–6; Huygens paper §III.A).
  for (size_t p = 0; p < parachutes_.size(); ++p) {
    const decelerator::Parachute& c = parachutes_[p];
    double* fs = xdot + chute_offsets_[p];
    fs[0] = fs[1] = fs[2] = 0.0;
    const auto phase = d.chutes[p].phase;
    if (phase == decelerator::ParachutePhase::kStowed) continue;
    // A released canopy no longer simulated acts on nothing.
    if (phase == decelerator::ParachutePhase::kReleased && !d.active[c.body]) continue;
    ParachuteSample ps;
    SampleParachute(p, t, x, d, d.active[c.vehicle] ? &s[c.vehicle] : nullptr,
                    d.active[c.body] ? &s[c.body] : nullptr, &ps);
    if (d.active[c.body]) {
      // The canopy body's own aerodynamics grow with the inflation (multi-body model).
      // (Only the multi-body canopy flies on its own aerodynamics; the two-body parachute's
      // drag is its drag area's, inside force_on_parachute_I.)
      const double scale =
          c.model == decelerator::ParachuteModel::kMultiBody ? ps.inflation_scale : 0.0;
      force_I[c.body] = scale * force_I[c.body] + ps.force_on_parachute_I;
      moment_B[c.body] = scale * moment_B[c.body] + ps.moment_on_canopy_B;
    }
    if (phase == decelerator::ParachutePhase::kReleased) continue;
    force_I[c.vehicle] += ps.force_on_vehicle_I;
    moment_B[c.vehicle] += ps.moment_on_vehicle_B;
    if (phase == decelerator::ParachutePhase::kDeploying) {
      fs[0] = ps.deploy_rate;
    } else {
      const double* xs = x + chute_offsets_[p];
      if (c.model == decelerator::ParachuteModel::kTwoBody) {
        fs[1] = c.connector.MaxRate(ps.elongation, ps.separation_rate, xs[1]);
      }
      fs[2] = ps.airspeed;
      // DCLDYN eq. 5: (m_p + m_A)·V̇_p + V_p·ṁ_A = ...; gravity acts on m_p only.
      m_inertial[c.body] += ps.included_mass + ps.apparent_mass;
      force_I[c.body] -= ps.added_mass_rate * s[c.body].v_air_I;
    }
  }
  for (size_t i = 0; i < nb; ++i) {
    const Body& b = bodies_[i];
    const size_t o = offsets_[i];
    double* f = xdot + o;
    if (!d.active[i]) {
      for (size_t k = 0; k < b.state_size(); ++k) f[k] = 0.0;
      continue;
    }
    Vec3 acc = s[i].gravity_I * (m_gravity[i] / m_inertial[i]) + force_I[i] / m_inertial[i];
    if (planar_.enabled) acc -= acc.dot(planar_.normal_I) * planar_.normal_I;
    for (int k = 0; k < 3; ++k) {
      f[slot::kPosition + k] = s[i].v_I[k];
      f[slot::kVelocity + k] = acc[k];
    }
    if (b.kind == BodyKind::kRigid6Dof) {
      const MassProperties& mp = d.mass[i];
      const Vec3& w = s[i].w_IB_B;
      // Euler's equations with the full inertia tensor (constant between events).
      Vec3 wdot;
      if (planar_.enabled) {
        // Rotation about the plane normal only: I_nn·ω̇ = M·n (w ∥ n, so w × I·w has no n part).
        const Vec3 n_B = s[i].R_IB.transpose() * planar_.normal_I;
        wdot = (moment_B[i].dot(n_B) / n_B.dot(mp.inertia * n_B)) * n_B;
      } else {
        wdot = mp.inertia_inv * (moment_B[i] - w.cross(mp.inertia * w));
      }
      QuatDerivative(x + o + slot::kQuaternion, w, f + slot::kQuaternion);
      for (int k = 0; k < 3; ++k) f[slot::kRate + k] = wdot[k];
    }
  }
}

bool System::StiffDerivatives(double t, const double* x, const DiscreteState& d,
                              double* xdot) const {
  (void)t;
  if (planar_.enabled) return false;
  std::fill(xdot, xdot + state_size_, 0.0);
  const size_t nb = bodies_.size();
  // Kinematics only: no environment, aerodynamics or gravity.
  std::array<Motion, kMaxBodies> s;
  std::array<Vec3, kMaxBodies> force_I, moment_B;
  for (size_t i = 0; i < nb; ++i) {
    force_I[i].setZero();
    moment_B[i].setZero();
    if (d.active[i]) s[i] = MotionOf(bodies_[i], x + offsets_[i]);
  }
  for (size_t p = 0; p < parachutes_.size(); ++p) {
    const decelerator::Parachute& c = parachutes_[p];
    if (!ConnectorAttached(c, d.chutes[p], d)) continue;
    const bool rigid_vehicle = bodies_[c.vehicle].kind == BodyKind::kRigid6Dof;
    const Motion& v = s[c.vehicle];
    const Motion& b = s[c.body];
    if (c.model == decelerator::ParachuteModel::kMultiBody) {
      const BridleLoads bl = EvaluateBridle(c, rigid_vehicle, v, b, nullptr);
      force_I[c.body] += bl.on_canopy_I;
      moment_B[c.body] += bl.moment_on_canopy_B;
      force_I[c.vehicle] += bl.on_vehicle_I;
      moment_B[c.vehicle] += bl.moment_on_vehicle_B;
    } else if (c.model == decelerator::ParachuteModel::kTwoBody) {
      // The riser of SampleParachute's two-body branch, without the canopy's drag and lift.
      Vec3 u;
      double f = 0.0;
      if (!RiserTension(c, AttachmentOf(c, rigid_vehicle, v), b, x[chute_offsets_[p] + 1], &u,
                        &f)) {
        continue;
      }
      force_I[c.body] += f * u;
      force_I[c.vehicle] -= f * u;
      if (rigid_vehicle) {
        moment_B[c.vehicle] += c.attach_B.cross(Vec3(v.R_IB.transpose() * (-f * u)));
      }
    }
  }
  for (size_t i = 0; i < nb; ++i) {
    if (!d.active[i]) continue;
    double* f = xdot + offsets_[i];
    const Vec3 acc = force_I[i] / BodyMass(i, x, d);
    for (int k = 0; k < 3; ++k) {
      f[slot::kPosition + k] = s[i].v_I[k];
      f[slot::kVelocity + k] = acc[k];
    }
    if (bodies_[i].kind == BodyKind::kRigid6Dof) {
      QuatDerivative(x + offsets_[i] + slot::kQuaternion, s[i].w_IB_B, f + slot::kQuaternion);
      const Vec3 wdot = d.mass[i].inertia_inv * moment_B[i];
      for (int k = 0; k < 3; ++k) f[slot::kRate + k] = wdot[k];
    }
  }
  return true;
}

namespace {

using Mat34 = Eigen::Matrix<double, 3, 4>;
using Mat3x13 = Eigen::Matrix<double, 3, 13>;

Mat3 Skew(const Vec3& a) {
  Mat3 s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

// ∂(R(q̂)·a)/∂q (columns w, x, y, z) for a scalar-first quaternion q normalised on the fly
// (DcmFromQuatArray), or of R(q̂)ᵀ·a if `transpose`. With v the vector part and s = ±1,
// N(q) = (w² − |v|²)·a + 2(v·a)·v + 2s·w·(v × a) = |q|²·R(q̂)·a (s = −1: R(q̂)ᵀ·a), so
// ∂(N/|q|²)/∂q = (∂N/∂q − 2·R(q̂)a·qᵀ)/|q|².
Mat34 RotationDerivative(const double* q, const Vec3& a, bool transpose) {
  const double w = q[0];
  const Vec3 v(q[1], q[2], q[3]);
  const double s = transpose ? -1.0 : 1.0;
  const double n2 = w * w + v.squaredNorm();
  const Vec3 vxa = v.cross(a);
  const Vec3 ra = ((w * w - v.squaredNorm()) * a + 2.0 * v.dot(a) * v + 2.0 * s * w * vxa) / n2;
  Mat34 dn;
  dn.col(0) = 2.0 * w * a + 2.0 * s * vxa;
  dn.rightCols<3>() = -2.0 * a * v.transpose() + 2.0 * v * a.transpose() +
                      2.0 * v.dot(a) * Mat3::Identity() - 2.0 * s * w * Skew(a);
  const Eigen::Matrix<double, 1, 4> qt(w, v.x(), v.y(), v.z());
  return (dn - 2.0 * ra * qt) / n2;
}

}  // namespace

bool System::StiffJacobian(double t, const double* x, const DiscreteState& d, const int* compact,
                           size_t k, double* J) const {
  (void)t;
  using decelerator::ParachuteModel;
  if (planar_.enabled) return false;
  auto attached = [&](size_t p) { return ConnectorAttached(parachutes_[p], d.chutes[p], d); };
  for (size_t p = 0; p < parachutes_.size(); ++p) {
    const decelerator::Parachute& c = parachutes_[p];
    if (!attached(p)) continue;
    if (c.model == ParachuteModel::kTwoBody) return false;
    if (c.model == ParachuteModel::kMultiBody && !c.swivel && c.swivel_damping > 0.0) {
      return false;
    }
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
  // Bridle legs (EvaluateBridle): F_i = f_i·u_i on the vehicle at its point r_i, −F_i on the
  // canopy at the confluence point ℓ = (line length, 0, 0). With dl = C − P_i, w = Ċ − Ṗ_i,
  // e = |dl| − L0, ė = u·w and P = I − u·uᵀ:
  //   ∂F_i = [u·(f_e·uᵀ + f_ė·wᵀP/|dl|) + f·P/|dl|]·∂dl + f_ė·u·uᵀ·∂w,
  // with dl and w through the states of both bodies (positions, velocities, attitudes, rates).
  for (size_t p = 0; p < parachutes_.size(); ++p) {
    const decelerator::Parachute& c = parachutes_[p];
    if (!attached(p) || c.model != ParachuteModel::kMultiBody) continue;
    const bool rigid_vehicle = bodies_[c.vehicle].kind == BodyKind::kRigid6Dof;
    const size_t ov = offsets_[c.vehicle], oc = offsets_[c.body];
    const Motion v = MotionOf(bodies_[c.vehicle], x + ov);
    const Motion b = MotionOf(bodies_[c.body], x + oc);
    const double* qv = x + ov + slot::kQuaternion;
    const double* qc = x + oc + slot::kQuaternion;
    const Vec3 ell(c.line_length, 0.0, 0.0);
    const Confluence cf = ConfluenceOf(c, b);
    const Mat34 d_conf_q = RotationDerivative(qc, ell, false);
    const Mat34 d_vconf_q = RotationDerivative(qc, b.w_IB_B.cross(ell), false);
    const Mat3 d_vconf_w = -b.R_IB * Skew(ell);
    // ∂(ΣF)/∂(canopy states), ∂(ΣF)/∂(vehicle states), ∂(vehicle moment)/∂(each).
    Mat3x13 f_c = Mat3x13::Zero(), f_v = Mat3x13::Zero();
    Mat3x13 mv_c = Mat3x13::Zero(), mv_v = Mat3x13::Zero();
    Vec3 total = Vec3::Zero();
    for (size_t i = 0; i < c.legs.size(); ++i) {
      const Vec3& r_i = c.legs[i].vehicle_point_B;
      const Leg leg = LegOf(c, i, rigid_vehicle, v, cf);
      if (!(leg.len > 0.0)) continue;
      const Vec3& u = leg.u;
      const Vec3& wr = leg.w;
      const double len = leg.len, e = leg.e, e_rate = leg.e_rate;
      const double f = c.leg_law.Force(e, e_rate, e);
      // The law's slopes by forward difference (one-sided at slack, as a quotient is).
      const double de = 1e-9 * std::max(1.0, std::abs(e));
      const double dr = 1e-9 * std::max(1.0, std::abs(e_rate));
      const double f_e = (c.leg_law.Force(e + de, e_rate, e + de) - f) / de;
      const double f_r = (c.leg_law.Force(e, e_rate + dr, e) - f) / dr;
      const Mat3 proj = Mat3::Identity() - u * u.transpose();
      const Mat3 a = u * (f_e * u.transpose() + f_r * wr.transpose() * proj / len) + f * proj / len;
      const Mat3 bw = f_r * u * u.transpose();
      Mat3x13 g_c = Mat3x13::Zero(), g_v = Mat3x13::Zero();  // ∂F_i
      g_c.block<3, 3>(0, slot::kPosition) = a;
      g_c.block<3, 3>(0, slot::kVelocity) = bw;
      g_c.block<3, 4>(0, slot::kQuaternion) = a * d_conf_q + bw * d_vconf_q;
      g_c.block<3, 3>(0, slot::kRate) = bw * d_vconf_w;
      g_v.block<3, 3>(0, slot::kPosition) = -a;
      g_v.block<3, 3>(0, slot::kVelocity) = -bw;
      const Vec3 fi = f * u;
      total += fi;
      if (rigid_vehicle) {
        g_v.block<3, 4>(0, slot::kQuaternion) =
            -a * RotationDerivative(qv, r_i, false) -
            bw * RotationDerivative(qv, v.w_IB_B.cross(r_i), false);
        g_v.block<3, 3>(0, slot::kRate) = bw * v.R_IB * Skew(r_i);
        // Vehicle moment r_i × (R_vᵀ·F_i).
        const Mat3 lever = Skew(r_i) * v.R_IB.transpose();
        mv_c += lever * g_c;
        mv_v += lever * g_v;
        mv_v.block<3, 4>(0, slot::kQuaternion) += Skew(r_i) * RotationDerivative(qv, fi, true);
      }
      f_c += g_c;
      f_v += g_v;
    }
    // Canopy moment −ℓ × (R_cᵀ·ΣF).
    const Mat3 lever_c = -Skew(ell) * b.R_IB.transpose();
    Mat3x13 mc_c = lever_c * f_c, mc_v = lever_c * f_v;
    mc_c.block<3, 4>(0, slot::kQuaternion) += -Skew(ell) * RotationDerivative(qc, total, true);
    const double m_v = BodyMass(c.vehicle, x, d), m_c = BodyMass(c.body, x, d);
    const Mat3& iv = d.mass[c.vehicle].inertia_inv;
    const Mat3& ic = d.mass[c.body].inertia_inv;
    const Mat3x13 wv_c = iv * mv_c, wv_v = iv * mv_v, wc_c = ic * mc_c, wc_v = ic * mc_v;
    // Into J: the rows of both bodies' velocities and rates, the columns of their states.
    const size_t nv = bodies_[c.vehicle].state_size(), nc = bodies_[c.body].state_size();
    auto write = [&](size_t col_full, size_t col, const Mat3x13& fv, const Mat3x13& wc,
                     const Mat3x13& wv) {
      const int cc = compact[col_full];
      if (cc < 0) return;
      double* jc = J + static_cast<size_t>(cc) * k;
      for (size_t r = 0; r < 3; ++r) {
        const int rows[4] = {compact[ov + slot::kVelocity + r], compact[oc + slot::kVelocity + r],
                             compact[oc + slot::kRate + r],
                             rigid_vehicle ? compact[ov + slot::kRate + r] : -1};
        const double values[4] = {fv(r, col) / m_v, -fv(r, col) / m_c, wc(r, col), wv(r, col)};
        for (int e = 0; e < 4; ++e) {
          if (rows[e] >= 0) jc[rows[e]] += values[e];
        }
      }
    };
    for (size_t col = 0; col < nc; ++col) write(oc + col, col, f_c, wc_c, wv_c);
    for (size_t col = 0; col < nv; ++col) write(ov + col, col, f_v, wc_v, wv_v);
  }
  return true;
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
  return StateKind::kPosition;  // the parachutes' lengths
}

double System::ConnectorTension(size_t p, double t, const double* x, const DiscreteState& d) const {
  const decelerator::Parachute& c = parachutes_[p];
  if (d.chutes[p].phase == decelerator::ParachutePhase::kInflating &&
      c.model != decelerator::ParachuteModel::kSimple) {
    // The connector alone, from the two bodies' states: what SampleParachute computes for
    // `tension` in these branches, without the environment, aerodynamics and body samples.
    const bool rigid_vehicle = bodies_[c.vehicle].kind == BodyKind::kRigid6Dof;
    const Motion v = MotionOf(bodies_[c.vehicle], x + offsets_[c.vehicle]);
    const Motion b = MotionOf(bodies_[c.body], x + offsets_[c.body]);
    if (c.model == decelerator::ParachuteModel::kMultiBody) {
      ParachuteSample o;
      EvaluateBridle(c, rigid_vehicle, v, b, &o);
      return o.tension;
    }
    Vec3 u;
    double tension = 0.0;
    if (RiserTension(c, AttachmentOf(c, rigid_vehicle, v), b, x[chute_offsets_[p] + 1], &u,
                     &tension)) {
      return tension;
    }
  }
  ParachuteSample ps;
  SampleParachute(p, t, x, d, &ps);
  return ps.tension;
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

namespace {
void SetVelocity(double* xb, const Vec3& v) {
  for (int k = 0; k < 3; ++k) xb[slot::kVelocity + k] = v[k];
}
Vec3 Velocity(const double* xb) {
  return Vec3(xb[slot::kVelocity], xb[slot::kVelocity + 1], xb[slot::kVelocity + 2]);
}
}  // namespace

void System::DeployParachute(size_t p, double t, double* x, DiscreteState& d) const {
  const decelerator::Parachute& c = parachutes_[p];
  decelerator::ParachuteMode& mode = d.chutes[p];
  if (mode.phase != decelerator::ParachutePhase::kStowed) return;
  BodySample v;
  Sample(c.vehicle, t, x, d, &v);
  const Attachment att =
      AttachmentOf(c, bodies_[c.vehicle].kind == BodyKind::kRigid6Dof, MotionOf(v));
  const Vec3 dir_I = DeploymentDirection(c, v);
  // The pack leaves the vehicle; ejection conserves momentum (the vehicle recoils).
  TransferPack(c, d);
  d.active[c.body] = 1;
  double* xv = x + offsets_[c.vehicle];
  double* xc = x + offsets_[c.body];
  for (int k = 0; k < 3; ++k) xc[slot::kPosition + k] = att.p_I[k];
  SetVelocity(xc, att.v_I + c.deployment.ejection_speed * dir_I);
  SetVelocity(xv, Velocity(xv) - (c.pack_mass / d.mass[c.vehicle].mass) *
                                     c.deployment.ejection_speed * dir_I);
  double* xs = x + chute_offsets_[p];
  xs[0] = xs[1] = xs[2] = 0.0;
  mode.phase = decelerator::ParachutePhase::kDeploying;
  mode.deploy_time = t;
}

double System::LineStretch(size_t p, double t, double* x, DiscreteState& d) const {
  const decelerator::Parachute& c = parachutes_[p];
  decelerator::ParachuteMode& mode = d.chutes[p];
  if (mode.phase != decelerator::ParachutePhase::kDeploying) return 0.0;
  double* xs = x + chute_offsets_[p];
  xs[0] = c.line_length;
  xs[1] = 0.0;
  xs[2] = 0.0;
  mode.phase = decelerator::ParachutePhase::kInflating;
  mode.line_stretch_time = t;
  // Snatch: fraction f of the canopy mass meets the vehicle inelastically (DCLDYN §I).
  double* xv = x + offsets_[c.vehicle];
  double* xc = x + offsets_[c.body];
  const double mv = BodyMass(c.vehicle, x, d);
  const double mc = BodyMass(c.body, x, d);
  const double ms = c.snatch_fraction * mc;
  const Vec3 vv = Velocity(xv), vc = Velocity(xc);
  const Vec3 common = (mv * vv + ms * vc) / (mv + ms);
  const double e0 = 0.5 * mv * vv.squaredNorm() + 0.5 * mc * vc.squaredNorm();
  SetVelocity(xv, common);
  const Vec3 vc_new = (1.0 - c.snatch_fraction) * vc + c.snatch_fraction * common;
  SetVelocity(xc, vc_new);
  const double e1 = 0.5 * mv * common.squaredNorm() + 0.5 * mc * vc_new.squaredNorm();
  mode.snatch_energy = e0 - e1;
  BodySample v;
  Sample(c.vehicle, t, x, d, &v);
  mode.line_stretch_speed = v.aero_in.speed;
  mode.line_stretch_altitude = v.geodetic.altitude;
  if (c.model == decelerator::ParachuteModel::kMultiBody &&
      bodies_[c.body].kind == BodyKind::kRigid6Dof) {
    // The canopy body starts from the bag's state, its x axis along the line to the vehicle's
    // confluence point (so the legs start at their rest lengths) and spinning with the vehicle.
    const Vec3 p_bag(xc[slot::kPosition], xc[slot::kPosition + 1], xc[slot::kPosition + 2]);
    const Vec3 x_axis = (v.p_I + v.R_IB * c.attach_B - p_bag).normalized();
    StartCanopyAttitude(x_axis, v.R_IB, v.R_IB * v.w_IB_B, xc);
  }
  if (c.model == decelerator::ParachuteModel::kSimple) {
    // Simple model: the canopy has no body of its own; its mass joins the vehicle.
    // (BodyMass counts it with the vehicle from now on, so the vehicle's own mass, which
    // events may set, stays the same in both models.)
    const double m_canopy = BodyMass(c.body, x, d);
    const double m_vehicle = BodyMass(c.vehicle, x, d);
    const Vec3 merged = (m_vehicle * Velocity(xv) + m_canopy * Velocity(xc)) / (m_vehicle + m_canopy);
    SetVelocity(xv, merged);
    d.active[c.body] = 0;
  }
  StartStage(p, 0, t, x, d);
  return e0 - e1;
}

void System::StartStage(size_t p, int k, double t, const double* x, DiscreteState& d) const {
  const decelerator::Parachute& c = parachutes_[p];
  decelerator::ParachuteMode& mode = d.chutes[p];
  if (k >= static_cast<int>(c.stages.size())) return;
  double cds_now = c.deployment.pack_drag_area;
  BodySample v;
  Sample(c.vehicle, t, x, d, &v);
  if (k > 0) {
    // The drag area the canopy has reached in the current stage (before the Mach factor).
    const decelerator::Stage& cur = c.stages[static_cast<size_t>(mode.stage)];
    BodySample b;
    Sample(c.body, t, x, d, &b);
    cds_now = decelerator::EvaluateInflation(cur.inflation, t - mode.stage_start,
                                             x[chute_offsets_[p] + 2] - mode.stage_distance_start,
                                             mode.stage_cds_start, cur.drag_area,
                                             mode.stage_fill_time, c.diameter, b.aero_in.speed)
                  .drag_area;
  }
  // Fill time t_f = n·D0/V with V the vehicle's airspeed when the stage starts.
  BeginStage(c, k, t, cds_now, v.aero_in.speed, x[chute_offsets_[p] + 2], mode);
}

void System::ReleaseParachute(size_t p, double t, const double* x, DiscreteState& d) const {
  const decelerator::Parachute& c = parachutes_[p];
  decelerator::ParachuteMode& mode = d.chutes[p];
  (void)t;
  if (mode.phase == decelerator::ParachutePhase::kStowed) {
    // Released before deployment: the pack simply goes (a jettison).
    d.mass[c.vehicle].mass -= c.pack_mass;
    mode.phase = decelerator::ParachutePhase::kReleased;
    return;
  }
  // The paid-out lines leave with the canopy: once released, BodyMass no longer moves their
  // mass to the vehicle, and the parachute body carries its whole pack mass again.
  (void)x;
  mode.phase = decelerator::ParachutePhase::kReleased;
  if (!c.track_after_release) d.active[c.body] = 0;  // it drifts away, no longer simulated
}

void System::PlaceDeployedParachutes(double t, double* x) const {
  const DiscreteState d = InitialDiscreteState(0);
  for (size_t p = 0; p < parachutes_.size(); ++p) {
    const decelerator::Parachute& c = parachutes_[p];
    if (!c.deployed_at_start || c.stages.empty()) continue;
    BodySample v;
    Sample(c.vehicle, t, x, d, &v);
    const bool rigid_vehicle = bodies_[c.vehicle].kind == BodyKind::kRigid6Dof;
    // The attachment (two-body riser) or nominal confluence point, as in SampleParachute, and
    // the vehicle's inertial rate (the canopy turns with it).
    const Vec3 r_att = rigid_vehicle ? Vec3(v.R_IB * c.attach_B) : Vec3::Zero();
    const Vec3 w_I = rigid_vehicle ? Vec3(v.R_IB * v.w_IB_B) : Vec3::Zero();
    const Vec3 p_att = v.p_I + r_att;
    const Vec3 v_att = v.v_I + w_I.cross(r_att);
    // The canopy trails the attachment point upstream, at the line length: towards the
    // vehicle is along the air-relative velocity of that point (with no airspeed: the
    // vehicle's +x axis, a rigid vehicle's aft being −x; a point mass's: down).
    const Vec3 v_air = v.v_air_I + w_I.cross(r_att);
    Vec3 u = v.gravity_I.norm() > 0.0 ? Vec3(v.gravity_I.normalized()) : Vec3(Vec3::UnitZ());
    if (v_air.norm() > 0.0) {
      u = v_air.normalized();
    } else if (rigid_vehicle) {
      u = v.R_IB.col(0);
    }
    const double len = c.model == decelerator::ParachuteModel::kSimple ? 0.0 : c.line_length;
    const Vec3 p_c = p_att - len * u;
    // Moving rigidly with the vehicle: the lines start at their rest length, not stretching.
    const Vec3 v_c = v_att + w_I.cross(p_c - p_att);
    double* xc = x + offsets_[c.body];
    for (int k = 0; k < 3; ++k) {
      xc[slot::kPosition + k] = p_c[k];
      xc[slot::kVelocity + k] = v_c[k];
    }
    if (bodies_[c.body].kind == BodyKind::kRigid6Dof) {
      // Canopy axes as at LineStretch: x from the canopy towards the vehicle.
      StartCanopyAttitude(u, v.R_IB, w_I, xc);
    }
    double* xs = x + chute_offsets_[p];
    xs[0] = c.line_length;  // paid out: BodyMass moves the lines' mass to the vehicle
    xs[1] = 0.0;
    xs[2] = 0.0;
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
