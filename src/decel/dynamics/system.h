// The assembled system: bodies in one environment (planet, atmosphere, wind), its pure
// derivative function, and the evaluation of every output quantity of a body.
// Equations of motion (docs/dynamics.md), planet-centred inertial frame I:
//   ṗ = v,  v̇ = g_I(p) + R_IB·F_aero_B / m
//   q̇_IB = ½ q_IB ⊗ [0, w_IB_B],  I·ẇ = M_aero_B − w × (I·w)
// Aerodynamics see the air-relative velocity v − ω×p − R_IN·v_wind_N and the body rate
// relative to the planet-fixed frame, w_IB_B − R_BI·ω_IF.
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "decel/decelerator/parachute.h"
#include "decel/dynamics/body.h"
#include "decel/env/atmosphere.h"
#include "decel/env/planet.h"
#include "decel/env/wind.h"

namespace decel::dynamics {

struct Environment {
  env::Planet planet;
  std::shared_ptr<const env::Atmosphere> atmosphere;  ///< never null
  std::shared_ptr<const env::Wind> wind;              ///< never null
};

/// State of one flight-software spin controller (events/despin_controller.h), changed only at
/// its ticks.
struct SpinControlMode {
  bool enabled = false;  ///< the enabling event has fired and a tick has run since
  bool on = false;       ///< torque commanded now
  /// Time the controller last switched off [s]; −∞ while it has never been on.
  double last_off = -std::numeric_limits<double>::infinity();
  int activations = 0;  ///< number of switch-ons so far
  double torque = 0.0;  ///< commanded torque about the body x axis now [N·m]
};

/// What can change at events (discrete state). Sized at set-up; events overwrite values.
struct DiscreteState {
  std::vector<MassProperties> mass;   ///< per body
  std::vector<char> active;           ///< per body: 1 while the body is integrated
  std::vector<double> event_times;    ///< per event definition: time it fired, NaN if not
  std::vector<decelerator::ParachuteMode> chutes;  ///< per parachute
  std::vector<int> aero_config;  ///< per body: -1 its own aerodynamics, k its configuration k
  /// Per body: torque commanded by flight software (actuators), body axes, about the CG [N·m];
  /// held constant between flight-software ticks (zero-order hold).
  std::vector<Vec3> command_torque_B;
  std::vector<SpinControlMode> spin_control;  ///< per spin controller (sim::Model::despin)
};

/// Motion restricted to one inertial plane (DCLDYN's planar 3-DOF: range, altitude, pitch).
struct PlanarConstraint {
  bool enabled = false;
  Vec3 normal_I = Vec3::UnitY();  ///< unit normal of the plane of motion, inertial axes
};

/// A parachute's connector and canopy at one instant (outputs, metrics, witnesses).
struct ParachuteSample {
  double separation = 0.0;       ///< attachment point to parachute [m]
  double separation_rate = 0.0;  ///< m/s
  double elongation = 0.0;       ///< beyond the rest length (deployed length while deploying) [m]
  double tension = 0.0;          ///< N
  bool slack = true;
  double deployed_length = 0.0;  ///< m
  double deploy_rate = 0.0;      ///< m/s
  double parachute_mass = 0.0;   ///< kg (pack while deploying, canopy after)
  double included_mass = 0.0;    ///< kg
  double apparent_mass = 0.0;    ///< kg
  double added_mass_rate = 0.0;  ///< kg/s
  double drag_area = 0.0;        ///< m², including the Mach factor
  double drag = 0.0;             ///< N
  double lift = 0.0;             ///< N (two-body lift, DCLDYN eq. 6)
  double angle_of_attack = 0.0;  ///< α_p: relative wind to riser [rad]
  double airspeed = 0.0;         ///< m/s
  double min_extraction = 0.0;   ///< N, while deploying
  Vec3 force_on_parachute_I = Vec3::Zero();  ///< tension + drag + deployment force [N]
  Vec3 tension_dir_I = Vec3::Zero();         ///< unit vector parachute → attachment
  Vec3 attach_I = Vec3::Zero();              ///< attachment point position [m]
  Vec3 deploy_force_I = Vec3::Zero();        ///< deployment force on the pack [N]
  double momentum_flux_rate = 0.0;           ///< kg/s of material paid out
  // Multi-body model: bridle legs and the canopy's attitude relative to the vehicle.
  size_t leg_count = 0;
  std::array<double, decelerator::kMaxLegs> leg_force{};  ///< N
  std::array<bool, decelerator::kMaxLegs> leg_slack{};
  Vec3 confluence_I = Vec3::Zero();        ///< canopy confluence point [m]
  Vec3 force_on_vehicle_I = Vec3::Zero();  ///< everything the parachute does to the vehicle [N]
  Vec3 moment_on_vehicle_B = Vec3::Zero();  ///< about the vehicle's CG [N·m]
  Vec3 moment_on_canopy_B = Vec3::Zero();   ///< about the canopy's CG, canopy axes [N·m]
  double pull_angle = 0.0;     ///< canopy CG off the vehicle's aft axis (−x) [rad]
  double buoyancy = 0.0;       ///< POST2 apparent-mass force magnitude m_A·g [N]
  double inflation_scale = 1.0;  ///< canopy aerodynamics scale (drag area / full) [-]
};

/// Everything about one body at one instant (outputs, witnesses, diagnostics).
struct BodySample {
  env::Geodetic geodetic;       ///< lat/lon [rad], geometric height [m]
  Vec3 p_I = Vec3::Zero();      ///< [m]
  Vec3 p_F = Vec3::Zero();      ///< [m]
  Vec3 v_I = Vec3::Zero();      ///< inertial velocity [m/s]
  Vec3 v_N = Vec3::Zero();      ///< planet-relative velocity in NED [m/s]
  Vec3 wind_N = Vec3::Zero();   ///< [m/s]
  Vec3 v_air_I = Vec3::Zero();  ///< air-relative velocity in I components [m/s]
  Euler321 euler;               ///< attitude relative to NED [rad] (6-DOF only)
  Vec3 w_IB_B = Vec3::Zero();   ///< inertial body rate [rad/s]
  Mat3 R_IB = Mat3::Identity();
  env::AtmosphereSample air;
  aero::AeroInput aero_in;
  aero::AeroOutput aero_out;
  Vec3 gravity_I = Vec3::Zero();  ///< gravitational acceleration [m/s²]
  double mass = 0.0;
  bool atmosphere_out_of_range = false;
  bool wind_out_of_range = false;
};

/// What a state component is, for absolute tolerances by kind (sim::IntegratorSettings).
enum class StateKind {
  kPosition,  ///< body position, or a parachute's length state (deployed length, elongation,
              ///< travel) [m]
  kVelocity,  ///< [m/s]
  kAttitude,  ///< quaternion component [1]
  kRate,      ///< body rate [rad/s]
};

class System {
 public:
  static constexpr size_t kMaxBodies = 16;
  /// Continuous states of each parachute: deployed length [m], largest connector elongation
  /// [m] (hysteresis), canopy travel since line stretch [m].
  static constexpr size_t kParachuteStates = 3;

