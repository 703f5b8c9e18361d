// The program frame of rrl/cli/program.h.

#include "rrl/cli/program.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <stdexcept>

#include "rrl/io/text.h"
#include "rrl/learn/learner.h"
#include "rrl/run/cluster.h"
#include "rrl/version.h"

namespace rrl::cli {

void print_result(const std::string& text) {
  errno = 0;
  const bool ok =
      std::fwrite(text.data(), 1, text.size(), stdout) == text.size() && std::fflush(stdout) == 0;
  if (!ok)
    throw std::runtime_error(std::string("cannot write standard output: ") +
                             (errno ? std::strerror(errno) : "write failed"));
}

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

// The frame of run(), before the study's processes end (run::finish).
int run_body(CLI::App& app, const std::vector<std::string>& argv,
             const std::function<int()>& body) {
  const std::string name = app.get_name();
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
  try {
    run::cluster();  // MPI started, under a launcher (run/cluster.h)
    const int code = body();
    print_result("");  // anything still buffered must arrive too
    return code;
  } catch (const std::invalid_argument& e) {
    print_error(name, e.what());
    return kBadInput;
  } catch (const learn::DivergenceError& e) {
    print_error(name, e.what());
    return kDiverged;
  } catch (const std::bad_alloc&) {
    print_error(name, "out of memory");
    return kEnvironmentFailure;
  } catch (const std::exception& e) {
    print_error(name, e.what());
    return kEnvironmentFailure;
  }
}

}  // namespace

int run(CLI::App& app, const std::vector<std::string>& argv, const std::function<int()>& body) {
  return run::finish(run_body(app, argv, body));
}

int run(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  return run(app, arguments(argc, argv), body);
}

}  // namespace rrl::cli
