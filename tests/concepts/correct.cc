// The plant and problem of three_state.h without a mistake: this file must compile and run.
#include "three_state.h"

int main() { return concepts::make_learner().critic().size() == 75 ? 0 : 1; }
