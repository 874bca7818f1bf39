#pragma once
// A 4x4 matrix for homogeneous coordinates, stored column-major as OpenGL expects.
// (SimTK::Mat44's element access trips GCC's -Warray-bounds in Vec.h, and OpenGL wants this layout.)

#include <array>

#include "core/simbody.h"

namespace ridersim::render {

class Matrix4 {
 public:
  /// The zero matrix.
  Matrix4() = default;
  static Matrix4 identity() {
    Matrix4 m;
    for (int k = 0; k < 4; ++k) m(k, k) = 1;
    return m;
  }
  /// The homogeneous form of a rigid transform X (rotation R, translation p): [R p; 0 1].
  static Matrix4 fromTransform(const SimTK::Transform& X) {
    Matrix4 m;
    const SimTK::Mat33& R = X.R().asMat33();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m(r, c) = R(r, c);
      m(r, 3) = X.p()[r];
    }
    m(3, 3) = 1;
    return m;
  }

  double& operator()(int row, int column) { return values_[4 * column + row]; }
  double operator()(int row, int column) const { return values_[4 * column + row]; }
  /// The 16 values, column after column.
  const double* data() const { return values_.data(); }

  /// m * (x, y, z, w).
  SimTK::Vec4 operator*(const SimTK::Vec4& v) const {
    SimTK::Vec4 out(0);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) out[r] += (*this)(r, c) * v[c];
    return out;
  }

 private:
  std::array<double, 16> values_{};
};

}  // namespace ridersim::render
