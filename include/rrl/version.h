#pragma once
/// \file
/// rrl's version, for library users: the numbers at compile time (this header is where the
/// version is written; CMakeLists.txt reads it from here), and build_info(), what built the
/// library linked in: the version, the git commit, the compiler and standard library, the build
/// type. The programs print it for --version and record it in every output (docs/FORMATS.md).

#include <string>

#define RRL_VERSION_MAJOR 0
#define RRL_VERSION_MINOR 2
#define RRL_VERSION_PATCH 0
/// One number that grows with each release: 10000 * major + 100 * minor + patch.
#define RRL_VERSION (RRL_VERSION_MAJOR * 10000 + RRL_VERSION_MINOR * 100 + RRL_VERSION_PATCH)

namespace rrl {

struct BuildInfo {
  std::string version;     ///< "0.2.0"
  std::string commit;      ///< the full git hash, "-dirty" appended with uncommitted changes;
                           ///< "unknown" when built outside a git checkout
  std::string compiler;    ///< "GCC 12.2.0", "Clang 14.0.6"
  std::string library;     ///< the C++ standard library: "libstdc++ 20230528", "libc++ 14000"
  std::string build_type;  ///< CMAKE_BUILD_TYPE, "+sanitize" with RRL_SANITIZE
};

/// What built the rrl library this program links (not the caller's compiler).
const BuildInfo& build_info();

/// "NAME rrl 0.2.0 (commit 1a2b3c4…, GCC 12.2.0, libstdc++ 20230528, Release)": a program's
/// --version line.
std::string version_line(const std::string& program);

}  // namespace rrl
