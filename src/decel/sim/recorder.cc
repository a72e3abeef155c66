#include "decel/sim/recorder.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace decel::sim {
namespace {
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
}

const std::vector<std::string>& BodyQuantityNames() {
  static const std::vector<std::string> kNames = {
      "altitude_m",
      "latitude_deg",
      "longitude_deg",
      "v_north_m_s",
      "v_east_m_s",
      "v_down_m_s",
      "speed_m_s",
      "roll_deg",
      "pitch_deg",
      "yaw_deg",
      "p_deg_s",
      "q_deg_s",
      "r_deg_s",
      "mach",
      "qbar_Pa",
      "density_kg_m3",
      "pressure_Pa",
      "temperature_K",
      "speed_of_sound_m_s",
      "gravity_m_s2",
      "airspeed_m_s",
      "alpha_deg",
      "beta_deg",
      "aero_force_x_N",
      "aero_force_y_N",
      "aero_force_z_N",
      "mass_kg",
      "flight_path_angle_deg",
      "nadir_deg",
      "sensed_accel_m_s2",
      "sensed_accel_x_m_s2",
      "alpha_total_deg",
      "heat_rate_W_m2",
      "north_m",
      "east_m",
      "downrange_m",
      "crossrange_m",
      "force_north_N",
      "force_east_N",
      "force_down_N",
      "parachute_force_north_N",
      "parachute_force_east_N",
      "parachute_force_down_N",
  };
  return kNames;
}

LocalFrame LocalFrame::Of(const Model& model) {
  LocalFrame f;
  const dynamics::System& sys = model.system;
  if (sys.body_count() == 0) return f;
  const env::Planet& planet = sys.environment().planet;
  const dynamics::DiscreteState d =
      sys.InitialDiscreteState(model.events.size(), model.despin.size());
  dynamics::BodySample s;
  sys.Sample(0, model.start_time, model.initial_state.data(), d, &s);
  const double lat = model.output.origin_given ? model.output.origin_latitude : s.geodetic.latitude;
  const double lon =
      model.output.origin_given ? model.output.origin_longitude : s.geodetic.longitude;
  f.origin_F = planet.GeodeticToFixed(env::Geodetic{lat, lon, 0.0});
  f.R_FN = planet.NedToFixed(lat, lon);
  // The initial heading: of the first body's planet-relative horizontal velocity, else of a
  // rigid body's x axis, else north.
  if (std::hypot(s.v_N.x(), s.v_N.y()) > 0.0) {
    f.heading = std::atan2(s.v_N.y(), s.v_N.x());
  } else if (sys.body(0).kind == dynamics::BodyKind::kRigid6Dof) {
    f.heading = s.euler.yaw;
  }
  f.cos_heading = std::cos(f.heading);
  f.sin_heading = std::sin(f.heading);
  f.valid = true;
  return f;
}

void BodyQuantities(const dynamics::System& sys, size_t body, double t, const double* x,
                    const dynamics::DiscreteState& d, double* o, dynamics::BodySample* sample,
                    const double* xdot, const LocalFrame* frame) {
  dynamics::BodySample local;
  dynamics::BodySample& s = sample ? *sample : local;
  sys.Sample(body, t, x, d, &s);
  SampleQuantities(sys, body, t, s, d, o, xdot, frame);
}

