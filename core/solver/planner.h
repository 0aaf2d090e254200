#pragma once
// The planner's settings: what the scene's water asks of the grid, the
// directions and the SH order at each preset (docs/solver.md). It implements
// resolve_settings (solver.h) and says why in the solve report.

#include <string>

#include "murk/core/scene/scene_desc.h"
#include "murk/core/solver/solver.h"

namespace murk::solver {

// Why the grid, the directions and the SH order are what they are: the
// report's decisions, from what resolve_settings recorded in the settings.
void report_plan(const SolverSettings& settings, const scene::SolverDesc& solver, const std::string& quadrature,
                 SolveReport& report);

}  // namespace murk::solver
