// `planet:` deck section (docs/planets.md): catalogue entry, shape, rotation and gravitation.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "decel/env/gravity_models.h"
#include "decel/env/planet_catalog.h"
#include "decel/io/csv_table.h"
#include "decel/io/parse_env.h"

namespace decel::io {

namespace {

const char* ShapeName(env::PlanetShape s) {
  switch (s) {
    case env::PlanetShape::kFlat:
      return "flat";
    case env::PlanetShape::kSphere:
      return "sphere";
    case env::PlanetShape::kEllipsoid:
      return "ellipsoid";
  }
  return "ellipsoid";
}

// Reports each present key of `keys` as not used by `model` (and marks it read so that it is
// not reported a second time as unknown).
void RejectKeys(const MapReader& g, const std::string& model,
                std::initializer_list<const char*> keys) {
  for (const char* k : keys) {
    if (g.Get(k) != nullptr) {
      g.Error(k, fmt::format("'{}' is not used by gravity model '{}'", k, model));
    }
  }
}

bool IsWholeNumber(double v) { return std::isfinite(v) && v == std::floor(v); }

// Reads a coefficient file `n, m, C, S` (fully normalised, dimensionless) truncated to
// `degree_in` (nullopt: the file's own maximum). Problems are reported at the deck key `file`.
std::optional<env::HarmonicCoefficients> ReadCoefficients(const MapReader& g,
                                                          const std::string& path,
                                                          std::optional<int> degree_in) {
  Diagnostics& diag = g.diag();
  const size_t before = diag.size();
  CsvTable t = CsvTable::Read(path, diag, g.Get("file"));
  if (diag.size() != before) return std::nullopt;
  auto n = t.Column("n", dim::kNone, diag);
  auto m = t.Column("m", dim::kNone, diag);
  auto c = t.Column("C", dim::kNone, diag);
  auto s = t.Column("S", dim::kNone, diag);
  if (!n || !m || !c || !s) return std::nullopt;
  if (t.rows() == 0) {
    g.Error("file", fmt::format("{}: no coefficient rows", path));
    return std::nullopt;
  }
  const int kMax = env::SphericalHarmonicGravity::kMaxDegree;
  int file_degree = 0;
  bool ok = true;
  for (size_t i = 0; i < t.rows(); ++i) {
    const double nv = (*n)[i], mv = (*m)[i];
    auto bad = [&](const std::string& what) {
      g.Error("file",
              fmt::format("{}: data row {} (line {}): {}", path, i + 1, t.row_line(i), what));
      ok = false;
    };
    if (!IsWholeNumber(nv) || !IsWholeNumber(mv) || nv < 0 || mv < 0 || mv > nv) {
      bad(fmt::format("need integers 0 <= m <= n, got n = {}, m = {}", nv, mv));
      continue;
    }
    if (nv > kMax) {
      bad(fmt::format("degree {} is above the supported maximum {}", nv, kMax));
      continue;
    }
    if (!std::isfinite((*c)[i]) || !std::isfinite((*s)[i])) bad("coefficient is not finite");
    file_degree = std::max(file_degree, static_cast<int>(nv));
  }
  if (!ok) return std::nullopt;

  const int degree = degree_in.value_or(file_degree);
  if (degree > file_degree) {
    g.Error("degree", fmt::format("degree {} is above the file's maximum degree {} ({})", degree,
                                  file_degree, path));
    return std::nullopt;
  }
  env::HarmonicCoefficients h = env::HarmonicCoefficients::Zero(file_degree);
  std::vector<bool> seen(h.c.size(), false);
  for (size_t i = 0; i < t.rows(); ++i) {
    const int ni = static_cast<int>((*n)[i]), mi = static_cast<int>((*m)[i]);
    const size_t k = env::HarmonicCoefficients::Index(ni, mi);
    auto bad = [&](const std::string& what) {
      g.Error("file",
              fmt::format("{}: data row {} (line {}): {}", path, i + 1, t.row_line(i), what));
      ok = false;
    };
    if (seen[k]) bad(fmt::format("duplicate coefficient n = {}, m = {}", ni, mi));
    seen[k] = true;
    if (ni == 0 && ((*c)[i] != 1.0 || (*s)[i] != 0.0)) {
      bad("C00 must be 1 and S00 0 (the central term is set by 'gm')");
    }
    if (mi == 0 && (*s)[i] != 0.0) bad(fmt::format("S{}0 must be 0", ni));
    h.Set(ni, mi, (*c)[i], (*s)[i]);
  }
  if (!ok) return std::nullopt;
  if (degree == file_degree) return h;
  env::HarmonicCoefficients out = env::HarmonicCoefficients::Zero(degree);
  for (int ni = 0; ni <= degree; ++ni) {
    for (int mi = 0; mi <= ni; ++mi) out.Set(ni, mi, h.C(ni, mi), h.S(ni, mi));
  }
  return out;
}

// `planet.gravity`: returns null after reporting a problem.
std::shared_ptr<const env::Gravity> ParseGravity(const MapReader& g, const env::PlanetConstants& c,
                                                 env::PlanetShape shape, double* gm_out) {
  const bool flat = shape == env::PlanetShape::kFlat;
  const std::string model =
      g.Choice("model", {"constant", "point_mass", "j2", "harmonics"}, flat ? "constant" : "j2");
  if (flat && model != "constant") {
    g.Error("model", fmt::format("shape flat needs gravity model 'constant', not '{}'", model));
    return nullptr;
  }
  if (!flat && model == "constant") {
    g.Error("model", fmt::format("gravity model 'constant' needs shape flat (shape is '{}')",
                                 ShapeName(shape)));
    return nullptr;
  }
  const auto positive = MapReader::Positive();
  try {
    if (model == "constant") {
      RejectKeys(g, model, {"gm", "j2", "reference_radius", "file", "degree"});
      const double gv =
          g.Quantity("g", dim::kAcceleration, c.surface_gravity, MapReader::NonNegative());
      *gm_out = c.gm;
      return std::make_shared<env::ConstantGravity>(gv);
    }
    RejectKeys(g, model, {"g"});
    if (model == "point_mass") {
      RejectKeys(g, model, {"j2", "reference_radius", "file", "degree"});
      *gm_out = g.Quantity("gm", dim::kGravParam, c.gm, positive);
      return std::make_shared<env::PointMassGravity>(*gm_out);
    }
    if (model == "j2") {
      RejectKeys(g, model, {"file", "degree"});
      *gm_out = g.Quantity("gm", dim::kGravParam, c.gm, positive);
      const double rr = g.Quantity("reference_radius", dim::kLength, c.reference_radius, positive);
      const double j2 = g.Number("j2", c.j2);
      return std::make_shared<env::J2Gravity>(*gm_out, rr, j2);
    }
    // harmonics
    RejectKeys(g, model, {"j2"});
    if (g.Has("file")) {
      // Coefficients belong to their own GM and reference radius: both are required.
      const size_t before = g.diag().size();
      const double gm = g.Quantity("gm", dim::kGravParam, std::nullopt, positive);
      const double rr = g.Quantity("reference_radius", dim::kLength, std::nullopt, positive);
      std::optional<int> degree;
      if (g.Has("degree")) {
        degree = g.Integer("degree", 0, 0, env::SphericalHarmonicGravity::kMaxDegree);
      }
      const std::string path = g.Path("file");
      if (g.diag().size() != before) return nullptr;
      auto coeffs = ReadCoefficients(g, path, degree);
      if (!coeffs) return nullptr;
      *gm_out = gm;
      return std::make_shared<env::SphericalHarmonicGravity>(gm, rr, std::move(*coeffs));
    }
    if (c.harmonics.degree < 2) {
      g.Error("file", fmt::format("gravity model 'harmonics' needs 'file' (catalogue '{}' has "
                                  "no built-in coefficients)",
                                  c.name));
      return nullptr;
    }
    *gm_out = g.Quantity("gm", dim::kGravParam, c.gm, positive);
    const double rr = g.Quantity("reference_radius", dim::kLength, c.reference_radius, positive);
    const int degree =
        g.Integer("degree", c.harmonics.degree, 0, env::SphericalHarmonicGravity::kMaxDegree);
    if (degree > c.harmonics.degree) {
      g.Error("degree", fmt::format("degree {} is above the built-in {} coefficients' degree {}",
                                    degree, c.name, c.harmonics.degree));
      return nullptr;
    }
    env::HarmonicCoefficients h = env::HarmonicCoefficients::Zero(degree);
    for (int n = 0; n <= degree; ++n) {
      for (int m = 0; m <= n; ++m) h.Set(n, m, c.harmonics.C(n, m), c.harmonics.S(n, m));
    }
    return std::make_shared<env::SphericalHarmonicGravity>(*gm_out, rr, std::move(h));
  } catch (const std::invalid_argument& e) {
    g.Error("model", e.what());
    return nullptr;
  }
}

}  // namespace

env::Planet ParsePlanet(const MapReader& section) {
  const std::string catalog = section.Choice("catalog", {"earth", "mars", "titan"}, "earth");
  const env::PlanetConstants c = env::FindPlanetConstants(catalog).value_or(env::EarthConstants());

  env::Planet p;
  p.name = c.name;
  const std::string shape_name =
      section.Choice("shape", {"flat", "sphere", "ellipsoid"}, ShapeName(c.shape));
  p.shape = shape_name == "flat"     ? env::PlanetShape::kFlat
            : shape_name == "sphere" ? env::PlanetShape::kSphere
                                     : env::PlanetShape::kEllipsoid;
  const bool flat = p.shape == env::PlanetShape::kFlat;
  p.equatorial_radius =
      section.Quantity("radius", dim::kLength, c.equatorial_radius, MapReader::Positive());

  // Flattening: only an ellipsoid has one; f in [0, 1).
  p.flattening = p.shape == env::PlanetShape::kEllipsoid ? c.flattening : 0.0;
  if (section.Has("flattening")) {
    const double f = section.Number("flattening", p.flattening, MapReader::NonNegative());
    if (!(f < 1.0)) {
      section.Error("flattening", fmt::format("value {} is out of range: must be < 1", f));
    } else if (p.shape != env::PlanetShape::kEllipsoid && f != 0.0) {
      section.Error(
          "flattening",
          fmt::format("flattening applies to shape ellipsoid only (shape is '{}')", shape_name));
    } else if (f >= 0.0) {
      p.flattening = f;
    }
  }

  // Rotation: on by default for a round planet; a flat planet never rotates.
  const bool rotation = section.Bool("rotation", !flat);
  if (flat && rotation) {
    section.Error("rotation", "a flat planet cannot rotate (set rotation: false or drop it)");
  }
  const auto rate = section.OptionalQuantity("rotation_rate", dim::kAngularRate);
  if (rate && (flat || !rotation)) {
    section.Error("rotation_rate", flat ? "a flat planet has no rotation rate"
                                        : "rotation_rate given but rotation is false");
  }
  p.rotation_rate = (!flat && rotation) ? rate.value_or(c.rotation_rate) : 0.0;

  // Gravitation; on error keep a usable placeholder.
  double gm = c.gm;
  p.gravity = ParseGravity(section.Map("gravity"), c, p.shape, &gm);
  p.gm = gm;
  if (!p.gravity) {
    p.gravity = flat ? std::shared_ptr<const env::Gravity>(
                           std::make_shared<env::ConstantGravity>(c.surface_gravity))
                     : std::make_shared<env::PointMassGravity>(c.gm);
  }
  return p;
}

}  // namespace decel::io
