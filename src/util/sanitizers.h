// PHONGLAB_ASAN: defined when this build runs under AddressSanitizer, whichever compiler built it.
#pragma once

// GCC says so with __SANITIZE_ADDRESS__; clang (the sanitizer build's compiler) through
// __has_feature, and clang 14 does not define GCC's macro.
#if defined(__SANITIZE_ADDRESS__)
#define PHONGLAB_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PHONGLAB_ASAN 1
#endif
#endif
