// The heap hook of alloc_hook.h: operator new/delete replaced here, malloc & co. wrapped by the
// linker (bluefoot_alloc_hook_test adds the --wrap options to every program that links it).
#include "alloc_hook.h"

#include <cstddef>
#include <cstdlib>
#include <new>

namespace {
bool g_armed = false;
int g_allocations = 0;
// Counts one entry into the heap while a counter is alive.
void note() {
  if (g_armed) {
    ++g_allocations;
  }
}
}  // namespace

extern "C" {
void* __real_malloc(std::size_t);
void* __real_calloc(std::size_t, std::size_t);
void* __real_realloc(void*, std::size_t);
void* __real_aligned_alloc(std::size_t, std::size_t);
int __real_posix_memalign(void**, std::size_t, std::size_t);
void* __wrap_malloc(std::size_t n) {
  note();
  return __real_malloc(n);
}
void* __wrap_calloc(std::size_t n, std::size_t s) {
  note();
  return __real_calloc(n, s);
}
void* __wrap_realloc(void* p, std::size_t n) {
  note();
  return __real_realloc(p, n);
}
void* __wrap_aligned_alloc(std::size_t a, std::size_t n) {
  note();
  return __real_aligned_alloc(a, n);
}
int __wrap_posix_memalign(void** p, std::size_t a, std::size_t n) {
  note();
  return __real_posix_memalign(p, a, n);
}
}

void* operator new(std::size_t n) {
  note();
  void* p = __real_malloc(n == 0 ? 1 : n);
  if (p == nullptr) {
    std::abort();
  }
  return p;
}
void* operator new[](std::size_t n) {
  return operator new(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
  note();
  void* p = nullptr;
  if (__real_posix_memalign(&p, static_cast<std::size_t>(a), n == 0 ? 1 : n) != 0) {
    std::abort();
  }
  return p;
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return operator new(n, a);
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

namespace bluefoot::test {

AllocationCounter::AllocationCounter() {
  g_allocations = 0;
  g_armed = true;
}

AllocationCounter::~AllocationCounter() {
  g_armed = false;
}

int AllocationCounter::count() const {
  return g_allocations;
}

}  // namespace bluefoot::test
