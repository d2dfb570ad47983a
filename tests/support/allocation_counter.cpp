#include "allocation_counter.hpp"

#include <cstddef>

namespace coopnav::test {
namespace {

// Initial-exec TLS in the executable: reading it never allocates.
thread_local bool t_counting = false;
thread_local std::uint64_t t_allocations = 0;
thread_local std::uint64_t t_frees = 0;

inline void on_allocation() noexcept {
  if (t_counting) ++t_allocations;
}
inline void on_free() noexcept {
  if (t_counting) ++t_frees;
}

}  // namespace

void start_counting_allocations() noexcept {
  t_allocations = 0;
  t_frees = 0;
  t_counting = true;
}

AllocationCounts stop_counting_allocations() noexcept {
  t_counting = false;
  return {t_allocations, t_frees};
}

bool allocation_counting_available() noexcept { return true; }

}  // namespace coopnav::test

#if defined(__SANITIZE_ADDRESS__)

// ASan owns malloc; it calls these hooks on every allocation and free.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));

namespace {
void malloc_hook(const volatile void*, std::size_t) { coopnav::test::on_allocation(); }
void free_hook(const volatile void*) { coopnav::test::on_free(); }
// Installed before main(), for the whole process.
[[maybe_unused]] const int kHooksInstalled = __sanitizer_install_malloc_and_free_hooks(&malloc_hook, &free_hook);
}  // namespace

#else

// Interpose glibc's allocator: these definitions in the executable take
// precedence over libc's for every library of the process.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t n) {
  coopnav::test::on_allocation();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  coopnav::test::on_allocation();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  coopnav::test::on_allocation();
  return __libc_realloc(p, n);
}
void* memalign(std::size_t alignment, std::size_t n) {
  coopnav::test::on_allocation();
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  coopnav::test::on_allocation();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  coopnav::test::on_allocation();
  void* p = __libc_memalign(alignment, n);
  if (p == nullptr) return 12;  // ENOMEM
  *out = p;
  return 0;
}
void free(void* p) {
  if (p != nullptr) coopnav::test::on_free();
  __libc_free(p);
}
}

#endif
