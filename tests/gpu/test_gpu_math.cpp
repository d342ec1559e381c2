// CPU checks of the CUDA backend: the __host__ __device__ per-item functions (device_math.hpp)
// against forces/frame_elasticity, and the flat two-pass scheme (flat_tables.cpp, the kernels'
// sequence run on the CPU) against MechanicalSystem and ImplicitEuler. These run everywhere.

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "fascia/forces/enhanced_strain.hpp"
#include "fascia/forces/frame_elasticity.hpp"
#include "fascia/forces/gauge_stabilization.hpp"
#include "fascia/forces/mass.hpp"
#include "fascia/gpu/flat_tables.hpp"
#include "fascia/solve/mechanical_system.hpp"
#include "gpu/gpu_test_support.hpp"
#include "util/tolerance.hpp"

namespace fascia {
namespace {

using test::relative_difference;

/// Per-item math: 1e-12 relative (round-off of a different summation order).
constexpr double kMathTolerance = 1e-12;
/// A whole step through CG: 1e-10 relative.
constexpr double kStepTolerance = 1e-10;

struct FlatFrames {
  std::vector<double> u, R, Rrest, C, D;
  gpu::FrameView view() const { return {u.data(), R.data(), Rrest.data(), C.data(), D.data()}; }
};

FlatFrames flat_frames(const gpu::FlatTables& t, const State& state) {
  const gpu::FlatState s = gpu::flatten(state);
  FlatFrames f;
  f.u = s.u;
  f.R.resize(9 * t.frames);
  f.Rrest.resize(9 * t.frames);
  f.C.resize(9 * t.frames);
  f.D.resize(9 * t.frames);
  for (int i = 0; i < t.frames; ++i)
    gpu::frame_rotations(i, s.q.data(), t.rest_quat.data(), f.R.data(), f.Rrest.data(), f.C.data(), f.D.data());
  return f;
}

Mat3 as_mat3(const double* m) { return Eigen::Map<const Mat3>(m); }

class GpuMath : public ::testing::TestWithParam<int> {};

TEST_P(GpuMath, FrameRotationsMatchFrameKinematics) {
  std::mt19937 rng(GetParam());
  const Model model = test::random_supported_model(rng, 4, 5);
  const State state = test::random_moving_state(model, rng);
  FrameRotations r;
  r.update(model, state);
  const gpu::FlatTables t = gpu::build_flat_tables(model);
  const FlatFrames f = flat_frames(t, state);
  for (int i = 0; i < t.frames; ++i) {
    EXPECT_LT((as_mat3(f.R.data() + 9 * i) - r.rotation[i]).norm(), kMathTolerance);
    EXPECT_LT((as_mat3(f.C.data() + 9 * i) - r.relative[i]).norm(), kMathTolerance);
    EXPECT_LT((as_mat3(f.D.data() + 9 * i) - r.relative_minus_identity[i]).norm(),
              kMathTolerance * r.relative_minus_identity[i].norm());
  }
}

TEST_P(GpuMath, PointStressTangentAndForcesMatchFrameElasticity) {
  std::mt19937 rng(GetParam());
  const Model model = test::random_supported_model(rng, 4, 5);
  const State state = test::random_moving_state(model, rng);
  FrameRotations r;
  r.update(model, state);
  const gpu::FlatTables t = gpu::build_flat_tables(model);
  const gpu::TableView tv = t.view();
  const FlatFrames f = flat_frames(t, state);
  const gpu::FrameView fv = f.view();
  const Body& body = model.bodies[0];
  for (int s = 0; s < t.points; ++s) {
    const Mat3 H_cpu = displacement_gradient(body.points, s, r);
    double H[9];
    kernel::point_displacement_gradient(gpu::point_tables(tv), gpu::frame_states(fv), s, H);
    EXPECT_LT((as_mat3(H) - H_cpu).norm(), kMathTolerance * H_cpu.norm()) << "point " << s;

    double F[9], E[9], S[9], P[9], W;
    kernel::stvk_point(H, t.lambda[s], t.mu[s], F, E, S, P, &W);
    for (const GeometricStiffness mode : {GeometricStiffness::Off, GeometricStiffness::Symmetric}) {
      const PointTerms terms = plain_point_terms(*body.law, H_cpu, mode, true);
      EXPECT_LT((as_mat3(F) - terms.stress.F).norm(), kMathTolerance * terms.stress.F.norm());
      EXPECT_LT((as_mat3(S) - terms.stress.S).norm(), kMathTolerance * terms.stress.S.norm());
      EXPECT_LT((as_mat3(P) - terms.P).norm(), kMathTolerance * terms.P.norm());
      EXPECT_NEAR(W, terms.stress.energy_density, kMathTolerance * std::abs(terms.stress.energy_density));
      const Vec9 dF = Vec9::Random();
      double dP[9];
      kernel::stvk_tangent_apply(F, S, t.lambda[s], t.mu[s], mode == GeometricStiffness::Symmetric, dF.data(), dP);
      const Vec9 dP_cpu = terms.A * dF;
      EXPECT_LT((Eigen::Map<const Vec9>(dP) - dP_cpu).norm(), kMathTolerance * dP_cpu.norm());
    }
    const Mat3 P_cpu = plain_point_terms(*body.law, H_cpu, GeometricStiffness::Symmetric, false).P;
    for (int e = body.points.begin(s); e < body.points.end(s); ++e) {
      const int i = body.points.frame[e];
      double a[3], out[6], G[9];
      gpu::lever_arm(tv, fv, e, a);
      const Vec3 a_cpu = lever_arm(body.points, e, r);
      EXPECT_LT((Eigen::Map<const Vec3>(a) - a_cpu).norm(), kMathTolerance * a_cpu.norm());
      kernel::entry_force(a, t.gradient.data() + 3 * e, t.weight[e], f.C.data() + 9 * i, P, 1.0, out);
      const Vec6 out_cpu = deformation_gradient_jacobian_transpose(a_cpu, body.points.gradient[e],
                                                                   body.points.weight[e], r.relative[i], P_cpu);
      EXPECT_LT((Eigen::Map<const Vec6>(out) - out_cpu).norm(), kMathTolerance * out_cpu.norm());
      kernel::entry_geometric_block(a, t.gradient.data() + 3 * e, t.weight[e], f.C.data() + 9 * i, P, G);
      const Mat3 G_cpu = rotation_hessian_of_trace(
          (a_cpu * body.points.gradient[e].transpose() + body.points.weight[e] * r.relative[i]) * P_cpu.transpose());
      EXPECT_LT((as_mat3(G) - G_cpu).norm(), kMathTolerance * G_cpu.norm());
    }
  }
}

TEST_P(GpuMath, MassExternalLoadsAndBlockInverse) {
  std::mt19937 rng(GetParam());
  const Model model = test::random_supported_model(rng, 4, 5);
  const State state = test::random_moving_state(model, rng);
  FrameRotations r;
  r.update(model, state);
  const gpu::FlatTables t = gpu::build_flat_tables(model);
  const FlatFrames f = flat_frames(t, state);
  const std::vector<Mat6> mass = lumped_mass(model, r);
  for (int i = 0; i < t.frames; ++i) {
    Mat6 M;
    gpu::lumped_mass_block(t.view(), f.view(), i, M.data());
    EXPECT_LT((M - mass[i]).norm(), kMathTolerance * mass[i].norm());
    // A symmetric positive definite block: Cholesky inverse; an indefinite one: the diagonal fallback.
    const Mat6 spd = M + Mat6::Identity() * M.norm();
    Mat6 inv;
    gpu::safe_block_inverse(spd.data(), false, inv.data());
    const Mat6 inv_cpu = Eigen::LLT<Mat6>(spd).solve(Mat6::Identity());
    EXPECT_LT((inv - inv_cpu).norm(), kMathTolerance * inv_cpu.norm());
    Mat6 indefinite = spd;
    indefinite(2, 2) = -1.0;
    gpu::safe_block_inverse(indefinite.data(), false, inv.data());
    for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(inv(k, k), k == 2 ? 1.0 : 1.0 / indefinite(k, k));
    EXPECT_EQ(inv(0, 1), 0.0);
  }
}

TEST(GpuTables, IndirectionListsEveryEntryOnceInAscendingOrder) {
  std::mt19937 rng(7);
  const Model model = test::table3_beam(2);
  const gpu::FlatTables t = gpu::build_flat_tables(model);
  ASSERT_EQ(t.frames, 72);
  ASSERT_EQ(t.points, 28 * 8);
  ASSERT_EQ(t.entries, 4 * t.points);
  std::vector<int> seen(t.entries, 0);
  for (int i = 0; i < t.frames; ++i)
    for (int j = t.slot_offset[i]; j < t.slot_offset[i + 1]; ++j) {
      EXPECT_EQ(t.entry_frame[t.slots[j]], i);
      if (j > t.slot_offset[i]) {
        EXPECT_LT(t.slots[j - 1], t.slots[j]);
      }
      ++seen[t.slots[j]];
    }
  for (int e = 0; e < t.entries; ++e) EXPECT_EQ(seen[e], 1) << "entry " << e;
  int fixed = 0;
  for (unsigned char m : t.prescribed) fixed += m;
  EXPECT_EQ(fixed, 6 * 9);  // the 3 x 3 frames at x = 0
}

TEST(GpuTables, UnsupportedModelsAreRejectedWithTheReason) {
  std::mt19937 rng(3);
  Model model = test::random_supported_model(rng, 3, 2);
  EXPECT_NO_THROW(gpu::check_supported(model));
  model.bodies[0].gauge_stabilization = 1e-7;
  try {
    gpu::check_supported(model);
    FAIL() << "gauge stabilisation accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gauge stabilisation"), std::string::npos) << e.what();
  }
  model.bodies[0].gauge_stabilization = 0.0;
  model.solver.geometric_stiffness = GeometricStiffness::Full;
  EXPECT_THROW(gpu::check_supported(model), std::invalid_argument);
  model.solver.geometric_stiffness = GeometricStiffness::Symmetric;
  model.solver.mass_matrix = MassMatrixKind::Consistent;
  EXPECT_THROW(gpu::check_supported(model), std::invalid_argument);
  model.solver.mass_matrix = MassMatrixKind::Lumped;
  model.point_forces.emplace_back();
  EXPECT_THROW(gpu::check_supported(model), std::invalid_argument);
  // A scene with the default gauge stabilisation is refused too.
  SceneSpec spec = gpu::table3_beam_spec(2);
  spec.bodies[0].gauge_stabilization = kDefaultGaugeStabilization;
  EXPECT_THROW(gpu::check_supported(build_model(spec)), std::invalid_argument);
}

