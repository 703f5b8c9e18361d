// zoo: plants nobody tuned, each with its problem and its recipe in one header (furuta.h,
// compliant_pendulum.h, ball_beam.h, and the DC motor of examples/dc_motor), learned with
// LearnerSettings{} and the channel costs of rules.h. One program for all of them:
//
//   zoo PLANT learn --scheme vg-robust|vg-standard --out DIR [--trials N] [--controllers K] ...
//   zoo PLANT evaluate --controller DIR/controller-0.json [--tests N --seed S] ...
//   zoo PLANT max-param --controller DIR/controller-0.json --param NAME ...
//
// with the subcommands and flags of rrl/cli/task_program.h after PLANT. Exit codes: rrl::cli's
// (0 done, 2 bad input, 1 a failed write); a missing or unknown PLANT is bad input.

#include <cstdio>
#include <string>

#include "../dc_motor/dc_motor.h"
#include "ball_beam.h"
#include "compliant_pendulum.h"
#include "furuta.h"
#include "rrl/cli/task_program.h"

namespace {

struct Entry {
  const char* name;
  const char* description;
  int (*main)(int, char**, const std::string&, const std::string&);
};

template <class Recipe>
int run_plant(int argc, char** argv, const std::string& program, const std::string& description) {
  return rrl::cli::task_main<Recipe>(argc, argv, program, description,
                                     {"vg-robust", "vg-standard"});
}

const Entry kPlants[] = {
    {"dc_motor", "Swing-up of a pendulum driven through a DC motor with inductance",
     run_plant<dc::DcMotorRecipe>},
    {"furuta", "Swing-up of a Furuta (rotary inverted) pendulum, QUBE-Servo 2 parameters",
     run_plant<zoo::FurutaRecipe>},
    {"compliant_pendulum", "Swing-up of a pendulum driven through a series-elastic joint",
     run_plant<zoo::CompliantRecipe>},
    {"ball_beam", "Regulation of a ball on a beam to the beam's centre",
     run_plant<zoo::BallBeamRecipe>},
};

std::string plant_names() {
  std::string names;
  for (const Entry& e : kPlants) names += (names.empty() ? "" : ", ") + std::string(e.name);
  return names;
}

void print_help() {
  std::printf(
      "Plants nobody tuned, learned with the library's default settings\n"
      "Usage: zoo PLANT SUBCOMMAND [OPTIONS]  (zoo PLANT --help for the subcommands)\n\n"
      "Plants:\n");
  for (const Entry& e : kPlants) std::printf("  %-20s %s\n", e.name, e.description);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string plant = argc > 1 ? argv[1] : "";
  if (plant == "--help" || plant == "-h") {
    print_help();
    return 0;
  }
  for (const Entry& e : kPlants)
    if (plant == e.name) return e.main(argc - 1, argv + 1, "zoo " + plant, e.description);
  std::fprintf(stderr, "zoo: error: %s (plants: %s; zoo --help)\n",
               plant.empty() ? "no PLANT given" : ("unknown plant '" + plant + "'").c_str(),
               plant_names().c_str());
  return rrl::study::kBadInput;
}
