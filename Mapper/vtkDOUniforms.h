/**
 * @file vtkDOUniforms.h
 * @brief Small helpers that hand glm values to a vtkShaderProgram's uniforms.
 */

#ifndef vtkDOUniforms_h
#define vtkDOUniforms_h

#include "vtkShaderProgram.h"

#include <glm/glm.hpp>

namespace vtkDOUniforms
{
inline void SetVec3(vtkShaderProgram* program, const char* name, const glm::dvec3& v)
{
  const float f[3] = { static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z) };
  program->SetUniform3f(name, f);
}

// glm is column-major, as GLSL expects.
inline void SetMat3(vtkShaderProgram* program, const char* name, const glm::dmat3& m)
{
  float f[9];
  for (int c = 0; c < 3; ++c)
  {
    for (int r = 0; r < 3; ++r)
    {
      f[3 * c + r] = static_cast<float>(m[c][r]);
    }
  }
  program->SetUniformMatrix3x3(name, f);
}

inline void SetMat4(vtkShaderProgram* program, const char* name, const glm::dmat4& m)
{
  float f[16];
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      f[4 * c + r] = static_cast<float>(m[c][r]);
    }
  }
  program->SetUniformMatrix4x4(name, f);
}

// Uniform `base` + volume index, e.g. "volumeTexture1".
inline std::string Indexed(const char* base, int index)
{
  return std::string(base) + std::to_string(index);
}
}

#endif
// VTK-HeaderTest-Exclude: vtkDOUniforms.h
