#pragma once
/// \file
/// JSON forms of rrl's objects (NGnet, costs, plant parameters; settings: io/settings.h), with
/// readers that check everything they read and say what is wrong in one line
/// (std::invalid_argument).

#include <Eigen/Core>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "rrl/approx/ngnet.h"
#include "rrl/plant/parameters.h"
#include "rrl/reward/channel_cost.h"
#include "rrl/reward/costs.h"

namespace rrl::io {

using nlohmann::json;

/// A vector (one row or one column) as a JSON array, any other matrix as an array of its rows.
inline json matrix_json(const Eigen::MatrixXd& m) {
  if (m.rows() == 1 || m.cols() == 1) {
    json v = json::array();
    for (int i = 0; i < m.size(); ++i) v.push_back(m(i));
    return v;
  }
  json rows = json::array();
  for (int i = 0; i < m.rows(); ++i) {
    json r = json::array();
    for (int j = 0; j < m.cols(); ++j) r.push_back(m(i, j));
    rows.push_back(r);
  }
  return rows;
}

/// Throws std::invalid_argument("<where>: <what>").
[[noreturn]] inline void bad(const std::string& where, const std::string& what) {
  throw std::invalid_argument(where + ": " + what);
}

/// The member `key` of object `j`, which must exist.
inline const json& member(const json& j, const char* key, const std::string& where) {
  if (!j.is_object()) bad(where, "expected an object");
  const auto it = j.find(key);
  if (it == j.end()) bad(where, std::string("missing \"") + key + "\"");
  return *it;
}
/// A finite number.
inline double number(const json& j, const char* key, const std::string& where) {
  const json& v = member(j, key, where);
  if (!v.is_number()) bad(where, std::string("\"") + key + "\" must be a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) bad(where, std::string("\"") + key + "\" must be finite");
  return d;
}
/// A number that may be +infinity, written as the string "inf".
inline double number_or_inf(const json& j, const char* key, const std::string& where) {
  const json& v = member(j, key, where);
  if (v.is_string() && v.get<std::string>() == "inf")
    return std::numeric_limits<double>::infinity();
  return number(j, key, where);
}
inline json inf_or_number(double v) { return std::isinf(v) ? json("inf") : json(v); }
inline int integer(const json& j, const char* key, const std::string& where) {
  const json& v = member(j, key, where);
  if (!v.is_number_integer()) bad(where, std::string("\"") + key + "\" must be an integer");
  if (v.is_number_unsigned()
          ? v.get<unsigned long long>() > 2147483647ull
          : (v.get<long long>() > 2147483647ll || v.get<long long>() < -2147483647ll))
    bad(where, std::string("\"") + key + "\" is out of range");
  return static_cast<int>(v.get<long long>());
}
inline std::string string(const json& j, const char* key, const std::string& where) {
  const json& v = member(j, key, where);
  if (!v.is_string()) bad(where, std::string("\"") + key + "\" must be a string");
  return v.get<std::string>();
}
inline bool boolean(const json& j, const char* key, const std::string& where) {
  const json& v = member(j, key, where);
  if (!v.is_boolean()) bad(where, std::string("\"") + key + "\" must be true or false");
  return v.get<bool>();
}

// ---- NGnet ----
/// The largest NGnet a file may describe, in bases (the product of the axis counts; the
/// cart-pole's is 21,609): its weights take 400 MB per output.
inline constexpr long long kMaxNGnetBases = 50'000'000;

inline json to_json(const approx::NGnet& net) {
  json axes = json::array();
  for (const approx::Axis& a : net.axes()) {
    axes.push_back({{"lo", a.lo}, {"hi", a.hi}, {"count", a.count}, {"periodic", a.periodic}});
    if (a.wrap) axes.back()["wrap"] = true;  // only then: files of other axes stay as they were
  }
  json weights = json::array();
  for (int o = 0; o < net.outputs(); ++o) {
    json row = json::array();
    for (int k = 0; k < net.size(); ++k) row.push_back(net.weights()(o, k));
    weights.push_back(std::move(row));
  }
  return {{"axes", axes}, {"window_radius", net.window_radius()}, {"weights", weights}};
}

