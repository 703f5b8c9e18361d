#pragma once
/// \file
/// The detection idiom of the concept checks (plant/concept.h, problem/concept.h,
/// approx/concept.h): `rrl::detected<Op, T...>` is true when the expression type Op<T...> is
/// well formed, and `rrl::detected_as<R, Op, T...>` when it is moreover exactly R.

#include <type_traits>

namespace rrl {

/// The detector behind `detected` (Void: the std::void_t of Op<T...> when well formed).
template <class Void, template <class...> class Op, class... T>
struct Detector {
  static constexpr bool value = false;
  using type = void;
};
template <template <class...> class Op, class... T>
struct Detector<std::void_t<Op<T...>>, Op, T...> {
  static constexpr bool value = true;
  using type = Op<T...>;
};

template <template <class...> class Op, class... T>
inline constexpr bool detected = Detector<void, Op, T...>::value;

/// Op<T...>'s type when well formed, void otherwise.
template <template <class...> class Op, class... T>
using detected_t = typename Detector<void, Op, T...>::type;

template <class R, template <class...> class Op, class... T>
inline constexpr bool detected_as = std::is_same_v<detected_t<Op, T...>, R>;

}  // namespace rrl