  System() = default;
  /// Throws std::invalid_argument for more than kMaxBodies bodies.
  System(Environment env, std::vector<Body> bodies,
         std::vector<decelerator::Parachute> parachutes = {}, PlanarConstraint planar = {});

  size_t state_size() const { return state_size_; }
  size_t body_count() const { return bodies_.size(); }
  size_t offset(size_t body) const { return offsets_[body]; }
  /// True if state component j does not move under d: a component of a body that is inactive
  /// and is not the body of a parachute being deployed or inflated (Derivatives neither moves
  /// it nor reads it), or a parachute state Derivatives gives no rate in its phase (deployed
  /// length after deployment, largest elongation but for an inflating two-body riser, travel
  /// but while inflating; all three while stowed or released). Such a state keeps its value, so
  /// an implicit integrator may hold it out of its Newton system.
  bool StateInert(size_t j, const DiscreteState& d) const;
  /// The kind of state component j.
  StateKind state_kind(size_t j) const;
  const Body& body(size_t i) const { return bodies_[i]; }
  const std::vector<Body>& bodies() const { return bodies_; }
  const Environment& environment() const { return env_; }
  /// Index of the body called `name`, or -1.
  int FindBody(const std::string& name) const;

  /// The initial discrete state (mass properties of t = 0, all bodies active, no commanded
  /// torque, `spin_controllers` idle spin controllers).
  DiscreteState InitialDiscreteState(size_t event_count, size_t spin_controllers = 0) const;

  /// Pure derivative: xdot = f(t, x; d). Never allocates, never changes anything else.
  void Derivatives(double t, const double* x, const DiscreteState& d, double* xdot) const;

  /// The stiff part of the derivative, for an implicit integrator's Newton matrix
  /// (docs/integrators.md "Jacobian"): the kinematics (ṗ = v, q̇ = ½ q ⊗ ω) and the
  /// accelerations from the connectors of inflating parachutes only (multi-body bridle legs,
  /// two-body riser), divided by the body's mass (added masses left out) and inertia; no
  /// environment, aerodynamics, gravity or gyroscopic terms. Cheap, and it carries what
  /// turns with a spinning body. Returns false (xdot untouched) when there is none to give
  /// (planar constraint).
  bool StiffDerivatives(double t, const double* x, const DiscreteState& d, double* xdot) const;

  /// The Jacobian of StiffDerivatives, analytic, into the column-major k×k `J` (overwritten)
  /// of the states with `compact[j] >= 0` (row and column compact[j]; the others are left out):
  /// the kinematics of every body and the multi-body bridle legs (Huygens paper eq. 1, with
  /// the leg law's slopes by difference). Returns false (J untouched) when the stiff part has
  /// a term it does not cover (a two-body riser, a bridle without swivel but with swivel
  /// damping, the planar constraint): the caller then differences StiffDerivatives.
  /// docs/integrators.md "Jacobian".
  bool StiffJacobian(double t, const double* x, const DiscreteState& d, const int* compact,
                     size_t k, double* J) const;

