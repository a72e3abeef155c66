// Checkpoints and restarts (docs/restart.md): a run restarted from a checkpoint of itself goes
// on bit for bit (history rows after the checkpoint, events, metrics, counters, final state);
// a checkpoint at an event leaves the writing run unchanged; the checkpoint survives its file
// format exactly; a restart deck is mapped by name and checked.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "decel/io/checkpoint_file.h"
#include "decel/io/deck.h"
#include "decel/sim/checkpoint.h"
#include "decel/sim/memory_history.h"
#include "decel/sim/run.h"
#include "support/files.h"

namespace {

using decel::sim::CheckpointRequest;
using decel::sim::MemoryHistory;
using decel::sim::RunOptions;
using decel::sim::RunResult;
using decel::sim::RunState;

const std::string kSrc = DECEL_SOURCE_DIR;

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Recorded {
  RunResult r;
  MemoryHistory h;
  std::vector<RunState> checkpoints;
};

Recorded RunWith(const decel::sim::Model& m, std::vector<CheckpointRequest> at,
                 const RunState* restart = nullptr) {
  Recorded o;
  RunOptions opt;
  opt.checkpoints = std::move(at);
  opt.on_checkpoint = [&](const RunState& s) { o.checkpoints.push_back(s); };
  opt.restart = restart;
  o.r = decel::sim::Run(m, &o.h, opt);
  return o;
}

// Through the file format: JSON text and back.
RunState RoundTrip(const RunState& s) {
  const auto text = decel::io::CheckpointToJson(s, {"deck", "deck.yaml", "0"}).dump(1);
  return decel::io::CheckpointFromJson(nlohmann::ordered_json::parse(text), "test");
}

// The rows of `h` strictly after time t, flat.
std::vector<double> RowsAfter(const MemoryHistory& h, double t) {
  std::vector<double> v;
  for (size_t r = 0; r < h.rows(); ++r) {
    if (h.at(r, 0) > t) {
      v.insert(v.end(), h.data().begin() + static_cast<long>(r * h.columns().size()),
               h.data().begin() + static_cast<long>((r + 1) * h.columns().size()));
    }
  }
  return v;
}

void ExpectSameBits(const std::vector<double>& a, const std::vector<double>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  size_t differ = 0;
  for (size_t i = 0; i < a.size(); ++i) differ += SameBits(a[i], b[i]) ? 0 : 1;
  EXPECT_EQ(differ, 0u) << what << ": " << differ << " of " << a.size() << " values differ";
}

// The restarted run `b` continues `a` (which wrote the checkpoint at time tc) bit for bit.
// `same_rows`: both wrote rows at the same times before tc (the history's row counts match).
void ExpectContinues(const Recorded& a, const Recorded& b, double tc, bool same_rows = true) {
  EXPECT_EQ(b.h.columns(), a.h.columns());
  ASSERT_GT(b.h.rows(), 1u);
  EXPECT_TRUE(SameBits(b.h.at(0, 0), tc)) << "the restart's first row is at the checkpoint";
  const auto ra = RowsAfter(a.h, tc), rb = RowsAfter(b.h, tc);
  EXPECT_GT(ra.size(), 0u);
  ExpectSameBits(ra, rb, "history rows after the checkpoint");
  EXPECT_EQ(b.r.status, a.r.status);
  EXPECT_EQ(b.r.reason, a.r.reason);
  EXPECT_TRUE(SameBits(b.r.time, a.r.time));
  ExpectSameBits(a.r.state, b.r.state, "final state");
  ASSERT_EQ(a.r.events.size(), b.r.events.size());
  for (size_t i = 0; i < a.r.events.size(); ++i) {
    EXPECT_EQ(a.r.events[i].name, b.r.events[i].name);
    EXPECT_TRUE(SameBits(a.r.events[i].time, b.r.events[i].time)) << a.r.events[i].name;
    EXPECT_EQ(a.r.events[i].actions, b.r.events[i].actions);
  }
  ASSERT_EQ(a.r.metrics.size(), b.r.metrics.size());
  for (size_t i = 0; i < a.r.metrics.size(); ++i) {
    EXPECT_EQ(a.r.metrics[i].name, b.r.metrics[i].name);
    EXPECT_TRUE(SameBits(a.r.metrics[i].value, b.r.metrics[i].value))
        << a.r.metrics[i].name << ": " << a.r.metrics[i].value << " vs " << b.r.metrics[i].value;
    EXPECT_EQ(a.r.metrics[i].null_reason, b.r.metrics[i].null_reason);
  }
  EXPECT_EQ(b.r.steps, a.r.steps);
  EXPECT_EQ(b.r.rejected, a.r.rejected);
  EXPECT_EQ(b.r.evaluations, a.r.evaluations);
  if (same_rows) {
    EXPECT_EQ(b.r.rows, a.r.rows);
  }
  EXPECT_EQ(b.r.solver.newton_iterations, a.r.solver.newton_iterations);
  EXPECT_EQ(b.r.solver.matrix_updates, a.r.solver.matrix_updates);
  EXPECT_EQ(b.r.solver.full_jacobians, a.r.solver.full_jacobians);
  ASSERT_EQ(b.r.range.size(), a.r.range.size());
  for (size_t i = 0; same_rows && i < a.r.range.size(); ++i) {
    EXPECT_EQ(b.r.range[i].atmosphere, a.r.range[i].atmosphere);
    EXPECT_EQ(b.r.range[i].wind, a.r.range[i].wind);
    EXPECT_EQ(b.r.range[i].aero, a.r.range[i].aero);
  }
}

struct Case {
  const char* deck;
  const char* event;
  double time;  ///< s, between steps
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.deck; }

class RestartBitForBit : public ::testing::TestWithParam<Case> {};

TEST_P(RestartBitForBit, AtAnEventTheWritingRunIsUnchangedAndTheRestartContinuesIt) {
  const auto deck = decel::io::LoadDeck(kSrc + "/" + GetParam().deck);
  const auto plain = RunWith(*deck.model, {});
  const auto writing = RunWith(*deck.model, {{GetParam().event, 0.0}});
  ExpectSameBits(plain.h.data(), writing.h.data(), "the writing run's history");
  ASSERT_EQ(writing.checkpoints.size(), 1u);
  const RunState st = RoundTrip(writing.checkpoints[0]);
  EXPECT_EQ(st.request, GetParam().event);
  // Taken after the event fired: its time is the event's.
  double fired = std::numeric_limits<double>::quiet_NaN();
  for (const auto& e : plain.r.events) {
    if (e.name == GetParam().event) fired = e.time;
  }
  EXPECT_TRUE(SameBits(st.time, fired));
  const auto restarted = RunWith(*deck.model, {}, &st);
  ExpectContinues(plain, restarted, st.time);
}

TEST_P(RestartBitForBit, AtATimeBetweenStepsTheRestartContinuesTheWritingRun) {
  const auto deck = decel::io::LoadDeck(kSrc + "/" + GetParam().deck);
  const double t = GetParam().time;
  const auto writing = RunWith(*deck.model, {{"", t}});
  ASSERT_EQ(writing.checkpoints.size(), 1u);
  const RunState st = RoundTrip(writing.checkpoints[0]);
  EXPECT_TRUE(SameBits(st.time, t));
  // The writing run has a row at no output time there: the time is between its samples.
  const auto plain = RunWith(*deck.model, {});
  EXPECT_THROW(plain.h.RowAt(t, 0.0), std::out_of_range);
  const auto restarted = RunWith(*deck.model, {}, &st);
  ExpectContinues(writing, restarted, t);
  // The writing run's step was clamped there: it differs from the plain run, within the
  // integrator's tolerance (the final time of the descent to well under a millisecond).
  EXPECT_NEAR(writing.r.time, plain.r.time, 1e-3 * std::max(1.0, plain.r.time / 1000.0));
}

INSTANTIATE_TEST_SUITE_P(
    Decks, RestartBitForBit,
    ::testing::Values(Case{"examples/huygens/huygens_simple.yaml", "main.line_stretch", 120.0371},
                      Case{"examples/dcldyn/heavy_cargo.yaml", "transfer", 4.5671},
                      // despin controller running at the time checkpoint
                      Case{"examples/dragonfly/cbe_primary.yaml", "despin_start", 7000.123},
                      // BDF (CVODE): every checkpoint is a reset point
                      Case{"examples/huygens/huygens.yaml", "main.line_stretch", 500.25}),
    [](const auto& param_info) {
      std::string n = param_info.param.deck;
      n = n.substr(n.rfind('/') + 1);
      n = n.substr(0, n.find('.'));
      return n;
    });

// The other observers (cluster contact, cargo on the floor, connector, seat exposure, a
// separation's recontact pair) and
// elements with their own modes (catapult, rocket motor): a time checkpoint in the middle of
// what they watch.
class RestartObservers : public ::testing::TestWithParam<Case> {};

TEST_P(RestartObservers, TheirMetricsContinueBitForBit) {
  const auto deck = decel::io::LoadDeck(kSrc + "/" + GetParam().deck);
  const auto writing = RunWith(*deck.model, {{"", GetParam().time}});
  ASSERT_EQ(writing.checkpoints.size(), 1u);
  const RunState st = RoundTrip(writing.checkpoints[0]);
  // Some observer has seen something by then: its saved state is not a fresh observer's.
  size_t changed = 0;
  const auto& sys = deck.model->system;
  for (const auto& e : st.elements) {
    const auto fresh = sys.FindElement(e.name)->MakeObservers(sys);
    ASSERT_EQ(fresh.size(), e.observers.size()) << e.name;
    for (size_t j = 0; j < fresh.size(); ++j) {
      std::vector<double> v;
      fresh[j]->SaveState(&v);
      ASSERT_EQ(v.size(), e.observers[j].size()) << e.name;
      for (size_t i = 0; i < v.size(); ++i) changed += SameBits(v[i], e.observers[j][i]) ? 0 : 1;
    }
  }
  EXPECT_GT(changed, 0u);
  ExpectContinues(writing, RunWith(*deck.model, {}, &st), GetParam().time);
}

INSTANTIATE_TEST_SUITE_P(
    Decks, RestartObservers,
    ::testing::Values(Case{"examples/clusters/multibody.yaml", "", 5.0123},
                      Case{"examples/crew_escape/low_altitude_ejection.yaml", "", 0.4123},
                      Case{"examples/air_delivery/gravity_drop.yaml", "", 2.0123},
                      Case{"examples/harness/reorientation_6dof.yaml", "", 6.0123},
                      Case{"examples/huygens/heatshield_separation.yaml", "", 40.0123}),
    [](const auto& param_info) {
      std::string n = param_info.param.deck;
      n = n.substr(n.rfind('/') + 1);
      return n.substr(0, n.find('.'));
    });

TEST(RestartRk4, AtAnEventAndBetweenGridPoints) {
  auto text = decel::test_support::ReadFile(kSrc + "/examples/dcldyn/heavy_cargo.yaml");
  const std::string from = "integrator: {method: dopri5, rtol: 1e-8, atol: 1e-6, max_step: 0.05 s}";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "integrator: {method: rk4, step: 0.004 s}");
  const auto deck = decel::io::LoadDeckFromText(text, "rk4.yaml", kSrc + "/examples/dcldyn");
  const auto plain = RunWith(*deck.model, {});
  const auto writing = RunWith(*deck.model, {{"main.line_stretch", 0.0}, {"", 7.0021}});
  ASSERT_EQ(writing.checkpoints.size(), 2u);
  // The event checkpoint comes first (main's line stretch is near 5 s).
  const RunState at_event = RoundTrip(writing.checkpoints[0]);
  const RunState at_time = RoundTrip(writing.checkpoints[1]);
  EXPECT_EQ(at_time.request, "t = 7.0021 s");
  // Before 7.0021 s the writing run is the plain one: the event checkpoint changes nothing.
  const auto before = [](const MemoryHistory& h, double t) {
    std::vector<double> v;
    for (size_t r = 0; r < h.rows() && h.at(r, 0) < t; ++r) {
      for (size_t c = 0; c < h.columns().size(); ++c) v.push_back(h.at(r, c));
    }
    return v;
  };
  ExpectSameBits(before(plain.h, 7.0021), before(writing.h, 7.0021), "rows before 7.0021 s");
  ExpectContinues(writing, RunWith(*deck.model, {{"", 7.0021}}, &at_event), at_event.time);
  ExpectContinues(writing, RunWith(*deck.model, {}, &at_time), at_time.time);
}

