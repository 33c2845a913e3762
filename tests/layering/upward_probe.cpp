// SPDX-License-Identifier: MIT
// Must not compile: planning sits below app, so app's headers are not on its include path.
#include "app/run_plan.h"
