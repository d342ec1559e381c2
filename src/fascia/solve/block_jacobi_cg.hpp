#pragma once
/// @file
/// Conjugate gradient preconditioned by the inverses of the system's 6x6 diagonal blocks (or
/// their diagonals: Jacobi), the vector work of an iteration fused into three passes over the
/// blocks (p·Ap; the updates of x and r with z = M⁻¹ r, r·z and r·r; the new p), threaded over
/// fixed chunks of blocks. Each sum is formed chunk by chunk, in chunk order, whatever the number
/// of threads, so that the iterates are the same bits with any thread count. The same iteration
/// as preconditioned_cg (conjugate_gradient.hpp), whose separate Eigen expressions passed over
/// the vectors eight times an iteration on one thread (measured: 1.7 of the SOFA-size beam's
/// 2.4 ms of solve a step, against 0.7 ms for its 26 threaded products).

#include <vector>

#include "fascia/solve/conjugate_gradient.hpp"

namespace fascia {

/// Systems of fewer 6x6 blocks keep CG's passes (and the preconditioner's inverses) on the
/// calling thread.
inline constexpr int kThreadedCgBlocks = 512;

/// CG on `system` (size 6 x block_inverse.size()) from the initial guess x, with z = M⁻¹ r
/// block by block; stops as preconditioned_cg does and reports the same way.
LinearSolveReport block_jacobi_cg(const LinearSystem& system, const std::vector<Mat6>& block_inverse, const VecX& b,
                                  VecX& x, double tolerance, int max_iterations, CgWorkspace& work);

}  // namespace fascia
