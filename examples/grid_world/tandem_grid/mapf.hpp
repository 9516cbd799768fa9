// SPDX-License-Identifier: MIT
#pragma once
/// \file The grid world's motion layer: one-shot multi-agent path finding, one algorithm per
/// header under `motion/`, all sharing one prepared instance, one space-time search and one
/// validator.
///
/// - motion/problem.hpp: `MapfProblem`, `MapfResult`, `MapfOptions`, `MapfStatus`.
/// - motion/instance.hpp: `check_problem`, the prepared form every solver works on.
/// - motion/validate.hpp: `validate_solution`.
/// - motion/space_time_search.hpp: the single-agent space-time A*.
/// - motion/reservation_table.hpp: the planned paths by cell and step.
/// - motion/prioritized.hpp: `solve_prioritized` (PP with restarts).
/// - motion/pibt.hpp: PIBT, one step of every agent (LaCAM's configuration generator).
/// - motion/lacam.hpp: `solve_lacam` (LaCAM*, complete and anytime).
/// - motion/eecbs.hpp: `solve_eecbs` (bounded-suboptimal), `solve_cbs` (optimal).
/// - motion/focal_search.hpp: their low level (constraints, conflict counts, focal A*).
/// - motion/lns.hpp: large-neighbourhood search (anytime improvement of a solution).
/// - motion/sipp.hpp: safe-interval path planning against a reservation table.
/// - motion/blocking.hpp: who blocks whom (pairs with no joint solution).
/// - motion/solve.hpp: `solve_mapf` (the default: PP first, then LaCAM*), solvers by name.

#include "motion/blocking.hpp"
#include "motion/eecbs.hpp"
#include "motion/instance.hpp"
#include "motion/lacam.hpp"
#include "motion/lns.hpp"
#include "motion/pibt.hpp"
#include "motion/prioritized.hpp"
#include "motion/problem.hpp"
#include "motion/sipp.hpp"
#include "motion/solve.hpp"
#include "motion/validate.hpp"
