#pragma once
/// \file
/// The pieces of a unit's content check (io::RunFolder::Options::check_unit), by which a resumed
/// study verifies each unit it adopts (study/unit_study.h): each throws std::invalid_argument
/// saying what does not hold, for the folder to refuse the unit by name.

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>

#include "rrl/io/text.h"

namespace rrl::study::unit_check {

/// The result as a JSON object.
inline nlohmann::json object(const std::string& text) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument("its result is not JSON");
  }
  if (!j.is_object()) throw std::invalid_argument("its result is not a JSON object");
  return j;
}

/// j[key], which must be there and of kind `kind` ("number", "boolean", "string", "array",
/// "object").
inline const nlohmann::json& member(const nlohmann::json& j, const char* key, const char* kind) {
  const auto it = j.find(key);
  if (it == j.end() || std::string(it->type_name()) != kind ||
      (it->is_number() && !std::isfinite(it->get<double>())))
    throw std::invalid_argument(std::string("its result has no ") + kind + " \"" + key + "\"");
  return *it;
}

/// j[key] as a number in [lo, hi].
inline double number(const nlohmann::json& j, const char* key, double lo, double hi) {
  const double v = member(j, key, "number").get<double>();
  if (!(v >= lo && v <= hi))
    throw std::invalid_argument(std::string("its result has ") + key + " " + io::shown_number(v) +
                                ", outside [" + io::shown_number(lo) + ", " + io::shown_number(hi) +
                                "]");
  return v;
}

/// The identity `id` must be one of `ids` (the batch's, where they are known up front).
inline void known(const std::string& id, const std::set<std::string>& ids) {
  if (ids.count(id) == 0) throw std::invalid_argument("not a unit of this study");
}

}  // namespace rrl::study::unit_check
