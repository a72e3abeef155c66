// The assembled system (docs/architecture.md, docs/dynamics.md): bodies in one environment
// (planet, atmosphere, wind) and the physics elements acting on them (dynamics/element.h).
// System owns the state layout — every body's block, then every element's states — and the
// pure derivative, which is the sum of what the elements add. Equations of motion in the
// planet-centred inertial frame I, for body i with external force F and moment M (the sum of
// its elements' loads), mass m, inertial mass m' = m + added masses and inertia I:
//   ṗ = v,  v̇ = g_I(p)·m/m' + F_I/m'
//   q̇_IB = ½ q_IB ⊗ [0, w_IB_B],  I·ẇ = M_B − w × (I·w)
// Gravity acts on the body's own mass only (DCLDYN overview eq. 5: added air masses have no
// weight); it is the field every body is in, not an element. A body whose motion a host
// simulation prescribes (DiscreteState::prescribed, docs/coupling.md) moves with the host's
// accelerations instead, its loads summed all the same; the host's air data
// (DiscreteState::host_air) replace the atmosphere and wind models while given.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "decel/dynamics/body.h"
#include "decel/dynamics/element.h"
#include "decel/dynamics/state.h"
#include "decel/env/atmosphere.h"
#include "decel/env/planet.h"
#include "decel/env/wind.h"

namespace decel::dynamics {

struct Environment {
  env::Planet planet;
  std::shared_ptr<const env::Atmosphere> atmosphere;  ///< never null
  std::shared_ptr<const env::Wind> wind;              ///< never null
};

/// Motion restricted to one inertial plane (DCLDYN's planar 3-DOF: range, altitude, pitch).
struct PlanarConstraint {
  bool enabled = false;
  Vec3 normal_I = Vec3::UnitY();  ///< unit normal of the plane of motion, inertial axes
};

/// The elements every body has: its aerodynamics (dynamics/body_loads.h) and the torques
/// flight software commands (DiscreteState::command_torque_B), followed by `more`.
std::vector<std::shared_ptr<Element>> StandardElements(
    std::vector<std::shared_ptr<Element>> more = {});

class System {
 public:
  System() = default;
  /// Lays out the state (bodies, then each element's states in order) and the elements'
  /// discrete blocks, and attaches each element to its place.
  System(Environment env, std::vector<Body> bodies,
         std::vector<std::shared_ptr<Element>> elements = StandardElements(),
         PlanarConstraint planar = {});

  size_t state_size() const { return state_size_; }
  size_t body_count() const { return bodies_.size(); }
  size_t offset(size_t body) const { return offsets_[body]; }
  const Body& body(size_t i) const { return bodies_[i]; }
  const std::vector<Body>& bodies() const { return bodies_; }
  const Environment& environment() const { return env_; }
  const PlanarConstraint& planar() const { return planar_; }
  const std::vector<std::shared_ptr<const Element>>& elements() const { return elements_; }
  /// Index of the body called `name`, or -1.
  int FindBody(const std::string& name) const;
  /// The element called `name`, or null.
  const Element* FindElement(const std::string& name) const;

  /// True if state component j does not move under d: a component of a body that is inactive
  /// and that no element moves (Element::MovesBody), or an element's state it gives no rate
  /// (Element::StateInert). Such a state keeps its value, so an implicit integrator may hold it
  /// out of its Newton system.
  bool StateInert(size_t j, const DiscreteState& d) const;
  /// The kind of state component j.
  StateKind state_kind(size_t j) const;

  /// The initial discrete state: mass properties of t = 0, every body active but those that
  /// start inactive, no commanded torque, `spin_controllers` idle spin controllers, then each
  /// element's discrete block and changes of t = 0 (Element::InitializeModes). Its workspace
  /// is sized for this system.
  DiscreteState InitialDiscreteState(size_t event_count, size_t spin_controllers = 0) const;
  /// Writes the elements' initial states into x at time t, the bodies' blocks already filled
  /// (Element::PlaceInitialState).
  void PlaceInitialState(double t, double* x) const;

  /// Pure derivative: xdot = f(t, x; d). Allocates nothing once d's workspace is sized.
  void Derivatives(double t, const double* x, const DiscreteState& d, double* xdot) const;

