#pragma once
/// Basic value types shared by every layer: Eigen vectors in SI units, body ids.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>

namespace subgrade {

using Vec3 = Eigen::Vector3d;     ///< 3-vector, SI units of whatever it holds
using Mat3 = Eigen::Matrix3d;     ///< 3x3 matrix (inertia tensors [kg m^2], rotations)
using Quat = Eigen::Quaterniond;  ///< unit quaternion, body-to-world rotation

using BodyId = std::int32_t;  ///< index of a body in the world's flat arrays
inline constexpr BodyId kNoBody = -1;

inline constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace subgrade
