// Bad decks: every kind of problem gives `FILE:LINE:COL: error: key.path: message`, all of
// them at once, and no model.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "decel/io/deck.h"
#include "decel/sim/recorder.h"
#include "support/run_deck.h"

namespace decel {
namespace {

// A valid deck; each test breaks one thing.
const std::string kGood = R"yaml(name: good
planet: {shape: flat, gravity: {model: constant, g: 9.80665 m/s^2}}
atmosphere: {model: us1976}
bodies:
  - name: ball
    type: point_mass
    mass: 2 kg
    reference: {area: 0.1 m^2}
    aero: {CD: 0.5}
    initial: {altitude: 1000 m}
end_time: 10 s
)yaml";

// Diagnostics of a deck text ("" if it compiles).
std::string Errors(const std::string& text) {
  return test_support::DeckErrors(text, "test.yaml", "/tmp");
}

// A new folder of its own under the system's temporary folder (tests run in parallel).
std::string UniqueDir() {
  std::string templ = (std::filesystem::temp_directory_path() / "decel_deck_XXXXXX").string();
  EXPECT_NE(mkdtemp(templ.data()), nullptr);
  return templ;
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(DeckErrors, GoodDeckCompiles) { EXPECT_EQ(Errors(kGood), ""); }

TEST(DeckErrors, UnknownKeyWithSuggestion) {
  const std::string e = Errors(Replace(kGood, "    mass: 2 kg", "    mass: 2 kg\n    mas: 2 kg"));
  EXPECT_NE(e.find("test.yaml:8:5: error: bodies[0].mas: unknown key 'mas' (did you mean 'mass'?)"),
            std::string::npos)
      << e;
}

TEST(DeckErrors, MissingUnit) {
  const std::string e = Errors(Replace(kGood, "mass: 2 kg", "mass: 2"));
  EXPECT_NE(e.find("test.yaml:7:11: error: bodies[0].mass: missing unit"), std::string::npos) << e;
}

TEST(DeckErrors, IncompatibleUnit) {
  const std::string e = Errors(Replace(kGood, "end_time: 10 s", "end_time: 10 m"));
  EXPECT_NE(e.find("test.yaml:11:11: error: end_time: incompatible unit 'm'"), std::string::npos)
      << e;
}

TEST(DeckErrors, WrongType) {
  const std::string e = Errors(Replace(kGood, "initial: {altitude: 1000 m}", "initial: [1000 m]"));
  EXPECT_NE(e.find("test.yaml:10:14: error: bodies[0].initial: expected a map"), std::string::npos)
      << e;
}

TEST(DeckErrors, MissingField) {
  const std::string e = Errors(Replace(kGood, "    mass: 2 kg\n", ""));
  EXPECT_NE(e.find("test.yaml:5:5: error: bodies[0].mass: missing required key"), std::string::npos)
      << e;
}

TEST(DeckErrors, OutOfRange) {
  const std::string e = Errors(Replace(kGood, "mass: 2 kg", "mass: -2 kg"));
  EXPECT_NE(
      e.find("test.yaml:7:11: error: bodies[0].mass: value -2 kg is out of range: must be > 0"),
      std::string::npos)
      << e;
}

TEST(DeckErrors, BadChoice) {
  const std::string e = Errors(Replace(kGood, "type: point_mass", "type: pointmass"));
  EXPECT_NE(
      e.find("test.yaml:6:11: error: bodies[0].type: expected one of: rigid_6dof, point_mass"),
      std::string::npos)
      << e;
}

TEST(DeckErrors, MalformedYaml) {
  const std::string e = Errors(Replace(kGood, "aero: {CD: 0.5}", "aero: {CD: 0.5"));
  EXPECT_NE(e.find("test.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("malformed YAML"), std::string::npos) << e;
}

TEST(DeckErrors, UnknownEventBodyAndEvent) {
  const std::string e = Errors(kGood + R"yaml(events:
  - name: a
    when: {altitude_below: 10 m}
    body: rock
  - name: b
    when: {after_event: nothing, delay: 1 s}
)yaml");
  EXPECT_NE(e.find("test.yaml:15:11: error: events[0].body: no body named 'rock' (bodies: ball)"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("events[1].when: no other event named 'nothing'"), std::string::npos) << e;
}

// `after:` and `when.after_event:` name events that may come later; each resolves to the
// index of the event that arms it, or is an error at the key that names it.
TEST(DeckErrors, EventReferencesResolveByName) {
  const std::string events = R"yaml(events:
  - {name: a, when: {time: 1 s}, after: c}
  - {name: b, when: {after_event: a, delay: 1 s}}
  - {name: c, when: {time: 3 s}}
)yaml";
  const io::CompiledDeck deck = io::LoadDeckFromText(kGood + events, "refs.yaml");
  ASSERT_EQ(deck.model->events.size(), 4u);  // and ball.ground_impact
  EXPECT_EQ(deck.model->events[0].armed_after, 2);
  EXPECT_EQ(deck.model->events[1].armed_after, 0);
  EXPECT_EQ(deck.model->events[2].armed_after, -1);
  EXPECT_EQ(deck.model->events[3].armed_after, -1);

  const std::string e = Errors(kGood + R"yaml(events:
  - {name: a, when: {time: 1 s}, after: nothing}
  - {name: b, when: {time: 1 s}, after: b}
  - {name: c, when: {after_event: a}, after: b}
  - {name: d, when: {after_event: d}}
  - {name: e, when: {time: 1 s}, after: ball.ground_impact}
)yaml");
  EXPECT_NE(e.find("test.yaml:13:41: error: events[0].after: no other event named 'nothing'"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("test.yaml:14:41: error: events[1].after: no other event named 'b'"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("events[2].after: 'after' cannot be combined with when.after_event"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("events[3].when: no other event named 'd'"), std::string::npos) << e;
  // The ground impacts come after every other event and cannot arm one.
  EXPECT_NE(e.find("events[4].after: no other event named 'ball.ground_impact'"), std::string::npos)
      << e;
}

TEST(DeckErrors, AllProblemsReportedAtOnce) {
  std::string bad = Replace(kGood, "mass: 2 kg", "mass: 2");
  bad = Replace(bad, "end_time: 10 s", "end_time: 10 m");
  bad = Replace(bad, "name: good", "name: good\ncolour: red");
  const std::string e = Errors(bad);
  EXPECT_NE(e.find("bodies[0].mass"), std::string::npos) << e;
  EXPECT_NE(e.find("end_time"), std::string::npos) << e;
  EXPECT_NE(e.find("colour: unknown key"), std::string::npos) << e;
}

TEST(DeckErrors, MalformedTableNamesTheTableFileAndLine) {
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream csv(dir + "/bad_atmosphere.csv");
    csv << "altitude [m],temperature [K],pressure [Pa]\n0,288.15,101325\n1000,281.65,x\n";
  }
  const std::string e = Errors(Replace(kGood, "atmosphere: {model: us1976}",
                                       "atmosphere: {model: table, file: " + dir +
                                           "/bad_atmosphere.csv, molar_mass: 0.0289644 kg/mol}"));
  EXPECT_NE(e.find("bad_atmosphere.csv:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number, got 'x'"), std::string::npos) << e;
}

TEST(DeckErrors, ErrorsInsideAnIncludedFileNameThatFile) {
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream inc(dir + "/body_part.yaml");
    inc << "name: ball\ntype: point_mass\nmass: 2 slugs\ninitial: {altitude: 1000 m}\n";
  }
  const std::string text =
      "planet: {shape: flat, gravity: {model: constant, g: 9.8 m/s^2}}\n"
      "atmosphere: {model: us1976}\n"
      "bodies:\n  - include: body_part.yaml\nend_time: 1 s\n";
  std::string e;
  try {
    io::LoadDeckFromText(text, "main.yaml", dir);
  } catch (const InputError& err) {
    e = err.what();
  }
  EXPECT_NE(e.find("body_part.yaml:3:7: error: bodies[0].mass: unknown unit 'slugs'"),
            std::string::npos)
      << e;
}

TEST(DeckErrors, IncludeCycleIsAnError) {
  const std::string dir = ::testing::TempDir();
  { std::ofstream(dir + "/cycle_a.yaml") << "include: cycle_b.yaml\n"; }
  { std::ofstream(dir + "/cycle_b.yaml") << "include: cycle_a.yaml\n"; }
  std::string e;
  try {
    io::LoadDeck(dir + "/cycle_a.yaml");
  } catch (const InputError& err) {
    e = err.what();
  }
  EXPECT_NE(e.find("include cycle"), std::string::npos) << e;
}

// Absolute tolerances by kind of state carry their units (SI inside), a wrong one is an
// error at its key, and the state layout tells each state's kind.
TEST(DeckErrors, BdfMaximumOrder) {
  const std::string with =
      Replace(kGood, "end_time: 10 s", "end_time: 10 s\nintegrator: {max_order: 2}");
  EXPECT_EQ(io::LoadDeckFromText(with, "order.yaml").model->integrator.max_order, 2);
  EXPECT_EQ(io::LoadDeckFromText(kGood, "order.yaml").model->integrator.max_order, 5);
  for (const char* bad : {"0", "6", "2.5"}) {
    const std::string e =
        Errors(Replace(kGood, "end_time: 10 s",
                       std::string("end_time: 10 s\nintegrator: {max_order: ") + bad + "}"));
    EXPECT_NE(e.find("test.yaml:12:25: error: integrator.max_order:"), std::string::npos) << e;
  }
}

TEST(DeckErrors, AbsoluteToleranceByKind) {
  const std::string with =
      Replace(kGood, "end_time: 10 s",
              "end_time: 10 s\nintegrator: {atol: 1e-8, atol_rate: 1 deg/s, atol_position: 1 mm}");
  const io::CompiledDeck deck = io::LoadDeckFromText(with, "kinds.yaml");
  const sim::IntegratorSettings& is = deck.model->integrator;
  EXPECT_DOUBLE_EQ(is.atol_rate, std::numbers::pi / 180.0);
  EXPECT_DOUBLE_EQ(is.atol_position, 1e-3);
  EXPECT_TRUE(std::isnan(is.atol_velocity));
  const dynamics::System& sys = deck.model->system;
  ASSERT_EQ(sys.state_size(), 6u);  // a point mass: position, velocity
  EXPECT_EQ(sys.state_kind(2), dynamics::StateKind::kPosition);
  EXPECT_EQ(sys.state_kind(3), dynamics::StateKind::kVelocity);
  const std::string e =
      Errors(Replace(kGood, "end_time: 10 s", "end_time: 10 s\nintegrator: {atol_rate: 1e-5 m/s}"));
  EXPECT_NE(e.find("test.yaml:12:25: error: integrator.atol_rate: incompatible unit 'm/s'"),
            std::string::npos)
      << e;
}

// Reproducers from a mutation fuzz of the example decks (each crashed or passed before).
TEST(DeckErrors, EventsWithoutBodiesAreAnErrorNotACrash) {
  // `bodys:` (a typo) with an event acting on a body: a located diagnostic for the missing
  // key and the unknown one, nothing about the events that cannot be compiled.
  std::string text = Replace(kGood, "bodies:", "bodys:");
  text +=
      "events:\n  - {name: drop, body: ball, when: {altitude_below: 500 m},\n"
      "     actions: [{set_mass_properties: {body: ball, mass: 1 kg}}]}\n";
  const std::string e = Errors(text);
  EXPECT_NE(e.find("error: bodies: missing required key"), std::string::npos) << e;
  EXPECT_NE(e.find("test.yaml:4:1: error: bodys: unknown key 'bodys' (did you mean 'bodies'?)"),
            std::string::npos)
      << e;
  EXPECT_EQ(e.find("error: events"), std::string::npos) << e;
}
TEST(DeckErrors, ValuesMustBeFiniteInSi) {
  std::string e = Errors(Replace(kGood, "end_time: 10 s", "end_time: 1e308 h"));
  EXPECT_NE(e.find("test.yaml:11:11: error: end_time: '1e308 h' is too large"), std::string::npos)
      << e;
  e = Errors(Replace(kGood, "mass: 2 kg", "mass: 1e308 t"));
  EXPECT_NE(e.find("bodies[0].mass: '1e308 t' is too large"), std::string::npos) << e;
}
TEST(DeckErrors, UnitExponentsAreBounded) {
  // 2147483647 + 2147483647 + 3 wraps to a length in 32-bit arithmetic.
  const std::string e =
      Errors(Replace(kGood, "altitude: 1000 m", "altitude: 1 m^2147483647*m^2147483647*m^3"));
  EXPECT_NE(e.find("exponent 2147483647 in unit"), std::string::npos) << e;
  EXPECT_NE(Errors(Replace(kGood, "altitude: 1000 m", "altitude: 1 m^40*m^40/m^79"))
                .find("has an exponent out of range"),
            std::string::npos);
  EXPECT_EQ(Errors(Replace(kGood, "altitude: 1000 m", "altitude: 1 km^2/km")), "");
}
TEST(DeckErrors, HistoryRowsAreBounded) {
  std::string e =
      Errors(Replace(kGood, "end_time: 10 s", "end_time: 10 s\noutput: {interval: 5e-324 s}"));
  EXPECT_NE(e.find("test.yaml:12:20: error: output.interval:"), std::string::npos) << e;
  e = Errors(Replace(kGood, "end_time: 10 s", "end_time: 1e10 s"));
  EXPECT_NE(e.find("end_time:"), std::string::npos) << e;
  EXPECT_NE(e.find("set a longer output.interval"), std::string::npos) << e;
}
TEST(DeckErrors, HistoryValuesAreBounded) {
  // 5e7 + 1 rows pass the row bound; times the point mass's columns they pass 1e9 values.
  const std::string deck =
      Replace(kGood, "end_time: 10 s", "end_time: 5e5 s\noutput: {interval: 0.01 s}");
  const io::CompiledDeck ok = io::LoadDeckFromText(Replace(deck, "5e5 s", "5e3 s"), "ok.yaml");
  const size_t columns = sim::Recorder(*ok.model).columns().size();
  ASSERT_GT(columns, 20u);
  const std::string e = Errors(deck);
  EXPECT_EQ(e, fmt::format("test.yaml:12:20: error: output.interval: 5e+07 history rows of {} "
                           "columns are {:.3g} values; at most 1e+09",
                           columns, 50000001.0 * static_cast<double>(columns)));
  // Without output.interval the error is at end_time (0.1 s rows by default).
  EXPECT_NE(Errors(Replace(kGood, "end_time: 10 s", "end_time: 5e6 s"))
                .find("test.yaml:11:11: error: end_time: 5e+07 history rows of"),
            std::string::npos);
}
TEST(DeckErrors, IncludeListOutlivesItsYamlNode) {
  // A list `include: [a, b]` was read through a reference into a temporary (undefined
  // behaviour that AddressSanitizer reports as stack-use-after-scope); both files merge.
  const std::string dir = UniqueDir();
  { std::ofstream(dir + "/env.yaml") << "atmosphere: {model: us1976}\n"; }
  { std::ofstream(dir + "/t.yaml") << "end_time: 10 s\n"; }
  std::string text = Replace(kGood, "atmosphere: {model: us1976}\n", "");
  text = Replace(text, "end_time: 10 s\n", "include: [env.yaml, t.yaml]\n");
  EXPECT_EQ(test_support::DeckErrors(text, "test.yaml", dir), "");
}

// Limits (docs/deck.md, "Limits"): each is one located error, found before anything is built.
TEST(DeckErrors, AliasBombIsRefused) {
  // Nine levels of eight aliases to the level below: 8^9 = 134 million values from 500 bytes
  // (it took 16 s and 5.7 GB at seven levels before the limit).
  std::string text = "name: bomb\na0: &a0 [x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 9; ++i) {
    text += fmt::format("a{}: &a{} [", i, i);
    for (int k = 0; k < 8; ++k) text += fmt::format("{}*a{}", k ? ", " : "", i - 1);
    text += "]\n";
  }
  const std::string e = Errors(text);
  EXPECT_NE(e.find("test.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("error: the deck has more than 1000000 values (after expanding aliases)"),
            std::string::npos)
      << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << "one error, nothing about the missing keys: " << e;
}
TEST(DeckErrors, DeepNestingIsRefused) {
  const std::string e = Errors(kGood + "extra: " + std::string(100, '[') + std::string(100, ']'));
  EXPECT_NE(e.find("test.yaml:12:"), std::string::npos) << e;
  EXPECT_NE(e.find("lists and maps nested more than 64 deep"), std::string::npos) << e;
}
TEST(DeckErrors, ListsOfBodiesAndParachutesAreBounded) {
  std::string text = Replace(kGood, "end_time: 10 s", "parachutes:\n");
  for (int i = 0; i < 5000; ++i) {
    text += fmt::format(
        "  - {{name: p{}, vehicle: ball, pack_mass: 1 kg, diameter: 1 m, line_length: 5 m,"
        " connector: {{law: linear, k: 1e4 N/m}}, stages: [{{drag_area: 1 m^2}}]}}\n",
        i);
  }
  std::string e = Errors(text + "end_time: 10 s\n");
  EXPECT_NE(e.find("test.yaml:13:3: error: parachutes: 5000 items: at most 100 are allowed here"),
            std::string::npos)
      << e.substr(0, 2000);
  text = "planet: {shape: flat, gravity: {model: constant, g: 9.8 m/s^2}}\nbodies:\n";
  for (int i = 0; i < 5000; ++i) {
    text += fmt::format("  - {{name: b{}, type: point_mass, mass: 1 kg}}\n", i);
  }
  e = Errors(text + "end_time: 1 s\n");
  EXPECT_NE(e.find("test.yaml:3:3: error: bodies: 5000 items: at most 100 are allowed here"),
            std::string::npos)
      << e.substr(0, 2000);
}
TEST(DeckErrors, EmptyOrTruncatedDeckIsLocated) {
  EXPECT_EQ(Errors(""), "test.yaml:1:1: error: the deck is empty: expected a map of keys");
  EXPECT_EQ(Errors("# nothing but a comment\n\n"),
            "test.yaml:1:1: error: the deck is empty: expected a map of keys");
  EXPECT_EQ(Errors("- a\n- b\n"), "test.yaml:1:1: error: a deck is a map of keys, not a list");
  // Cut after a key: the empty value is located at its key, not at 0:0.
  const std::string e = Errors(kGood.substr(0, kGood.find("atmosphere:")) + "atmosphere:");
  EXPECT_NE(e.find("test.yaml:3:1: error: atmosphere: expected a map of keys but found nothing"),
            std::string::npos)
      << e;
}
TEST(DeckErrors, IncludeOfADeviceFolderOrHugeFileIsRefused) {
  const std::string dir = UniqueDir();
  const std::string deck = kGood + "include: ";
  std::string e = test_support::DeckErrors(deck + "/dev/zero\n", "test.yaml", dir);
  EXPECT_EQ(e,
            "test.yaml:12:1: error: include: '/dev/zero': not a regular file (a deck is a YAML "
            "text file)");
  e = test_support::DeckErrors(deck + ".\n", "test.yaml", dir);
  EXPECT_NE(e.find("test.yaml:12:1: error: include: '" + dir + "/': not a regular file"),
            std::string::npos)
      << e;
  // A sparse file one byte over the limit: refused from its size, without reading it.
  { std::ofstream(dir + "/huge.yaml") << "a: b\n"; }
  std::filesystem::resize_file(dir + "/huge.yaml", (std::uintmax_t{64} << 20) + 1);
  e = test_support::DeckErrors(deck + "huge.yaml\n", "test.yaml", dir);
  EXPECT_NE(e.find("test.yaml:12:1: error: include: '" + dir +
                   "/huge.yaml' is 67108865 bytes: "
                   "the deck and its includes may hold at most 64 MiB"),
            std::string::npos)
      << e;
  std::filesystem::remove_all(dir);
}
TEST(DeckErrors, IncludedFilesAreCounted) {
  // A list of 100,000 includes of one small file stayed under the byte and value limits but
  // took 5 s to parse (the mutation fuzz), and nested include lists multiply: at most 1000
  // files are read, each include counted every time it is read.
  const std::string dir = UniqueDir();
  { std::ofstream(dir + "/end.yaml") << "end_time: 10 s\n"; }
  const auto deck_with = [&](int n) {
    std::string list;
    for (int i = 0; i < n; ++i) list += (i ? ", " : "") + std::string("end.yaml");
    return Replace(kGood, "end_time: 10 s\n", "include: [" + list + "]\n");
  };
  EXPECT_EQ(test_support::DeckErrors(deck_with(1000), "test.yaml", dir), "");
  const std::string e = test_support::DeckErrors(deck_with(1001), "test.yaml", dir);
  EXPECT_EQ(e,
            "test.yaml:11:1: error: include: the deck reads more than 1000 files (each include "
            "counted every time it is read)");
  std::filesystem::remove_all(dir);
}
TEST(DeckErrors, BytesThatAreNotUtf8AreLocated) {
  // `name: good` with a stray 0xd2 (the fuzz): the deck ran, then summary.json (UTF-8 JSON
  // holding the deck) failed to write after the outputs folder was made.
  std::string e = Errors(Replace(kGood, "name: good", "name: go\xd2od"));
  EXPECT_EQ(e, "test.yaml:1:9: error: byte 0xd2 is not UTF-8 text (a deck is UTF-8)");
  // In a comment too (YAML is Unicode text); an overlong '/' and a surrogate are not UTF-8.
  e = Errors(kGood + "# \xc0\xaf\n");
  EXPECT_EQ(e, "test.yaml:12:3: error: byte 0xc0 is not UTF-8 text (a deck is UTF-8)");
  e = Errors(kGood + "x: \xed\xa0\x80\n");
  EXPECT_EQ(e, "test.yaml:12:4: error: byte 0xed is not UTF-8 text (a deck is UTF-8)");
  // A cut sequence at the very end of the text.
  e = Errors(kGood + "description: \xe2\x82");
  EXPECT_EQ(e, "test.yaml:12:14: error: byte 0xe2 is not UTF-8 text (a deck is UTF-8)");
  // Well-formed multibyte text is a deck's own: ° (2 bytes), € (3), 𝛼 (4).
  EXPECT_EQ(Errors(Replace(kGood, "name: good", "name: good\ndescription: 5° € \xf0\x9d\x9b\xbc")),
            "");
}
TEST(DeckErrors, ASectionThatIsNotAMapIsOneLocatedError) {
  // On Titan the atmosphere section is required; given as a list it was reported twice, the
  // second time as "<input>: error: an atmosphere section is required" with no place.
  std::string text =
      Replace(kGood, "planet: {shape: flat,", "planet: {catalog: titan, shape: flat,");
  text = Replace(text, "atmosphere: {model: us1976}", "atmosphere: [us1976]");
  EXPECT_EQ(Errors(text),
            "test.yaml:3:13: error: atmosphere: expected a map of keys but found a list");
  // Absent, it is one error at the deck's first key.
  EXPECT_NE(Errors(Replace(text, "atmosphere: [us1976]\n", ""))
                .find("test.yaml:1:1: error: atmosphere: an atmosphere section is required for "
                      "planet 'titan'"),
            std::string::npos);
}
TEST(DeckErrors, EmptyTableIsLocatedAtTheKeyThatNamesIt) {
  // /proc/self/mem is a regular file that reads as nothing: "FILE: error: the table file has
  // no header row" had no line; it is the deck key's.
  const std::string dir = UniqueDir();
  { std::ofstream(dir + "/empty.csv") << "# only a comment\n"; }
  for (const std::string& file : {dir + "/empty.csv", std::string("/proc/self/mem")}) {
    const std::string e = Errors(
        Replace(kGood, "atmosphere: {model: us1976}",
                "atmosphere: {model: table, file: " + file + ", molar_mass: 0.0289644 kg/mol}"));
    EXPECT_EQ(e, "test.yaml:3:34: error: atmosphere.file: table file '" + file +
                     "': the table file has no header row");
  }
  std::filesystem::remove_all(dir);
}
TEST(DeckErrors, TableOfADeviceIsRefused) {
  // It was read forever (a line without end).
  const std::string e =
      Errors(Replace(kGood, "atmosphere: {model: us1976}",
                     "atmosphere: {model: table, file: /dev/zero, molar_mass: 0.0289644 kg/mol}"));
  // Located at the deck key that names the file.
  EXPECT_NE(e.find("test.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("error: atmosphere.file: table file '/dev/zero': not a regular file (a table "
                   "is a CSV text file)"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace decel