// DOP853 (its dense output made on demand, its step size and FSAL derivative carried): the
// same checkpoints as RK4 above, each restart continuing the writing run bit for bit.
TEST(RestartDop853, AtAnEventAndBetweenSteps) {
  auto text = decel::test_support::ReadFile(kSrc + "/examples/dcldyn/heavy_cargo.yaml");
  const std::string from = "integrator: {method: dopri5, rtol: 1e-8, atol: 1e-6, max_step: 0.05 s}";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(),
               "integrator: {method: dop853, rtol: 1e-8, atol: 1e-6, max_step: 0.05 s}");
  const auto deck = decel::io::LoadDeckFromText(text, "dop853.yaml", kSrc + "/examples/dcldyn");
  const auto plain = RunWith(*deck.model, {});
  const auto writing = RunWith(*deck.model, {{"main.line_stretch", 0.0}, {"", 7.0021}});
  ASSERT_EQ(writing.checkpoints.size(), 2u);
  const RunState at_event = RoundTrip(writing.checkpoints[0]);
  const RunState at_time = RoundTrip(writing.checkpoints[1]);
  ExpectContinues(writing, RunWith(*deck.model, {{"", 7.0021}}, &at_event), at_event.time);
  ExpectContinues(writing, RunWith(*deck.model, {}, &at_time), at_time.time);
  // The event checkpoint leaves the run as it was up to the time checkpoint's clamped step.
  EXPECT_NEAR(writing.r.time, plain.r.time, 1e-3 * std::max(1.0, plain.r.time / 1000.0));
}

