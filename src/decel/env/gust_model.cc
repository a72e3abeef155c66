#include "decel/env/gust_model.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

namespace decel::env {
namespace {

constexpr uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ull;

// SplitMix64 output function (Vigna, splitmix64.c).
constexpr uint64_t Mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// The k-th word of the SplitMix64 sequence started at `key` (counter-based: no state).
constexpr uint64_t Word(uint64_t key, uint64_t k) { return Mix64(key + (k + 1) * kGoldenGamma); }

// A word to a double in the open interval (0, 1): (top 53 bits + 1/2) / 2^53.
constexpr double OpenUnit(uint64_t w) { return (static_cast<double>(w >> 11) + 0.5) * 0x1.0p-53; }

// Key of the stream of one gust component (0 north, 1 east, 2 down).
constexpr uint64_t ComponentKey(uint64_t seed, uint64_t component) {
  return Mix64(Mix64(seed ^ 0x6A5D39EAE116586Dull) + (component + 1) * kGoldenGamma);
}

constexpr size_t kMaxNodes = 4000000;

// First-order Gauss-Markov profile, exact AR(1) discretisation (header).
Table1D Profile(uint64_t key, double sigma, double phi, double bottom, double spacing,
                size_t nodes) {
  std::vector<double> h(nodes), g(nodes);
  const double innovation = sigma * std::sqrt(1.0 - phi * phi);
  for (size_t k = 0; k < nodes; ++k) {
    h[k] = bottom + spacing * static_cast<double>(k);
    const double z = GustNormal(key, k);
    g[k] = k == 0 ? sigma * z : phi * g[k - 1] + innovation * z;
  }
  return Table1D(std::move(h), std::move(g));
}

}  // namespace

// Box-Muller (Box & Muller 1958): z = sqrt(-2 ln u1) cos(2 pi u2), one normal per pair.
double GustNormal(uint64_t key, uint64_t k) {
  const double u1 = OpenUnit(Word(key, 2 * k));
  const double u2 = OpenUnit(Word(key, 2 * k + 1));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

GustWind::GustWind(std::shared_ptr<const Wind> mean, const GustParams& p)
    : mean_(std::move(mean)), bottom_(p.bottom), top_(p.top) {
  if (!mean_) throw std::invalid_argument("gust: no mean wind");
  if (!(p.sigma >= 0.0) || !(p.vertical_sigma >= 0.0)) {
    throw std::invalid_argument("gust: sigma and vertical_sigma must be >= 0");
  }
  if (!(p.correlation_length > 0.0)) {
    throw std::invalid_argument("gust: correlation_length must be > 0");
  }
  if (!(p.top > p.bottom)) throw std::invalid_argument("gust: top must be above bottom");
  if (!(p.spacing >= 0.0)) throw std::invalid_argument("gust: spacing must be >= 0");
  spacing_ = p.spacing > 0.0 ? p.spacing : p.correlation_length / 16.0;
  const double cells = std::ceil((p.top - p.bottom) / spacing_);
  if (!(cells + 1.0 <= static_cast<double>(kMaxNodes))) {
    throw std::invalid_argument(
        "gust: the altitude grid would exceed 4,000,000 nodes (raise spacing or narrow "
        "bottom..top)");
  }
  const size_t nodes = static_cast<size_t>(cells) + 1;
  top_ = p.bottom + spacing_ * static_cast<double>(nodes - 1);
  const double phi = std::exp(-spacing_ / p.correlation_length);
  if (p.sigma > 0.0) {
    north_ = Profile(ComponentKey(p.seed, 0), p.sigma, phi, p.bottom, spacing_, nodes);
    east_ = Profile(ComponentKey(p.seed, 1), p.sigma, phi, p.bottom, spacing_, nodes);
  }
  if (p.vertical_sigma > 0.0) {
    down_ = Profile(ComponentKey(p.seed, 2), p.vertical_sigma, phi, p.bottom, spacing_, nodes);
  }
}

GustWind GustWind::WithMean(std::shared_ptr<const Wind> mean) const {
  if (!mean) throw std::invalid_argument("gust: no mean wind");
  GustWind out = *this;
  out.mean_ = std::move(mean);
  return out;
}

Vec3 GustWind::Gust(double altitude) const {
  if (!(altitude >= bottom_ && altitude <= top_)) return Vec3::Zero();
  return Vec3(north_.empty() ? 0.0 : north_.Evaluate(altitude),
              east_.empty() ? 0.0 : east_.Evaluate(altitude),
              down_.empty() ? 0.0 : down_.Evaluate(altitude));
}

Vec3 GustWind::VelocityNed(double altitude, double time, bool* out_of_range) const {
  return mean_->VelocityNed(altitude, time, out_of_range) + Gust(altitude);
}

}  // namespace decel::env
