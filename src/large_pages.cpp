// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The programs' global operator new: malloc, and for a block of at least 4 MB the
// advice that the kernel back it with transparent huge pages (Linux's madvise mode,
// Debian's default, gives them only where asked). A large array then costs one page
// fault per 2 MB instead of one per 4 KB when it is first written, and fewer TLB misses
// when the neighbourhood walk reads it at random. And glibc's threshold for giving a
// block its own mapping is fixed at 1 MB: by default it rises to the size of every
// mapped block freed (up to 32 MB), after which such blocks come from the heap, where
// what is freed stays resident; a fixed threshold gives every large array back to the
// system when it is freed. doc/performance.md has the figures of both.
// Linked into the tool and the benchmarks; the library itself allocates as it always did.
#include <cstdint>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace {

#if defined(__GLIBC__)
constexpr int own_mapping_threshold = 1 << 20;
// set before main(), at the initialisation of this file's statics
const int fixed_mmap_threshold = mallopt(M_MMAP_THRESHOLD, own_mapping_threshold);
#endif

constexpr std::size_t huge_page = std::size_t(2) << 20;
constexpr std::size_t large_block = std::size_t(4) << 20;

void* allocate(std::size_t size)
{
  void* p = std::malloc(size == 0 ? 1 : size);
  if(!p)
    throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if(size >= large_block)
  {
    // the whole huge pages inside the block; advice only, so a refusal changes nothing
    const std::uintptr_t first = (std::uintptr_t(p) + huge_page - 1) & ~(huge_page - 1);
    const std::uintptr_t last = (std::uintptr_t(p) + size) & ~(huge_page - 1);
    if(last > first)
      madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
  }
#endif
  return p;
}

} // namespace

// every form that pairs with free(): the plain, array, nothrow and sized ones (the
// aligned forms keep the library's own pair)
void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept
{
  try
  {
    return allocate(size);
  }
  catch(const std::bad_alloc&)
  {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
