#include "fascia/validate/registry.hpp"

namespace fascia::validate {

const std::vector<ValidationCase>& validation_cases() {
  static const std::vector<ValidationCase> cases = {
      {"cantilever_section", "Figure 6: steel cantilever, tip deflection against the section's frames", true,
       run_cantilever_section},
      {"cantilever_length", "Figure 7: steel cantilever, tip deflection against the length's frames", true,
       run_cantilever_length},
      {"figure8_frames", "Figure 8: soft beam, large deflection, frames (linear and trilinear)", true,
       run_figure8_frames},
      {"figure8_fem", "Figure 8: frames against corotational hexahedra and tetrahedra", true, run_figure8_fem},
      {"figure13", "Figure 13: 21 x 3 x 3 frames against 64 x 4 x 4 hexahedra", true, run_figure13},
      {"figure8_calculix", "Figure 8 beam against CalculiX", false, run_figure8_calculix},
      {"vpcs", "Table 1: AFNOR VPCS traction test", true, run_vpcs_traction},
      {"three_beams", "Figure 3: three beams of decreasing stiffness", true, run_three_beams},
      {"sheet", "Figure 4: a sheet of coplanar points", true, run_sheet},
      {"rod_torsion", "Figure 5: a rod of collinear points turned half a turn", true, run_rod_torsion},
      {"convergence_order", "Convergence order: error against the frame spacing h", true, run_convergence_order},
      {"newton", "Newton convergence with and without the geometric stiffness", true, run_newton_convergence},
      {"solvers", "Direct and conjugate-gradient solvers agree", true, run_solver_agreement},
      {"elastica", "Elastica: large deflection under a tip load, frames", false, run_elastica_frames},
      {"elastica_calculix", "Elastica: CalculiX against the exact solution", false, run_elastica_calculix},
      {"thin_structures", "Thin structures: plate, rod bending, rod torsion against theory", true,
       run_thin_structures},
      {"shells", "Shells: plates against Kirchhoff, the Scordelis-Lo roof", true, run_shells},
  };
  return cases;
}

}  // namespace fascia::validate
