#pragma once
/// @file
/// Work storage that the force functions of forces/ reuse from call to call (the per-item results
/// of forces/ordered_parallel.hpp, one scratch per OpenMP thread), owned by their caller: each
/// potential keeps one ForceScratch in its workspace (assembly/potential.hpp), so no force function
/// holds static or thread_local storage. A function finds its own storage by type; the first call
/// makes it, and later calls reuse it without allocating.
///
/// Every force function also has an overload without a ForceScratch, which uses a fresh one (it
/// allocates: for tests and tools, not for a time loop).

#include <memory>
#include <typeindex>
#include <vector>

namespace fascia {

/// Threads of the team that the next parallel region makes (OpenMP's maximum; 1 without OpenMP).
int team_size();
/// This thread's index in its team (0 outside a parallel region and without OpenMP).
int thread_index();

class ForceScratch {
 public:
  /// The storage of type T, made on first use. Not thread-safe: call it before a parallel region.
  template <class T>
  T& get() {
    for (Entry& e : m_entries)
      if (e.type == std::type_index(typeid(T))) return *static_cast<T*>(e.object.get());
    m_entries.push_back({std::type_index(typeid(T)), std::make_shared<T>()});
    return *static_cast<T*>(m_entries.back().object.get());
  }

 private:
  struct Entry {
    std::type_index type;
    std::shared_ptr<void> object;  // shared_ptr<void> keeps T's deleter
  };
  std::vector<Entry> m_entries;
};

/// One T per thread of a parallel region: for_team() before the region, mine() inside it.
template <class T>
class PerThread {
 public:
  PerThread& for_team() {
    if (static_cast<int>(m_slots.size()) < team_size()) m_slots.resize(team_size());
    return *this;
  }
  T& mine() { return m_slots[thread_index()]; }

 private:
  std::vector<T> m_slots;
};

}  // namespace fascia
