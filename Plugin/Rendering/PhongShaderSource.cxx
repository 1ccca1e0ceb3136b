// SPDX-License-Identifier: BSD-3-Clause
#include "PhongShaderSource.h"

#include "EnvironmentGLSL.h"
#include "PhongLightsGLSL.h"
#include "PhongTermsGLSL.h"

#include "vtkShaderProgram.h"

#include <sstream>
#include <vector>

namespace li
{
namespace vtk
{
namespace
{

/// The sections of an embedded .glsl file: "//LI::Section <name>" starts one.
const std::map<std::string, std::string>& Sections()
{
  static const std::map<std::string, std::string> sections = []
  {
    std::map<std::string, std::string> result;
    const std::string marker = "//LI::Section ";
    for (const char* file : { PhongTermsGLSL, PhongLightsGLSL, EnvironmentGLSL })
    {
      const std::string text = file;
      std::size_t start = text.find(marker);
      while (start != std::string::npos)
      {
        const std::size_t nameEnd = text.find('\n', start);
        const std::string name =
          text.substr(start + marker.size(), nameEnd - start - marker.size());
        const std::size_t next = text.find(marker, nameEnd);
        result[name] =
          text.substr(nameEnd + 1, (next == std::string::npos ? text.size() : next) - nameEnd - 1);
        start = next;
      }
    }
    return result;
  }();
  return sections;
}

} // namespace

std::string GlslSection(const std::string& name)
{
  const auto& sections = Sections();
  const auto it = sections.find(name);
  return it == sections.end() ? "#error missing GLSL section " + name + "\n" : it->second;
}

namespace
{

void ReplaceAll(std::string& text, const std::string& what, const std::string& with)
{
  vtkShaderProgram::Substitute(text, what, with, true);
}

const char* TypeName(li::LightType type)
{
  switch (type)
  {
    case li::LightType::Distant:
      return "distant";
    case li::LightType::Point:
      return "point";
    case li::LightType::Spot:
      return "spot";
    case li::LightType::Ambient:
      break;
  }
  return "ambient";
}

/// GLSL constants naming the values of li_lightType.
std::string LightTypeConstants()
{
  std::ostringstream os;
  for (li::LightType type : { li::LightType::Distant, li::LightType::Point, li::LightType::Spot })
  {
    os << "const int li_" << TypeName(type) << "Light = " << ShaderLightType(type) << ";\n";
  }
  return os.str();
}

/// A per-type loop function (DistantLights, PointLights, SpotLights) with its tokens replaced.
std::string TypeLoop(const PhongSignature& s, li::LightType type, int count)
{
  const std::string name = TypeName(type);
  std::string section = type == li::LightType::Distant ? "DistantLights"
    : type == li::LightType::Point                     ? "PointLights"
                                                       : "SpotLights";
  std::string code = GlslSection(section);
  ReplaceAll(code, "@COUNT@", std::to_string(count));
  ReplaceAll(code,
    "@ATTENUATION@(" + name + ")",
    s.Attenuation ? "Attenuation(li_" + name + "Attenuation[i], length(toLight))" : "1.0");
  ReplaceAll(code,
    "@ADD@(" + name + ")",
    s.Specular ? "AddLight(n, v, l, factor, li_" + name + "Diffuse[i], li_" + name +
        "Specular[i], diffuseSum, specularSum)"
               : "AddLightDiffuse(n, l, factor, li_" + name + "Diffuse[i], diffuseSum)");
  return code;
}

/// The functions the lights of `s` need, in dependency order.
std::string LightFunctions(const PhongSignature& s)
{
  std::ostringstream os;
  const bool all = !s.Specialize;
  const bool specular = all || s.Specular;
  const bool spot = all || s.Spot > 0;
  if (specular || spot)
  {
    os << GlslSection("ShadingPow");
  }
  os << GlslSection("LambertDiffuse");
  if (specular)
  {
    if (s.Model == li::SpecularModel::Phong)
    {
      os << GlslSection("Reflect") << GlslSection("PhongSpecular");
    }
    else
    {
      os << GlslSection("BlinnPhongSpecular");
    }
  }
  if (all || (s.Attenuation && (s.Point > 0 || s.Spot > 0)))
  {
    os << GlslSection("Attenuation");
  }
  if (spot)
  {
    os << GlslSection("SpotFactor");
  }
  if (specular)
  {
    std::string add = GlslSection("AddLight");
    ReplaceAll(add,
      "  //LI::SpecularTerm\n",
      GlslSection(s.Model == li::SpecularModel::Phong ? "PhongTerm" : "BlinnPhongTerm"));
    os << add;
  }
  else
  {
    os << GlslSection("AddLightDiffuse");
  }
  if (all)
  {
    os << LightTypeConstants() << GlslSection("AllLights");
  }
  else
  {
    if (s.Distant > 0)
    {
      os << TypeLoop(s, li::LightType::Distant, s.Distant);
    }
    if (s.Point > 0)
    {
      os << TypeLoop(s, li::LightType::Point, s.Point);
    }
    if (s.Spot > 0)
    {
      os << TypeLoop(s, li::LightType::Spot, s.Spot);
    }
  }
  return os.str();
}

/// LightFunctions holds Reflect already (the Phong specular term).
bool LightsHaveReflect(const PhongSignature& s)
{
  return s.HasDirectLights() && (!s.Specialize || s.Specular) &&
    s.Model == li::SpecularModel::Phong;
}

/// The environment's functions for `s` (none without the term).
std::string EnvironmentFunctions(const PhongSignature& s)
{
  if (!s.HasEnvironment())
  {
    return {};
  }
  std::string code = LightsHaveReflect(s) ? std::string() : GlslSection("Reflect");
  code += GlslSection("EnvironmentDirection");
  const bool cube = s.Environment == EnvironmentKind::CubeMap;
  code += GlslSection(cube ? "CubeMapCoordinates" : "EquirectangularCoordinates") +
    GlslSection("BilinearLookup") + GlslSection(cube ? "CubeMapLookup" : "EquirectangularLookup") +
    GlslSection("SampleEnvironment");
  return code;
}

/// E(r_v) for the normal `n` (r_v = Reflect(v, n)), into `target`.
std::string EnvironmentCall(const std::string& n, const std::string& target)
{
  return "  " + target + " = SampleEnvironment(Reflect(li_v, " + n + "));\n";
}

/// Calls of the per-type loops, summing into `diffuse` and `specular`.
std::string LightCalls(const PhongSignature& s,
  const std::string& n,
  const std::string& diffuse,
  const std::string& specular)
{
  std::ostringstream os;
  const std::string args = "(li_p, " + n + ", li_v, " + diffuse + ", " + specular + ");\n";
  if (!s.Specialize)
  {
    os << "  AddAllLights" << args;
    return os.str();
  }
  if (s.Distant > 0)
  {
    os << "  AddDistantLights" << args;
  }
  if (s.Point > 0)
  {
    os << "  AddPointLights" << args;
  }
  if (s.Spot > 0)
  {
    os << "  AddSpotLights" << args;
  }
  return os.str();
}

std::string EyeVector(const std::string& position)
{
  return "  vec3 li_v = li_cameraParallel == 1 ? vec3(0.0, 0.0, 1.0) : SafeNormalize(-" + position +
    ");\n";
}

} // namespace

bool PhongSignature::operator==(const PhongSignature& o) const
{
  return this->Lit == o.Lit && this->Specialize == o.Specialize && this->PerVertex == o.PerVertex &&
    this->VtkColors == o.VtkColors && this->HaveNormals == o.HaveNormals &&
    this->Distant == o.Distant && this->Point == o.Point && this->Spot == o.Spot &&
    this->Attenuation == o.Attenuation && this->Specular == o.Specular && this->Model == o.Model &&
    this->Clamp == o.Clamp && this->MaxLights == o.MaxLights && this->Environment == o.Environment;
}

std::string PhongSignature::ToString() const
{
  std::ostringstream os;
  if (!this->Lit)
  {
    return "unlit (VTK's code)";
  }
  os << (this->Specialize ? "specialized" : "all-features")
     << (this->PerVertex ? " per-vertex" : " per-fragment") << " distant=" << this->Distant
     << " point=" << this->Point << " spot=" << this->Spot
     << (this->Attenuation ? " attenuation" : "")
     << (this->Specular
            ? (this->Model == li::SpecularModel::Phong ? " specular=phong" : " specular=blinn")
            : "")
     << (this->Clamp ? " clamp" : "") << (this->VtkColors ? " vtk-colors" : "")
     << (this->HaveNormals ? "" : " no-normals")
     << (this->Environment != EnvironmentKind::None
            ? std::string(" environment=") + li::vtk::ToString(this->Environment)
            : std::string());
  return os.str();
}

std::string UniformDeclarations(const PhongSignature& s, bool vertexStage)
{
  std::ostringstream os;
  const bool geometryHere = s.NeedsGeometry() && (vertexStage == s.PerVertex);
  const bool lightsHere = s.HasDirectLights() && geometryHere;
  const bool all = !s.Specialize;
  if (!vertexStage)
  {
    os << "uniform vec3 li_ambient; // ka (G + sum La), folded on the CPU\n";
    if (s.VtkColors)
    {
      os << "uniform vec3 li_ambientLight; // G + sum La\n";
    }
    if (s.HasDirectLights())
    {
      os << "uniform vec3 li_kd;\n";
      if (s.Specular)
      {
        os << "uniform vec3 li_ks;\n";
      }
    }
    if (s.HasEnvironment())
    {
      os << "uniform vec3 li_kr; // reflectivity of the kr E(r_v) term\n";
    }
  }
  if (!geometryHere)
  {
    return os.str();
  }
  os << "uniform int li_cameraParallel;\n";
  if (s.HasEnvironment())
  {
    os << "uniform mat3 li_environmentBasis; // columns: right x up, up, right (view)\n"
       << "uniform ivec2 li_environmentSize; // of the image, or of one face\n"
       << "uniform sampler2D li_environment; // RGB32F texels, texelFetch only\n";
  }
  if (!lightsHere)
  {
    return os.str();
  }
  if (s.Specular)
  {
    os << "uniform float li_shininess;\n";
  }
  if (all)
  {
    const int n = s.MaxLights;
    os << "uniform int li_lightCount;\n"
       << "uniform int li_lightType[" << n << "];\n"
       << "uniform vec3 li_lightPosition[" << n << "];\n"
       << "uniform vec3 li_lightAxis[" << n << "];\n"
       << "uniform vec3 li_lightDiffuse[" << n << "];\n"
       << "uniform vec3 li_lightSpecular[" << n << "];\n"
       << "uniform vec3 li_lightAttenuation[" << n << "];\n"
       << "uniform vec2 li_lightCone[" << n << "];\n";
    return os.str();
  }
  auto arrays = [&os, &s](const char* type, int count, bool positional, bool spot)
  {
    if (count == 0)
    {
      return;
    }
    const std::string prefix = std::string("uniform vec3 li_") + type;
    const std::string size = "[" + std::to_string(count) + "];\n";
    os << prefix << "Diffuse" << size;
    if (s.Specular)
    {
      os << prefix << "Specular" << size;
    }
    if (!positional)
    {
      os << prefix << "ToLight" << size;
      return;
    }
    os << prefix << "Position" << size;
    if (s.Attenuation)
    {
      os << prefix << "Attenuation" << size;
    }
    if (spot)
    {
      os << prefix << "Axis" << size << "uniform vec2 li_" << type << "Cone" << size;
    }
  };
  arrays("distant", s.Distant, false, false);
  arrays("point", s.Point, true, false);
  arrays("spot", s.Spot, true, true);
  return os.str();
}

void ReplaceShaderLight(std::map<vtkShader::Type, vtkShader*>& shaders, const PhongSignature& s)
{
  std::string vs = shaders[vtkShader::Vertex]->GetSource();
  std::string fs = shaders[vtkShader::Fragment]->GetSource();
  const bool direct = s.HasDirectLights();
  const bool environment = s.HasEnvironment();
  const bool geometry = s.NeedsGeometry();

  std::ostringstream fsDec;
  fsDec << "// LocalIllumination Phong lighting: " << s.ToString() << "\n"
        << UniformDeclarations(s, false);
  if (s.Clamp)
  {
    fsDec << GlslSection("Saturate");
  }
  if (geometry)
  {
    fsDec << GlslSection("SafeNormalize");
  }

  // I = ambient + kd diffuseSum + ks specularSum + kr E, then the clamp.
  std::ostringstream fsImpl;
  const std::string ambient = s.VtkColors ? "ambientColor * li_ambientLight" : "li_ambient";
  const std::string kd = s.VtkColors ? "diffuseColor" : "li_kd";
  const std::string sum = ambient + (direct ? " + " + kd + " * li_diffuseSum" : "") +
    (direct && s.Specular ? " + li_ks * li_specularSum" : "") +
    (environment ? " + li_kr * li_environmentColor" : "");
  if (!geometry)
  {
    fsImpl << "  vec3 li_color = " << ambient << ";\n";
  }
  else if (s.PerVertex)
  {
    // Gouraud: the sums come from the vertex shader, one pair per side.
    std::ostringstream vsDec;
    vsDec << "//VTK::Light::Dec\n"
          << "// LocalIllumination Phong lighting, per vertex: " << s.ToString() << "\n"
          << UniformDeclarations(s, true) << GlslSection("SafeNormalize")
          << (direct ? LightFunctions(s) : std::string()) << EnvironmentFunctions(s);
    std::vector<std::string> outputs;
    if (direct)
    {
      outputs.push_back("li_diffuse");
    }
    if (direct && s.Specular)
    {
      outputs.push_back("li_specular");
    }
    if (environment)
    {
      outputs.push_back("li_environment");
    }
    std::ostringstream vsImpl;
    vsImpl << "  vec3 li_p = vertexVCVSOutput.xyz;\n"
           << "  vec3 li_n = SafeNormalize(normalVCVSOutput);\n"
           << EyeVector("li_p");
    for (const std::string& output : outputs)
    {
      vsDec << "out vec3 " << output << "Front;\nout vec3 " << output << "Back;\n";
      fsDec << "in vec3 " << output << "Front;\nin vec3 " << output << "Back;\n";
      fsImpl << "  vec3 " << output << (output == "li_environment" ? "Color" : "Sum")
             << " = gl_FrontFacing ? " << output << "Front : " << output << "Back;\n";
    }
    if (direct)
    {
      vsImpl << "  li_diffuseFront = vec3(0.0);\n  li_diffuseBack = vec3(0.0);\n";
      if (s.Specular)
      {
        vsImpl << "  li_specularFront = vec3(0.0);\n  li_specularBack = vec3(0.0);\n"
               << LightCalls(s, "li_n", "li_diffuseFront", "li_specularFront")
               << LightCalls(s, "-li_n", "li_diffuseBack", "li_specularBack");
      }
      else
      {
        vsImpl << "  vec3 li_unused = vec3(0.0);\n"
               << LightCalls(s, "li_n", "li_diffuseFront", "li_unused")
               << LightCalls(s, "-li_n", "li_diffuseBack", "li_unused");
      }
    }
    if (environment)
    {
      vsImpl << EnvironmentCall("li_n", "li_environmentFront")
             << EnvironmentCall("-li_n", "li_environmentBack");
    }
    vsImpl << "  //VTK::Light::Impl\n";
    vtkShaderProgram::Substitute(vs, "//VTK::Light::Dec", vsDec.str(), false);
    vtkShaderProgram::Substitute(vs, "//VTK::Light::Impl", vsImpl.str(), false);
    fsImpl << "  vec3 li_color = " << sum << ";\n";
  }
  else
  {
    fsDec << (direct ? LightFunctions(s) : std::string()) << EnvironmentFunctions(s);
    fsImpl << "  vec3 li_p = vertexVC.xyz;\n"
           << "  vec3 li_n = normalVCVSOutput; // unit, or zero (SafeNormalize)\n"
           << EyeVector("li_p");
    if (direct)
    {
      fsImpl << "  vec3 li_diffuseSum = vec3(0.0);\n"
             << "  vec3 li_specularSum = vec3(0.0);\n"
             << LightCalls(s, "li_n", "li_diffuseSum", "li_specularSum");
    }
    if (environment)
    {
      fsImpl << "  vec3 li_environmentColor;\n" << EnvironmentCall("li_n", "li_environmentColor");
    }
    fsImpl << "  vec3 li_color = " << sum << ";\n";
  }
  if (s.Clamp)
  {
    fsImpl << "  li_color = Saturate(li_color);\n";
  }
  fsImpl << "  gl_FragData[0] = vec4(li_color, opacity);\n  //VTK::Light::Impl\n";

  // A zero normal must not become NaN: VTK normalizes the interpolated point
  // normal, the cell normal and the normal of a degenerate triangle.
  if (geometry)
  {
    vtkShaderProgram::Substitute(fs,
      "vec3 normalVCVSOutput = normalize(normalVCVSOutput);",
      "vec3 normalVCVSOutput = SafeNormalize(normalVCVSOutput);",
      false);
    vtkShaderProgram::Substitute(fs,
      "normalVCVSOutput = normalize(normalMatrix * normalVCVSOutput);",
      "normalVCVSOutput = SafeNormalize(normalMatrix * normalVCVSOutput);",
      false);
    vtkShaderProgram::Substitute(fs,
      "vec3 normalVCVSOutput = normalize(cross(fdx,fdy));",
      "vec3 normalVCVSOutput = SafeNormalize(cross(fdx,fdy));",
      false);
  }
  vtkShaderProgram::Substitute(fs, "//VTK::Light::Dec", fsDec.str() + "//VTK::Light::Dec", false);
  vtkShaderProgram::Substitute(fs, "//VTK::Light::Impl", fsImpl.str(), false);
  shaders[vtkShader::Vertex]->SetSource(vs);
  shaders[vtkShader::Fragment]->SetSource(fs);
}

} // namespace vtk
} // namespace li