  /// The stiff part of the derivative, for an implicit integrator's Newton matrix
  /// (docs/integrators.md "Jacobian"): the kinematics (ṗ = v, q̇ = ½ q ⊗ ω) and the
  /// accelerations of the elements' stiff loads (Element::AddStiffLoads) divided by the body's
  /// mass (added masses left out) and inertia; no environment, aerodynamics, gravity or
  /// gyroscopic terms. Returns false (xdot untouched) when there is none to give (planar
  /// constraint).
  bool StiffDerivatives(double t, const double* x, const DiscreteState& d, double* xdot) const;

  /// The Jacobian of StiffDerivatives, analytic, into the column-major k×k `J` (overwritten)
  /// of the states with `compact[j] >= 0` (row and column compact[j]; the others are left out):
  /// the kinematics of every body and each element's part (Element::AddStiffJacobian).
  /// Returns false (J untouched) when an element does not cover its part under d, or under the
  /// planar constraint: the caller then differences StiffDerivatives.
  bool StiffJacobian(double t, const double* x, const DiscreteState& d, const int* compact,
                     size_t k, double* J) const;

  /// Evaluates body `i` at (t, x) in full (environment, aerodynamics, derived outputs).
  /// `with_euler = false` skips the Euler angles (`out->euler` is NaN) and, on a sphere or
  /// an ellipsoid, the latitude and longitude (NaN; the height is computed), which no force,
  /// trigger or load needs: the derivative, the triggers and the load tracking take that path.
  void Sample(size_t i, double t, const double* x, const DiscreteState& d, BodySample* out,
              bool with_euler = true) const;
  /// Completes a sample that Sample(..., with_euler = false) (or the derivative, into d's
  /// workspace) made of body i at time t: fills the Euler angles and, on a sphere or an
  /// ellipsoid, the latitude and longitude, so that *s is bit for bit what
  /// Sample(..., with_euler = true) gives.
  void CompleteSample(size_t i, double t, BodySample* s) const;
  /// The kinematics of body i straight from its states (what Sample puts in the same fields).
  Motion MotionOf(size_t i, const double* x) const;

  /// Sensed (non-gravitational specific) acceleration of body i at its CG, inertial axes
  /// [m/s²]: v̇ − g, what an ideal accelerometer at the CG reads (aerodynamics, parachutes,
  /// added mass). Evaluates the full derivative into d's workspace: no allocation.
  Vec3 SensedAcceleration(size_t i, double t, const double* x, const DiscreteState& d) const;

  /// Geodetic coordinates of body i only (cheap: no environment or aerodynamics).
  env::Geodetic Geodetic(size_t i, double t, const double* x) const;

  /// Keeps every quaternion of the state unit length (after each accepted step).
  void Normalize(double* x) const;

  /// Mass of body i now [kg]: its discrete mass plus what the elements move onto or off it
  /// (Element::AddBodyMass, in element order).
  double BodyMass(size_t i, const double* x, const DiscreteState& d) const;
  /// Inertia tensor of body i now [kg·m², body axes, about its CG]: its discrete inertia plus
  /// what the elements change (Element::AddBodyInertia, in element order).
  Mat3 BodyInertia(size_t i, const double* x, const DiscreteState& d) const;

  /// Starts body `body` (inactive until now) at the state of body `from`, displaced by
  /// `offset_B` and moving at `dv_B` relative to it (both in `from`'s body axes).
  void SeparateBody(size_t body, size_t from, const Vec3& offset_B, const Vec3& dv_B, double t,
                    double* x, DiscreteState& d) const;

 private:
  /// Sample with the planet's rotation R_IF(t) given (the derivative takes it once for all
  /// bodies).
  void SampleWith(size_t i, double t, const Mat3& R_IF, const double* x, const DiscreteState& d,
                  BodySample* out, bool with_euler) const;
  void SizeWorkspace(const DiscreteState& d) const;

  Environment env_;
  std::vector<Body> bodies_;
  std::vector<size_t> offsets_;
  std::vector<std::shared_ptr<const Element>> elements_;
  PlanarConstraint planar_;
  size_t state_size_ = 0;
  std::vector<size_t> acceleration_readers_;  ///< elements with Element::ReadsAccelerations
  bool inertia_changes_ = false;              ///< some element has Element::ChangesInertia
};

}  // namespace decel::dynamics