/// The flat two-pass scheme (partials per entry, then per-frame sums through the indirection)
/// against MechanicalSystem: gradient and both stiffness modes.
void expect_flat_scheme_matches(const Model& model, const State& state) {
  MechanicalSystem system(model);
  system.set_state(state);
  VecX g_cpu;
  const double pi_cpu = system.gradient(1.0, g_cpu);
  gpu::FlatReference flat(model);
  flat.set_state(state);
  VecX g;
  const double pi = flat.gradient(g);
  EXPECT_LT(relative_difference(g, g_cpu), kMathTolerance);
  EXPECT_NEAR(pi, pi_cpu, kMathTolerance * std::abs(pi_cpu) + 1e-300);
  std::mt19937 rng(11);
  VecX x(model.dof_count());
  for (int k = 0; k < x.size(); ++k) x[k] = test::random_vector(rng)[0];
  for (const GeometricStiffness mode : {GeometricStiffness::Off, GeometricStiffness::Symmetric}) {
    VecX y_cpu, y;
    system.apply_stiffness(1.0, mode, x, y_cpu);
    flat.apply_stiffness(mode, x, y);
    EXPECT_LT(relative_difference(y, y_cpu), kMathTolerance) << "mode " << static_cast<int>(mode);
  }
}

TEST_P(GpuMath, FlatSchemeMatchesMechanicalSystemOnRandomModels) {
  std::mt19937 rng(GetParam());
  const Model model = test::random_supported_model(rng, 5, 7);
  expect_flat_scheme_matches(model, test::random_moving_state(model, rng));
}