TEST(CheckpointFile, DoublesRoundTripExactly) {
  RunState s;
  const double specials[] = {0.0,
                             -0.0,
                             1.0 / 3.0,
                             -2.5e-310,  // subnormal
                             std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::min(),
                             std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(),
                             0.1 + 0.2};
  s.f0.assign(std::begin(specials), std::end(specials));
  s.f_now = s.f0;
  s.time = 0.1 + 0.2;
  s.h = std::nextafter(1.0, 2.0);
  RunState::Element e;
  e.name = "chute";
  e.x = {std::nextafter(0.0, 1.0)};
  e.modes = {0x00, 0x7f, 0x80, 0xff};
  e.observers = {{}, {std::numeric_limits<double>::quiet_NaN(), -0.0}};
  s.elements.push_back(e);
  const RunState r = RoundTrip(s);
  ExpectSameBits(s.f0, r.f0, "f0");
  EXPECT_TRUE(SameBits(r.time, s.time));
  EXPECT_TRUE(SameBits(r.h, s.h));
  ASSERT_EQ(r.elements.size(), 1u);
  ExpectSameBits(e.x, r.elements[0].x, "states");
  EXPECT_EQ(r.elements[0].modes, e.modes);
  ASSERT_EQ(r.elements[0].observers.size(), 2u);
  ExpectSameBits(e.observers[1], r.elements[0].observers[1], "observer");
}

