// SPDX-License-Identifier: MIT
#pragma once
/// \file The automata stage: minimal DFAs of LTLf and co-safe LTL formulas, and their uses.

#include <tandem/automata/dfa.hpp>
#include <tandem/automata/distance.hpp>
#include <tandem/automata/guard.hpp>
#include <tandem/automata/monitor.hpp>
#include <tandem/automata/to_dfa.hpp>
