#pragma once
// Whether this build replaces glibc's malloc with a sanitizer's (AddressSanitizer,
// ThreadSanitizer, MemorySanitizer), for what tunes glibc's malloc (src/cli/main.cpp) and its
// tests. GCC says so by macros, clang by __has_feature.

namespace vochart {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool kSanitizerMalloc = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
inline constexpr bool kSanitizerMalloc = true;
#else
inline constexpr bool kSanitizerMalloc = false;
#endif
#else
inline constexpr bool kSanitizerMalloc = false;
#endif

}  // namespace vochart
