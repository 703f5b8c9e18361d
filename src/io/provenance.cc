// The provenance object of rrl/io/provenance.h.

#include "rrl/io/provenance.h"

#include "rrl/version.h"

namespace rrl::io {

nlohmann::json provenance(const std::vector<std::string>& command_line) {
  const BuildInfo& b = build_info();
  return {{"rrl_version", b.version},   {"commit", b.commit},
          {"compiler", b.compiler},     {"standard_library", b.library},
          {"build_type", b.build_type}, {"command_line", command_line}};
}

}  // namespace rrl::io
