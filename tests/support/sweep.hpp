#pragma once
// How many repetitions a sweep of random instances runs. Under AddressSanitizer
// (tools/sanitize.sh) the code runs about ten times slower and what that suite looks for is a
// memory error or undefined behaviour on each code path, not the breadth of the sweep: there
// the heaviest sweeps take fewer instances of the same kinds. The Release suite runs them whole.

namespace mrta::testing {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kUnderSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kUnderSanitizer = true;
#else
inline constexpr bool kUnderSanitizer = false;
#endif
#else
inline constexpr bool kUnderSanitizer = false;
#endif

/// `full` repetitions, or `sanitized` under AddressSanitizer.
constexpr int sweep(int full, int sanitized) { return kUnderSanitizer ? sanitized : full; }

}  // namespace mrta::testing
