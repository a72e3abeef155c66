// History columns of docs/outputs.md that are derived, against closed forms: the local
// position (north/east from the origin, downrange/crossrange along the initial heading) on a
// flat and on a spherical planet, the forces (total and the parachute's part) of a body hanging
// in equilibrium under a canopy, and the columns a point mass does not have.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "support/run_deck.h"

namespace decel {
namespace {

constexpr double kPi = std::numbers::pi;

bool HasColumn(const sim::MemoryHistory& h, const std::string& name) {
  for (const auto& c : h.columns()) {
    if (c == name) return true;
  }
  return false;
}

// In vacuum without gravity a point mass moves in a straight line: after t at (3, 4, 0) m/s it
// is 3t north, 4t east, 5t downrange along its heading atan2(4, 3), 0 crossrange.
TEST(HistoryColumns, LocalPositionOnAFlatPlanet) {
  const auto o = test_support::RunDeckText(R"yaml(
planet: {shape: flat, gravity: {model: constant, g: 0 m/s^2}}
atmosphere: {model: exponential, surface_density: 1e-30 kg/m^3, scale_height: 7000 m}
bodies:
  - {name: a, type: point_mass, mass: 1 kg,
     initial: {altitude: 100 m, latitude: 0.01 deg, velocity_ned: [3 m/s, 4 m/s, 0 m/s]}}
  - {name: b, type: point_mass, mass: 1 kg,
     initial: {altitude: 100 m, latitude: 0.01 deg, velocity_ned: [0 m/s, -2 m/s, 0 m/s]}}
output: {interval: 1 s}
end_time: 10 s
)yaml");
  ASSERT_EQ(o.r.status, sim::RunStatus::kCompleted) << o.r.reason;
  const size_t last = o.h.rows() - 1;
  const double t = o.h.at(last, "time_s");
  EXPECT_NEAR(o.h.at(last, "a.north_m"), 3.0 * t, 1e-9);
  EXPECT_NEAR(o.h.at(last, "a.east_m"), 4.0 * t, 1e-9);
  EXPECT_NEAR(o.h.at(last, "a.downrange_m"), 5.0 * t, 1e-9);
  EXPECT_NEAR(o.h.at(last, "a.crossrange_m"), 0.0, 1e-9);
  // The second body in the same frame (the first body's heading): west is to the left of it.
  const double psi = std::atan2(4.0, 3.0);
  EXPECT_NEAR(o.h.at(last, "b.east_m"), -2.0 * t, 1e-9);
  EXPECT_NEAR(o.h.at(last, "b.downrange_m"), -2.0 * t * std::sin(psi), 1e-9);
  EXPECT_NEAR(o.h.at(last, "b.crossrange_m"), -2.0 * t * std::cos(psi), 1e-9);
  // A point mass has no attitude, rate or incidence columns, and no heat rate without heating.
  for (const char* c : {"a.roll_deg", "a.q_deg_s", "a.alpha_deg", "a.nadir_deg", "a.aero_force_y_N",
                        "a.heat_rate_W_m2"}) {
    EXPECT_FALSE(HasColumn(o.h, c)) << c;
  }
  EXPECT_TRUE(HasColumn(o.h, "a.aero_force_x_N"));
}

// On a non-rotating sphere a body starting at (φ0, λ0) with the origin given elsewhere: its
// north and east are the components of the chord from the origin's ground point in the
// origin's NED axes, here at the start (t = 0) from the spherical geometry.
TEST(HistoryColumns, LocalPositionOnASphereFromANamedOrigin) {
  const double R = 6.0e6, lat0 = 10.0, lon0 = 20.0, lat1 = 10.05, lon1 = 20.03, h = 500.0;
  const auto o = test_support::RunDeckText(std::string(R"yaml(
planet: {shape: sphere, radius: 6000 km, rotation: false, gravity: {model: point_mass, gm: 3.986e14 m^3/s^2}}
atmosphere: {model: exponential, surface_density: 1e-30 kg/m^3, scale_height: 7000 m}
bodies:
  - {name: a, type: point_mass, mass: 1 kg,
     initial: {altitude: 500 m, latitude: 10.05 deg, longitude: 20.03 deg,
               velocity_ned: [0 m/s, 0 m/s, 0 m/s]}}
output: {interval: 1 s, origin: {latitude: 10 deg, longitude: 20 deg}}
end_time: 1 s
)yaml"));
  ASSERT_EQ(o.r.status, sim::RunStatus::kCompleted) << o.r.reason;
  auto fixed = [&](double lat_deg, double lon_deg, double r) {
    const double la = lat_deg * kPi / 180.0, lo = lon_deg * kPi / 180.0;
    return std::array<double, 3>{r * std::cos(la) * std::cos(lo), r * std::cos(la) * std::sin(lo),
                                 r * std::sin(la)};
  };
  const auto p = fixed(lat1, lon1, R + h), q = fixed(lat0, lon0, R);
  const double d[3] = {p[0] - q[0], p[1] - q[1], p[2] - q[2]};
  const double la = lat0 * kPi / 180.0, lo = lon0 * kPi / 180.0;
  // NED unit vectors at the origin in planet-fixed axes.
  const double n[3] = {-std::sin(la) * std::cos(lo), -std::sin(la) * std::sin(lo), std::cos(la)};
  const double e[3] = {-std::sin(lo), std::cos(lo), 0.0};
  const double north = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
  const double east = d[0] * e[0] + d[1] * e[1] + d[2] * e[2];
  EXPECT_NEAR(o.h.at(0, "a.north_m"), north, 1e-6);
  EXPECT_NEAR(o.h.at(0, "a.east_m"), east, 1e-6);
  // About the arc lengths R·Δφ and R·cos φ·Δλ (5.2 km and 3.1 km), the tangent plane's
  // departure from them being ~1e-6 relative at this distance.
  EXPECT_NEAR(north, R * 0.05 * kPi / 180.0, 20.0);
  EXPECT_NEAR(east, R * std::cos(la) * 0.03 * kPi / 180.0, 20.0);
}

// A payload hanging at its equilibrium speed under an open simple canopy in constant density
// (no drag of its own; the density varies by 1e-9 over the run): the canopy's drag, applied at the
// confluence point, is the weight to 1e-8, so
// the parachute's force is −m·g down and the total external force is zero.
TEST(HistoryColumns, ParachuteForceInTheVehicleColumns) {
  const double m = 100.0, g = 9.80665, cds = 20.0, rho = 1.2;
  const double v = std::sqrt(2.0 * m * g / (rho * cds));
  const std::string speed = test_support::DeckNumber(v);
  const auto o = test_support::RunDeckText(std::string(R"yaml(
planet: {shape: flat, gravity: {model: constant, g: 9.80665 m/s^2}}
atmosphere: {model: exponential, surface_density: 1.2 kg/m^3, scale_height: 1e12 m}
bodies:
  - {name: payload, type: point_mass, mass: 100 kg,
     initial: {altitude: 1000 m, velocity_ned: [0 m/s, 0 m/s, )yaml") +
                                           speed + R"yaml( m/s]}}
parachutes:
  - {name: main, model: simple, vehicle: payload, deployed_at_start: true,
     stages: [{drag_area: 20 m^2}]}
output: {interval: 1 s}
end_time: 5 s
)yaml");
  ASSERT_EQ(o.r.status, sim::RunStatus::kCompleted) << o.r.reason;
  // The simple canopy open from the start never has a body of its own: no columns for one,
  // but its own (drag, drag area) are there.
  EXPECT_FALSE(HasColumn(o.h, "main.altitude_m"));
  EXPECT_TRUE(HasColumn(o.h, "main.drag_N"));
  for (size_t row = 0; row < o.h.rows(); ++row) {
    EXPECT_NEAR(o.h.at(row, "payload.parachute_force_down_N"), -m * g, 1e-8 * m * g);
    EXPECT_NEAR(o.h.at(row, "payload.parachute_force_north_N"), 0.0, 1e-12);
    EXPECT_NEAR(o.h.at(row, "payload.force_down_N"), 0.0, 1e-8 * m * g);
    EXPECT_EQ(o.h.at(row, "payload.aero_force_x_N"), 0.0);
  }
}

}  // namespace
}  // namespace decel
