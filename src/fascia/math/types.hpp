#pragma once
/// @file
/// Basic linear-algebra types used throughout Fascia (double precision, SI units).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fascia {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Vec9 = Eigen::Matrix<double, 9, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat9 = Eigen::Matrix<double, 9, 9>;
using Mat96 = Eigen::Matrix<double, 9, 6>;
using Mat69 = Eigen::Matrix<double, 6, 9>;
using Quat = Eigen::Quaterniond;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;

/// Number of generalised degrees of freedom of a frame: translation (3) and rotation vector (3).
inline constexpr int kFrameDofs = 6;

}  // namespace fascia
