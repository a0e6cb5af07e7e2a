#include "experiments/monte_carlo/random.hpp"

#include <cmath>
#include <numbers>

namespace qsddre::experiments {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t stream_seed(std::uint64_t campaign_seed, std::uint64_t index, RandomStream stream) {
  return splitmix64(splitmix64(splitmix64(campaign_seed) ^ index) ^ static_cast<std::uint64_t>(stream));
}

Rng::Rng(std::uint64_t seed) {
  for (auto& word : s_) word = seed = splitmix64(seed);  // never all zero: splitmix64 is a bijection
}

std::uint64_t Rng::next() {  // xoshiro256** (Blackman & Vigna 2018)
  const auto rotl = [](std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); };
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform() {
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

double Rng::normal() {
  const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

quadrotor::Quaternion uniform_rotation(Rng& rng) {
  const double u1 = rng.uniform();
  const double a = 2.0 * std::numbers::pi * rng.uniform();
  const double b = 2.0 * std::numbers::pi * rng.uniform();
  const double r1 = std::sqrt(1.0 - u1);
  const double r2 = std::sqrt(u1);
  return quadrotor::Quaternion(r2 * std::cos(b), r1 * std::sin(a), r1 * std::cos(a), r2 * std::sin(b));
}

}  // namespace qsddre::experiments
