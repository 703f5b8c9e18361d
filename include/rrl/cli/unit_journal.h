#pragma once
/// \file
/// The journal of a program's work units (run/batch.h) in its run folder: each finished unit as
/// `unit-<id>.json` (docs/FORMATS.md#unit-files: {"format": "rrl-unit", "version": 1, "unit":
/// id, "result": the unit's result}), written atomically as it finishes (the folder's record
/// lists the units at the run's end), so that the same command with --resume goes on from them
/// (docs/CLUSTER.md#resume). A unit file holds no provenance: it is the same bytes whichever
/// run, shard or process made it, so that shards merge (scripts/merge_units.py).

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "rrl/cli/program.h"
#include "rrl/io/files.h"
#include "rrl/io/output.h"
#include "rrl/run/batch.h"

namespace rrl::cli {

/// The name pattern of unit files, among a run folder's outputs.
inline constexpr const char* kUnitFiles = io::RunFolder::kUnitPattern;

/// The unit files' format (docs/FORMATS.md#unit-files).
inline constexpr const char* kUnitFormat = "rrl-unit";
inline constexpr int kUnitVersion = 1;

/// A journal keeping units in `folder` (the root's; it must outlive the journal's use). A kept
/// file that is not the unit it is named for is bad input (std::invalid_argument).
inline run::Journal folder_journal(io::RunFolder& folder) {
  run::Journal j;
  j.read = [&folder](const std::string& id) -> run::Result {
    const std::string name = "unit-" + id + ".json", path = folder.path() + "/" + name;
    if (folder.kept_units().count(name) == 0) return std::nullopt;
    nlohmann::json unit;
    try {
      unit = nlohmann::json::parse(io::read_file(path));
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument(path + ": not JSON: " + e.what());
    }
    if (!unit.is_object() || unit.value("format", "") != kUnitFormat ||
        unit.value("unit", "") != id || !unit.contains("result"))
      throw std::invalid_argument(path + ": not the unit file of unit " + id);
    return unit["result"].dump();
  };
  j.keep = [&folder](const std::string& id, const std::string& text) {
    const nlohmann::json unit = {{"format", kUnitFormat},
                                 {"version", kUnitVersion},
                                 {"unit", id},
                                 {"result", nlohmann::json::parse(text)}};
    folder.keep("unit-" + id + ".json", unit.dump() + "\n");
  };
  return j;
}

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
