// SPDX-License-Identifier: MIT
// Must not compile: figures links results, but results/algorithm_json.h is private to results.
#include "results/algorithm_json.h"
