// The plant or problem with one mistake (three_state.h); this file must not compile.
#define MISTAKE_STATE_TYPE
#include "three_state.h"

int main() { return concepts::make_learner().critic().size() > 0 ? 0 : 1; }
