// SPDX-License-Identifier: BSD-3-Clause
#include "PhongShaderGenerator.h"

#include "CompositeLeaves.h"
#include "EnvironmentGLSL.h"
#include "PhongLightsGLSL.h"
#include "PhongMapping.h"
#include "PhongTermsGLSL.h"

#include "vtk_glew.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkLightingMapPass.h"
#include "vtkMatrix4x4.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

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

std::string Section(const std::string& name)
{
  const auto& sections = Sections();
  const auto it = sections.find(name);
  return it == sections.end() ? "#error missing GLSL section " + name + "\n" : it->second;
}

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

/// The value of li_lightType for a light of `type` in the all-features
/// shader: the C++ enumerator, the one source of the numbers (the shader
/// names them with the constants of LightTypeConstants).
int ShaderLightType(li::LightType type)
{
  return static_cast<int>(type);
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
  std::string code = Section(section);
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
    os << Section("ShadingPow");
  }
  os << Section("LambertDiffuse");
  if (specular)
  {
    if (s.Model == li::SpecularModel::Phong)
    {
      os << Section("Reflect") << Section("PhongSpecular");
    }
    else
    {
      os << Section("BlinnPhongSpecular");
    }
  }
  if (all || (s.Attenuation && (s.Point > 0 || s.Spot > 0)))
  {
    os << Section("Attenuation");
  }
  if (spot)
  {
    os << Section("SpotFactor");
  }
  if (specular)
  {
    std::string add = Section("AddLight");
    ReplaceAll(add,
      "  //LI::SpecularTerm\n",
      Section(s.Model == li::SpecularModel::Phong ? "PhongTerm" : "BlinnPhongTerm"));
    os << add;
  }
  else
  {
    os << Section("AddLightDiffuse");
  }
  if (all)
  {
    os << LightTypeConstants() << Section("AllLights");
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

bool HasDirectLights(const PhongSignature& s)
{
  return s.HaveNormals && (!s.Specialize || s.Distant + s.Point + s.Spot > 0);
}

bool HasEnvironment(const PhongSignature& s)
{
  return s.Environment != EnvironmentKind::None;
}

/// The shader needs n, v and the eye vector: direct lights or the environment.
bool NeedsGeometry(const PhongSignature& s)
{
  return HasDirectLights(s) || HasEnvironment(s);
}

/// LightFunctions holds Reflect already (the Phong specular term).
bool LightsHaveReflect(const PhongSignature& s)
{
  return HasDirectLights(s) && (!s.Specialize || s.Specular) && s.Model == li::SpecularModel::Phong;
}

/// The environment's functions for `s` (none without the term).
std::string EnvironmentFunctions(const PhongSignature& s)
{
  if (!HasEnvironment(s))
  {
    return {};
  }
  std::string code = LightsHaveReflect(s) ? std::string() : Section("Reflect");
  code += Section("EnvironmentDirection");
  const bool cube = s.Environment == EnvironmentKind::CubeMap;
  code += Section(cube ? "CubeMapCoordinates" : "EquirectangularCoordinates") +
    Section("BilinearLookup") + Section(cube ? "CubeMapLookup" : "EquirectangularLookup") +
    Section("SampleEnvironment");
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

void SetVec3(vtkShaderProgram* program, const char* name, const glm::dvec3& v)
{
  const float f[3] = { static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z) };
  program->SetUniform3f(name, f);
}

glm::dvec3 Unit(const glm::dvec3& v)
{
  const li::NormalResult<double> n = li::SafeNormalize(v);
  return n.normal;
}

/// Uniform arrays, filled per light.
struct Arrays
{
  /// ToLight: a distant light's unit vector towards the light. Axis: the unit
  /// direction the light shines in: a spot light's axis, and in the
  /// all-features shader, which has one array for both, a distant light's
  /// -ToLight.
  std::vector<float> Position, ToLight, Axis, Diffuse, Specular, Attenuation, Cone;
  std::vector<int> Type;
  void Add(const li::Light<double>& light)
  {
    const bool distant = light.type == li::LightType::Distant;
    const glm::dvec3 toLight = distant ? Unit(light.toLight) : glm::dvec3(0.0);
    const glm::dvec3 axis = light.type == li::LightType::Spot ? Unit(light.spotAxis) : -toLight;
    for (const auto& [target, v] :
      { std::pair<std::vector<float>*, glm::dvec3>{ &this->Position, light.position },
        { &this->ToLight, toLight },
        { &this->Axis, axis },
        { &this->Diffuse, light.diffuse },
        { &this->Specular, light.specular },
        { &this->Attenuation, light.attenuation } })
    {
      target->push_back(static_cast<float>(v.x));
      target->push_back(static_cast<float>(v.y));
      target->push_back(static_cast<float>(v.z));
    }
    this->Cone.push_back(static_cast<float>(light.cosCutoff));
    this->Cone.push_back(static_cast<float>(light.spotExponent));
    this->Type.push_back(ShaderLightType(light.type));
  }
  int Count() const { return static_cast<int>(this->Type.size()); }
  void Set(vtkShaderProgram* program, const std::string& prefix, bool all) const
  {
    const int n = this->Count();
    if (n == 0)
    {
      return;
    }
    auto name = [&prefix](const char* field) { return prefix + field; };
    program->SetUniform3fv(name("Diffuse").c_str(), n, this->Diffuse.data());
    program->SetUniform3fv(name("Specular").c_str(), n, this->Specular.data());
    program->SetUniform3fv(name("Attenuation").c_str(), n, this->Attenuation.data());
    program->SetUniform3fv(name("Position").c_str(), n, this->Position.data());
    program->SetUniform2fv(name("Cone").c_str(), n, this->Cone.data());
    if (all)
    {
      program->SetUniform3fv(name("Axis").c_str(), n, this->Axis.data());
      program->SetUniform1iv(name("Type").c_str(), n, this->Type.data());
    }
    else if (prefix == "li_distant")
    {
      program->SetUniform3fv(name("ToLight").c_str(), n, this->ToLight.data());
    }
    else if (prefix == "li_spot")
    {
      program->SetUniform3fv(name("Axis").c_str(), n, this->Axis.data());
    }
  }
};

} // namespace

