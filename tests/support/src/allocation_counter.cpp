// The one translation unit that replaces the allocator of an allocation test
// (allocation_counter.hpp): global operator new/delete in every form, and
// malloc, calloc, realloc, aligned_alloc, posix_memalign and memalign, all
// forwarding to glibc's own allocator and counting while an AllocationScope
// is alive. operator new calls glibc directly, so a `new` counts once.

#include "dcmstress/test/allocation_counter.hpp"

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace {

std::atomic<int> g_scopes{0};
std::atomic<long> g_allocations{0};

}  // namespace

/// Counts one allocation inside a scope; a debugger can break here.
extern "C" [[gnu::noinline]] void dcmstress_counted_allocation() {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  asm volatile("");  // keeps the call
}

namespace dcmstress::test {

AllocationScope::AllocationScope() : start_(0) {
  g_scopes.fetch_add(1);
  start_ = g_allocations.load();
}

AllocationScope::~AllocationScope() { g_scopes.fetch_sub(1); }

long AllocationScope::count() const { return g_allocations.load() - start_; }

}  // namespace dcmstress::test

#if DCMSTRESS_TEST_ALLOCATION_COUNTING

extern "C" void* __libc_malloc(std::size_t size) noexcept;
extern "C" void* __libc_calloc(std::size_t n, std::size_t size) noexcept;
extern "C" void* __libc_realloc(void* p, std::size_t size) noexcept;
extern "C" void* __libc_memalign(std::size_t alignment, std::size_t size) noexcept;

namespace {

void count() {
  if (g_scopes.load(std::memory_order_relaxed) > 0) dcmstress_counted_allocation();
}

/// operator new's loop: retry through the new handler, else std::bad_alloc.
void* allocate(std::size_t size, std::size_t alignment) {
  if (size == 0) size = 1;
  for (;;) {
    void* p = alignment == 0 ? __libc_malloc(size) : __libc_memalign(alignment, size);
    if (p != nullptr) return p;
    const std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}

}  // namespace

// The C allocator, as glibc supports interposing it (free stays glibc's).
extern "C" void* malloc(std::size_t size) noexcept {
  count();
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t n, std::size_t size) noexcept {
  count();
  return __libc_calloc(n, size);
}
extern "C" void* realloc(void* p, std::size_t size) noexcept {
  count();
  return __libc_realloc(p, size);
}
extern "C" void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  count();
  return __libc_memalign(alignment, size);
}
extern "C" void* memalign(std::size_t alignment, std::size_t size) noexcept {
  count();
  return __libc_memalign(alignment, size);
}
extern "C" int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  if (alignment == 0 || alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return EINVAL;
  count();
  const int saved_errno = errno;
  void* p = __libc_memalign(alignment, size);
  errno = saved_errno;
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}

// The C++ allocator.
void* operator new(std::size_t size) {
  count();
  return allocate(size, 0);
}
void* operator new[](std::size_t size) {
  count();
  return allocate(size, 0);
}
void* operator new(std::size_t size, std::align_val_t alignment) {
  count();
  return allocate(size, static_cast<std::size_t>(alignment));
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  count();
  return allocate(size, static_cast<std::size_t>(alignment));
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return ::operator new(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return ::operator new[](size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  try {
    return ::operator new(size, alignment);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  try {
    return ::operator new[](size, alignment);
  } catch (...) {
    return nullptr;
  }
}

void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

#endif
