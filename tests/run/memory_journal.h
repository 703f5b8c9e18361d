#pragma once
// A journal of work units in memory (run::Journal over a map, safe from any thread): where the
// batch tests, in one process (run/batch_test.cc) and over MPI ranks (run/cluster_batch_check.cc),
// keep their units.

#include <map>
#include <mutex>
#include <string>

#include "rrl/run/batch.h"

namespace rrl::testing {

struct MemoryJournal {
  std::map<std::string, std::string> kept;  ///< by unit identity
  std::mutex mutex;

  /// A journal reading and keeping `kept` (this object must outlive it).
  run::Journal journal() {
    run::Journal j;
    j.read = [this](const std::string& id) -> run::Result {
      std::lock_guard<std::mutex> lock(mutex);
      const auto it = kept.find(id);
      return it == kept.end() ? run::Result() : run::Result(it->second);
    };
    j.keep = [this](const std::string& id, const std::string& text) {
      std::lock_guard<std::mutex> lock(mutex);
      kept[id] = text;
    };
    return j;
  }
};

}  // namespace rrl::testing
