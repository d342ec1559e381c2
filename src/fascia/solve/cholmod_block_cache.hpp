#pragma once
/// @file
/// A cache of CHOLMOD's large freed blocks, so that the temporaries of one factorisation are the
/// next one's (the same sizes, step after step). CHOLMOD allocates and frees a permuted copy of
/// the matrix and its other work at every factorisation; glibc serves such blocks by mmap or from
/// the heap by thresholds that it moves at run time, and trims the heap's top, so that whether
/// those blocks keep their pages depended on everything else the program allocated. Measured on
/// the liver in interactive mode: 28 ms a step and 66,000 page faults a run (all in
/// `cholmod_transpose_sym`) once one more long-lived allocation elsewhere moved glibc's
/// thresholds, against 17 ms and 14,500. Fixing glibc's thresholds for the whole process
/// (mallopt) fixed the liver but slowed Table 3's beam from 61 to 68 ms a step: this cache acts
/// on CHOLMOD's blocks alone.
///
/// It goes through SuiteSparse's allocator hooks (`SuiteSparse_config`), which are process-wide:
/// it is installed only when they are still the C library's functions (an embedding program's
/// own allocator is left alone), and blocks CHOLMOD had allocated before (not in the cache's set
/// of blocks in use) are handed back to `free` and `realloc`.

#include <cstddef>

namespace fascia {

/// Installs the cache into SuiteSparse's allocator hooks, once (thread-safe; later calls do
/// nothing). CholmodFactor calls it before its first CHOLMOD call. A program that runs CHOLMOD on
/// other threads of its own should create its first Fascia solver before it starts them, as
/// SuiteSparse asks of any change of its hooks.
void use_block_cache_for_cholmod();

/// Blocks of at least this many bytes are kept when freed (smaller ones go back to `free`).
inline constexpr std::size_t kCachedBlockBytes = 256 * 1024;
/// At most this many freed blocks, and this many bytes in all, are kept.
inline constexpr int kCachedBlocks = 8;
inline constexpr std::size_t kCachedBytes = 512u * 1024 * 1024;

}  // namespace fascia
