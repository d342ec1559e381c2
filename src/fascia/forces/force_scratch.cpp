#include "fascia/forces/force_scratch.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace fascia {

int team_size() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

int thread_index() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

}  // namespace fascia
