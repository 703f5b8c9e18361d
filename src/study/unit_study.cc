// The life cycle of a unit study (rrl/study/unit_study.h).

#include "rrl/study/unit_study.h"

#include <cstdio>
#include <utility>

#include "rrl/io/unit_file.h"
#include "rrl/run/cluster.h"
#include "rrl/study/ending.h"
#include "rrl/study/learning_run.h"
#include "rrl/study/stop.h"

namespace rrl::study {

namespace {

// A journal keeping units in `folder` (which must outlive it): read(id) is a unit the folder
// adopted (verified when it was claimed), keep writes a unit file.
run::Journal folder_journal(io::RunFolder& folder) {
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

long kept_units(const run::BatchResult& r) {
  long kept = 0;
  for (const run::Result& x : r.results) kept += x.has_value();
  return kept;
}

}  // namespace

std::optional<UnitFolder> search_units_folder(
    const std::string& result, bool resume, const std::string& program,
    const std::vector<std::string>& arguments, const nlohmann::json& study,
    std::function<void(const std::string&, const std::string&)> check_unit) {
  if (result.empty()) return std::nullopt;
  return UnitFolder{result + ".units",
                    {"--result",
                     program,
                     arguments,
                     {kUnitFiles},
                     !resume,
                     nullptr,
                     resume,
                     study,
                     {},
                     std::move(check_unit)}};
}

UnitStudy::UnitStudy(std::string name, const UnitRun& run, const std::optional<UnitFolder>& folder)
    : name_(std::move(name)),
      run_(run),
      shard_(run.shard.empty() ? run::Shard{} : run::parse_shard(run.shard)) {
  if (!folder || !run::is_root()) return;
  folder_.emplace(folder->path, folder->options);
  journal_ = folder_journal(*folder_);
}

run::BatchResult UnitStudy::run(const run::Batch& batch, Progress* progress, long remote_ticks,
                                bool everywhere) {
  run::BatchOptions options;
  options.threads = thread_count(run_.threads);
  options.journal = folder_ ? &journal_ : nullptr;
  options.stop = &stop_requested();
  options.everywhere = everywhere;
  options.shard = shard_;
  if (progress)
    options.on_remote_result = [progress, remote_ticks](int) {
      for (long t = 0; t < remote_ticks; ++t) progress->tick();
    };
  install_stop_handlers();
  return run::run_batch(batch, options);
}

std::optional<int> UnitStudy::ended_here(const run::BatchResult& r) {
  if (!run::is_root()) return r.stopped ? kInterrupted : 0;  // the root writes
  if (!r.partial || r.stopped) return std::nullopt;
  if (!folder_) return 0;
  folder_->finish("partial");
  print_result(name_ + ": shard " + std::to_string(shard_.index) + "/" +
               std::to_string(shard_.count) + ": " + std::to_string(kept_units(r)) + " of " +
               std::to_string(r.results.size()) + " units kept in " + folder_->path() +
               "; merge the shards with scripts/merge_units.py, then --resume\n");
  return 0;
}

int UnitStudy::interrupted(const run::BatchResult& r, const std::string& units) {
  finish(true);
  std::fprintf(stderr, "%s: interrupted: %ld of %zu %s kept in %s (--resume goes on from them)\n",
               name_.c_str(), kept_units(r), r.results.size(), units.c_str(),
               folder_ ? folder_->path().c_str() : "no folder");
  return kInterrupted;
}

void UnitStudy::finish(bool interrupted) {
  if (folder_) folder_->finish(interrupted ? "interrupted" : "complete");
}

}  // namespace rrl::study
