#include "fascia/solve/cholmod_factor.hpp"

#include "fascia/solve/cholmod_block_cache.hpp"

#include <cholmod.h>

#include <new>
#include <stdexcept>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace fascia {

/// CHOLMOD's workspace (`cholmod_common`), the factor, and the solve's reusable dense workspaces.
struct CholmodFactor::Cholmod {
  cholmod_common common{};
  cholmod_factor* factor = nullptr;
  cholmod_dense* solution = nullptr;
  cholmod_dense* work_y = nullptr;
  cholmod_dense* work_e = nullptr;

  Cholmod() {
    use_block_cache_for_cholmod();  // the temporaries of each factorisation keep their pages
    cholmod_start(&common);
    common.print = 0;                           // failures are reported through info(), not printed
    common.supernodal = CHOLMOD_AUTO;           // supernodal where the fill makes it pay
    common.quick_return_if_not_posdef = true;   // an indefinite matrix goes to the LDLT at once
  }
  ~Cholmod() {
    free_factor();
    cholmod_free_dense(&solution, &common);
    cholmod_free_dense(&work_y, &common);
    cholmod_free_dense(&work_e, &common);
    cholmod_finish(&common);
  }
  void free_factor() {
    if (factor) cholmod_free_factor(&factor, &common);
  }
};

namespace {

/// Runs `f` with OpenMP's parallel regions serialised. Debian's CHOLMOD runs parts of its
/// supernodal factorisation in OpenMP teams of a fixed 4 threads (CHOLMOD_OMP_NUM_THREADS,
/// compiled in), whatever OMP_NUM_THREADS says: on a 2-core machine those teams spin against
/// each other and made the liver's interactive step 35 ms instead of 21 (measured with
/// OMP_THREAD_LIMIT=2). With max-active-levels 0 every region inside `f` runs on the calling
/// thread. Called outside the force kernels' parallel regions only (the direct solve); every
/// CHOLMOD call goes through it.
template <class F>
void without_openmp_teams(F&& f) {
#ifdef _OPENMP
  const int levels = omp_get_max_active_levels();
  omp_set_max_active_levels(0);
  f();
  omp_set_max_active_levels(levels);
#else
  f();
#endif
}

/// `a` as CHOLMOD sees it, without a copy: the lower triangle of a compressed column matrix.
cholmod_sparse lower_triangle_view(const SparseMatrix& a) {
  if (!a.isCompressed()) throw std::invalid_argument("CholmodFactor: the matrix must be compressed");
  cholmod_sparse view{};
  view.nrow = static_cast<size_t>(a.rows());
  view.ncol = static_cast<size_t>(a.cols());
  view.nzmax = static_cast<size_t>(a.nonZeros());
  view.p = const_cast<int*>(a.outerIndexPtr());
  view.i = const_cast<int*>(a.innerIndexPtr());
  view.x = const_cast<double*>(a.valuePtr());
  view.stype = -1;  // symmetric, entries above the diagonal ignored
  view.itype = CHOLMOD_INT;
  view.xtype = CHOLMOD_REAL;
  view.dtype = CHOLMOD_DOUBLE;
  view.sorted = 1;
  view.packed = 1;
  return view;
}

cholmod_dense vector_view(const VecX& b) {
  cholmod_dense view{};
  view.nrow = static_cast<size_t>(b.size());
  view.ncol = 1;
  view.nzmax = static_cast<size_t>(b.size());
  view.d = static_cast<size_t>(b.size());
  view.x = const_cast<double*>(b.data());
  view.xtype = CHOLMOD_REAL;
  view.dtype = CHOLMOD_DOUBLE;
  return view;
}

}  // namespace

CholmodFactor::CholmodFactor() : m_cholmod(std::make_unique<Cholmod>()) {}
CholmodFactor::~CholmodFactor() = default;