TEST(CheckpointFile, RefusesAnotherFormatOrVersion) {
  RunState s;
  auto j = decel::io::CheckpointToJson(s, {});
  j["version"] = 99;
  try {
    decel::io::CheckpointFromJson(j, "x.json");
    FAIL();
  } catch (const decel::io::CheckpointFileError& e) {
    EXPECT_NE(std::string(e.what()).find("version 99"), std::string::npos) << e.what();
  }
  j["format"] = "something";
  EXPECT_THROW(decel::io::CheckpointFromJson(j, "x.json"), decel::io::CheckpointFileError);
  auto k = decel::io::CheckpointToJson(s, {});
  k.erase("integrator");
  try {
    decel::io::CheckpointFromJson(k, "x.json");
    FAIL();
  } catch (const decel::io::CheckpointFileError& e) {
    EXPECT_NE(std::string(e.what()).find("'integrator' is missing"), std::string::npos) << e.what();
  }
}

TEST(CheckpointRequests, NamesTimesAndTheirErrors) {
  std::string why;
  auto q = decel::io::ParseCheckpointRequest("2 min", &why);
  ASSERT_TRUE(q);
  EXPECT_TRUE(q->event.empty());
  EXPECT_EQ(q->time, 120.0);
  q = decel::io::ParseCheckpointRequest("main.line_stretch", &why);
  ASSERT_TRUE(q);
  EXPECT_EQ(q->event, "main.line_stretch");
  EXPECT_FALSE(decel::io::ParseCheckpointRequest("120", &why));  // no unit
  EXPECT_FALSE(decel::io::ParseCheckpointRequest("120 m", &why));
  const auto deck = decel::io::LoadDeck(kSrc + "/examples/dcldyn/heavy_cargo.yaml");
  auto p = decel::sim::CheckRequests(*deck.model, {{"nosuch", 0.0}});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("transfer"), std::string::npos) << "lists the deck's events: " << p[0];
  EXPECT_EQ(decel::sim::CheckRequests(*deck.model, {{"", 200.0}}).size(), 1u);  // the end
  EXPECT_EQ(decel::sim::CheckRequests(*deck.model, {{"", -1.0}}).size(), 1u);
  EXPECT_TRUE(decel::sim::CheckRequests(*deck.model, {{"", 0.0}, {"transfer", 0.0}}).empty());
  EXPECT_EQ(decel::sim::CheckRequests(*deck.model, {{"", 3.0}}, 3.0).size(), 1u);  // restart's t
}

