// SPDX-License-Identifier: MIT
// Control: planning may include what it links (optim, terrain, core).
#include "optim/optimizer.h"
#include "planning/planner.h"
#include "terrain/terrain.h"
