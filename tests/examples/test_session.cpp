// A Session (sim/session.hpp) run in pieces gives the states and the summary of one
// run_simulation; steering: a grab spring's equilibrium force is a point load's.

#include <gtest/gtest.h>

#include <filesystem>

#include "fascia/scene/scene_loader.hpp"
#include "fascia/builders/build_model.hpp"
#include "fascia/sim/session.hpp"
#include "fascia/sim/simulation.hpp"

namespace fascia {
namespace {

namespace fs = std::filesystem;

Model example(const std::string& name) {
  return build_model(load_scene((fs::path(FASCIA_SOURCE_DIR) / "examples" / (name + ".yaml")).string()));
}

TEST(Session, StepsInPiecesGiveTheStatesOfOneRun) {
  const Model reference = example("cantilever_dynamic");
  const RunResult run = run_simulation(reference);
  Model model = example("cantilever_dynamic");
  Session session(model);
  for (int done = 0; done < model.solver.steps; done += 7)
    EXPECT_EQ(session.step(std::min(7, model.solver.steps - done)), RunStatus::Converged);
  const RunResult pieces = session.result();
  ASSERT_EQ(pieces.state.frame_count(), run.state.frame_count());
  for (int i = 0; i < run.state.frame_count(); ++i) {
    EXPECT_EQ(pieces.state.displacement[i], run.state.displacement[i]) << "frame " << i;
    EXPECT_EQ(pieces.state.orientation[i].coeffs(), run.state.orientation[i].coeffs()) << "frame " << i;
  }
  EXPECT_EQ(pieces.state.time, run.state.time);
  ASSERT_EQ(pieces.history.size(), run.history.size());
  EXPECT_EQ(pieces.history.back().probes[0].displacement, run.history.back().probes[0].displacement);
  EXPECT_EQ(pieces.report.residuals, run.report.residuals);
  EXPECT_EQ(pieces.total_potential_energy, run.total_potential_energy);
}

TEST(Session, ResetRestoresTheSceneAndTheRestState) {
  Model model = example("fem_beam_tet");
  Session session(model);
  const Vec3 scene_force = model.point_forces[0].force;
  session.set_load_force(0, Vec3(0, 0, -5));
  const int id = session.grab(0, Vec3(2, 0, 0), Vec3(2, 0, 0.01), 1e3);
  session.move_grab(id, Vec3(2, 0, 0.02));
  EXPECT_EQ(model.grabs.size(), 1);
  EXPECT_EQ(model.grabs.target[0], Vec3(2, 0, 0.02));
  EXPECT_EQ(session.solve_static(), RunStatus::Converged);
  session.reset();
  EXPECT_EQ(model.point_forces[0].force, scene_force);
  EXPECT_EQ(model.grabs.size(), 0);
  EXPECT_EQ(session.state().displacement, make_rest_state(model).displacement);
  EXPECT_THROW(session.release(id), std::invalid_argument);
  EXPECT_THROW(session.grab(0, Vec3(50, 0, 0), Vec3::Zero(), 1.0), std::invalid_argument);  // outside the rod
  EXPECT_THROW(session.set_load_force(3, Vec3::Zero()), std::invalid_argument);
}

TEST(Session, AGrabsEquilibriumForceActsLikeThePointLoadOfItsSpring) {
  // The FEM rod of fem_beam_tet without its tip load, its tip grabbed and pulled down.
  Model grabbed = example("fem_beam_tet");
  grabbed.gravity = Vec3::Zero();
  Session a(grabbed);
  a.scale_load(0, 0.0);
  const Vec3 tip(4, 0, 0), target(4, 0.01, -0.05);
  const double k = 5e4;
  a.grab(0, tip, target, k);
  ASSERT_EQ(a.solve_static(), RunStatus::Converged);
  const RunResult ra = a.result();
  const Vec3 f = k * (target - ra.probes[0].position);
  ASSERT_GT(f.norm(), 1.0);

  Model loaded = example("fem_beam_tet");
  loaded.gravity = Vec3::Zero();
  Session b(loaded);
  b.set_load_force(0, f);
  ASSERT_EQ(b.solve_static(), RunStatus::Converged);
  const RunResult rb = b.result();
  EXPECT_LT((ra.probes[0].displacement - rb.probes[0].displacement).norm(), 1e-6 * rb.probes[0].displacement.norm());
  EXPECT_LT((ra.reactions[0].force + f).norm(), 1e-6 * f.norm());
}

}  // namespace
}  // namespace fascia