TEST(GpuFlat, FlatSchemeMatchesMechanicalSystemOnTheBeam) {
  std::mt19937 rng(5);
  const Model model = test::table3_beam(2);
  State state = make_rest_state(model);
  for (int i = 0; i < state.frame_count(); ++i) {
    const double x = model.rest_position[i].x();
    state.displacement[i] = Vec3(0.0, 0.0, -1e-3 * x * x) + test::random_vector(rng, 1e-5);
    state.orientation[i] = (quat_from_rotation_vector(Vec3(0.0, 2e-3 * x, 0.0)) * state.orientation[i]).normalized();
  }
  expect_flat_scheme_matches(model, state);
}

/// The block-Jacobi diagonal of the flat scheme against add_elastic_hessian_diagonal.
TEST_P(GpuMath, DiagonalBlocksMatchFrameElasticity) {
  std::mt19937 rng(GetParam());
  const Model model = test::random_supported_model(rng, 4, 6);
  const State state = test::random_moving_state(model, rng);
  FrameRotations r;
  r.update(model, state);
  const gpu::FlatTables t = gpu::build_flat_tables(model);
  const FlatFrames f = flat_frames(t, state);
  std::vector<double> F(9 * t.points), S(9 * t.points), P(9 * t.points), energy(t.points), partial(36 * t.entries);
  for (int s = 0; s < t.points; ++s)
    gpu::point_stress_and_forces(t.view(), f.view(), s, F.data(), S.data(), P.data(), energy.data(), partial.data());
  for (const GeometricStiffness mode : {GeometricStiffness::Off, GeometricStiffness::Symmetric}) {
    std::vector<Mat6> blocks(t.frames, Mat6::Zero());
    add_elastic_hessian_diagonal(model, state, r, mode, blocks);
    for (int s = 0; s < t.points; ++s)
      gpu::point_diagonal_partials(t.view(), f.view(), s, F.data(), S.data(), P.data(),
                                   mode == GeometricStiffness::Symmetric, partial.data());
    for (int i = 0; i < t.frames; ++i) {
      Mat6 block;
      gpu::reduce_frame(t.view(), i, partial.data(), 36, block.data());
      EXPECT_LT((block - blocks[i]).norm(), kMathTolerance * blocks[i].norm()) << "frame " << i;
    }
  }
}