void SampleQuantities(const dynamics::System& sys, size_t body, double t,
                      const dynamics::BodySample& s, const dynamics::DiscreteState& d, double* o,
                      const double* xdot, const LocalFrame* frame) {
  const bool rigid = sys.body(body).kind == dynamics::BodyKind::kRigid6Dof;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  size_t k = 0;
  o[k++] = s.geodetic.altitude;
  o[k++] = s.geodetic.latitude * kRadToDeg;
  o[k++] = s.geodetic.longitude * kRadToDeg;
  o[k++] = s.v_N.x();
  o[k++] = s.v_N.y();
  o[k++] = s.v_N.z();
  o[k++] = s.v_N.norm();
  o[k++] = rigid ? s.euler.roll * kRadToDeg : nan;
  o[k++] = rigid ? s.euler.pitch * kRadToDeg : nan;
  o[k++] = rigid ? s.euler.yaw * kRadToDeg : nan;
  o[k++] = rigid ? s.w_IB_B.x() * kRadToDeg : nan;
  o[k++] = rigid ? s.w_IB_B.y() * kRadToDeg : nan;
  o[k++] = rigid ? s.w_IB_B.z() * kRadToDeg : nan;
  o[k++] = s.aero_in.mach;
  o[k++] = s.aero_in.qbar;
  o[k++] = s.air.density;
  o[k++] = s.air.pressure;
  o[k++] = s.air.temperature;
  o[k++] = s.air.speed_of_sound;
  o[k++] = s.gravity_I.norm();
  o[k++] = s.aero_in.speed;
  o[k++] = rigid ? s.aero_in.alpha * kRadToDeg : nan;
  o[k++] = rigid ? s.aero_in.beta * kRadToDeg : nan;
  if (rigid) {
    o[k++] = s.aero_out.force_B.x();
    o[k++] = s.aero_out.force_B.y();
    o[k++] = s.aero_out.force_B.z();
  } else {
    // Point mass: the aerodynamic x axis is the air-relative velocity.
    o[k++] = s.aero_out.force_B.x();
    o[k++] = 0.0;
    o[k++] = 0.0;
  }
  o[k++] = s.mass;
  const double vh = std::hypot(s.v_N.x(), s.v_N.y());
  o[k++] = (vh > 0.0 || s.v_N.z() != 0.0) ? std::atan2(-s.v_N.z(), vh) * kRadToDeg : 0.0;
  // Nadir angle: the body x axis from the local down direction.
  if (rigid) {
    const Vec3 x_N = DcmFromEuler321(s.euler).col(0);
    o[k++] = std::acos(std::clamp(x_N.z(), -1.0, 1.0)) * kRadToDeg;
  } else {
    o[k++] = nan;
  }
  // Sensed (specific) acceleration: what an accelerometer at the CG reads, v̇ − g.
  if (xdot) {
    const double* f = xdot + sys.offset(body) + dynamics::slot::kVelocity;
    const Vec3 a_I = Vec3(f[0], f[1], f[2]) - s.gravity_I;
    o[k++] = a_I.norm();
    o[k++] = rigid ? (s.R_IB.transpose() * a_I).x() : nan;
  } else {
    o[k++] = nan;
    o[k++] = nan;
  }
  o[k++] = rigid ? s.aero_in.alpha_total * kRadToDeg : nan;
  // Stagnation heat rate, convective + radiative with margins (aero/sutton_graves.h), NaN for
  // a body without heating.
  const auto& heating = sys.body(body).heating;
  o[k++] = heating.enabled()
               ? aero::StagnationHeatRates(heating, s.air.density, s.aero_in.speed).total
               : nan;
  // Local position: components of p_F − origin in the origin's NED frame (its tangent plane;
  // on a flat planet the planet-fixed north and east themselves), and along and across the
  // initial heading (crossrange positive to the right).
  if (frame && frame->valid) {
    const Vec3 r_N = frame->R_FN.transpose() * (s.p_F - frame->origin_F);
    const double c = frame->cos_heading, sn = frame->sin_heading;
    o[k++] = r_N.x();
    o[k++] = r_N.y();
    o[k++] = c * r_N.x() + sn * r_N.y();
    o[k++] = -sn * r_N.x() + c * r_N.y();
  } else {
    for (int j = 0; j < 4; ++j) o[k++] = nan;
  }
  // Forces in NED, from the derivative just evaluated (the loads every element added, the
  // body's aerodynamics among them): the total external force with gravity on the body's own
  // mass, and the part the other elements apply (its parachutes' risers, bridles and drag).
  if (xdot) {
    const auto& w = d.work;
    const env::Planet& planet = sys.environment().planet;
    const Mat3 R_IN =
        planet.shape == env::PlanetShape::kFlat
            ? Mat3::Identity()
            : Mat3(planet.FixedToInertial(t) * planet.NedToFixedAt(s.p_F, s.geodetic));
    const Vec3 loads_I = w.force_I[body];
    Vec3 aero_I = s.R_IB * s.aero_out.force_B;
    if (!rigid) {
      const double va = s.v_air_I.norm();
      aero_I = va > 0.0 ? Vec3(s.aero_out.force_B.x() * s.v_air_I / va) : Vec3::Zero();
    }
    const Vec3 total_N = R_IN.transpose() * (loads_I + w.gravity_mass[body] * s.gravity_I);
    const Vec3 chute_N = R_IN.transpose() * (loads_I - aero_I);
    for (int j = 0; j < 3; ++j) o[k++] = total_N[j];
    for (int j = 0; j < 3; ++j) o[k++] = chute_N[j];
  } else {
    for (int j = 0; j < 6; ++j) o[k++] = nan;
  }
}

