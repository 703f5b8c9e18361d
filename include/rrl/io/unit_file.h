#pragma once
/// \file
/// A unit file (docs/FORMATS.md#unit-files) is a claim: "this is the result of unit ID of the
/// study with this digest", with a checksum over its own bytes, verified before a run adopts it
/// (--resume, scripts/merge_units.py). Its text is
///   {"format":"rrl-unit","version":2,"unit":ID,"study":DIGEST,"result":RESULT,"checksum":SUM}
/// on one line, where DIGEST is study_digest() of the study it belongs to and SUM the SHA-256 of
/// every byte before `,"checksum":`. A unit file holds no provenance: the same unit of the same
/// study is the same bytes whichever run, shard, process or machine made it.

#include <nlohmann/json.hpp>
#include <string>

namespace rrl::io {

inline constexpr const char* kUnitFormat = "rrl-unit";
inline constexpr int kUnitVersion = 2;

/// The digest naming a study: SHA-256 of the unit format's version, the program and the study's
/// JSON (everything that decides a unit's content: task, plant, settings, trials, seeds, ...).
std::string study_digest(const std::string& program, const nlohmann::json& study);

/// The text of unit `id`'s file: its result (JSON text) under the study `digest`.
std::string unit_file_text(const std::string& id, const std::string& digest,
                           const std::string& result);

/// The result (JSON text) of the unit file `text` read from `path`, verified to be unit `id` of
/// the study `digest` with a matching checksum; std::invalid_argument naming `path` and what
/// does not match otherwise.
std::string verified_unit_result(const std::string& text, const std::string& path,
                                 const std::string& id, const std::string& digest);

}  // namespace rrl::io