bool PhongSignature::operator==(const PhongSignature& o) const
{
  return this->Lit == o.Lit && this->Specialize == o.Specialize && this->PerVertex == o.PerVertex &&
    this->VtkColors == o.VtkColors && this->HaveNormals == o.HaveNormals &&
    this->Distant == o.Distant && this->Point == o.Point && this->Spot == o.Spot &&
    this->Attenuation == o.Attenuation && this->Specular == o.Specular && this->Model == o.Model &&
    this->Clamp == o.Clamp && this->MaxLights == o.MaxLights && this->Environment == o.Environment;
}

int PhongShaderGenerator::LightLimit(bool perVertex)
{
  if (this->FragmentUniformVectors < 0)
  {
    GLint fragment = 0, vertex = 0;
    glGetIntegerv(GL_MAX_FRAGMENT_UNIFORM_VECTORS, &fragment);
    glGetIntegerv(GL_MAX_VERTEX_UNIFORM_VECTORS, &vertex);
    this->FragmentUniformVectors = fragment;
    this->VertexUniformVectors = vertex;
  }
  const int budget = perVertex ? this->VertexUniformVectors : this->FragmentUniformVectors;
  const int fit = (budget - ReservedUniformVectors) / UniformVectorsPerLight;
  return std::max(1, std::min(MaximumNumberOfLights, fit));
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

PhongSignature PhongShaderGenerator::UpdateScene(vtkRenderer* renderer,
  vtkActor* actor,
  const PhongSettings& settings,
  bool lit,
  bool haveNormals,
  bool perVertexPossible,
  bool vtkColors,
  std::string& error,
  PhongEnvironment::Messages& environmentMessages)
{
  PhongSignature s;
  s.Lit = lit;
  if (!lit)
  {
    return s;
  }
  s.Specialize = settings.Specialize;
  s.Model = settings.Specular;
  s.Clamp = settings.Clamp;
  s.VtkColors = vtkColors;
  s.HaveNormals = haveNormals;

  vtkCamera* camera = renderer->GetActiveCamera();
  this->Parallel = camera->GetParallelProjection() != 0;
  std::vector<li::Light<double>> world;
  std::string why;
  if (!ConvertLights(renderer->GetLights(), camera, world, why))
  {
    error = "lights ignored: " + why;
    world.clear();
  }
  if (!ConvertMaterial(actor->GetProperty(), settings.Shininess, this->Material, why))
  {
    error += std::string(error.empty() ? "" : "; ") + "material is black: " + why;
    this->Material.ka = this->Material.kd = this->Material.ks = glm::dvec3(0.0);
    this->Material.shininess = 1.0;
  }
  this->AmbientLight = settings.UseGlobalAmbient ? settings.GlobalAmbient : GlobalAmbient(renderer);

  // World to view coordinates (rigid: VTK's view transform).
  vtkMatrix4x4* view = camera->GetModelViewTransformMatrix();
  auto point = [view](const glm::dvec3& p)
  {
    const double in[4] = { p.x, p.y, p.z, 1.0 };
    double out[4];
    view->MultiplyPoint(in, out);
    return glm::dvec3(out[0], out[1], out[2]);
  };
  auto vector = [view](const glm::dvec3& d)
  {
    const double in[4] = { d.x, d.y, d.z, 0.0 };
    double out[4];
    view->MultiplyPoint(in, out);
    return glm::dvec3(out[0], out[1], out[2]);
  };

  this->Lights.clear();
  bool anySpecularLight = false;
  int ignored = 0;
  s.MaxLights = std::min(
    settings.MaximumNumberOfLights, this->LightLimit(settings.PerVertex && perVertexPossible));
  for (const li::Light<double>& light : world)
  {
    this->AmbientLight += light.ambient;
    if (light.type == li::LightType::Ambient || !haveNormals)
    {
      continue; // folded into the ambient constant; no code
    }
    if (static_cast<int>(this->Lights.size()) >= s.MaxLights)
    {
      ++ignored;
      continue;
    }
    li::Light<double> v = light;
    v.position = point(light.position);
    v.toLight = vector(light.toLight);
    v.spotAxis = vector(light.spotAxis);
    this->Lights.push_back(v);
    anySpecularLight = anySpecularLight || li::MaxAbs(light.specular) > 0.0;
    switch (light.type)
    {
      case li::LightType::Distant:
        ++s.Distant;
        break;
      case li::LightType::Point:
        ++s.Point;
        break;
      case li::LightType::Spot:
        ++s.Spot;
        break;
      case li::LightType::Ambient:
        break;
    }
    if (light.type != li::LightType::Distant && light.attenuation != glm::dvec3(1.0, 0.0, 0.0))
    {
      s.Attenuation = true;
    }
  }
  if (ignored > 0)
  {
    error += std::string(error.empty() ? "" : "; ") + std::to_string(ignored) +
      " lights beyond the maximum of " + std::to_string(s.MaxLights) + " ignored";
  }
  s.Specular = anySpecularLight && li::MaxAbs(this->Material.ks) > 0.0;

  // The mirror-reflection term: prepared only when it is on.
  this->Reflectivity = settings.Reflectivity;
  if (!IsFinite(this->Reflectivity) ||
    std::min({ this->Reflectivity.x, this->Reflectivity.y, this->Reflectivity.z }) < 0.0)
  {
    error += std::string(error.empty() ? "" : "; ") +
      "Reflectivity must be finite and non-negative; the reflection is off";
    this->Reflectivity = glm::dvec3(0.0);
  }
  if (haveNormals && li::MaxAbs(this->Reflectivity) > 0.0)
  {
    vtkTexture* texture = renderer->GetEnvironmentTexture() ? renderer->GetEnvironmentTexture()
                                                            : settings.EnvironmentTexture.Get();
    s.Environment = this->Environment.Update(texture,
      vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow()),
      settings.MaximumEnvironmentSize,
      environmentMessages);
  }
  if (s.Environment != EnvironmentKind::None)
  {
    li::EnvironmentFrame<double> frame;
    std::string why;
    if (RendererEnvironmentFrame(renderer, frame, why))
    {
      li::vtk::EnvironmentBasis(frame, &view->Element[0][0], this->EnvironmentBasis);
    }
    else
    {
      error += std::string(error.empty() ? "" : "; ") + "the reflection is off: " + why;
      s.Environment = EnvironmentKind::None;
    }
  }
  s.PerVertex = settings.PerVertex && perVertexPossible &&
    (!this->Lights.empty() || s.Environment != EnvironmentKind::None);
  if (!s.Specialize)
  {
    // One shader for every scene: only the settings are part of the signature.
    s.Distant = s.Point = s.Spot = 0;
    s.Attenuation = s.Specular = true;
    s.PerVertex = settings.PerVertex && perVertexPossible && haveNormals;
  }
  return s;
}

