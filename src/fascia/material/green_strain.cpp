#include "fascia/material/green_strain.hpp"

namespace fascia {

Mat3 green_strain(const Mat3& H) { return 0.5 * (H + H.transpose() + H.transpose() * H); }

Mat69 strain_variation_map(const Mat3& F) {
  Mat69 L = Mat69::Zero();
  // vec index of dF(k, b) is 3 b + k.
  for (int k = 0; k < 3; ++k) {
    L(0, 0 + k) = F(k, 0);                          // dE11 = F_:1 . dF_:1
    L(1, 3 + k) = F(k, 1);                          // dE22
    L(2, 6 + k) = F(k, 2);                          // dE33
    L(3, 3 + k) = F(k, 0); L(3, 0 + k) = F(k, 1);   // 2 dE12 = F_:1.dF_:2 + F_:2.dF_:1
    L(4, 6 + k) = F(k, 1); L(4, 3 + k) = F(k, 2);   // 2 dE23
    L(5, 6 + k) = F(k, 0); L(5, 0 + k) = F(k, 2);   // 2 dE13
  }
  return L;
}

}  // namespace fascia
