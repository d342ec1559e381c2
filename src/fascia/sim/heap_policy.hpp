#pragma once
/// @file
/// How the C library's heap hands freed memory back (glibc). CHOLMOD allocates and frees a
/// permuted copy of the matrix at every factorisation (cholmod_transpose_sym). glibc serves such
/// blocks either from the heap or by mmap, by a threshold it moves at run time, and trims the
/// heap's top when enough is free; which one a block gets depends on what else the program
/// allocated. When it is mmap (or a trimmed heap top), every factorisation faults in fresh pages:
/// measured on the liver in interactive mode, 66,000 page faults and 28 ms a step against 14,500
/// and 17 ms, the same code with one more long-lived allocation elsewhere.

namespace fascia {

/// Serves blocks up to 32 MiB from the heap and keeps up to 256 MiB of freed memory at its top,
/// so that the same allocation step after step reuses the same pages. Process-wide (mallopt);
/// the CLI and the Python module call it at start. A program that embeds Fascia may call it
/// too, or set `GLIBC_TUNABLES=glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=268435456`.
/// Does nothing where the C library is not glibc.
void keep_freed_heap_memory();

}  // namespace fascia