std::string PhongShaderGenerator::UniformDeclarations(const PhongSignature& s, bool vertexStage)
{
  std::ostringstream os;
  const bool geometryHere = NeedsGeometry(s) && (vertexStage == s.PerVertex);
  const bool lightsHere = HasDirectLights(s) && geometryHere;
  const bool all = !s.Specialize;
  if (!vertexStage)
  {
    os << "uniform vec3 li_ambient; // ka (G + sum La), folded on the CPU\n";
    if (s.VtkColors)
    {
      os << "uniform vec3 li_ambientLight; // G + sum La\n";
    }
    if (HasDirectLights(s))
    {
      os << "uniform vec3 li_kd;\n";
      if (s.Specular)
      {
        os << "uniform vec3 li_ks;\n";
      }
    }
    if (HasEnvironment(s))
    {
      os << "uniform vec3 li_kr; // reflectivity of the kr E(r_v) term\n";
    }
  }
  if (!geometryHere)
  {
    return os.str();
  }
  os << "uniform int li_cameraParallel;\n";
  if (HasEnvironment(s))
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

void PhongShaderGenerator::ReplaceShaderLight(std::map<vtkShader::Type, vtkShader*>& shaders,
  const PhongSignature& s)
{
  std::string vs = shaders[vtkShader::Vertex]->GetSource();
  std::string fs = shaders[vtkShader::Fragment]->GetSource();
  const bool direct = HasDirectLights(s);
  const bool environment = HasEnvironment(s);
  const bool geometry = NeedsGeometry(s);

  std::ostringstream fsDec;
  fsDec << "// LocalIllumination Phong lighting: " << s.ToString() << "\n"
        << UniformDeclarations(s, false);
  if (s.Clamp)
  {
    fsDec << Section("Saturate");
  }
  if (geometry)
  {
    fsDec << Section("SafeNormalize");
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
          << UniformDeclarations(s, true) << Section("SafeNormalize")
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

void PhongShaderGenerator::SetUniforms(vtkShaderProgram* program, const PhongSignature& s)
{
  if (!s.Lit)
  {
    return;
  }
  SetVec3(program, "li_ambient", this->Material.ka * this->AmbientLight);
  SetVec3(program, "li_ambientLight", this->AmbientLight);
  if (!NeedsGeometry(s))
  {
    return;
  }
  program->SetUniformi("li_cameraParallel", this->Parallel ? 1 : 0);
  if (HasEnvironment(s))
  {
    SetVec3(program, "li_kr", this->Reflectivity);
    program->SetUniformMatrix3x3("li_environmentBasis", this->EnvironmentBasis);
    this->Environment.Activate(program);
  }
  if (!HasDirectLights(s))
  {
    return;
  }
  SetVec3(program, "li_kd", this->Material.kd);
  SetVec3(program, "li_ks", this->Material.ks);
  program->SetUniformf("li_shininess", static_cast<float>(this->Material.shininess));
  if (!s.Specialize)
  {
    Arrays all;
    for (const li::Light<double>& light : this->Lights)
    {
      all.Add(light);
    }
    program->SetUniformi("li_lightCount", all.Count());
    all.Set(program, "li_light", true);
    return;
  }
  Arrays distant, point, spot;
  for (const li::Light<double>& light : this->Lights)
  {
    (light.type == li::LightType::Distant    ? distant
        : light.type == li::LightType::Point ? point
                                             : spot)
      .Add(light);
  }
  distant.Set(program, "li_distant", false);
  point.Set(program, "li_point", false);
  spot.Set(program, "li_spot", false);
}

} // namespace vtk
} // namespace li

namespace li
{
namespace vtk
{

bool IsLitByVtk(vtkActor* actor,
  bool trianglesOrStrips,
  bool havePointNormals,
  bool drawingTubesOrSpheres)
{
  vtkProperty* property = actor->GetProperty();
  if (!property->GetLighting() || property->GetInterpolation() == VTK_PBR)
  {
    return false;
  }
  vtkInformation* info = actor->GetPropertyKeys();
  if (info &&
    (info->Has(vtkLightingMapPass::RENDER_NORMALS()) ||
      info->Has(vtkLightingMapPass::RENDER_LUMINANCE())))
  {
    return false;
  }
  bool need = false;
  if (property->GetRepresentation() == VTK_POINTS)
  {
    need = property->GetInterpolation() != VTK_FLAT && havePointNormals;
  }
  else
  {
    need = trianglesOrStrips || (property->GetInterpolation() != VTK_FLAT && havePointNormals);
  }
  return need || drawingTubesOrSpheres;
}

PhongMapperCore::PhongMapperCore()
  : Settings(std::make_shared<PhongSettings>())
  , Statistics(std::make_shared<PhongStatistics>())
{
}

bool PhongMapperCore::NeedRebuild(const void* primitive,
  vtkRenderer* renderer,
  vtkActor* actor,
  const PhongPrimitiveState& state,
  std::string& errorOut,
  std::string& warningOut)
{
  std::string error;
  PhongEnvironment::Messages environment;
  const PhongSignature now = this->Generator.UpdateScene(renderer,
    actor,
    *this->Settings,
    state.Lit,
    state.HaveNormals,
    state.PerVertexPossible,
    state.VtkColors,
    error,
    environment);
  errorOut.clear();
  if (error != this->Statistics->LastError)
  {
    this->Statistics->LastError = error;
    errorOut = error;
  }
  if (!environment.Error.empty()) // reported when the texture is prepared
  {
    errorOut += std::string(errorOut.empty() ? "" : "; ") + environment.Error;
  }
  warningOut = environment.Warning;
  if (now.Environment != EnvironmentKind::None)
  {
    this->Statistics->EnvironmentTextureSize[0] = this->Generator.Environment.UploadedWidth();
    this->Statistics->EnvironmentTextureSize[1] = this->Generator.Environment.UploadedHeight();
  }
  this->Current[primitive] = now;
  const auto built = this->Built.find(primitive);
  return built == this->Built.end() || built->second != now;
}

bool PhongMapperCore::ReplaceShaderLight(const void* primitive,
  std::map<vtkShader::Type, vtkShader*>& shaders)
{
  const PhongSignature& s = this->Current[primitive];
  if (!s.Lit)
  {
    return false;
  }
  PhongShaderGenerator::ReplaceShaderLight(shaders, s);
  return true;
}

void PhongMapperCore::ShadersBuilt(const void* primitive,
  std::map<vtkShader::Type, vtkShader*>& shaders)
{
  const PhongSignature& s = this->Current[primitive];
  this->Built[primitive] = s;
  ++this->Statistics->RebuildCount;
  this->Statistics->LastFragmentSource = shaders[vtkShader::Fragment]->GetSource();
  this->Statistics->LastVertexSource = shaders[vtkShader::Vertex]->GetSource();
  this->Statistics->LastSignature = s.ToString();
  this->Statistics->LightLimit = s.MaxLights;
}

bool PhongMapperCore::SetUniforms(const void* primitive, vtkShaderProgram* program)
{
  const PhongSignature& s = this->Current[primitive];
  if (!s.Lit)
  {
    return false;
  }
  this->Generator.SetUniforms(program, s);
  return true;
}

std::string CheckRenderInput(vtkPolyData* input)
{
  if (!input)
  {
    return {};
  }
  vtkDataArray* normals = input->GetPointData()->GetNormals();
  if (!normals)
  {
    return {};
  }
  const std::string name = normals->GetName() ? normals->GetName() : "";
  if (normals->GetNumberOfComponents() != 3)
  {
    return "the point normals array \"" + name + "\" has " +
      std::to_string(normals->GetNumberOfComponents()) + " components, not 3; nothing drawn";
  }
  if (normals->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    return "the point normals array \"" + name + "\" has " +
      std::to_string(normals->GetNumberOfTuples()) + " tuples, the input has " +
      std::to_string(input->GetNumberOfPoints()) + " points; nothing drawn";
  }
  return {};
}

bool HasInfiniteBounds(vtkPolyData* input)
{
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return false;
  }
  const double* b = input->GetBounds();
  for (int i = 0; i < 6; ++i)
  {
    if (!std::isfinite(b[i]))
    {
      return true;
    }
  }
  return false;
}

RenderInputCheck CheckRenderInputs(vtkDataObject* input)
{
  RenderInputCheck check;
  auto* composite = vtkCompositeDataSet::SafeDownCast(input);
  if (!composite)
  {
    auto* poly = vtkPolyData::SafeDownCast(input);
    check.Problem = CheckRenderInput(poly);
    check.InfiniteBounds = HasInfiniteBounds(poly);
    return check;
  }
  detail::ForEachLeaf(composite,
    [&check](vtkCompositeDataIterator* it)
    {
      auto* poly = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
      const std::string problem = CheckRenderInput(poly);
      if (!problem.empty())
      {
        check.Problem = "block " + std::to_string(it->GetCurrentFlatIndex()) + ": " + problem;
      }
      check.InfiniteBounds = check.InfiniteBounds || HasInfiniteBounds(poly);
      return check.Problem.empty(); // the first bad block is reported
    });
  return check;
}

} // namespace vtk
} // namespace li
