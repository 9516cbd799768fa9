// SPDX-License-Identifier: MIT
#pragma once
/// \file The whole library: formulas, automata, the team planner and the language layer.

#include <tandem/config.hpp>
#include <tandem/version.hpp>
#if __has_include(<tandem/ltl.hpp>)
#include <tandem/ltl.hpp>
#else
#include <tandem/ltl/formula.hpp>
#endif
#if __has_include(<tandem/automata.hpp>)
#include <tandem/automata.hpp>
#endif
#if __has_include(<tandem/plan.hpp>)
#include <tandem/plan.hpp>
#endif
#if __has_include(<tandem/nl.hpp>)
#include <tandem/nl.hpp>
#endif
