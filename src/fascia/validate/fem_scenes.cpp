#include "fascia/validate/fem_scenes.hpp"

#include <sstream>

#include "fascia/scene/scene_loader.hpp"

namespace fascia {

std::string fem_cantilever_yaml(const FemCantileverOptions& o) {
  std::ostringstream s;
  s.precision(17);
  const double clamp = 1e-6 * o.length;
  s << "gravity: [0, 0, " << o.gravity << "]\n"
    << "bodies:\n"
    << "  - name: beam\n"
    << "    model: " << o.model << "\n"
    << "    formulation: " << o.formulation << "\n"
    << "    geometry: {box: {min: [0, " << -0.5 * o.width << ", " << -0.5 * o.height << "], max: [" << o.length
    << ", " << 0.5 * o.width << ", " << 0.5 * o.height << "]}}\n"
    << "    mesh: {grid: [" << o.grid[0] << ", " << o.grid[1] << ", " << o.grid[2] << "]}\n"
    << "    material: {law: stvk, young: " << o.young << ", poisson: " << o.poisson << "}\n"
    << "    mass: " << o.mass << "\n"
    << "constraints:\n"
    << "  - {body: beam, region: {box: {min: [" << -clamp << ", " << -o.width << ", " << -o.height << "], max: ["
    << clamp << ", " << o.width << ", " << o.height << "]}}, fix: all}\n";
  if (o.tip_force != 0.0)
    s << "loads:\n  - {body: beam, point: [" << o.length << ", 0, 0], force: [0, 0, " << o.tip_force << "]}\n";
  s << "probes:\n  - {name: tip, body: beam, point: [" << o.length << ", 0, 0]}\n"
    << "solver: {kind: static, load_steps: " << o.load_steps << ", tolerance: " << o.tolerance
    << ", linear_solver: " << o.linear_solver << "}\n";
  return s.str();
}

SceneSpec fem_cantilever_scene(const FemCantileverOptions& options) {
  return load_scene_from_string(fem_cantilever_yaml(options), "fem_cantilever.yaml");
}

}  // namespace fascia
