// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PhongUniforms.h
 * @brief The uniforms of the Phong mappers' shaders: a scene's values
 * (PhongScene.h) set on a program generated for its signature
 * (PhongShaderSource.h), every frame. Values never rebuild a shader.
 * Not installed.
 */
#ifndef LI_VTK_PHONG_UNIFORMS_H
#define LI_VTK_PHONG_UNIFORMS_H

class vtkShaderProgram;

namespace li
{
namespace vtk
{

class PhongScene;
struct PhongSignature;

/// Sets the uniforms of `scene`'s last Update on `program`, binding the
/// environment texture when the signature has the term.
void SetPhongUniforms(vtkShaderProgram* program,
  PhongScene& scene,
  const PhongSignature& signature);

} // namespace vtk
} // namespace li

#endif
