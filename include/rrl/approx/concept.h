#pragma once
/// \file
/// The approximator concept of approx/features.h, checked: `static_assert(
/// rrl::approx::check_approximator<A>())` stops a compilation at the first member A lacks or has
/// with the wrong signature, with one message that names it. The learner checks its critic,
/// actor and model types with it (learn/learner.h).

#include <ceres/jet.h>

#include <Eigen/Core>
#include <type_traits>
#include <utility>

#include "rrl/approx/features.h"
#include "rrl/detect.h"

namespace rrl::approx {

namespace concept_ops {
template <class A>
using Dims = decltype(std::declval<const A&>().dims());
template <class A>
using Size = decltype(std::declval<const A&>().size());
template <class A>
using Outputs = decltype(std::declval<const A&>().outputs());
template <class A>
using Weights = decltype(std::declval<A&>().weights());
template <class A>
using MakeFeatures = decltype(std::declval<const A&>().make_features());
template <class A>
using FeaturesOf = decltype(std::declval<const A&>().features(std::declval<const double*>(),
                                                              std::declval<Features*>(), true, 0));
template <class A>
using Value = decltype(std::declval<const A&>().value(std::declval<const Features&>(), 0));
template <class A>
using Gradient = decltype(std::declval<const A&>().gradient(std::declval<const Features&>(),
                                                            std::declval<double*>(), 0));
template <class A, class T>
using Evaluate = decltype(std::declval<const A&>().template evaluate<T>(std::declval<const T*>(),
                                                                        std::declval<T*>()));
template <class A>
using EvaluateDouble = Evaluate<A, double>;
template <class A>
using EvaluateJet = Evaluate<A, ceres::Jet<double, 2>>;
}  // namespace concept_ops

template <class>
inline constexpr bool kApproximatorConceptFailed = false;

/// True for an approximator of the concept; otherwise a static_assert names the first member
/// missing or wrong (approx/features.h lists them).
template <class A>
constexpr bool check_approximator() {
  using namespace concept_ops;
  if constexpr (!detected_as<int, Dims, A> || !detected_as<int, Size, A> ||
                !detected_as<int, Outputs, A>) {
    static_assert(kApproximatorConceptFailed<A>,
                  "rrl approximator concept (rrl/approx/features.h): needs `int dims() const;`, "
                  "`int size() const;` and `int outputs() const;`");
    return false;
  } else if constexpr (!detected_as<Eigen::MatrixXd&, Weights, A>) {
    static_assert(kApproximatorConceptFailed<A>,
                  "rrl approximator concept (rrl/approx/features.h): needs `Eigen::MatrixXd& "
                  "weights();` (outputs × size)");
    return false;
  } else if constexpr (!detected_as<Features, MakeFeatures, A> || !detected<FeaturesOf, A>) {
    static_assert(kApproximatorConceptFailed<A>,
                  "rrl approximator concept (rrl/approx/features.h): needs `Features "
                  "make_features() const;` and `void features(const double* x, Features* f, bool "
                  "with_gradient, int keep_axes) const;`");
    return false;
  } else if constexpr (!detected_as<double, Value, A> || !detected<Gradient, A>) {
    static_assert(kApproximatorConceptFailed<A>,
                  "rrl approximator concept (rrl/approx/features.h): needs `double value(const "
                  "Features&, int o) const;` and `void gradient(const Features&, double* grad, "
                  "int o) const;`");
    return false;
  } else if constexpr (!detected<EvaluateDouble, A> || !detected<EvaluateJet, A>) {
    static_assert(kApproximatorConceptFailed<A>,
                  "rrl approximator concept (rrl/approx/features.h): needs `template <class T> "
                  "void evaluate(const T* x, T* out) const;` for T = double and ceres::Jet");
    return false;
  } else {
    return true;
  }
}

}  // namespace rrl::approx
