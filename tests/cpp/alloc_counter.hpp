// Heap-allocation counter for the real-time rules: "the per-tick path allocates nothing".
//
// Every global operator new / delete (plain, array, nothrow, aligned) is replaced by a version
// that counts calls made while this thread's counting flag is on. Eigen's dynamic matrices do
// not use operator new (they call std::malloc), so malloc, calloc, realloc and the aligned C
// allocators are interposed too and forward to glibc's own entry points (__libc_malloc ...).
// The counting flag is off outside the counted regions, so gtest, the loggers and every other
// allocation in the binary run untouched.
//
// Use: exactly one .cpp per binary does
//     #define NEUROCORE_ALLOC_COUNTER_DEFINE
//     #include "alloc_counter.hpp"
// (replacement allocation functions must be defined once and may not be inline); every other
// file just includes the header.
#pragma once

#include <cstdint>

namespace nc_test {

struct AllocCounts {
  std::int64_t operator_new = 0;  // operator new / new[] calls, every overload
  std::int64_t c_alloc = 0;       // malloc, calloc, realloc, aligned_alloc, posix_memalign, ...
  std::int64_t total() const { return operator_new + c_alloc; }
};

// True when the C allocators are interposed (not under AddressSanitizer, which owns malloc).
bool c_allocators_counted() noexcept;

void start_counting() noexcept;        // zero this thread's counts and turn counting on
AllocCounts stop_counting() noexcept;  // turn counting off and return what was counted

// An operator new call also reaches malloc, so it shows in both counts; zero is what matters.
// Counts while in scope: `{ CountAllocations c; hot loop; n = c.stop().total(); }`.
class CountAllocations {
 public:
  CountAllocations() noexcept { start_counting(); }
  ~CountAllocations() {
    if (running_) stop_counting();
  }
  CountAllocations(const CountAllocations&) = delete;
  CountAllocations& operator=(const CountAllocations&) = delete;
  AllocCounts stop() noexcept {
    running_ = false;
    return stop_counting();
  }

 private:
  bool running_ = true;
};

}  // namespace nc_test

#ifdef NEUROCORE_ALLOC_COUNTER_DEFINE

#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define NC_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define NC_TEST_ASAN 1
#endif
#endif

namespace nc_test {
namespace {
// Plain thread_local PODs with constant initializers: no TLS wrapper, no allocation, safe to
// touch from inside malloc.
thread_local bool g_counting = false;
thread_local std::int64_t g_new_calls = 0;
thread_local std::int64_t g_c_calls = 0;

inline void note_new() noexcept {
  if (g_counting) ++g_new_calls;
}

void* allocate(std::size_t n) noexcept {
  note_new();
  return std::malloc(n ? n : 1);
}

void* allocate_aligned(std::size_t n, std::size_t align) noexcept {
  note_new();
  if (align < sizeof(void*)) align = sizeof(void*);
  void* p = nullptr;
  return posix_memalign(&p, align, n ? n : 1) == 0 ? p : nullptr;
}
}  // namespace

#ifdef NC_TEST_ASAN
bool c_allocators_counted() noexcept {
  return false;
}
#else
bool c_allocators_counted() noexcept {
  return true;
}
#endif

void start_counting() noexcept {
  g_new_calls = 0;
  g_c_calls = 0;
  g_counting = true;
}

AllocCounts stop_counting() noexcept {
  g_counting = false;
  AllocCounts c;
  c.operator_new = g_new_calls;
  c.c_alloc = g_c_calls;
  return c;
}

}  // namespace nc_test

// --- operator new / delete, every replaceable form --------------------------------------------

void* operator new(std::size_t n) {
  if (void* p = nc_test::allocate(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (void* p = nc_test::allocate(n)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  return nc_test::allocate(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return nc_test::allocate(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
  if (void* p = nc_test::allocate_aligned(n, static_cast<std::size_t>(a))) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) {
  if (void* p = nc_test::allocate_aligned(n, static_cast<std::size_t>(a))) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return nc_test::allocate_aligned(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return nc_test::allocate_aligned(n, static_cast<std::size_t>(a));
}

void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}

// --- the C allocators (glibc lets a program interpose them; its headers declare them noexcept) -

#if !defined(NC_TEST_ASAN) && defined(__GLIBC__)
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);

void* malloc(std::size_t n) noexcept {
  if (nc_test::g_counting) ++nc_test::g_c_calls;
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  if (nc_test::g_counting) ++nc_test::g_c_calls;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) noexcept {
  if (nc_test::g_counting) ++nc_test::g_c_calls;
  return __libc_realloc(p, n);
}
void* memalign(std::size_t align, std::size_t n) noexcept {
  if (nc_test::g_counting) ++nc_test::g_c_calls;
  return __libc_memalign(align, n);
}
void* aligned_alloc(std::size_t align, std::size_t n) noexcept {
  if (nc_test::g_counting) ++nc_test::g_c_calls;
  return __libc_memalign(align, n);
}
int posix_memalign(void** out, std::size_t align, std::size_t n) noexcept {
  if (nc_test::g_counting) ++nc_test::g_c_calls;
  // the contract of posix_memalign: a power of two multiple of sizeof(void*)
  if (align % sizeof(void*) != 0 || (align & (align - 1)) != 0) return EINVAL;
  void* p = __libc_memalign(align, n);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
}  // extern "C"
#endif

#endif  // NEUROCORE_ALLOC_COUNTER_DEFINE
