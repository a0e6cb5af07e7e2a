#pragma once
// Deterministic random numbers for Monte Carlo campaigns, identical on every
// platform (no std:: distributions, whose algorithms are implementation
// defined): xoshiro256** seeded through splitmix64, uniform doubles from the
// top 53 bits, normals by Box-Muller, rotations uniform on SO(3) by
// Shoemake's method.
//
// Each run's stream depends only on (campaign seed, case index, purpose):
// stream_seed() hashes the three with the splitmix64 finaliser, so any case
// is reproduced alone (monte_carlo --replay INDEX), in any order, on any
// thread or shard.

#include <cstdint>

#include "models/quadrotor/quaternion.hpp"

namespace qsddre::experiments {

/// The splitmix64 finaliser of x + golden-ratio increment (Steele et al. 2014).
[[nodiscard]] std::uint64_t splitmix64(std::uint64_t x);

/// Independent sub-streams of one case.
enum class RandomStream : std::uint64_t { Conditions = 1, MeasurementNoise = 2 };

/// Seed of one stream of case `index` of a campaign seeded with `campaign_seed`.
[[nodiscard]] std::uint64_t stream_seed(std::uint64_t campaign_seed, std::uint64_t index, RandomStream stream);

class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  std::uint64_t next();
  /// Uniform in [0, 1), 53 random bits.
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal (Box-Muller, one draw per two uniforms).
  double normal();

 private:
  std::uint64_t s_[4];
};

/// A unit quaternion [w, x, y, z] uniform on S^3 (so its rotation is uniform
/// on SO(3)): Shoemake, "Uniform random rotations", Graphics Gems III (1992).
[[nodiscard]] quadrotor::Quaternion uniform_rotation(Rng& rng);

}  // namespace qsddre::experiments
