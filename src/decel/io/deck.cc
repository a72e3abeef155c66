// CompileModel: the deck's sections in the order they depend on one another (docs/deck.md
// lists the file that parses each).
#include "decel/io/deck.h"

#include <filesystem>

#include "decel/io/campaign_spec.h"
#include "decel/io/compile_parachutes.h"
#include "decel/io/compile_special.h"
#include "decel/io/parse_bodies.h"
#include "decel/io/parse_env.h"
#include "decel/io/parse_events.h"
#include "decel/io/parse_integrator.h"
#include "decel/io/study_spec.h"

namespace decel::io {

std::shared_ptr<const sim::Model> CompileModel(const DeckNode& root,
                                               const std::string& default_name, Diagnostics& diag) {
  const size_t errors_before = diag.size();
  MapReader top(&root, &diag);
  if (!top.valid()) return nullptr;
  auto model = std::make_shared<sim::Model>();
  model->name = top.String("name", default_name);
  top.String("description", "");
  if (const DeckNode* report = top.Get("report")) MarkAllRead(*report);  // docs/report.md
  if (const DeckNode* study = top.Get("study")) MarkAllRead(*study);     // docs/studies.md

  // Environment.
  dynamics::Environment env;
  env.planet = ParsePlanet(top.Map("planet"));
  env.atmosphere = ParseAtmosphere(top.Map("atmosphere"), env.planet);
  env.wind = ParseWind(top.Map("wind"));

  // Bodies, then the parachutes with their own bodies, the special elements (air delivery,
  // crew escape, harness connectors), the plane of motion, the run settings.
  DeckBodies deck = ParseBodies(top);
  std::vector<decelerator::Parachute> chutes = CompileParachutes(top, deck);
  auto special = CompileSpecialElements(top, env, deck);
  const dynamics::PlanarConstraint planar = ParsePlanar(top, env.planet, deck);
  ParseIntegrator(top, model.get());
  BuildSystem(env, deck, std::move(chutes), std::move(special), planar, model.get());

  // Events: the user's (with the despin controllers they enable), the elements' (parachutes'),
  // then every name resolved, then the ground impacts.
  UserEvents user = ParseUserEvents(top, model.get());
  model->user_events = model->events.size();
  AddElementEvents(model.get());
  ResolveEvents(top, user, model.get());
  AddGroundImpacts(deck.stop_at_ground, model.get());

  ReportUnknownKeys(root, diag);
  if (diag.size() > errors_before) return nullptr;

  const dynamics::System& sys = model->system;
  model->initial_state.assign(sys.state_size(), 0.0);
  for (size_t b = 0; b < sys.body_count(); ++b) {
    InitialState(sys.environment().planet, model->start_time, sys.body(b), deck.inits[b],
                 model->initial_state.data() + sys.offset(b));
  }
  PlaceElementStates(model.get());
  BoundHistory(top, *model);
  if (diag.size() > errors_before) return nullptr;
  return model;
}

namespace {
CompiledDeck Finish(DeckNode tree, const std::string& path, const std::string& name,
                    Diagnostics& diag) {
  CompiledDeck out;
  // A campaign deck compiles to its nominal case; its monte_carlo section is still checked.
  DeckNode section = ExtractMonteCarlo(tree);
  // A study deck's `study:` section (docs/studies.md) is checked too; `decel study` runs it.
  DeckNode study = ExtractSection(tree, "study");
  if (diag.empty()) out.model = CompileModel(tree, name, diag);
  CampaignSpec spec;
  if (out.model && section.kind != DeckNode::Kind::kNull) {
    spec = ParseCampaign(section, tree, *out.model, diag);
    out.campaign = {true, spec.runs, spec.dispersions.size()};
  }
  if (out.model && study.kind != DeckNode::Kind::kNull) {
    ParseStudy(study, tree, *out.model, out.campaign.present ? &spec : nullptr, diag);
    if (out.campaign.present) CheckStudyCampaign(section, spec, diag);
  }
  if (!diag.empty()) throw InputError(diag);
  out.tree = std::move(tree);
  out.path = path;
  return out;
}
}  // namespace

CompiledDeck LoadDeck(const std::string& path) {
  Diagnostics diag;
  DeckNode tree = LoadDeckFile(path, diag);
  return Finish(std::move(tree), path, std::filesystem::path(path).stem().string(), diag);
}

CompiledDeck LoadDeckFromText(const std::string& text, const std::string& name,
                              const std::string& base_dir) {
  Diagnostics diag;
  DeckNode tree = LoadDeckText(text, name, base_dir, diag);
  return Finish(std::move(tree), "", std::filesystem::path(name).stem().string(), diag);
}

}  // namespace decel::io