inline approx::NGnet ngnet_from_json(const json& j, const std::string& where) {
  const json& axes_json = member(j, "axes", where);
  if (!axes_json.is_array() || axes_json.empty()) bad(where, "\"axes\" must be a non-empty array");
  std::vector<approx::Axis> axes;
  for (size_t d = 0; d < axes_json.size(); ++d) {
    const std::string w = where + ".axes[" + std::to_string(d) + "]";
    approx::Axis a{number(axes_json[d], "lo", w), number(axes_json[d], "hi", w),
                   integer(axes_json[d], "count", w), boolean(axes_json[d], "periodic", w)};
    a.wrap = axes_json[d].is_object() && axes_json[d].contains("wrap") &&
             boolean(axes_json[d], "wrap", w);  // absent: false
    if (a.count < 1) bad(w, "grid size must be >= 1");
    if (!(a.hi > a.lo)) bad(w, "needs lo < hi");
    if (a.periodic && a.wrap) bad(w, "\"periodic\" and \"wrap\" exclude each other");
    axes.push_back(a);
  }
  if (axes.size() > static_cast<size_t>(approx::NGnet::kMaxDims)) bad(where, "too many axes");
  // The number of bases, overflow-safe (every count is in [1, 2^31)), checked against the limit
  // and against every stored row before the network (rows × bases weights) is allocated: a file
  // of a few bytes must not make the reader allocate gigabytes.
  long long bases = 1;
  for (const approx::Axis& a : axes) {
    if (a.count > kMaxNGnetBases / bases)
      bad(where, "grid too large (more than " + std::to_string(kMaxNGnetBases) + " bases)");
    bases *= a.count;
  }
  const int radius = integer(j, "window_radius", where);
  if (radius < 0 || radius > 10000) bad(where, "\"window_radius\" must be between 0 and 10000");
  const json& w = member(j, "weights", where);
  if (!w.is_array() || w.empty()) bad(where, "\"weights\" must be a non-empty array of rows");
  for (size_t o = 0; o < w.size(); ++o)
    if (!w[o].is_array() || w[o].size() != static_cast<size_t>(bases))
      bad(where, "weight row " + std::to_string(o) + " must hold " + std::to_string(bases) +
                     " numbers (the product of the axis counts)");
  approx::NGnet net(axes, static_cast<int>(w.size()), radius);
  for (size_t o = 0; o < w.size(); ++o) {
    for (int k = 0; k < net.size(); ++k) {
      if (!w[o][k].is_number()) bad(where, "weights must be numbers");
      const double v = w[o][k].get<double>();
      if (!std::isfinite(v)) bad(where, "weights must be finite");
      net.weights()(o, k) = v;
    }
  }
  return net;
}

// ---- costs ----
inline json to_json(const reward::QuadraticCost& c) {
  return {{"type", "quadratic"}, {"weight", inf_or_number(c.weight)}};
}
inline json to_json(const reward::SaturatingCost& c) {
  return {{"type", "saturating"}, {"scale", c.scale}, {"maximum", c.maximum}};
}
inline void from_json_checked(const json& j, reward::QuadraticCost* c, const std::string& where) {
  if (string(j, "type", where) != "quadratic") bad(where, "expected a quadratic cost");
  c->weight = number_or_inf(j, "weight", where);
  if (!(c->weight > 0)) bad(where, "cost weight must be > 0");
}
inline void from_json_checked(const json& j, reward::SaturatingCost* c, const std::string& where) {
  if (string(j, "type", where) != "saturating") bad(where, "expected a saturating cost");
  c->scale = number(j, "scale", where);
  c->maximum = number(j, "maximum", where);
  if (!(c->scale > 0 && c->maximum > 0)) bad(where, "cost scale and maximum must be > 0");
}
inline json to_json(const reward::ChannelCost& c) {
  return {{"type", "channel"},
          {"form", c.saturating() ? "saturating" : "quadratic"},
          {"weight", inf_or_number(c.weight)},
          {"maximum", inf_or_number(c.maximum)}};
}
inline void from_json_checked(const json& j, reward::ChannelCost* c, const std::string& where) {
  if (string(j, "type", where) != "channel") bad(where, "expected a channel cost");
  const std::string form = string(j, "form", where);
  if (form != "quadratic" && form != "saturating")
    bad(where, "channel cost form must be \"quadratic\" or \"saturating\"");
  c->form = form == "saturating" ? reward::CostForm::kSaturating : reward::CostForm::kQuadratic;
  c->weight = number_or_inf(j, "weight", where);
  c->maximum = number_or_inf(j, "maximum", where);
  try {
    c->validate();
  } catch (const std::invalid_argument& e) {
    bad(where, e.what());
  }
}

// ---- plant parameters, by name ----
template <class Plant>
json parameters_to_json(const Plant& plant) {
  json j = json::object();
  for (const auto& p : Plant::parameters()) j[p.name] = plant.*(p.field);
  return j;
}
template <class Plant>
void parameters_from_json(const json& j, Plant* plant, const std::string& where) {
  if (!j.is_object()) bad(where, "expected an object of parameters");
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!it->is_number()) bad(where, "parameter " + it.key() + " must be a number");
    try {
      plant::set_parameter(*plant, it.key(), it->get<double>());
    } catch (const std::invalid_argument& e) {
      bad(where, e.what());
    }
  }
  // Every parameter is given: a file without one must not run on a default silently.
  for (const auto& p : Plant::parameters())
    if (!j.contains(p.name)) bad(where, std::string("missing parameter \"") + p.name + "\"");
}

}  // namespace rrl::io
