// The CLI11 validators of rrl/cli/validators.h, on io/text.h's number rule.

#include "rrl/cli/validators.h"

#include <stdexcept>
#include <string>

#include "rrl/io/text.h"

namespace rrl::cli {

CLI::Validator number_in(const study::NumberRange& range) {
  return CLI::Validator([range](std::string& s) { return study::refusal(range, s); }, "NUMBER");
}

CLI::Validator finite_number() { return number_in(study::limits::kFinite); }
CLI::Validator positive_number() { return number_in(study::limits::kPositive); }

CLI::Validator whole_in(const study::WholeRange& range) {
  return CLI::Validator([range](std::string& s) { return study::refusal(range, s); }, "INTEGER");
}

CLI::Validator positive_int() { return whole_in(study::limits::kPositiveInt); }
CLI::Validator nonnegative_int() { return whole_in(study::limits::kNonnegativeInt); }
CLI::Validator seed() { return whole_in(study::limits::kSeed); }

CLI::Validator non_empty() {
  return CLI::Validator([](std::string& s) { return study::refusal(study::limits::kNonEmpty, s); },
                        "NONEMPTY");
}

std::vector<double> number_list(const std::string& text, const std::string& what,
                                const CLI::Validator& each) {
  return io::parse_number_list(text, what, [&each](const std::string& part) {
    std::string value = part;
    return each(value);
  });
}

}  // namespace rrl::cli
