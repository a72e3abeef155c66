// The Dragonfly example (examples/dragonfly, docs/dragonfly.md): the nominal CBE-primary
// sequence, its peak entry load against Allen–Eggers (NACA Report 1381, 1958), and four dispersed
// cases of its Monte Carlo campaign.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "decel/decelerator/parachute_element.h"
#include "decel/io/campaign.h"
#include "decel/io/deck.h"
#include "decel/sim/cvode_integrator.h"
#include "decel/sim/memory_history.h"
#include "decel/sim/run.h"
#include "support/run_deck.h"

namespace decel {
namespace {
namespace fs = std::filesystem;
using test_support::EventTime;

const std::string kDir = std::string(DECEL_SOURCE_DIR) + "/examples/dragonfly/";
constexpr double kG0 = 9.80665;
constexpr double kDeg = std::numbers::pi / 180.0;

struct Nominal {
  io::CompiledDeck deck;
  sim::RunResult r;
  sim::MemoryHistory h;
};

const Nominal& CbePrimary() {
  static Nominal* n = [] {
    auto* o = new Nominal;
    o->deck = io::LoadDeck(kDir + "cbe_primary.yaml");
    o->r = sim::Run(*o->deck.model, &o->h);
    return o;
  }();
  return *n;
}

size_t RowAt(const sim::MemoryHistory& h, double t) {
  for (size_t i = 0; i < h.rows(); ++i) {
    if (h.at(i, 0) >= t) return i;
  }
  return h.rows() - 1;
}

TEST(Dragonfly, SequenceInOrderAndLanderReleaseLogic) {
  const Nominal& n = CbePrimary();
  ASSERT_EQ(n.r.status, sim::RunStatus::kTerminated) << n.r.reason;
  ASSERT_NE(n.r.reason.find("lander_release"), std::string::npos) << n.r.reason;
  const std::vector<std::string> order = {
      "entry_detect", "drogue_window", "drogue_deploy",     "drogue.line_stretch",
      "mach_1p4",     "main_deploy",   "main.line_stretch", "heatshield_jettison",
      "despin_start", "lander_release"};
  for (size_t k = 1; k < order.size(); ++k) {
    EXPECT_LT(EventTime(n.r, order[k - 1]), EventTime(n.r, order[k])) << order[k];
  }
  // Drogue inside the 5 s window, at Mach 1.5 (threshold) or at the backup timer.
  const double tw = EventTime(n.r, "drogue_window"), td = EventTime(n.r, "drogue_deploy");
  EXPECT_LE(td - tw, 5.0 + 1e-6);
  const auto& h = n.h;
  const size_t rd = RowAt(h, td);
  EXPECT_TRUE(h.at(rd, "vehicle.mach") < 1.5 + 1e-6 || std::abs(td - tw - 5.0) < 1e-6);
  // Timers: jettison 120 s after main deploy, despin 30 s later.
  EXPECT_NEAR(EventTime(n.r, "heatshield_jettison") - EventTime(n.r, "main_deploy"), 120.0, 1e-6);
  EXPECT_NEAR(EventTime(n.r, "despin_start") - EventTime(n.r, "heatshield_jettison"), 30.0, 1e-6);
  // Main deploy where the sensed pressure reaches 112.5 kPa (bias 0): between 4 and 6 km.
  const size_t rm = RowAt(h, EventTime(n.r, "main_deploy"));
  EXPECT_NEAR(h.at(rm, "vehicle.pressure_Pa"), 112.5e3, 1.0);
  EXPECT_GT(h.at(rm, "vehicle.altitude_m"), 4000.0);
  EXPECT_LT(h.at(rm, "vehicle.altitude_m"), 6000.0);
  // Release: in the 1000–800 m window; above 800 m only with v_down < 2.9 m/s, the despin
  // controller off for at least 2 s (it has switched on at least once).
  const size_t rr = h.rows() - 1;
  const double alt = h.at(rr, "vehicle.altitude_m");
  EXPECT_LE(alt, 1000.0 + 1e-3);
  EXPECT_GE(alt, 800.0 - 1e-3);
  if (alt > 800.0 + 1e-3) {
    EXPECT_LT(h.at(rr, "vehicle.v_down_m_s"), 2.9);
    EXPECT_EQ(h.at(rr, "despin.on"), 0.0);
    EXPECT_EQ(h.at(RowAt(h, EventTime(n.r, "lander_release") - 2.0), "despin.on"), 0.0);
    EXPECT_LT(std::abs(h.at(rr, "vehicle.p_deg_s")), 3.0);  // inside the outer deadband
  }
  EXPECT_GE(h.at(rr, "despin.activations"), 1.0);
  // Mass: 2309 kg less the drogue and main packs (merged back while attached) and the
  // 700 kg heat shield: the vehicle carries the open main at release.
  EXPECT_NEAR(h.at(rr, "vehicle.mass_kg"), 2309.0 - 40.0 - 700.0, 1e-6);
}

// The same scenario with both parachutes as multi-body canopies on triple bridles
// (cbe_primary_multibody.yaml, CVODE BDF): the two parachute models agree on the descent — the
// sequence, the pressure-triggered main deployment and the release time within 0.5 % (the
// Huygens check of the two models asks 1 %) — and the mass is conserved: the open main flies
// as its own body, so vehicle + main equals the simple model's vehicle, which carries it.
TEST(Dragonfly, MultiBodyParachutesAgreeWithTheSimpleModel) {
  if (!sim::HaveCvode()) GTEST_SKIP() << "built without SUNDIALS: the deck uses method: bdf";
  const Nominal& s = CbePrimary();
  auto deck = io::LoadDeck(kDir + "cbe_primary_multibody.yaml");
  sim::MemoryHistory h;
  const sim::RunResult r = sim::Run(*deck.model, &h);
  ASSERT_EQ(r.status, sim::RunStatus::kTerminated) << r.reason;
  ASSERT_NE(r.reason.find("lander_release"), std::string::npos) << r.reason;
  for (const char* e : {"drogue_deploy", "main_deploy", "heatshield_jettison", "lander_release"}) {
    EXPECT_NEAR(EventTime(r, e) / EventTime(s.r, e), 1.0, 5e-3) << e;
  }
  const size_t rr = h.rows() - 1, rs = s.h.rows() - 1;
  EXPECT_NEAR(h.at(rr, "vehicle.mass_kg") + h.at(rr, "main.mass_kg"), s.h.at(rs, "vehicle.mass_kg"),
              1e-6);
  // Release in the same 1000–800 m window.
  EXPECT_LE(h.at(rr, "vehicle.altitude_m"), 1000.0 + 1e-3);
  EXPECT_GE(h.at(rr, "vehicle.altitude_m"), 800.0 - 1e-3);
}

// The multi-body overlay (multibody.yaml) gives every scenario the same multi-body canopies
// on CVODE BDF, and changes nothing else: the events and the vehicle are the scenario's own.
TEST(Dragonfly, MultiBodyOverlayKeepsEachScenario) {
  for (const std::string s : {"cbe_primary", "cbe_backup", "mpv_primary", "mpv_backup"}) {
    const auto simple = io::LoadDeck(kDir + s + ".yaml");
    const auto multi = io::LoadDeck(kDir + s + "_multibody.yaml");
    EXPECT_EQ(multi.model->integrator.method, sim::Method::kBdf) << s;
    const auto chutes = decelerator::ParachutesOf(multi.model->system);
    ASSERT_EQ(chutes.size(), 2u) << s;
    for (const auto* c : chutes) {
      EXPECT_EQ(c->parachute().model, decelerator::ParachuteModel::kMultiBody)
          << s << " " << c->name();
    }
    ASSERT_EQ(multi.model->events.size(), simple.model->events.size()) << s;
    for (size_t i = 0; i < simple.model->events.size(); ++i) {
      EXPECT_EQ(multi.model->events[i].trigger->Describe(),
                simple.model->events[i].trigger->Describe())
          << s << " event " << i;
    }
    EXPECT_EQ(multi.model->system.body(0).name, simple.model->system.body(0).name) << s;
    EXPECT_EQ(multi.model->initial_state[3], simple.model->initial_state[3]) << s;  // v_x
  }
}

TEST(Dragonfly, PeakEntryLoadMatchesAllenEggers) {
  // Allen–Eggers (docs/references.md): a_max = V_E² sin γ / (2 e H) at V = V_E/√e. Here V_E =
  // 7000 m/s at 1270 km, γ_E = −50°. Titan's atmosphere is not exponential, so H is the local
  // density scale height at the altitude of the simulated peak (from the deck's atmosphere),
  // and γ is the local flight-path angle of the straight entry line there,
  // cos γ = r_E cos γ_E / r (Allen–Eggers neglects gravity and curvature). Stated tolerance
  // 10 %: gravity steepens the path by ~1.5° by the peak (sin ratio ~1.05).
  const Nominal& n = CbePrimary();
  const auto& h = n.h;
  size_t ipk = 0;
  for (size_t i = 0; i < h.rows(); ++i) {
    if (h.at(i, "vehicle.sensed_accel_m_s2") > h.at(ipk, "vehicle.sensed_accel_m_s2")) ipk = i;
  }
  const double a_pk = h.at(ipk, "vehicle.sensed_accel_m_s2");
  const double h_pk = h.at(ipk, "vehicle.altitude_m");
  const auto& atm = *n.deck.model->system.environment().atmosphere;
  const double H =
      10e3 / std::log(atm.Evaluate(h_pk - 5e3).density / atm.Evaluate(h_pk + 5e3).density);
  const double R = 2575e3, rE = R + 1270e3, VE = 7000.0;
  const double gamma = std::acos(rE * std::cos(50.0 * kDeg) / (R + h_pk));
  const double ae = VE * VE * std::sin(gamma) / (2.0 * std::exp(1.0) * H);
  EXPECT_NEAR(a_pk / ae, 1.0, 0.10) << "peak " << a_pk / kG0 << " g, Allen-Eggers " << ae / kG0;
  // With the simulated local flight-path angle the estimate is much closer (3 %).
  const double gamma_sim = -h.at(ipk, "vehicle.flight_path_angle_deg") * kDeg;
  EXPECT_NEAR(a_pk / (VE * VE * std::sin(gamma_sim) / (2.0 * std::exp(1.0) * H)), 1.0, 0.03);
  // The speed at the peak: V_E/√e within 5 %.
  EXPECT_NEAR(h.at(ipk, "vehicle.speed_m_s") / (VE / std::sqrt(std::exp(1.0))), 1.0, 0.05);
  // And the paper's requirement (Table 1): below 12 g.
  EXPECT_LT(a_pk, 12.0 * kG0);
}

TEST(Dragonfly, FourDispersedCasesOfTheCampaign) {
  const io::Campaign c = io::LoadCampaign(kDir + "mc/cbe_primary.yaml");
  io::CampaignOptions o;
  o.out_dir = (fs::path(::testing::TempDir()) / "dragonfly_mc").string();
  fs::remove_all(o.out_dir);
  o.runs = 4;
  o.threads = 2;
  const io::CampaignOutcome out = io::RunCampaign(c, o);
  EXPECT_EQ(out.records, 4u);
  EXPECT_EQ(out.failed, 0u);
  std::ifstream in(fs::path(o.out_dir) / "cases.csv");
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> cols;
  std::stringstream hs(header);
  for (std::string s; std::getline(hs, s, ',');) cols.push_back(s);
  auto col = [&](const std::string& name) {
    for (size_t i = 0; i < cols.size(); ++i) {
      if (cols[i] == name) return i;
    }
    ADD_FAILURE() << "no column " << name;
    return size_t{0};
  };
  const size_t ialt = col("release_altitude_m"), itime = col("descent_time_s"),
               iload = col("peak_entry_load_m_s2"), ibias = col("events[4].when.bias_Pa");
  int n = 0;
  double bias_sum_sq = 0.0;
  while (std::getline(in, line)) {
    std::vector<std::string> v;
    std::stringstream ls(line);
    for (std::string s; std::getline(ls, s, ',');) v.push_back(s);
    if (!line.empty() && line.back() == ',') v.emplace_back();  // an empty last cell
    ASSERT_EQ(v.size(), cols.size()) << line;
    EXPECT_EQ(v[2], "terminated") << line;
    const double alt = std::stod(v[ialt]);
    EXPECT_GE(alt, 800.0 - 1e-3);
    EXPECT_LE(alt, 1000.0 + 1e-3);
    EXPECT_GT(std::stod(v[itime]), 100.0 * 60.0);
    EXPECT_LT(std::stod(v[itime]), 150.0 * 60.0);
    EXPECT_GT(std::stod(v[iload]), 9.0 * kG0);
    EXPECT_LT(std::stod(v[iload]), 12.0 * kG0);
    bias_sum_sq += std::pow(std::stod(v[ibias]), 2);
    ++n;
  }
  EXPECT_EQ(n, 4);
  EXPECT_GT(bias_sum_sq, 0.0);  // the pressure-sensor bias is dispersed
}

}  // namespace
}  // namespace decel
