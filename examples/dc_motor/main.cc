// dc_motor: the swing-up of a pendulum driven through a DC motor with inductance (dc_motor.h),
// through the installed package only, with the library's default critic rate rule and no
// hand-tuned η (docs/TUTORIAL.md#11-the-dc-motor-example). One line of main gives the shipped
// programs' subcommands for this recipe (rrl/cli/task_program.h):
//
//   dc_motor learn --scheme vg-robust|vg-standard --out DIR [--trials N] [--controllers K] ...
//   dc_motor evaluate --controller DIR/controller-0.json [--tests N --seed S] ...
//   dc_motor max-param --controller DIR/controller-0.json --param L ...
// Exit codes: rrl::cli's (0 done, 2 bad input, 1 a failed write).

#include "dc_motor.h"
#include "rrl/cli/task_program.h"

int main(int argc, char** argv) {
  return rrl::cli::task_main<dc::DcMotorRecipe>(
      argc, argv, "dc_motor", "Swing-up of a pendulum driven through a DC motor with inductance",
      {"vg-robust", "vg-standard"});
}
