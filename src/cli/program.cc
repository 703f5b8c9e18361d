// The program frame of rrl/cli/program.h.

#include "rrl/cli/program.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <new>
#include <stdexcept>

#include "rrl/io/memory.h"
#include "rrl/io/text.h"
#include "rrl/learn/learner.h"
#include "rrl/run/cluster.h"
#include "rrl/version.h"

namespace rrl::cli {

void print_error(const std::string& program, const std::string& what) {
  std::fprintf(stderr, "%s: error: %s\n", program.c_str(), io::one_line(what).c_str());
}

std::vector<std::string> arguments(int argc, char** argv) {
  return std::vector<std::string>(argv, argv + argc);
}

namespace {

// The subcommand a parse error arose in ("max-param: "), or nothing: CLI11's messages do not
// say which subcommand refused a flag.
std::string subcommand_prefix(const CLI::App& app) {
  std::string prefix;
  for (const CLI::App* sub = &app; !sub->get_subcommands().empty();) {
    sub = sub->get_subcommands().front();
    prefix += sub->get_name() + ": ";
  }
  return prefix;
}

// CLI11's "A subcommand is required" names neither the word given nor the subcommands there
// are: say both. Other errors as CLI11 gives them.
std::string parse_error(const CLI::App& app, const CLI::ParseError& e) {
  const auto subcommands = app.get_subcommands([](const CLI::App*) { return true; });
  const bool missing_subcommand = dynamic_cast<const CLI::RequiredError*>(&e) &&
                                  app.get_require_subcommand_min() > 0 &&
                                  app.get_subcommands().empty();
  if (!missing_subcommand) return subcommand_prefix(app) + e.what();
  std::string names;
  for (size_t i = 0; i < subcommands.size(); ++i)
    names += (i == 0                        ? ""
              : i + 1 == subcommands.size() ? " or "
                                            : ", ") +
             subcommands[i]->get_name();
  const std::vector<std::string> rest = app.remaining();
  if (!rest.empty() && rest[0].rfind('-', 0) != 0)  // a word where the subcommand goes
    return "unknown subcommand " + io::quoted(rest[0]) + ": expected " + names;
  return "a subcommand is required: " + names;
}

// CLI11 reads the arguments last first.
void parse(CLI::App& app, const std::vector<std::string>& argv) {
  std::vector<std::string> reversed(argv.rbegin(), argv.rend());
  if (!reversed.empty()) reversed.pop_back();  // argv[0]
  app.parse(reversed);
}

// What to print when memory runs out, composed at the start (printing it allocates nothing),
// and a reserve released when an allocation first fails, so that the destructors that run
// while the std::bad_alloc unwinds can still allocate (nlohmann::json's does).
char out_of_memory_line[512] = "error: out of memory\n";
std::atomic<char*> reserve{nullptr};
std::terminate_handler previous_terminate = nullptr;

void print_out_of_memory() {
  const ssize_t ignored =
      ::write(STDERR_FILENO, out_of_memory_line, std::strlen(out_of_memory_line));
  (void)ignored;
}

void on_allocation_failure() {
  if (char* r = reserve.exchange(nullptr)) std::free(r);
  throw std::bad_alloc();
}

// std::bad_alloc where no handler can take it (thrown by a destructor or another noexcept
// function while an allocation failure unwinds): the same line and exit 1, never SIGABRT.
[[noreturn]] void on_terminate() {
  if (const std::exception_ptr e = std::current_exception()) {
    try {
      std::rethrow_exception(e);
    } catch (const std::bad_alloc&) {
      print_out_of_memory();
      std::_Exit(kEnvironmentFailure);
    } catch (...) {
    }
  }
  if (previous_terminate) previous_terminate();
  std::abort();
}

// The frame of run(), before the study's processes end (run::finish). MPI starts when the work
// first asks for the study's processes (run/cluster.h), so a program that cannot use them can
// refuse before it (run::refuse_several_processes).
int run_body(CLI::App& app, const std::vector<std::string>& argv,
             const std::function<int()>& body) {
  const std::string name = app.get_name();
  try {
    if (!app.get_version_ptr())
      app.set_version_flag("--version", version_line(name), "Print rrl's version and commit, exit");
    try {
      parse(app, argv);
    } catch (const CLI::CallForVersion& e) {
      return app.exit(e);
    } catch (const CLI::CallForHelp& e) {
      return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
      return app.exit(e);
    } catch (const CLI::ParseError& e) {
      print_error(name, parse_error(app, e));
      return kBadInput;
    }
    const int code = body();
    print_result("");  // anything still buffered must arrive too
    return code;
  } catch (const std::invalid_argument& e) {
    print_error(name, e.what());
    return kBadInput;
  } catch (const rrl::DivergenceError& e) {
    print_error(name, e.what());
    return kDiverged;
  } catch (const std::bad_alloc&) {
    print_out_of_memory();
    return kEnvironmentFailure;
  } catch (const std::exception& e) {
    print_error(name, e.what());
    return kEnvironmentFailure;
  } catch (...) {
    print_error(name, "unknown error");
    return kEnvironmentFailure;
  }
}

}  // namespace

// The handlers, then the line naming `name` and the limit, and the reserve (64 MiB, at most a
// sixteenth of the limit).
void guard_memory(const char* name) noexcept {
  std::set_new_handler(on_allocation_failure);
  if (!previous_terminate) previous_terminate = std::set_terminate(on_terminate);
  std::snprintf(out_of_memory_line, sizeof out_of_memory_line, "%s: error: out of memory\n", name);
  try {
    const io::MemoryLimit limit = io::available_memory();
    std::snprintf(out_of_memory_line, sizeof out_of_memory_line,
                  "%s: error: out of memory (this process may use %s: %s)\n", name,
                  io::format_bytes(static_cast<double>(limit.bytes)).c_str(), limit.source.c_str());
    const std::uint64_t bytes = std::min<std::uint64_t>(std::uint64_t{64} << 20, limit.bytes / 16);
    std::free(reserve.exchange(nullptr));
    reserve = static_cast<char*>(std::malloc(bytes));
  } catch (const std::bad_alloc&) {  // the line without the limit, and no reserve
  }
}

int run(CLI::App& app, const std::vector<std::string>& argv, const std::function<int()>& body) {
  // A write beyond the file-size limit (ulimit -f) fails with EFBIG, as a full disk does, rather
  // than killing the program: its run folder is cleaned and the record says "failed".
  std::signal(SIGXFSZ, SIG_IGN);
  run::mute_other_ranks();  // under a launcher, only rank 0 prints, a parse error included
  int code = kEnvironmentFailure;
  try {
    guard_memory(app.get_name().c_str());
    code = run_body(app, argv, body);
  } catch (const std::bad_alloc&) {  // while printing another error
    print_out_of_memory();
  }
  return run::finish(code);
}

int run(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  return run(app, arguments(argc, argv), body);
}

}  // namespace rrl::cli
