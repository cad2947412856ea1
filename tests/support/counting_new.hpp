// A heap-call counter for the no-allocation tests. Linking support/counting_new.cpp into a test binary
// replaces every replaceable global operator new and operator delete (plain, array, nothrow, sized,
// aligned; C++17) with versions that count their calls, and counts the calls of malloc, calloc, realloc
// and the aligned variants, which Eigen's dynamic matrices use instead of operator new (with glibc by
// replacing them; under AddressSanitizer or ThreadSanitizer, whose runtimes own malloc, through their
// allocator's hook). count_heap_calls(f) reports the calls f made.
#ifndef WORLDC_TESTS_SUPPORT_COUNTING_NEW_HPP
#define WORLDC_TESTS_SUPPORT_COUNTING_NEW_HPP

namespace counting_new {

struct HeapCalls {
  unsigned long allocations, deallocations;  // operator new, operator delete
  unsigned long mallocs;  // malloc and friends, operator new's own included (0 if !counts_malloc())
};

unsigned long allocations();
unsigned long deallocations();
unsigned long mallocs();
bool counts_malloc();  // false where malloc cannot be counted (neither glibc nor a sanitizer)

template <class F>
HeapCalls count_heap_calls(F&& f) {
  const unsigned long a0 = allocations(), d0 = deallocations(), m0 = mallocs();
  f();
  return {allocations() - a0, deallocations() - d0, mallocs() - m0};
}

// Keeps the compiler from eliding an allocation whose result is otherwise unused.
inline void escape(const void* p) { asm volatile("" : : "g"(p) : "memory"); }

}  // namespace counting_new

#endif  // WORLDC_TESTS_SUPPORT_COUNTING_NEW_HPP