/// One linearised implicit Euler step of the flat scheme (the kernels' sequence on the CPU)
/// against ImplicitEuler with matrix-free CG, 60 iterations.
TEST_P(GpuMath, FlatStepMatchesImplicitEulerOnRandomModels) {
  std::mt19937 rng(GetParam());
  Model model = test::random_supported_model(rng, 5, 8);
  for (const auto& [alpha, beta] : {std::pair{0.0, 0.0}, std::pair{0.5, 0.01}}) {
    for (const GeometricStiffness mode : {GeometricStiffness::Symmetric, GeometricStiffness::Off}) {
      test::set_linearised_cg(model, 60, alpha, beta);
      model.solver.geometric_stiffness = mode;
      const State start = test::random_moving_state(model, rng);
      const State cpu = test::cpu_step(model, start);
      gpu::FlatReference flat(model);
      flat.set_state(start);
      flat.step(60);
      State out = start;
      flat.get_state(out);
      EXPECT_LT(test::step_difference(start, out, cpu, model.solver.dt), kStepTolerance)
          << "alpha " << alpha << " beta " << beta << " mode " << static_cast<int>(mode);
      EXPECT_NEAR(out.time, cpu.time, 1e-15);
    }
  }
}

/// The beam (steel, 432 DOF): CG does not converge to 1e-12 in 60 iterations after the first
/// step, and an unconverged CG iterate amplifies round-off (summation order) by orders of
/// magnitude: measured 3.7e-8 between the CPU and the flat scheme at step 3 with 60 iterations,
/// 2e-14 when both run CG to its tolerance. So: the first step from rest with 60 iterations and
/// three steps with CG to convergence at 1e-10; three steps at 60 iterations at kCgRoundoff.
constexpr double kCgRoundoff = 1e-5;

