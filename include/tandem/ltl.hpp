// SPDX-License-Identifier: MIT
#pragma once
/// \file The LTL stage: formulas, parsing, printing, and the formula utilities.

#include <tandem/ltl/aps.hpp>
#include <tandem/ltl/classes.hpp>
#include <tandem/ltl/formula.hpp>
#include <tandem/ltl/nnf.hpp>
#include <tandem/ltl/parse.hpp>
#include <tandem/ltl/parse_error.hpp>
#include <tandem/ltl/print.hpp>
#include <tandem/ltl/simplify.hpp>
#include <tandem/ltl/substitute.hpp>
