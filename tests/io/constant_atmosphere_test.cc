// `atmosphere: {model: constant}` (docs/atmosphere.md, "Constant"): a drag-only point mass
// falling from rest in air of constant density on a flat planet of constant gravity has the
// closed-form solution of m dv/dt = m g - 1/2 rho Cd S v^2:
//   v(t) = v_t tanh(g t / v_t),  fallen distance (v_t^2 / g) ln cosh(g t / v_t),
//   v_t = sqrt(2 m g / (rho Cd S)),
// and the history's air data are the deck's; inconsistent or missing inputs are located errors
// (and `decel run` exits with status 2, writing nothing).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "../support/run_deck.h"

namespace decel {
namespace {

using test_support::DeckErrors;
using test_support::RunDeckText;

constexpr double kG = 9.80665;
constexpr double kR = 8.314462618;  // J/(mol K)

std::string FallDeck(const std::string& atmosphere) {
  return "name: constant_fall\n"
         "planet: {shape: flat, gravity: {model: constant, g: 9.80665 m/s^2}}\n"
         "atmosphere: " +
         atmosphere +
         "\n"
         "bodies:\n"
         "  - name: ball\n"
         "    type: point_mass\n"
         "    mass: 10 kg\n"
         "    reference: {area: 0.5 m^2}\n"
         "    aero: {CD: 1.0}\n"
         "    initial: {altitude: 5000 m, speed: 0 m/s, flight_path_angle: -90 deg}\n"
         "integrator: {method: dopri5, rtol: 1e-11, atol: 1e-9}\n"
         "output: {interval: 0.5 s}\n"
         "end_time: 20 s\n";
}

TEST(ConstantAtmosphere, DragOnlyFallFromRestIsTheTanhLaw) {
  const double rho = 1.2, temperature = 290.0, m = 10.0, cd_s = 0.5;
  const auto o = RunDeckText(
      FallDeck("{model: constant, density: 1.2 kg/m^3, temperature: 290 K, gamma: 1.4}"));
  ASSERT_EQ(o.r.status, sim::RunStatus::kCompleted) << o.r.reason;
  const double vt = std::sqrt(2.0 * m * kG / (rho * cd_s));  // 18.08 m/s
  const size_t t_col = o.h.Column("time_s"), v_col = o.h.Column("ball.v_down_m_s"),
               h_col = o.h.Column("ball.altitude_m");
  ASSERT_GE(o.h.rows(), 41u);
  for (size_t i = 0; i < o.h.rows(); ++i) {
    const double t = o.h.at(i, t_col);
    const double v = vt * std::tanh(kG * t / vt);
    const double fallen = vt * vt / kG * std::log(std::cosh(kG * t / vt));
    EXPECT_NEAR(o.h.at(i, v_col), v, 1e-6) << "t = " << t;
    EXPECT_NEAR(o.h.at(i, h_col), 5000.0 - fallen, 1e-5) << "t = " << t;
  }
  // By 20 s (11 time constants v_t/g) the body is at terminal speed.
  EXPECT_NEAR(o.h.at(o.h.rows() - 1, v_col), vt, 1e-6);
  // The air data are the deck's at every altitude: p = rho R T / M with Earth air's M, and
  // a = sqrt(gamma R T / M).
  const double M = 0.0289644;
  const size_t last = o.h.rows() - 1;
  for (size_t i : {size_t{0}, last / 2, last}) {
    EXPECT_EQ(o.h.at(i, o.h.Column("ball.density_kg_m3")), rho);
    EXPECT_EQ(o.h.at(i, o.h.Column("ball.temperature_K")), temperature);
    EXPECT_NEAR(o.h.at(i, o.h.Column("ball.pressure_Pa")), rho * kR / M * temperature, 1e-9);
    EXPECT_NEAR(o.h.at(i, o.h.Column("ball.speed_of_sound_m_s")),
                std::sqrt(1.4 * kR / M * temperature), 1e-11);
  }
}

// A pressure given within 0.1 % of the gas law is used as given; the molar mass sets R/M.
TEST(ConstantAtmosphere, GivenPressureIsCheckedThenUsed) {
  const double rho = 1.225, t = 288.15, M = 0.0289644;
  const double gas_law = rho * kR / M * t;  // 101 325 Pa to 0.003 %
  const auto o = RunDeckText(FallDeck(
      "{model: constant, density: 1.225 kg/m^3, temperature: 15 degC, pressure: 1013.25 hPa}"));
  ASSERT_EQ(o.r.status, sim::RunStatus::kCompleted) << o.r.reason;
  EXPECT_NEAR(o.h.at(0, o.h.Column("ball.pressure_Pa")), 101325.0, 1e-9);
  EXPECT_LT(std::abs(101325.0 - gas_law) / gas_law, 1e-3);
  // Titan's nitrogen: M given, pressure derived.
  const auto titan = RunDeckText(
      "name: titan_box\n"
      "planet: {catalog: titan, shape: flat}\n"
      "atmosphere: {model: constant, density: 5.4 kg/m^3, temperature: 93.7 K,\n"
      "             molar_mass: 0.0278 kg/mol}\n"
      "bodies: [{name: b, type: point_mass, mass: 1 kg, reference: {area: 0.01 m^2},\n"
      "          aero: {CD: 1.0}, initial: {altitude: 100 m, speed: 1 m/s,\n"
      "          flight_path_angle: -90 deg}}]\n"
      "end_time: 1 s\n");
  ASSERT_EQ(titan.r.status, sim::RunStatus::kCompleted) << titan.r.reason;
  EXPECT_NEAR(titan.h.at(0, titan.h.Column("b.pressure_Pa")), 5.4 * kR / 0.0278 * 93.7, 1e-8);
}

TEST(ConstantAtmosphere, InconsistentPressureIsALocatedError) {
  // 1 bar against rho R T / M = 101 325 Pa: 1.3 % off.
  const std::string deck = FallDeck(
      "\n  model: constant\n  density: 1.225 kg/m^3\n  temperature: 288.15 K\n"
      "  pressure: 1 bar");
  const std::string err = DeckErrors(deck, "fall.yaml");
  EXPECT_NE(err.find("fall.yaml:7:13"), std::string::npos) << err;
  EXPECT_NE(err.find("departs from the gas law"), std::string::npos) << err;
  // Within the tolerance (0.05 % off): accepted.
  EXPECT_EQ(DeckErrors(FallDeck("{model: constant, density: 1.225 kg/m^3, temperature: 288.15 K,"
                                " pressure: 101376 Pa}")),
            "");
  // Just beyond it (0.15 % off): rejected.
  EXPECT_NE(DeckErrors(FallDeck("{model: constant, density: 1.225 kg/m^3, temperature: 288.15 K,"
                                " pressure: 101478 Pa}"))
                .find("departs from the gas law"),
            std::string::npos);
}

TEST(ConstantAtmosphere, MissingOrBadKeysAreLocatedErrors) {
  const std::string missing =
      DeckErrors(FallDeck("\n  model: constant\n  temperature: 288.15 K"), "fall.yaml");
  EXPECT_NE(missing.find("fall.yaml:4:3"), std::string::npos) << missing;  // at the section
  EXPECT_NE(missing.find("density"), std::string::npos) << missing;
  const std::string no_t = DeckErrors(FallDeck("{model: constant, density: 1 kg/m^3}"));
  EXPECT_NE(no_t.find("temperature"), std::string::npos) << no_t;
  const std::string no_unit =
      DeckErrors(FallDeck("{model: constant, density: 1.2, temperature: 288 K}"), "fall.yaml");
  EXPECT_NE(no_unit.find("fall.yaml:3:"), std::string::npos) << no_unit;
  EXPECT_NE(no_unit.find("density"), std::string::npos) << no_unit;
  const std::string negative =
      DeckErrors(FallDeck("{model: constant, density: 1.2 kg/m^3, temperature: -3 K}"));
  EXPECT_NE(negative.find("temperature"), std::string::npos) << negative;
  const std::string titan = DeckErrors(
      "planet: {catalog: titan}\n"
      "atmosphere: {model: constant, density: 5.4 kg/m^3, temperature: 93.7 K}\n"
      "bodies: [{name: b, type: point_mass, mass: 1 kg,\n"
      "          initial: {altitude: 100 m, speed: 1 m/s, flight_path_angle: 0 deg}}]\n"
      "end_time: 1 s\n",
      "titan.yaml");
  EXPECT_NE(titan.find("titan.yaml:2:"), std::string::npos) << titan;
  EXPECT_NE(titan.find("molar_mass is required for planet 'titan'"), std::string::npos) << titan;
}

// `decel run` on an inconsistent deck: exit status 2, the located message, no output folder.
TEST(ConstantAtmosphere, DecelRunExitsWithStatus2) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "decel_constant_atmosphere_cli";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "bad.yaml") << FallDeck(
      "{model: constant, density: 1.225 kg/m^3, temperature: 288.15 K, pressure: 90 kPa}");
  const std::string cmd = std::string(DECEL_BINARY) + " run " + (dir / "bad.yaml").string() +
                          " -o " + (dir / "out").string() + " 2> " + (dir / "err.txt").string();
  const int s = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(s));
  EXPECT_EQ(WEXITSTATUS(s), 2);
  std::ifstream in(dir / "err.txt");
  const std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(err.find("bad.yaml:3:"), std::string::npos) << err;
  EXPECT_NE(err.find("departs from the gas law"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

}  // namespace
}  // namespace decel