TEST(GpuFlat, FlatStepMatchesImplicitEulerOnTheBeam) {
  Model model = build_model(gpu::table3_beam_spec(2));
  model.solver.rayleigh_mass = 0.1;
  model.solver.rayleigh_stiffness = 1e-4;
  for (const int iterations : {60, 2000}) {
    model.solver.linear_max_iterations = iterations;
    State state = make_rest_state(model);
    for (int step = 0; step < 3; ++step) {
      const State cpu = test::cpu_step(model, state);
      gpu::FlatReference flat(model);
      flat.set_state(state);
      const int done = flat.step(iterations);
      EXPECT_LE(done, iterations);
      State out = state;
      flat.get_state(out);
      const double tolerance = iterations < 100 && step > 0 ? kCgRoundoff : kStepTolerance;
      EXPECT_LT(test::step_difference(state, out, cpu, model.solver.dt), tolerance)
          << "step " << step << ", " << iterations << " CG iterations at most";
      state = cpu;
    }
    EXPECT_LT(state.displacement.back().z(), 0.0);  // the beam falls under gravity
  }
}

/// The benchmark's beam (make_beam_benchmark: a 2 x 2 lattice across the section, Shepard ties,
/// no gauge stabilisation, CG never stopping early) is badly conditioned: at 400 points the CPU's
/// own CG storages (assembled, threaded vs matrix-free, serial) give steps that differ by O(1),
/// at 2600 points by 4e-4. So: the operators to round-off, and a step to within 10 x the CPU's
/// own spread.
TEST(GpuFlat, FlatSchemeOnTheBenchmarkBeamAgreesAsWellAsTheCpuWithItself) {
  Model model = test::benchmark_beam(2600);
  EXPECT_NO_THROW(gpu::check_supported(model));
  std::mt19937 rng(3);
  State moved = make_rest_state(model);
  for (Vec3& u : moved.displacement) u = test::random_vector(rng, 1e-4);
  expect_flat_scheme_matches(model, moved);
  const State rest = make_rest_state(model);
  const State cpu_free = test::cpu_step(model, rest);
  model.solver.linear_solver = LinearSolverKind::CgAssembled;
  const State cpu_assembled = test::cpu_step(model, rest);
  gpu::FlatReference flat(model);
  flat.set_state(rest);
  EXPECT_EQ(flat.step(0), 60);
  State out = rest;
  flat.get_state(out);
  const double spread = test::step_difference(rest, cpu_free, cpu_assembled, model.solver.dt);
  EXPECT_LT(test::step_difference(rest, out, cpu_assembled, model.solver.dt), 10.0 * std::max(spread, kStepTolerance))
      << "CPU matrix-free vs assembled: " << spread;
}

INSTANTIATE_TEST_SUITE_P(Seeds, GpuMath, ::testing::Values(1, 2, 3));

}  // namespace
}  // namespace fascia
