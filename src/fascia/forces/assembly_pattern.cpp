#include "fascia/forces/assembly_pattern.hpp"

#include "fascia/model/model.hpp"
#include "fascia/shell/shell_body.hpp"

namespace fascia {

AssemblyPattern build_assembly_pattern(const Model& model) {
  AssemblyPattern p;
  std::vector<std::pair<int, int>> pairs;
  for (const Body& body : model.bodies) {
    const IntegrationTable& t = body.points;
    for (int s = 0; s < t.size(); ++s)
      for (int k = t.begin(s); k < t.end(s); ++k)
        for (int l = t.begin(s); l < t.end(s); ++l)
          if (t.frame[k] < t.frame[l]) pairs.emplace_back(t.frame[k], t.frame[l]);
    const StrainCells& cells = body.strain_cells;
    for (int c = 0; c < cells.size(); ++c)
      for (int k = cells.frame_offset[c]; k < cells.frame_offset[c + 1]; ++k)
        for (int l = cells.frame_offset[c]; l < cells.frame_offset[c + 1]; ++l)
          if (cells.frame[k] < cells.frame[l]) pairs.emplace_back(cells.frame[k], cells.frame[l]);
    if (body.fem) {
      const FemBody& fem = *body.fem;
      const int n = fem.nodes_per_element();
      for (int e = 0; e < fem.mesh.element_count(); ++e)
        for (int k = 0; k < n; ++k)
          for (int l = 0; l < n; ++l) {
            const int fk = fem.node_frame[fem.mesh.element(e)[k]], fl = fem.node_frame[fem.mesh.element(e)[l]];
            if (fk < fl) pairs.emplace_back(fk, fl);
          }
    }
    if (body.shell)
      for (const ShellElementRest& e : body.shell->elements)
        for (int k = 0; k < 3; ++k)
          for (int l = 0; l < 3; ++l) {
            const int fk = body.shell->node_frame[e.node[k]], fl = body.shell->node_frame[e.node[l]];
            if (fk < fl) pairs.emplace_back(fk, fl);
          }
  }
  p.matrix.build_pattern(model.frame_count(), std::move(pairs));
  for (const Body& body : model.bodies) {
    const IntegrationTable& t = body.points;
    std::vector<int> offset(t.size() + 1, 0);
    std::vector<int> blocks;
    for (int s = 0; s < t.size(); ++s) {
      offset[s] = static_cast<int>(blocks.size());
      for (int k = t.begin(s); k < t.end(s); ++k)
        for (int l = t.begin(s); l < t.end(s); ++l)
          blocks.push_back(p.matrix.block_index(t.frame[k], t.frame[l]));
    }
    offset[t.size()] = static_cast<int>(blocks.size());
    p.pair_offset.push_back(std::move(offset));
    p.pair_block.push_back(std::move(blocks));
    std::vector<int> element_blocks;
    if (body.fem) {
      const FemBody& fem = *body.fem;
      const int n = fem.nodes_per_element();
      for (int e = 0; e < fem.mesh.element_count(); ++e)
        for (int k = 0; k < n; ++k)
          for (int l = 0; l < n; ++l)
            element_blocks.push_back(
                p.matrix.block_index(fem.node_frame[fem.mesh.element(e)[k]], fem.node_frame[fem.mesh.element(e)[l]]));
    }
    if (body.shell)  // shells: their triangles, 3 x 3 blocks each
      for (const ShellElementRest& e : body.shell->elements)
        for (int k = 0; k < 3; ++k)
          for (int l = 0; l < 3; ++l)
            element_blocks.push_back(p.matrix.block_index(body.shell->node_frame[e.node[k]], body.shell->node_frame[e.node[l]]));
    p.element_pair_block.push_back(std::move(element_blocks));
    const StrainCells& cells = body.strain_cells;
    std::vector<int> cell_offset(cells.size() + 1, 0), cell_blocks;
    for (int c = 0; c < cells.size(); ++c) {
      cell_offset[c] = static_cast<int>(cell_blocks.size());
      for (int k = cells.frame_offset[c]; k < cells.frame_offset[c + 1]; ++k)
        for (int l = cells.frame_offset[c]; l < cells.frame_offset[c + 1]; ++l)
          cell_blocks.push_back(p.matrix.block_index(cells.frame[k], cells.frame[l]));
    }
    cell_offset[cells.size()] = static_cast<int>(cell_blocks.size());
    p.cell_pair_offset.push_back(std::move(cell_offset));
    p.cell_pair_block.push_back(std::move(cell_blocks));
  }
  return p;
}

}  // namespace fascia
