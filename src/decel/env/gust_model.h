// A seeded gust (turbulence) model added to a mean wind (docs/titan.md, "Gusts"). The gust is
// a frozen random field of altitude: each NED component is a first-order Gauss-Markov process
// in altitude with standard deviation sigma and correlation length L, i.e. autocorrelation
// R(dh) = sigma^2 exp(-|dh|/L) (the exponential correlation of the Dryden model, MIL-HDBK-1797
// sec. 3.7, taken in altitude instead of along the flight path). A probe falling at speed V
// sees a correlation time L/V.
//
// The profile is precomputed at construction on a uniform altitude grid by the exact AR(1)
// discretisation (phi = exp(-dh/L)):
//   g_0 = sigma z_0,   g_{k+1} = phi g_k + sigma sqrt(1 - phi^2) z_{k+1},
// with z_k standard normals from a counter-based SplitMix64 stream keyed by (seed, component)
// (Steele, Lea & Flood, OOPSLA 2014; constants of Vigna's splitmix64.c) through the Box-Muller
// transform (Box & Muller 1958). No std:: distributions, no state after construction: the gust
// is a pure function of (seed, parameters, altitude), identical on every platform that has
// IEEE double and a correctly rounded sqrt (log, cos from libm).
// Between grid nodes the gust is interpolated linearly (which lowers the variance midway
// between nodes to sigma^2 (1 + phi)/2, 0.97 sigma^2 at the default spacing L/16); outside
// [bottom, top] the gust is zero.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "decel/core/table.h"
#include "decel/env/wind.h"

namespace decel::env {

/// Parameters of the gust field, SI.
struct GustParams {
  uint64_t seed = 0;                  ///< key of the random stream
  double sigma = 0.0;                 ///< std. deviation of the north and east gust [m/s]
  double vertical_sigma = 0.0;        ///< std. deviation of the down gust [m/s]
  double correlation_length = 500.0;  ///< L [m], > 0
  double bottom = 0.0;                ///< lowest altitude of the field [m]
  double top = 200.0e3;               ///< highest altitude of the field [m], > bottom
  double spacing = 0.0;               ///< grid step [m]; 0 means L/16
};

/// The k-th standard normal of the stream keyed by `key` (Box-Muller on two SplitMix64
/// uniforms in (0, 1)); pure.
double GustNormal(uint64_t key, uint64_t k);

/// A mean wind plus the gust field. Immutable; VelocityNed never allocates.
class GustWind final : public Wind {
 public:
  /// Throws std::invalid_argument on a null mean wind, negative sigmas, L <= 0, top <= bottom,
  /// spacing < 0, or a grid of more than 4,000,000 nodes.
  GustWind(std::shared_ptr<const Wind> mean, const GustParams& params);

  /// mean(h, t) + gust(h) [m/s], NED. out_of_range is the mean wind's.
  Vec3 VelocityNed(double altitude, double time, bool* out_of_range = nullptr) const override;
  std::string name() const override { return mean_->name() + "+gust"; }

  /// The same gust field (copied, not regenerated) on another mean wind. Throws
  /// std::invalid_argument on a null mean.
  GustWind WithMean(std::shared_ptr<const Wind> mean) const;
  /// The mean wind the gust is added to.
  const std::shared_ptr<const Wind>& mean() const { return mean_; }

  /// The gust alone at altitude h [m], NED [m/s] (zero outside [bottom, top]).
  Vec3 Gust(double altitude) const;
  /// The grid step used [m].
  double spacing() const { return spacing_; }

 private:
  std::shared_ptr<const Wind> mean_;
  Table1D north_, east_, down_;  // empty when that sigma is 0
  double bottom_ = 0.0, top_ = 0.0, spacing_ = 0.0;
};

}  // namespace decel::env
