#pragma once
/// @file
/// Test support: counts heap allocations over a region of a test.
///
/// Link `dcmstress::test_allocation_counter` (an OBJECT library, so its one
/// translation unit, src/allocation_counter.cpp, is always part of the
/// executable) into allocation tests only. That unit replaces the global
/// operator new and delete (every form) and interposes malloc, calloc,
/// realloc, aligned_alloc, posix_memalign and memalign, so an allocation is
/// counted once whichever way it is made: `new`, std containers, or Eigen
/// (which calls malloc). Two such units in one executable do not link
/// (duplicate operator new), and executables without it keep the default
/// allocator.
///
/// Under AddressSanitizer, which owns the allocator, nothing is replaced and
/// kAllocationCounting is false: every count is 0.

#if defined(__SANITIZE_ADDRESS__)
#define DCMSTRESS_TEST_ALLOCATION_COUNTING 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DCMSTRESS_TEST_ALLOCATION_COUNTING 0
#endif
#endif
#ifndef DCMSTRESS_TEST_ALLOCATION_COUNTING
#define DCMSTRESS_TEST_ALLOCATION_COUNTING 1
#endif

namespace dcmstress::test {

/// Whether allocations are counted (false under AddressSanitizer).
inline constexpr bool kAllocationCounting = DCMSTRESS_TEST_ALLOCATION_COUNTING != 0;

/// Counts the allocations of all threads from its construction on, until it
/// is destroyed. Allocations are counted only while at least one scope is
/// alive; a debugger can break on dcmstress_counted_allocation to see who
/// allocates inside one.
class AllocationScope {
 public:
  AllocationScope();
  ~AllocationScope();
  AllocationScope(const AllocationScope&) = delete;
  AllocationScope& operator=(const AllocationScope&) = delete;

  /// Allocations since construction.
  [[nodiscard]] long count() const;

 private:
  long start_;
};

/// The number of allocations that f() makes.
template <class F>
long count_allocations(F&& f) {
  const AllocationScope scope;
  f();
  return scope.count();
}

}  // namespace dcmstress::test
