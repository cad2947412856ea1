// A heap-call counter for the simulation's no-allocation-per-step test (check_sim.py heap): loaded with
// LD_PRELOAD, it counts heap allocations and writes "heap_calls = N" to stderr at exit.
//
// Plainly, it replaces malloc, calloc and realloc (operator new goes through malloc). dlsym may itself
// call calloc before the real functions are known: those calls are served from a small static pool,
// which free ignores. Under AddressSanitizer, whose allocator must stay the one in use (and whose
// library must come first in LD_PRELOAD), it counts through the allocator's hook instead, which sees
// every allocation: malloc, calloc, realloc and operator new.
#include <dlfcn.h>
#include <unistd.h>

#include <cstddef>
#include <cstdio>
#include <cstring>

namespace {

unsigned long calls = 0;

void report()
{
    char text[64];
    const int n = std::snprintf(text, sizeof(text), "heap_calls = %lu\n", calls);
    if (n > 0 && write(2, text, static_cast<std::size_t>(n)) < 0) {
        return;
    }
}

}  // namespace

#if defined(__SANITIZE_ADDRESS__)

// AddressSanitizer's interface (<sanitizer/allocator_interface.h>, which Debian's GCC 12 does not ship).
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));

namespace {

void count_allocation(const volatile void*, std::size_t) { ++calls; }
void ignore_free(const volatile void*) {}

struct Counter {
    Counter() { __sanitizer_install_malloc_and_free_hooks(count_allocation, ignore_free); }
    ~Counter() { report(); }
} counter;

}  // namespace

#else

namespace {

void* (*real_malloc)(std::size_t) = 0;
void* (*real_realloc)(void*, std::size_t) = 0;
void (*real_free)(void*) = 0;
alignas(16) char pool[1 << 14];
std::size_t pool_used = 0;

bool in_pool(const void* p)
{
    return static_cast<const char*>(p) >= pool && static_cast<const char*>(p) < pool + sizeof(pool);
}

void resolve()
{
    if (real_malloc == 0) {
        real_malloc = reinterpret_cast<void* (*)(std::size_t)>(dlsym(RTLD_NEXT, "malloc"));
        real_realloc = reinterpret_cast<void* (*)(void*, std::size_t)>(dlsym(RTLD_NEXT, "realloc"));
        real_free = reinterpret_cast<void (*)(void*)>(dlsym(RTLD_NEXT, "free"));
    }
}

struct Report {
    ~Report() { report(); }
} at_exit;

}  // namespace

extern "C" {

void* malloc(std::size_t size)
{
    ++calls;
    resolve();
    return real_malloc(size);
}

void* calloc(std::size_t count, std::size_t size)
{
    ++calls;
    const std::size_t bytes = count * size;
    if (real_malloc == 0) {  // inside dlsym: from the pool
        void* p = pool + pool_used;
        pool_used += (bytes + 15) & ~static_cast<std::size_t>(15);
        return pool_used <= sizeof(pool) ? p : 0;
    }
    void* p = real_malloc(bytes);
    if (p != 0) {
        std::memset(p, 0, bytes);
    }
    return p;
}

void* realloc(void* p, std::size_t size)
{
    ++calls;
    resolve();
    return real_realloc(p, size);
}

void free(void* p)
{
    if (p == 0 || in_pool(p)) {
        return;
    }
    resolve();
    real_free(p);
}

}  // extern "C"

#endif  // __SANITIZE_ADDRESS__
