#pragma once
// Passing Matrix4 to fixed-function OpenGL.

#include <GL/gl.h>

#include "render/matrix4.h"

namespace ridersim::render {

/// Replaces the current OpenGL matrix with `m`.
inline void glLoadMatrix(const Matrix4& m) { glLoadMatrixd(m.data()); }

/// Multiplies the current OpenGL matrix by `m` (on the right).
inline void glMultMatrix(const Matrix4& m) { glMultMatrixd(m.data()); }

}  // namespace ridersim::render