  /// Evaluates body `i` at (t, x) in full (environment, aerodynamics, derived outputs).
  /// `with_euler = false` skips the Euler angles (`out->euler` is NaN) and, on a spherical
  /// planet, the latitude and longitude (NaN; the height is computed), which no force,
  /// trigger or load needs: the derivative, the triggers and the load tracking take that path.
  void Sample(size_t i, double t, const double* x, const DiscreteState& d, BodySample* out,
              bool with_euler = true) const;

  /// Sensed (non-gravitational specific) acceleration of body i at its CG, inertial axes
  /// [m/s²]: v̇ − g, what an ideal accelerometer at the CG reads (aerodynamics, parachutes,
  /// added mass). Evaluates the full derivative on a stack buffer: no allocation.
  Vec3 SensedAcceleration(size_t i, double t, const double* x, const DiscreteState& d) const;

  /// Geodetic coordinates of body i only (cheap: no environment or aerodynamics).
  env::Geodetic Geodetic(size_t i, double t, const double* x) const;

  /// Keeps every quaternion of the state unit length (after each accepted step).
  void Normalize(double* x) const;

  const std::vector<decelerator::Parachute>& parachutes() const { return parachutes_; }
  size_t parachute_offset(size_t p) const { return chute_offsets_[p]; }
  const PlanarConstraint& planar() const { return planar_; }
  /// Mass of body i now [kg]: its discrete mass, plus paid-out lines of its parachutes, or
  /// minus them for a deploying pack.
  double BodyMass(size_t i, const double* x, const DiscreteState& d) const;
  /// Evaluates parachute p at (t, x). Fills the connector, canopy and added-mass quantities.
  void SampleParachute(size_t p, double t, const double* x, const DiscreteState& d,
                       ParachuteSample* out) const;
  /// The same, reusing samples of the vehicle and the parachute body already taken at (t, x)
  /// (either may be null).
  void SampleParachute(size_t p, double t, const double* x, const DiscreteState& d,
                       const BodySample* vehicle, const BodySample* canopy,
                       ParachuteSample* out) const;

  /// The connector tension of parachute p at (t, x) [N]: SampleParachute's `tension`, bit for
  /// bit. For an inflating multi-body bridle or two-body riser it is computed from the two
  /// bodies' states alone (no environment, aerodynamics or body samples): the load tracking
  /// samples it several times a step.
  double ConnectorTension(size_t p, double t, const double* x, const DiscreteState& d) const;

  // Parachute state changes, applied by event actions (events/parachute_actions.h).
  /// Deployment starts: the pack leaves the vehicle at the attachment point with the
  /// ejection speed along the deployment direction (momentum conserved).
  void DeployParachute(size_t p, double t, double* x, DiscreteState& d) const;
  /// Line stretch: a fraction of the canopy mass is snatched to the vehicle's velocity (an
  /// inelastic exchange: momentum conserved) and the first stage starts inflating. Returns the
  /// kinetic energy lost [J].
  double LineStretch(size_t p, double t, double* x, DiscreteState& d) const;
  /// Writes the continuous state of every parachute deployed at the start
  /// (Parachute::deployed_at_start; InitialDiscreteState sets its mode) into x, the state at
  /// time t with the vehicles' blocks already filled: the canopy body at line stretch, at
  /// `line_length` upstream of the vehicle's attachment point (against that point's
  /// air-relative velocity), moving rigidly with the vehicle; a 6-DOF canopy with its x axis
  /// towards the vehicle, as LineStretch places it; the lines paid out.
  void PlaceDeployedParachutes(double t, double* x) const;
  /// Starts stage k (disreef): its fill time uses the vehicle's airspeed now.
  void StartStage(size_t p, int k, double t, const double* x, DiscreteState& d) const;
  /// Starts body `body` (inactive until now) at the state of body `from`, displaced by
  /// `offset_B` and moving at `dv_B` relative to it (both in `from`'s body axes); `from`
  /// keeps its momentum minus what leaves with the new body when `conserve` is set.
  void SeparateBody(size_t body, size_t from, const Vec3& offset_B, const Vec3& dv_B, double t,
                    double* x, DiscreteState& d) const;
  /// Cuts the parachute away with its lines; it flies on as a free body.
  void ReleaseParachute(size_t p, double t, const double* x, DiscreteState& d) const;

 private:
  Vec3 DeploymentDirection(const decelerator::Parachute& c, const BodySample& vehicle) const;
  /// Sample with the planet's rotation R_IF(t) given (the derivative takes it once for all
  /// bodies).
  void SampleWith(size_t i, double t, const Mat3& R_IF, const double* x, const DiscreteState& d,
                  BodySample* out, bool with_euler) const;

  Environment env_;
  std::vector<Body> bodies_;
  std::vector<size_t> offsets_;
  std::vector<decelerator::Parachute> parachutes_;
  std::vector<size_t> chute_offsets_;
  PlanarConstraint planar_;
  size_t state_size_ = 0;
};

}  // namespace decel::dynamics
