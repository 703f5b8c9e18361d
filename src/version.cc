// build_info() of rrl/version.h. The commit comes from rrl_commit.h, which cmake/commit.cmake
// rewrites at every build when the checkout's HEAD or its dirty state changes.

#include "rrl/version.h"

#include "rrl_commit.h"

namespace rrl {

namespace {

#define RRL_STRINGIZE_(x) #x
#define RRL_STRINGIZE(x) RRL_STRINGIZE_(x)

std::string compiler() {
#if defined(__clang__)
  return "Clang " __clang_version__;
#elif defined(__GNUC__)
  return "GCC " RRL_STRINGIZE(__GNUC__) "." RRL_STRINGIZE(__GNUC_MINOR__) "." RRL_STRINGIZE(
      __GNUC_PATCHLEVEL__);
#else
  return "unknown compiler";
#endif
}

std::string standard_library() {
#if defined(_LIBCPP_VERSION)
  return "libc++ " RRL_STRINGIZE(_LIBCPP_VERSION);
#elif defined(__GLIBCXX__)
  return "libstdc++ " RRL_STRINGIZE(__GLIBCXX__);
#else
  return "unknown standard library";
#endif
}

std::string trimmed(std::string s) {
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

}  // namespace

const BuildInfo& build_info() {
  static const BuildInfo info{RRL_STRINGIZE(RRL_VERSION_MAJOR) "." RRL_STRINGIZE(
                                  RRL_VERSION_MINOR) "." RRL_STRINGIZE(RRL_VERSION_PATCH),
                              RRL_COMMIT, trimmed(compiler()), standard_library(), RRL_BUILD_TYPE};
  return info;
}

std::string version_line(const std::string& program) {
  const BuildInfo& b = build_info();
  return program + " rrl " + b.version + " (commit " + b.commit + ", " + b.compiler + ", " +
         b.library + ", " + b.build_type + ")";
}

}  // namespace rrl
