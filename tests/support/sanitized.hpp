// Whether this build runs under AddressSanitizer or ThreadSanitizer (g++ says so by a macro,
// clang by __has_feature): their allocators and shadow memory change what the memory tests
// measure, so those tests measure the release build only.
#pragma once

namespace fb76::test {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif

}  // namespace fb76::test
