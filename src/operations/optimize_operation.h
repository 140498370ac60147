#pragma once
// The recipe's "optimize" (§4.2.4): solvers/optimize_net.h run from a recipe
// operation's fields, one undo step, and refused when the result is infeasible.

#include "operations/recipe.h"

namespace wm {

// The recipe operation {"op": "optimize", "net": 0, "backend": "admm", "iterations": 500,
// "wfair": 0.1, "shearLimitDeg": 45, "anderson": true, "edgeTolerance": 1e-3, "timeLimit": 0,
// "acceptInfeasible": false, "polish": true}; an infeasible result fails the recipe
// (ErrorKind::Infeasible) unless acceptInfeasible is true.
void addOptimizeRecipeOperation(RecipeOperations& ops);

}  // namespace wm
