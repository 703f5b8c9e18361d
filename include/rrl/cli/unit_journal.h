#pragma once
/// \file
/// The journal of a program's work units (run/batch.h) in its run folder: each finished unit as
/// `unit-<id>.json` (io/unit_file.h, docs/FORMATS.md#unit-files: the unit's result under its
/// study's digest, with a checksum), written atomically as it finishes (the folder's record
/// lists the units at the run's end), so that the same command with --resume goes on from them
/// (docs/CLUSTER.md#resume) once the run folder has verified each (io/output.h). A unit file
/// holds no provenance: it is the same bytes whichever run, shard or process made it, so that
/// shards merge (scripts/merge_units.py).

#include <CLI/CLI.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>

#include "rrl/cli/program.h"
#include "rrl/io/files.h"
#include "rrl/io/output.h"
#include "rrl/io/text.h"
#include "rrl/io/unit_file.h"
#include "rrl/run/batch.h"

namespace rrl::cli {

/// The name pattern of unit files, among a run folder's outputs.
inline constexpr const char* kUnitFiles = io::RunFolder::kUnitPattern;

/// A journal keeping units in `folder` (the root's; it must outlive the journal's use): read(id)
/// is a unit the folder adopted (verified when it was claimed), keep writes a unit file.
inline run::Journal folder_journal(io::RunFolder& folder) {
  run::Journal j;
  j.read = [&folder](const std::string& id) -> run::Result {
    const auto& adopted = folder.adopted_units();
    const auto it = adopted.find(id);
    if (it == adopted.end()) return std::nullopt;
    return it->second;
  };
  j.keep = [&folder](const std::string& id, const std::string& text) {
    folder.keep("unit-" + id + ".json", io::unit_file_text(id, folder.study_digest(), text));
  };
  return j;
}

/// The pieces of a unit's content check (io::RunFolder::Options::check_unit): each throws
/// std::invalid_argument saying what does not hold, for the folder to refuse the unit by name.
namespace unit_check {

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

}  // namespace unit_check

/// --shard K/N (one job of a job array computes every N-th unit; docs/CLUSTER.md#job-arrays).
inline CLI::Option* add_shard_flag(CLI::App& app, std::string& shard) {
  return app.add_option("--shard", shard,
                        "compute only the units K, K + N, ... of the study (K/N: one job of a job "
                        "array); the outputs come from merging the shards' units "
                        "(scripts/merge_units.py) and --resume");
}

/// The shard of --shard `text` (empty: the whole study).
inline run::Shard shard_of(const std::string& text) {
  return text.empty() ? run::Shard{} : run::parse_shard(text);
}

/// Ends a shard's run on the root: its units kept in `folder` (state "partial"), one line on
/// stdout saying so; exit 0.
inline int finish_shard(io::RunFolder& folder, const std::string& program, const run::Shard& s,
                        const run::BatchResult& r) {
  folder.finish("partial");
  long kept = 0;
  for (const run::Result& x : r.results) kept += x.has_value();
  print_result(program + ": shard " + std::to_string(s.index) + "/" + std::to_string(s.count) +
               ": " + std::to_string(kept) + " of " + std::to_string(r.results.size()) +
               " units kept in " + folder.path() +
               "; merge the shards with scripts/merge_units.py, then --resume\n");
  return 0;
}

}  // namespace rrl::cli
