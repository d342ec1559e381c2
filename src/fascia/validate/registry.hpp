#pragma once
/// @file
/// The validation cases `fascia validate` knows, in report order. A case builds its scenes
/// (programmatically as a SceneSpec, or from examples/*.yaml with fields overridden), runs them
/// through the same build_model / solvers / probes as `fascia run`, and returns a CaseResult.
/// `--quick` runs the cases marked `quick`, each on its coarse meshes (CaseContext::quick).

#include <functional>
#include <string>
#include <vector>

#include "fascia/validate/case_result.hpp"

namespace fascia::validate {

struct CaseContext {
  bool quick = false;       ///< coarse meshes, the CI subset
  std::string source_dir;   ///< repository root (examples/, scripts/)
  std::string output_dir;   ///< where the report goes (cases may write scratch files under it)
};

struct ValidationCase {
  std::string name;   ///< for --only, e.g. "cantilever_section"
  std::string title;  ///< report section title
  bool quick = false; ///< part of the --quick subset
  std::function<CaseResult(const CaseContext&)> run;
};

/// Every registered case, in report order.
const std::vector<ValidationCase>& validation_cases();

// The case families (one file each).
CaseResult run_cantilever_section(const CaseContext& ctx);   // figure 6
CaseResult run_cantilever_length(const CaseContext& ctx);    // figure 7
CaseResult run_figure8_frames(const CaseContext& ctx);       // figure 8, frames
CaseResult run_vpcs_traction(const CaseContext& ctx);        // table 1
CaseResult run_three_beams(const CaseContext& ctx);          // figure 3
CaseResult run_sheet(const CaseContext& ctx);                // figure 4
CaseResult run_rod_torsion(const CaseContext& ctx);          // figure 5
CaseResult run_convergence_order(const CaseContext& ctx);    // error against h
CaseResult run_newton_convergence(const CaseContext& ctx);   // with / without K_geo
CaseResult run_solver_agreement(const CaseContext& ctx);     // direct against CG
CaseResult run_figure8_fem(const CaseContext& ctx);          // figure 8, corotational FEM
CaseResult run_figure13(const CaseContext& ctx);             // figure 13's pair
CaseResult run_figure8_calculix(const CaseContext& ctx);     // figure 8 against CalculiX
CaseResult run_elastica_frames(const CaseContext& ctx);      // elastica, frames
CaseResult run_elastica_calculix(const CaseContext& ctx);    // elastica, CalculiX
CaseResult run_thin_structures(const CaseContext& ctx);      // plate, rod bending, rod torsion
CaseResult run_shells(const CaseContext& ctx);               // shell plates, Scordelis-Lo roof

}  // namespace fascia::validate
