// A heap-call counter for the simulation's no-allocation-per-step test (check_sim.py heap): loaded with
// LD_PRELOAD, it counts the calls of malloc, calloc and realloc (operator new goes through malloc) and
// writes "heap_calls = N" to stderr at exit. dlsym may itself call calloc before the real functions
// are known: those calls are served from a small static pool, which free ignores.
#include <dlfcn.h>
#include <unistd.h>

#include <cstddef>
#include <cstdio>
#include <cstring>

namespace {

unsigned long calls = 0;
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
    ~Report()
    {
        char text[64];
        const int n = std::snprintf(text, sizeof(text), "heap_calls = %lu\n", calls);
        if (n > 0 && write(2, text, static_cast<std::size_t>(n)) < 0) {
            return;
        }
    }
} report;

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
