#include "fascia/model/model.hpp"

#include <algorithm>

namespace fascia {

double Model::characteristic_length() const {
  double l = 0.0;
  for (const Body& b : bodies) l = std::max(l, b.characteristic_length);
  return l > 0.0 ? l : 1.0;
}

}  // namespace fascia
