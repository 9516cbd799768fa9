// SPDX-License-Identifier: MIT
#pragma once
/// \file Whether this build runs under AddressSanitizer (CI's second run of the suite, at -O0
/// and 10-50 times slower). A test whose work is a large sample of sentences or formulas
/// checks every `sample_stride`-th item there: that finds the memory errors and undefined
/// behaviour the run is for, while accuracy marks, which need every item, are checked in the
/// ordinary (Release) run only.

#include <cstddef>

namespace tandem::testing {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool sanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool sanitized = true;
#else
inline constexpr bool sanitized = false;
#endif
#else
inline constexpr bool sanitized = false;
#endif

/// 1 in the ordinary build; under the sanitizers, every 8th item of a large sample.
inline constexpr std::size_t sample_stride = sanitized ? 8 : 1;

}  // namespace tandem::testing