std::vector<size_t> WrittenQuantities(const dynamics::Body& b) {
  // Attitude, rates, incidence and body-axis quantities do not exist for a point mass; the
  // heat rate only for a body with heating.
  static const std::vector<std::string> kRigidOnly = {
      "roll_deg",        "pitch_deg",      "yaw_deg",       "p_deg_s",   "q_deg_s",
      "r_deg_s",         "alpha_deg",      "beta_deg",      "nadir_deg", "sensed_accel_x_m_s2",
      "alpha_total_deg", "aero_force_y_N", "aero_force_z_N"};
  const auto& names = BodyQuantityNames();
  std::vector<size_t> keep;
  for (size_t i = 0; i < names.size(); ++i) {
    const bool rigid_only =
        std::find(kRigidOnly.begin(), kRigidOnly.end(), names[i]) != kRigidOnly.end();
    if (rigid_only && b.kind != dynamics::BodyKind::kRigid6Dof) continue;
    if (names[i] == "heat_rate_W_m2" && !b.heating.enabled()) continue;
    keep.push_back(i);
  }
  return keep;
}

Recorder::Recorder(const Model& model) : model_(model) {
  columns_.push_back("time_s");
  for (const auto& b : model.system.bodies()) {
    const size_t i = written_.size();
    bool never = false;
    for (const auto& e : model.system.elements()) never = never || e->BodyNeverActive(i);
    written_.push_back(never ? std::vector<size_t>{} : WrittenQuantities(b));
    for (size_t q : written_.back()) columns_.push_back(b.name + "." + BodyQuantityNames()[q]);
  }
  for (const auto& e : model.system.elements()) {
    const size_t before = columns_.size();
    e->AppendColumns(&columns_);
    element_columns_.push_back(columns_.size() - before);
  }
  // Flight-software controllers: on/off, commanded torque, switch-ons so far.
  for (const auto& c : model.despin) {
    for (const char* q : {".on", ".torque_N_m", ".activations"}) {
      columns_.push_back(c.settings().name + q);
    }
  }
  xdot_.assign(model.system.state_size(), 0.0);
  row_.assign(columns_.size(), 0.0);
  quantities_.assign(BodyQuantityNames().size(), 0.0);
  frame_ = LocalFrame::Of(model);
  range_.resize(model.system.body_count());
}

const std::vector<double>& Recorder::Fill(double t, const double* x,
                                          const dynamics::DiscreteState& d) {
  row_[0] = t;
  // The derivative samples every active body (without its Euler angles, and on a sphere or an
  // ellipsoid its latitude and longitude); the row completes that sample instead of sampling
  // again.
  model_.system.Derivatives(t, x, d, xdot_.data());
  dynamics::BodySample& s = sample_;
  double* o = row_.data() + 1;
  for (size_t b = 0; b < model_.system.body_count(); ++b) {
    const std::vector<size_t>& written = written_[b];
    if (!d.active[b]) {
      for (size_t k = 0; k < written.size(); ++k) *o++ = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    s = d.work.samples[b];
    model_.system.CompleteSample(b, t, &s);
    SampleQuantities(model_.system, b, t, s, d, quantities_.data(), xdot_.data(), &frame_);
    for (size_t q : written) *o++ = quantities_[q];
    range_[b].atmosphere += s.atmosphere_out_of_range;
    range_[b].wind += s.wind_out_of_range;
    range_[b].aero += s.aero_out.out_of_range;
  }
  const auto& elements = model_.system.elements();
  for (size_t e = 0; e < elements.size(); ++e) {
    if (element_columns_[e] == 0) continue;
    elements[e]->Outputs(model_.system, t, x, d, o);
    o += element_columns_[e];
  }
  for (const auto& c : model_.despin) {
    const auto& m = d.spin_control[c.index()];
    *o++ = m.on ? 1.0 : 0.0;
    *o++ = m.torque;
    *o++ = static_cast<double>(m.activations);
  }
  ++rows_;
  return row_;
}

}  // namespace decel::sim
