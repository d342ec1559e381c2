#include "fascia/model/model.hpp"

#include <algorithm>
#include <vector>

#include "fascia/fem/fem_body.hpp"
#include "fascia/shell/shell_body.hpp"

namespace fascia {

double volume_of(const Body& body) {
  if (body.fem) return body.fem->volume;
  if (body.shell) return body.shell->area * body.shell->material.thickness;
  double volume = 0.0;
  for (double v : body.points.volume) volume += v;
  return volume;
}

double Model::characteristic_length() const {
  double l = 0.0;
  for (const Body& b : bodies) l = std::max(l, b.characteristic_length);
  return l > 0.0 ? l : 1.0;
}

namespace {

/// Frames that some frame body's integration points use.
std::vector<char> frames_used_by_frame_bodies(const Model& model) {
  std::vector<char> used(model.frame_count(), 0);
  for (const Body& b : model.bodies)
    if (!b.fem)
      for (int f : b.points.frame) used[f] = 1;
  return used;
}

int dof_count_of(const Body& b, const std::vector<char>& used) {
  if (!b.fem) return kFrameDofs * b.frame_count;
  int dofs = 0;
  for (int i = b.first_frame; i < b.first_frame + b.frame_count; ++i) dofs += used[i] ? kFrameDofs : 3;
  return dofs;
}

}  // namespace

bool Model::rotation_locked(int frame) const {
  // A frame body that interpolates this frame gives its rotation a meaning (issue 4 coupling).
  return bodies.at(frame_body.at(frame)).fem && !frames_used_by_frame_bodies(*this)[frame];
}

int Model::reported_dof_count(int body) const {
  return dof_count_of(bodies.at(body), frames_used_by_frame_bodies(*this));
}

int Model::reported_dof_count() const {
  const std::vector<char> used = frames_used_by_frame_bodies(*this);
  int dofs = 0;
  for (const Body& b : bodies) dofs += dof_count_of(b, used);
  return dofs;
}

}  // namespace fascia