TEST(RestartMapping, ANewEventAndOtherOutputsContinueAsTheNewDeckRunsFromTheStart) {
  // Until the new event fires, the new deck's run is the old one's (an event that has not
  // fired changes nothing, nor does the output interval), so the restart of the new deck from
  // the old deck's checkpoint is the new deck's uninterrupted run, bit for bit.
  const auto deck = decel::io::LoadDeck(kSrc + "/examples/dcldyn/heavy_cargo.yaml");
  const auto writing = RunWith(*deck.model, {{"extraction.line_stretch", 0.0}});
  ASSERT_EQ(writing.checkpoints.size(), 1u);
  const RunState st = RoundTrip(writing.checkpoints[0]);
  const std::string transfer =
      "  - {name: transfer, when: {time: 3 s}, body: platform, actions: [{release: extraction}, "
      "{deploy: main}]}";
  auto text = decel::test_support::ReadFile(kSrc + "/examples/dcldyn/heavy_cargo.yaml");
  for (auto [from, to] : {std::pair<std::string, std::string>{
                              transfer, transfer + "\n  - {name: below_900m, when: "
                                                   "{altitude_below: 900 m}, body: platform}"},
                          {"output: {interval: 0.02 s}", "output: {interval: 0.25 s}"}}) {
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  const auto deck2 = decel::io::LoadDeckFromText(text, "stage2.yaml", kSrc + "/examples/dcldyn");
  EXPECT_TRUE(decel::sim::CheckRestart(*deck2.model, st).empty());
  const auto plain2 = RunWith(*deck2.model, {});
  const auto restarted = RunWith(*deck2.model, {}, &st);
  // The row counts continue the checkpoint's (0.02 s rows before it, not 0.25 s).
  ExpectContinues(plain2, restarted, st.time, false);
  EXPECT_EQ(restarted.r.rows - st.rows, static_cast<long>(restarted.h.rows()) - 1);
  bool fired = false;
  for (const auto& e : restarted.r.events) fired = fired || e.name == "below_900m";
  EXPECT_TRUE(fired);
}

TEST(RestartMapping, ANewParachuteDeploysFromTheRestart) {
  const auto deck = decel::io::LoadDeck(kSrc + "/examples/dcldyn/heavy_cargo.yaml");
  const auto writing = RunWith(*deck.model, {{"transfer", 0.0}});
  ASSERT_EQ(writing.checkpoints.size(), 1u);
  const RunState st = RoundTrip(writing.checkpoints[0]);
  auto text = decel::test_support::ReadFile(kSrc + "/examples/dcldyn/heavy_cargo.yaml");
  const std::string chutes = "parachutes:\n";
  text.replace(text.find(chutes), chutes.size(),
               "parachutes:\n"
               "  - name: reserve\n"
               "    vehicle: platform\n"
               "    pack_mass: 20 kg\n"
               "    diameter: 8 m\n"
               "    line_length: 20 m\n"
               "    connector: {law: linear, k: 6e4 N/m, damping: 3000 N*s/m}\n"
               "    deployment: {pack_drag_area: 0.5 m^2, ejection_speed: 10 m/s}\n"
               "    stages: [{drag_area: 30 m^2, inflation: {model: growth, fill_constant: 8, "
               "exponent: 1}}]\n");
  const std::string events = "events:\n";
  text.replace(text.find(events), events.size(),
               "events:\n  - {name: reserve_out, when: {time: 6 s}, body: platform, actions: "
               "[{deploy: reserve}]}\n");
  const auto deck2 = decel::io::LoadDeckFromText(text, "stage2.yaml", kSrc + "/examples/dcldyn");
  ASSERT_TRUE(decel::sim::CheckRestart(*deck2.model, st).empty());
  const auto restarted = RunWith(*deck2.model, {}, &st);
  EXPECT_NE(restarted.r.status, decel::sim::RunStatus::kFailed) << restarted.r.reason;
  double deploy = NAN, stretch = NAN;
  for (const auto& e : restarted.r.events) {
    if (e.name == "reserve_out") deploy = e.time;
    if (e.name == "reserve.line_stretch") stretch = e.time;
  }
  EXPECT_EQ(deploy, 6.0);
  EXPECT_GT(stretch, 6.0);
  // The carried bodies start where the checkpoint left them.
  const auto& sys = deck2.model->system;
  const auto& first = restarted.h;
  const size_t col = first.Column("platform.altitude_m");
  EXPECT_EQ(first.at(0, col), writing.h.at(writing.h.RowAt(st.time), col));
  EXPECT_GE(sys.FindBody("reserve"), 0);
}

TEST(RestartMapping, ABodyOrElementThatDoesNotMatchIsRefusedByName) {
  const auto deck = decel::io::LoadDeck(kSrc + "/examples/dcldyn/heavy_cargo.yaml");
  const auto writing = RunWith(*deck.model, {{"transfer", 0.0}});
  ASSERT_EQ(writing.checkpoints.size(), 1u);
  auto contains = [](const std::vector<std::string>& p, const std::string& s) {
    for (const auto& x : p) {
      if (x.find(s) != std::string::npos) return true;
    }
    return false;
  };
  RunState kind = writing.checkpoints[0];
  kind.bodies[0].kind = decel::dynamics::BodyKind::kRigid6Dof;
  auto p = decel::sim::CheckRestart(*deck.model, kind);
  EXPECT_TRUE(contains(p,
                       "body 'platform' is a rigid 6-DOF body in the checkpoint but a 3-DOF "
                       "point mass in the deck"));
  RunState extra = writing.checkpoints[0];
  extra.elements.push_back({"ghost", {}, {}, {}});
  extra.bodies.push_back(extra.bodies[0]);
  extra.bodies.back().name = "ghost_body";
  p = decel::sim::CheckRestart(*deck.model, extra);
  EXPECT_TRUE(contains(p, "element 'ghost' of the checkpoint is not in the deck"));
  EXPECT_TRUE(contains(p, "body 'ghost_body' of the checkpoint is not in the deck"));
  RunState modes = writing.checkpoints[0];
  for (auto& e : modes.elements) {
    if (e.name == "main") e.modes.resize(e.modes.size() + 16);
  }
  EXPECT_TRUE(contains(decel::sim::CheckRestart(*deck.model, modes), "element 'main' has"));
  RunState late = writing.checkpoints[0];
  late.time = 250.0;
  EXPECT_TRUE(contains(decel::sim::CheckRestart(*deck.model, late), "end time"));
  EXPECT_THROW(decel::sim::Run(*deck.model, nullptr, RunOptions{{}, nullptr, &kind}),
               std::invalid_argument);
}

}  // namespace
