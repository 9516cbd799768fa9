// SPDX-License-Identifier: MIT
#pragma once
/// \file Assertions and the root of Tandem's exception tree.

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

/// TANDEM_ASSERT checks an internal invariant; it compiles away under NDEBUG.
/// Checks on user input are never assertions: they throw a tandem::Error.
#ifdef NDEBUG
#define TANDEM_ASSERT(cond) static_cast<void>(0)
#else
#define TANDEM_ASSERT(cond)                                                                      \
  ((cond)                                                                                        \
       ? static_cast<void>(0)                                                                    \
       : (std::fprintf(stderr, "%s:%d: tandem internal error: %s\n", __FILE__, __LINE__, #cond), \
          std::abort()))
#endif

namespace tandem {

/// The root of every exception Tandem throws.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tandem
