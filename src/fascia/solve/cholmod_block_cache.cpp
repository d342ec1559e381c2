#include "fascia/solve/cholmod_block_cache.hpp"

#include <SuiteSparse_config.h>

#include <array>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <unordered_set>

namespace fascia {

namespace {

/// Each block starts with this header (16 bytes, so the caller's pointer keeps malloc's
/// alignment): its usable size.
struct Header {
  std::size_t size;
  std::size_t unused;
};
static_assert(sizeof(Header) == 16);

struct Cache {
  std::mutex mutex;
  std::array<Header*, kCachedBlocks> blocks{};  ///< nullptr: an empty slot
  std::size_t bytes = 0;
  /// The caller's pointers of our blocks in use: a block allocated before the cache was
  /// installed is not among them (nothing is read outside a block to tell).
  std::unordered_set<void*> live;
};

Cache& cache() {
  static Cache* c = new Cache;  // never destroyed: CHOLMOD may free blocks at exit
  return *c;
}

Header* header_of(void* p) { return static_cast<Header*>(p) - 1; }

/// True if p is one of our blocks in use; it is then no longer counted as in use.
bool release_if_ours(void* p) {
  Cache& c = cache();
  std::lock_guard<std::mutex> lock(c.mutex);
  return c.live.erase(p) > 0;
}

bool is_ours(void* p) {
  Cache& c = cache();
  std::lock_guard<std::mutex> lock(c.mutex);
  return c.live.count(p) > 0;
}

void* hand_out(Header* h) {
  Cache& c = cache();
  std::lock_guard<std::mutex> lock(c.mutex);
  c.live.insert(h + 1);
  return h + 1;
}

/// A kept block of at least n and at most 5/4 n bytes, the smallest; nullptr if none.
Header* take_cached(std::size_t n) {
  Cache& c = cache();
  std::lock_guard<std::mutex> lock(c.mutex);
  int best = -1;
  for (int k = 0; k < kCachedBlocks; ++k) {
    const Header* h = c.blocks[k];
    if (h && h->size >= n && h->size <= n + n / 4 && (best < 0 || h->size < c.blocks[best]->size)) best = k;
  }
  if (best < 0) return nullptr;
  Header* h = c.blocks[best];
  c.blocks[best] = nullptr;
  c.bytes -= h->size;
  return h;
}

/// Keeps h if there is room; false otherwise.
bool keep(Header* h) {
  Cache& c = cache();
  std::lock_guard<std::mutex> lock(c.mutex);
  if (c.bytes + h->size > kCachedBytes) return false;
  for (Header*& slot : c.blocks)
    if (!slot) {
      slot = h;
      c.bytes += h->size;
      return true;
    }
  return false;
}

void* cached_malloc(std::size_t n) {
  if (n >= kCachedBlockBytes)
    if (Header* h = take_cached(n)) return hand_out(h);
  if (n > SIZE_MAX - sizeof(Header)) return nullptr;
  auto* h = static_cast<Header*>(std::malloc(n + sizeof(Header)));
  if (!h) return nullptr;
  h->size = n;
  try {
    return hand_out(h);
  } catch (...) {  // the set could not grow: no block
    std::free(h);
    return nullptr;
  }
}

void cached_free(void* p) {
  if (!p) return;
  if (!release_if_ours(p)) return std::free(p);  // allocated before the cache was installed
  Header* h = header_of(p);
  if (h->size >= kCachedBlockBytes && keep(h)) return;
  std::free(h);
}

void* cached_calloc(std::size_t count, std::size_t size) {
  if (size != 0 && count > SIZE_MAX / size) return nullptr;
  void* p = cached_malloc(count * size);
  if (p) std::memset(p, 0, count * size);
  return p;
}

void* cached_realloc(void* p, std::size_t n) {
  if (!p) return cached_malloc(n);
  if (!is_ours(p)) return std::realloc(p, n);
  const std::size_t old = header_of(p)->size;
  if (n <= old) return p;
  void* q = cached_malloc(n);
  if (!q) return nullptr;
  std::memcpy(q, p, old);
  cached_free(p);
  return q;
}

}  // namespace

void use_block_cache_for_cholmod() {
  static std::once_flag once;
  std::call_once(once, [] {
    SuiteSparse_config_struct& config = SuiteSparse_config;
    const bool library_defaults = config.malloc_func == &std::malloc && config.calloc_func == &std::calloc &&
                                  config.realloc_func == &std::realloc && config.free_func == &std::free;
    if (!library_defaults) return;
    config.malloc_func = cached_malloc;
    config.calloc_func = cached_calloc;
    config.realloc_func = cached_realloc;
    config.free_func = cached_free;
  });
}

}  // namespace fascia
