#pragma once
/// @file
/// 3x3 matrices and 3-vectors as plain arrays, for the code compiled both for the CPU and by
/// nvcc for the device (forces/point_kernel.hpp, gpu/device_math.hpp): no Eigen, no CUDA types.
///
/// A 3x3 matrix is 9 doubles in column-major order, as Eigen stores a Mat3 (element (r, c) is
/// m[3 c + r]), so an Eigen Mat3's data() can be passed as is; vec() stacks the columns.

#include <cmath>

#if defined(__CUDACC__)
#define FASCIA_HD __host__ __device__ inline
#else
#define FASCIA_HD inline
#endif

namespace fascia::flat {

/// y = M x.
FASCIA_HD void mat_vec(const double* M, const double* x, double* y) {
  for (int r = 0; r < 3; ++r) y[r] = M[r] * x[0] + M[3 + r] * x[1] + M[6 + r] * x[2];
}

/// C = A B.
FASCIA_HD void mat_mul(const double* A, const double* B, double* C) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) C[3 * c + r] = A[r] * B[3 * c] + A[3 + r] * B[3 * c + 1] + A[6 + r] * B[3 * c + 2];
}

/// C = A B^T.
FASCIA_HD void mat_mul_bt(const double* A, const double* B, double* C) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) C[3 * c + r] = A[r] * B[c] + A[3 + r] * B[3 + c] + A[6 + r] * B[6 + c];
}

/// c = a x b.
FASCIA_HD void cross(const double* a, const double* b, double* c) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

/// S = [v]x.
FASCIA_HD void skew(const double* v, double* S) {
  S[0] = 0.0;   S[3] = -v[2]; S[6] = v[1];
  S[1] = v[2];  S[4] = 0.0;   S[7] = -v[0];
  S[2] = -v[1]; S[5] = v[0];  S[8] = 0.0;
}

FASCIA_HD double trace(const double* M) { return M[0] + M[4] + M[8]; }

}  // namespace fascia::flat