void CholmodFactor::analyzePattern(const SparseMatrix& a) {
  m_cholmod->free_factor();
  cholmod_sparse view = lower_triangle_view(a);
  without_openmp_teams([&] { m_cholmod->factor = cholmod_analyze(&view, &m_cholmod->common); });
  if (!m_cholmod->factor) throw std::bad_alloc();
  m_ldlt_analyzed = false;
  m_info = Eigen::InvalidInput;
}

void CholmodFactor::factorize(const SparseMatrix& a) {
  if (!m_cholmod->factor) analyzePattern(a);
  m_use_ldlt = m_prefer_ldlt || !factorize_with_cholmod(a);
  if (m_use_ldlt) factorize_with_ldlt(a);
}

bool CholmodFactor::factorize_with_cholmod(const SparseMatrix& a) {
  cholmod_sparse view = lower_triangle_view(a);
  cholmod_factor* factor = m_cholmod->factor;
  int ok = 0;
  without_openmp_teams([&] { ok = cholmod_factorize(&view, factor, &m_cholmod->common); });
  if (!ok || m_cholmod->common.status != CHOLMOD_OK || factor->minor != factor->n) return false;
  read_cholmod_pivots();
  if (!m_pivots.allFinite()) return false;  // a NaN that CHOLMOD's LDLᵀ passed on: the LDLT rejects it too
  m_info = Eigen::Success;
  return true;
}

void CholmodFactor::factorize_with_ldlt(const SparseMatrix& a) {
  if (!m_ldlt_analyzed) {
    m_ldlt.analyzePattern(a);
    m_ldlt_analyzed = true;
  }
  m_ldlt.factorize(a);
  m_info = m_ldlt.info();
  if (m_info == Eigen::Success && !m_ldlt.vectorD().allFinite()) m_info = Eigen::NumericalIssue;
  if (m_info != Eigen::Success) {
    m_prefer_ldlt = false;
    return;
  }
  m_pivots = m_ldlt.vectorD();
  m_prefer_ldlt = (m_pivots.array() < 0.0).any();
}

void CholmodFactor::read_cholmod_pivots() {
  const cholmod_factor& f = *m_cholmod->factor;
  const auto* x = static_cast<const double*>(f.x);
  m_pivots.resize(static_cast<Eigen::Index>(f.n));
  if (f.is_super) {
    // Supernode s holds columns super[s] .. super[s+1]-1 as a dense column-major block of
    // pi[s+1]-pi[s] rows at px[s], its diagonal on top.
    const auto* super = static_cast<const int*>(f.super);
    const auto* pi = static_cast<const int*>(f.pi);
    const auto* px = static_cast<const int*>(f.px);
    for (size_t s = 0; s < f.nsuper; ++s) {
      const int rows = pi[s + 1] - pi[s];
      for (int j = super[s]; j < super[s + 1]; ++j) {
        const int local = j - super[s];
        const double l = x[px[s] + local * rows + local];
        m_pivots[j] = l * l;
      }
    }
    return;
  }
  // Simplicial: the diagonal is the first entry of every column (D of an LDLᵀ, L_jj of an LLᵀ).
  const auto* p = static_cast<const int*>(f.p);
  for (size_t j = 0; j < f.n; ++j) {
    const double d = x[p[j]];
    m_pivots[static_cast<Eigen::Index>(j)] = f.is_ll ? d * d : d;
  }
}

const VecX& CholmodFactor::solve(const VecX& b) {
  if (m_use_ldlt) {
    m_solution = m_ldlt.solve(b);
    return m_solution;
  }
  cholmod_dense rhs = vector_view(b);
  Cholmod& c = *m_cholmod;
  int ok = 0;
  without_openmp_teams([&] {
    ok = cholmod_solve2(CHOLMOD_A, c.factor, &rhs, nullptr, &c.solution, nullptr, &c.work_y, &c.work_e, &c.common);
  });
  if (!ok) throw std::bad_alloc();
  m_solution = Eigen::Map<const VecX>(static_cast<const double*>(c.solution->x), b.size());
  return m_solution;
}

bool CholmodFactor::supernodal() const {
  return !m_use_ldlt && m_cholmod->factor && m_cholmod->factor->is_super;
}

}  // namespace fascia
