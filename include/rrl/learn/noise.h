#pragma once
/// \file
/// Exploration noise (section 4, "Exploration strategy"): low-pass filtered Gaussian noise
///   τ_n ṅ = -n + σ N(t),
/// discretised exactly as an Ornstein-Uhlenbeck process whose stationary standard deviation is σ:
///   n ← a n + σ √(1 - a²) ξ,  a = exp(-Δt/τ_n),  ξ ~ N(0, 1).
/// (The paper does not say how N(t) is scaled in discrete time; with this choice σ is the size
/// of the perturbation, as its "sizes of the perturbation σ_u and σ_w" suggests.)
/// And the modulation of σ by the value (Gullapalli 1990, section 4.2.1):
///   σ_u = σ_u⁰ min[1, max[0, (V1 - V)/(V1 - V0)]],  σ_w = σ_w⁰ min[1, max[0, (V - V0)/(V1 - V0)]].

#include <algorithm>
#include <cmath>

#include "rrl/random.h"

namespace rrl::learn {

/// A vector of independent filtered-noise channels.
template <int N>
class FilteredNoise {
 public:
  FilteredNoise(double dt, double tau_n) : a_(std::exp(-dt / tau_n)), b_(std::sqrt(1.0 - a_ * a_)) {
    reset();
  }
  void reset() {
    for (double& v : n_) v = 0.0;
  }
  /// Advances every channel by one step with standard deviation sigma; returns channel i.
  template <class Rng>
  void step(double sigma, Rng& rng) {
    for (int i = 0; i < (N > 0 ? N : 1); ++i) {
      n_[i] = a_ * n_[i] + sigma * b_ * normal_(rng);
    }
  }
  /// Channel i, n_i.
  double operator[](int i) const { return n_[i]; }

 private:
  double a_, b_;
  double n_[N > 0 ? N : 1];
  StandardNormal normal_;
};

/// The value-modulated noise sizes of section 4.2.1.
inline double control_noise_scale(double sigma0, double v, double v0, double v1) {
  return sigma0 * std::min(1.0, std::max(0.0, (v1 - v) / (v1 - v0)));
}
inline double disturbance_noise_scale(double sigma0, double v, double v0, double v1) {
  return sigma0 * std::min(1.0, std::max(0.0, (v - v0) / (v1 - v0)));
}

}  // namespace rrl::learn
