// dynlab's vocabulary types: fixed-size Eigen types for 3-vectors, 3x3, 4x4 and 6x6; dynamic ones
// only for joint-space quantities whose size is the robot's number of joints n.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace dynlab {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using VecX = Eigen::VectorXd;  // joint space, size n
using MatX = Eigen::MatrixXd;  // n x n, 6 x n, or M x n (a trajectory: one row per time step)
/// Vec3 and Mat3 on another scalar T, for lib's algorithms templated on the scalar (run on the
/// counting scalar of the operation counts, or on Lagrange's automatic differentiation).
template <class T>
using Vec3T = Eigen::Matrix<T, 3, 1>;
template <class T>
using Mat3T = Eigen::Matrix<T, 3, 3>;

/// The largest number of joints a model may have. Fixed-capacity per-link arrays use it, so the
/// fast paths never allocate.
inline constexpr int max_joints = 16;

/// Joint-space vector of at most max_joints entries that lives on the stack.
using JointVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, max_joints, 1>;

/// A rigid transform: rotation R and translation p, so that x_parent = R * x_child + p.
/// (The lecture's ^{i}_{i+1}R and ^{i}P_{i+1} for the transform from frame i+1 to frame i.)
struct Transform {
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();

  static Transform identity() { return {}; }
  static Transform from_matrix(const Mat4& T);
  Mat4 matrix() const;
  // Defined in types.cpp, not here: inline, their Eigen 3x3 products were instantiated in every
  // file that includes this header, used or not, which cost each student compile 0.4 s (issue 20).
  Transform inverse() const;
  Transform operator*(const Transform& other) const;
  Vec3 operator*(const Vec3& x) const;
};

// Elementary transforms (the DH building blocks).
Transform rot_x(double angle);
Transform rot_y(double angle);
Transform rot_z(double angle);
Transform trans_x(double distance);
Transform trans_y(double distance);
Transform trans_z(double distance);
Transform translation(const Vec3& p);
/// Roll-pitch-yaw (URDF's rpy): R = Rz(yaw) * Ry(pitch) * Rx(roll).
Mat3 rpy_to_matrix(const Vec3& rpy);

/// The skew-symmetric matrix of w, so that skew(w) * x == w.cross(x).
Mat3 skew(const Vec3& w);

}  // namespace dynlab
