// SPDX-License-Identifier: BSD-3-Clause
// BenchPhongMapper [--out PREFIX] [--frames N] [--theta N] [--rounds N]
// [--round-frames N] [--lights N,...] [--no-tessellation] [--quick]
// [--environment FILE]: frame
// times of VTK's default mapper, vtkPhongMapper and vtkPhongMapper with
// specialization off on a 1M-triangle sphere at 1024x1024 for 1 distant, 4,
// 16 and 64 mixed lights (--lights: only those counts); for 1 light, the
// spread of VTK default / vtkPhongMapper over --rounds rounds of
// --round-frames frames of each, the two mappers alternating which goes
// first; then (unless --no-tessellation) per-vertex against per-fragment
// shading, time and error against the CPU twin, at several tessellations;
// with --environment (an equirectangular image), the mirror-reflection term's
// cost: the 1- and 16-light frames with the term on (Reflectivity 0.35), with
// the environment present and Reflectivity 0, and without an environment, in
// alternating rounds beside a control pair of two identical mappers, and the
// CPU twin's (vtkPhongShading) time per point with and without the term, and
// what bounds that cost on this renderer: VTK's own mapper with the term's
// GLSL (Plugin/Rendering/glsl) added after its lighting, whole and in parts
// (one texelFetch per fragment, the mapping arithmetic alone, one
// hardware-filtered texture()). Not
// a test: run it under xvfb-run on an otherwise idle machine (llvmpipe renders
// on the CPU). Writes PREFIX.md and PREFIX.csv when --out is given.
//
// --dump-jit DIR MAPPER (MAPPER: specialized, all-features or vtk) renders the
// 16-light frame with one mapper and writes the process's anonymous executable
// mappings, the code llvmpipe compiled, to DIR/<address>.bin for
// Scripts/llvmpipe-jit.sh to disassemble (Linux only).
#include "PhongAccuracy.h"
#include "RenderCapture.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkOpenGLShaderProperty.h"
#include "vtkOpenGLTexture.h"
#include "vtkUniforms.h"
#include "vtkTextureObject.h"
#include "vtkNew.h"
#include "PhongShaderSource.h" // li::vtk::GlslSection
#include "vtkPhongMapper.h"
#include "vtkPhongSettings.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkOpenImageIOReader.h"
#include "vtkPhongShading.h"
#include "vtkPointData.h"
#include "vtkSphereSource.h"
#include "vtkTexture.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using li::testing::accuracy::AccuracyScene;

/// `count` lights: one distant light for count 1, else a fixed mix of
/// distant, point (attenuated) and spot lights around the sphere.
std::vector<vtkSmartPointer<vtkLight>> Lights(int count)
{
  std::vector<vtkSmartPointer<vtkLight>> lights;
  for (int i = 0; i < count; ++i)
  {
    auto light = vtkSmartPointer<vtkLight>::New();
    light->SetLightTypeToSceneLight();
    const double a = 2.399963 * i; // golden angle: spread around the sphere
    const double z = 1.0 - (i + 0.5) / count;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    light->SetPosition(3 * r * std::cos(a), 3 * r * std::sin(a), 3 * z + 1);
    light->SetFocalPoint(0, 0, 0);
    const double c = 1.0 / count;
    light->SetDiffuseColor(c * (0.5 + 0.5 * std::cos(a)), c, c * (0.5 + 0.5 * std::sin(a)));
    light->SetSpecularColor(c, c, c);
    light->SetAmbientColor(0, 0, 0);
    const int kind = count == 1 ? 0 : i % 3;
    light->SetPositional(kind != 0);
    light->SetConeAngle(kind == 2 ? 30 : 90);
    light->SetExponent(2);
    light->SetAttenuationValues(1, 0.05, 0.01);
    lights.push_back(light);
  }
  return lights;
}

enum class Mapper
{
  Vtk,
  Phong,
  PhongAllFeatures,
  Unlit ///< vtkPhongMapper with the actor's lighting off: the frame without shading
};

const char* Name(Mapper m)
{
  return m == Mapper::Vtk ? "VTK default"
    : m == Mapper::Phong  ? "vtkPhongMapper"
    : m == Mapper::Unlit  ? "vtkPhongMapper lighting off"
                          : "vtkPhongMapper specialization off";
}

/// One mapper's pipeline on its own 1024x1024 window.
struct Rig
{
  vtkNew<vtkActor> actor;
  vtkNew<vtkRenderer> renderer;
  vtkSmartPointer<vtkPolyDataMapper> mapper;
  vtkSmartPointer<vtkRenderWindow> window;
  std::vector<double> times;

  Rig(vtkPolyData* mesh, Mapper kind, int lightCount)
  {
    if (kind == Mapper::Vtk)
    {
      this->mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    }
    else
    {
      auto phong = vtkSmartPointer<vtkPhongMapper>::New();
      phong->GetSettings()->SetSpecialization(kind != Mapper::PhongAllFeatures);
      this->mapper = phong;
    }
    if (kind == Mapper::Unlit)
    {
      this->actor->GetProperty()->LightingOff();
    }
    this->mapper->SetInputData(mesh);
    this->actor->SetMapper(this->mapper);
    vtkProperty* p = this->actor->GetProperty();
    p->SetColor(1.0, 0.7, 0.4);
    p->SetAmbient(0.1);
    p->SetDiffuse(0.7);
    p->SetSpecular(0.4);
    p->SetSpecularPower(30);
    this->renderer->AddActor(this->actor);
    this->renderer->AutomaticLightCreationOff();
    for (const auto& light : Lights(lightCount))
    {
      this->renderer->AddLight(light);
    }
    vtkCamera* camera = this->renderer->GetActiveCamera();
    camera->SetPosition(0, 0, 3.2);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewAngle(40);
    this->renderer->ResetCameraClippingRange();
    this->window = li::testing::MakeOffscreenWindow(1024, 1024);
    this->window->AddRenderer(this->renderer);
    for (int i = 0; i < 2; ++i) // shader compile, buffer upload
    {
      this->window->Render();
      this->window->WaitForCompletion();
    }
  }

  /// Renders one frame from a new view; its time in ms (also kept in `times`).
  double Frame()
  {
    this->renderer->GetActiveCamera()->Azimuth(0.5); // a new view each frame
    const auto start = std::chrono::steady_clock::now();
    this->window->Render();
    this->window->WaitForCompletion();
    this->times.push_back(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    return this->times.back();
  }
};

double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

using Rigs = std::vector<std::unique_ptr<Rig>>;

/// One rig per Mapper, in the enum's order.
Rigs MakeRigs(vtkPolyData* mesh, int lightCount)
{
  Rigs rigs;
  for (Mapper m : { Mapper::Vtk, Mapper::Phong, Mapper::PhongAllFeatures, Mapper::Unlit })
  {
    rigs.push_back(std::make_unique<Rig>(mesh, m, lightCount));
  }
  return rigs;
}

/// Median frame times of the mappers, their frames interleaved
/// (A B C A B C ...) so that a busy machine slows all of them alike.
std::vector<double> MedianFrameMs(Rigs& rigs, int frames)
{
  for (int i = 0; i < frames; ++i)
  {
    for (auto& rig : rigs)
    {
      rig->Frame();
    }
  }
  std::vector<double> medians;
  for (auto& rig : rigs)
  {
    if (auto* phong = vtkPhongMapper::SafeDownCast(rig->mapper))
    {
      std::cerr << "  shader builds: " << phong->GetShaderRebuildCount() << " ("
                << phong->GetShaderSignature() << ")\n";
    }
    medians.push_back(Median(rig->times));
  }
  return medians;
}

/// Each round's median frame time of two mappers: `frames` frames of one,
/// then `frames` of the other, the first of the pair alternating from round
/// to round (A B, B A, A B, ...), so that the rounds' ratios show how much the
/// comparison moves on this machine in this run.
std::vector<std::pair<double, double>> AlternatingRounds(Rig& a, Rig& b, int rounds, int frames)
{
  std::vector<std::pair<double, double>> medians;
  for (int round = 0; round < rounds; ++round)
  {
    std::vector<double> times[2];
    for (int k = 0; k < 2; ++k)
    {
      const int which = (round + k) % 2;
      Rig& rig = which == 0 ? a : b;
      for (int i = 0; i < frames; ++i)
      {
        times[which].push_back(rig.Frame());
      }
    }
    medians.emplace_back(Median(times[0]), Median(times[1]));
  }
  return medians;
}

/// The q-quantile of `values` (linear interpolation between order statistics).
double Quantile(std::vector<double> values, double q)
{
  std::sort(values.begin(), values.end());
  const double at = q * static_cast<double>(values.size() - 1);
  const std::size_t i = static_cast<std::size_t>(at);
  const std::size_t j = std::min(i + 1, values.size() - 1);
  return values[i] + (at - static_cast<double>(i)) * (values[j] - values[i]);
}

/// The mapper --dump-jit names: specialized, all-features or vtk.
bool MapperFromName(const std::string& name, Mapper& kind)
{
  for (const auto& [text, mapper] :
    { std::pair<const char*, Mapper>{ "specialized", Mapper::Phong },
      { "all-features", Mapper::PhongAllFeatures },
      { "vtk", Mapper::Vtk } })
  {
    if (name == text)
    {
      kind = mapper;
      return true;
    }
  }
  return false;
}

/// Writes every anonymous executable mapping of this process (the code
/// llvmpipe's LLVM JIT compiled) to dir/<start address>.bin; the count written.
int DumpJitCode(const std::string& dir)
{
  std::ifstream maps("/proc/self/maps");
  std::string line;
  int written = 0;
  while (std::getline(maps, line))
  {
    std::istringstream fields(line);
    std::string range, perms, offset, device, inode, path;
    fields >> range >> perms >> offset >> device >> inode;
    std::getline(fields, path);
    if (perms.size() < 3 || perms[0] != 'r' || perms[2] != 'x' ||
      path.find_first_not_of(' ') != std::string::npos)
    {
      continue; // not readable code, or a file (a library) rather than JIT memory
    }
    const std::size_t dash = range.find('-');
    const std::uintptr_t begin = std::stoull(range.substr(0, dash), nullptr, 16);
    const std::uintptr_t end = std::stoull(range.substr(dash + 1), nullptr, 16);
    std::ofstream bin(dir + "/" + range.substr(0, dash) + ".bin", std::ios::binary);
    bin.write(reinterpret_cast<const char*>(begin), static_cast<std::streamsize>(end - begin));
    written += bin.good() ? 1 : 0;
  }
  return written;
}

/// The 1-minute load average (/proc/loadavg), or -1.
double LoadAverage()
{
  std::ifstream in("/proc/loadavg");
  double load = -1;
  in >> load;
  return load;
}

std::string Fixed(double v, int digits)
{
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

/// The ratio b/a of each round's medians.
std::vector<double> RoundRatios(const std::vector<std::pair<double, double>>& rounds)
{
  std::vector<double> ratios;
  for (const auto& [a, b] : rounds)
  {
    ratios.push_back(b / a);
  }
  return ratios;
}

/// "median (IQR lo-hi)" of ratios.
std::string Spread(const std::vector<double>& ratios)
{
  return Fixed(Quantile(ratios, 0.5), 3) + " (" + Fixed(Quantile(ratios, 0.25), 3) + "-" +
    Fixed(Quantile(ratios, 0.75), 3) + ")";
}

/// 3. The mirror-reflection term: frames with it on, with the environment
/// present and Reflectivity 0, without an environment, and a control pair of
/// two identical mappers (how far two equal rigs drift apart in this run);
/// then the CPU twin's time per point. `image` was read from `file`.
/// Appends to md and csv.
void EnvironmentSection(vtkPolyData* mesh,
  const std::string& file,
  vtkImageData* image,
  int rounds,
  int roundFrames,
  std::ostream& md,
  std::ostream& csv)
{
  vtkNew<vtkTexture> texture;
  texture->SetInputData(image);
  int dims[3];
  image->GetDimensions(dims);
  const vtkIdType triangles = mesh->GetNumberOfPolys();
  md << "\n## Mirror reflection: the environment term's cost, " << triangles
     << " triangles at 1024x1024, `" << file.substr(file.find_last_of('/') + 1) << "` (" << dims[0]
     << "x" << dims[1] << ")\n\nEach ratio is a frame time over the plain vtkPhongMapper's (no "
     << "environment) in " << rounds << " alternating rounds of " << roundFrames
     << " frames each: median (interquartile range). *control*: a second plain "
        "vtkPhongMapper, the noise of this run.\n\n| lights | plain ms | term on (kr = 0.35) | "
        "environment, kr = 0 | control |\n|---|---|---|---|---|\n";
  for (int count : { 1, 16 })
  {
    Rig plain(mesh, Mapper::Phong, count);
    Rig control(mesh, Mapper::Phong, count);
    Rig off(mesh, Mapper::Phong, count);
    Rig on(mesh, Mapper::Phong, count);
    for (Rig* rig : { &off, &on })
    {
      auto* phong = vtkPhongMapper::SafeDownCast(rig->mapper);
      phong->GetSettings()->SetEnvironmentTexture(texture);
      const double kr = rig == &on ? 0.35 : 0.0;
      phong->GetSettings()->SetReflectivity(kr, kr, kr);
      rig->Frame(); // builds the shader, uploads the environment
    }
    const auto termRounds = AlternatingRounds(plain, on, rounds, roundFrames);
    const auto offRounds = AlternatingRounds(plain, off, rounds, roundFrames);
    const auto controlRounds = AlternatingRounds(plain, control, rounds, roundFrames);
    std::vector<double> plainMs;
    for (const auto* r : { &termRounds, &offRounds, &controlRounds })
    {
      for (const auto& ab : *r)
      {
        plainMs.push_back(ab.first);
      }
    }
    const std::vector<double> term = RoundRatios(termRounds);
    const std::vector<double> kr0 = RoundRatios(offRounds);
    const std::vector<double> noise = RoundRatios(controlRounds);
    md << "| " << (count == 1 ? "1 distant" : std::to_string(count) + " mixed") << " | "
       << Fixed(Median(plainMs), 1) << " | " << Spread(term) << " | " << Spread(kr0) << " | "
       << Spread(noise) << " |\n";
    const char* names[] = { "term on", "kr = 0", "control" };
    const std::vector<double>* lists[] = { &term, &kr0, &noise };
    for (int k = 0; k < 3; ++k)
    {
      for (std::size_t r = 0; r < lists[k]->size(); ++r)
      {
        csv << "environment," << names[k] << "," << count << ",,," << triangles << ",per-fragment,"
            << Fixed((*lists[k])[r], 4) << ",,," << r + 1 << "\n";
      }
    }
    auto* onMapper = vtkPhongMapper::SafeDownCast(on.mapper);
    std::cerr << count << " lights, environment: " << onMapper->GetShaderSignature() << "\n";
  }
  md << "\nThe ratios are per round (term on / plain, ...), so each column's spread is that of "
        "the comparison itself; the control column shows what equal rigs give.\n";

  // The CPU twin: vtkPhongShading on the mesh's points, term off and on.
  md << "\n### The CPU twin (vtkPhongShading), " << mesh->GetNumberOfPoints()
     << " points, 1 distant light, median of " << rounds
     << " executions\n\n| reflectivity | ms | ns per point |\n|---|---|---|\n";
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPositional(false);
  light->SetPosition(1, 1, 1);
  light->SetFocalPoint(0, 0, 0);
  vtkNew<vtkLightCollection> lights;
  lights->AddItem(light);
  for (double kr : { 0.0, 0.35 })
  {
    vtkNew<vtkPhongShading> shading;
    shading->SetInputData(mesh);
    shading->SetLights(lights);
    shading->SetEyePosition(0, 0, 3.2);
    shading->SetEnvironmentTexture(texture);
    shading->SetReflectivity(kr, kr, kr);
    shading->Update(); // output arrays and the prepared environment
    std::vector<double> ms;
    for (int r = 0; r < rounds; ++r)
    {
      shading->Modified();
      const auto start = std::chrono::steady_clock::now();
      shading->Update();
      ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
          .count());
    }
    const double t = Median(ms);
    md << "| " << Fixed(kr, 2) << " | " << Fixed(t, 1) << " | "
       << Fixed(t * 1e6 / static_cast<double>(mesh->GetNumberOfPoints()), 1) << " |\n";
    csv << "cpu-twin,vtkPhongShading kr=" << Fixed(kr, 2) << ",1,,," << triangles << ",per-point,"
        << Fixed(t, 3) << ",,,\n";
  }
}

/// The product's GLSL section `name` (li::vtk::GlslSection, the sections the
/// Phong mappers copy into their shaders); exits on an unknown name.
std::string GlslSection(const std::string& name)
{
  const std::string code = li::vtk::GlslSection(name);
  if (code.rfind("#error", 0) == 0)
  {
    std::cerr << "no GLSL section " << name << "\n";
    std::exit(1);
  }
  return code;
}

/// 4. What bounds the term's cost here: VTK's default mapper (1 distant light)
/// with GLSL added after its lighting, each variant's frame over the plain
/// VTK frame in alternating rounds: one texelFetch per fragment (the least
/// any per-fragment environment read costs), the mapping arithmetic alone,
/// the arithmetic and one hardware-filtered texture() (a design that would
/// give up the CPU twin's exact bilinear weights), and the product's own
/// SampleEnvironment (which should cost what the term costs in vtkPhongMapper).
void EnvironmentBoundSection(vtkPolyData* mesh,
  vtkImageData* image,
  int rounds,
  int roundFrames,
  std::ostream& md,
  std::ostream& csv)
{
  const std::string functions = GlslSection("SafeNormalize") + GlslSection("Reflect") +
    GlslSection("EnvironmentDirection") + GlslSection("EquirectangularCoordinates") +
    GlslSection("BilinearLookup") + GlslSection("EquirectangularLookup") +
    GlslSection("SampleEnvironment");
  // After VTK's lighting: the view vector and the (normalized, two-sided)
  // normal of VTK's fragment shader, as vtkPhongMapper's li_v and n.
  const std::string prelude = "  vec3 li_v = SafeNormalize(-vertexVC.xyz);\n"
                              "  vec3 li_n = normalVCVSOutput;\n";
  const std::string uv = "  vec2 li_uv = EquirectangularCoordinates(EnvironmentDirection("
                         "li_environmentBasis, SafeNormalize(Reflect(li_v, li_n))));\n";
  struct Variant
  {
    const char* key; // the CSV's mapper column
    const char* name;
    std::string code;
    bool filtered;
  };
  const Variant variants[] = {
    { "one texelFetch",
      "one texelFetch per fragment, no arithmetic (the floor of any per-fragment read)",
      "  gl_FragData[0].rgb += 0.35 * texelFetch(li_environment, min(ivec2(gl_FragCoord.xy), "
      "li_environmentSize - 1), 0).rgb;\n",
      false },
    { "arithmetic alone",
      "the mapping arithmetic alone (Reflect, SafeNormalize, frame, two atan; no fetch)",
      uv + "  gl_FragData[0].rgb += 1e-6 * vec3(li_uv, 0.0);\n",
      false },
    { "arithmetic + texture()",
      "the arithmetic + one hardware-filtered texture() (GL_LINEAR: not the twin's weights)",
      uv + "  gl_FragData[0].rgb += 0.35 * texture(li_environment, li_uv).rgb;\n",
      true },
    { "SampleEnvironment",
      "the product's SampleEnvironment (the arithmetic + 4 texelFetch, exact bilinear)",
      "  gl_FragData[0].rgb += 0.35 * SampleEnvironment(Reflect(li_v, li_n));\n",
      false },
  };
  int dims[3];
  image->GetDimensions(dims);
  const int size[2] = { dims[0], dims[1] };
  float basis[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  const vtkIdType triangles = mesh->GetNumberOfPolys();
  md << "\n### What bounds the term's cost on this renderer\n\nVTK's default mapper, 1 distant "
        "light, with GLSL added after its lighting (the product's own functions, read from "
        "`Plugin/Rendering/glsl`); each ratio is the frame over the plain VTK frame in "
     << rounds << " alternating rounds of " << roundFrames
     << " frames: median (interquartile range). The texture is the image as float texels ("
     << image->GetNumberOfScalarComponents()
     << " channels). Target for the whole term: at most 1.10.\n\n| added per fragment | ratio | "
        "plain VTK ms |\n|---|---|---|\n";
  Rig plain(mesh, Mapper::Vtk, 1);
  struct Result
  {
    std::string key, name;
    std::vector<std::pair<double, double>> rounds;
  };
  std::vector<Result> results;
  for (const Variant& variant : variants)
  {
    Rig rig(mesh, Mapper::Vtk, 1);
    vtkNew<vtkTexture> texture;
    texture->SetInputData(image);
    texture->SetColorModeToDirectScalars(); // float texels, not colours mapped to bytes
    texture->SetInterpolate(variant.filtered);
    texture->SetRepeat(true);
    rig.actor->GetProperty()->SetTexture("li_environment", texture);
    auto* shader = vtkOpenGLShaderProperty::SafeDownCast(rig.actor->GetShaderProperty());
    shader->GetFragmentCustomUniforms()->SetUniform2i("li_environmentSize", size);
    shader->GetFragmentCustomUniforms()->SetUniformMatrix3x3("li_environmentBasis", basis);
    shader->AddFragmentShaderReplacement("void main()", true, functions + "void main()", false);
    shader->AddFragmentShaderReplacement(
      "//VTK::Light::Impl", true, "//VTK::Light::Impl\n//LI::Bound::Impl", false);
    shader->AddFragmentShaderReplacement("//LI::Bound::Impl", false, prelude + variant.code, false);
    rig.Frame(); // the new shader, the texture upload
    auto* object = vtkOpenGLTexture::SafeDownCast(texture)->GetTextureObject();
    if (!object || object->GetVTKDataType() != VTK_FLOAT)
    {
      std::cerr << "the bound's texture is not float\n";
      std::exit(1);
    }
    results.push_back(
      { variant.key, variant.name, AlternatingRounds(plain, rig, rounds, roundFrames) });
  }
  Rig control(mesh, Mapper::Vtk, 1);
  results.push_back({ "control",
    "nothing (control: a second plain VTK mapper)",
    AlternatingRounds(plain, control, rounds, roundFrames) });
  for (const auto& [key, name, list] : results)
  {
    std::vector<double> plainMs;
    for (const auto& ab : list)
    {
      plainMs.push_back(ab.first);
    }
    const std::vector<double> ratios = RoundRatios(list);
    md << "| " << name << " | " << Spread(ratios) << " | " << Fixed(Median(plainMs), 1) << " |\n";
    for (std::size_t r = 0; r < ratios.size(); ++r)
    {
      csv << "environment-bound," << key << ",1,,," << triangles << ",per-fragment,"
          << Fixed(ratios[r], 4) << ",,," << r + 1 << "\n";
    }
  }
}
} // namespace

int main(int argc, char* argv[])
{
  std::string out;
  int frames = 15;
  int rounds = 9;      // the 1-light comparison's alternating rounds
  int roundFrames = 5; // frames of each mapper per round
  bool quick = false;
  bool tessellation = true;
  std::vector<int> lightCounts{ 1, 4, 16, 64 };
  int theta = 1002;        // the frame-time mesh: theta x theta/2 (1002: 998k triangles)
  std::string environment; // an equirectangular image: the mirror-reflection section
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--out" && i + 1 < argc)
    {
      out = argv[++i];
    }
    else if (arg == "--frames" && i + 1 < argc)
    {
      frames = std::max(1, std::atoi(argv[++i]));
    }
    else if (arg == "--theta" && i + 1 < argc)
    {
      theta = std::max(8, std::atoi(argv[++i]));
    }
    else if (arg == "--rounds" && i + 1 < argc)
    {
      rounds = std::max(1, std::atoi(argv[++i]));
    }
    else if (arg == "--round-frames" && i + 1 < argc)
    {
      roundFrames = std::max(1, std::atoi(argv[++i]));
    }
    else if (arg == "--lights" && i + 1 < argc)
    {
      lightCounts.clear();
      std::istringstream list(argv[++i]);
      for (std::string count; std::getline(list, count, ',');)
      {
        lightCounts.push_back(std::max(1, std::atoi(count.c_str())));
      }
    }
    else if (arg == "--environment" && i + 1 < argc)
    {
      environment = argv[++i];
    }
    else if (arg == "--no-tessellation")
    {
      tessellation = false;
    }
    else if (Mapper kind = Mapper::Phong;
             arg == "--dump-jit" && i + 2 < argc && MapperFromName(argv[i + 2], kind))
    {
      const std::string dir = argv[++i];
      ++i; // the mapper's name
      vtkNew<vtkSphereSource> sphere;
      sphere->SetThetaResolution(256);
      sphere->SetPhiResolution(128);
      sphere->Update();
      Rig rig(sphere->GetOutput(), kind, 16); // renders twice: every shader is compiled
      const int n = DumpJitCode(dir);
      std::cerr << "wrote " << n << " code mappings of " << Name(kind) << " to " << dir << "\n";
      return n > 0 ? 0 : 1;
    }
    else if (arg == "--quick")
    {
      quick = true;
    }
    else if (arg == "--dump-shader")
    {
      // The generated fragment shader of 1 distant, 1 point, 1 spot light.
      AccuracyScene s = AccuracyScene::Mixed();
      s.lights = { s.lights[0], s.lights[2], s.lights[4] };
      s.size = 64;
      std::cout << li::testing::accuracy::FragmentSource(s) << "\n";
      return 0;
    }
    else
    {
      std::cerr << "usage: BenchPhongMapper [--out PREFIX] [--frames N] [--theta N] [--rounds N] "
                   "[--round-frames N] [--lights N,...] [--no-tessellation] [--quick] "
                   "[--environment FILE] [--dump-shader] [--dump-jit DIR "
                   "specialized|all-features|vtk]\n";
      return 2;
    }
  }

  const double loadBefore = LoadAverage();
  std::ostringstream md;
  std::ostringstream csv;
  csv << "table,mapper,lights,theta,phi,triangles,interpolation,ms,mean_error_255,max_error_255,"
         "round\n";

  // 1. Frame times on a 1M-triangle sphere at 1024x1024.
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(theta);
  source->SetPhiResolution(theta / 2); // 1002: 2 * 1002 * 499 = 1M triangles
  source->Update();
  vtkPolyData* mesh = source->GetOutput();
  const vtkIdType triangles = mesh->GetNumberOfPolys();
  md
    << "## Frame time, " << triangles << " triangles at 1024x1024 (median of " << frames
    << " interleaved frames, ms)\n\n| lights | VTK default | vtkPhongMapper | specialization off | "
       "all-features / specialized | lighting off | shading cost, all-features / specialized "
       "|\n|---|---|---|---|---|---|---|\n";
  if (quick)
  {
    lightCounts = { 1, 16 };
  }
  std::vector<std::pair<double, double>> oneLightRounds; // (VTK default, vtkPhongMapper) ms
  for (int count : lightCounts)
  {
    Rigs rigs = MakeRigs(mesh, count);
    const std::vector<double> ms = MedianFrameMs(rigs, frames);
    for (Mapper m : { Mapper::Vtk, Mapper::Phong, Mapper::PhongAllFeatures, Mapper::Unlit })
    {
      const double t = ms[static_cast<std::size_t>(m)];
      csv << "frame," << Name(m) << "," << count << "," << theta << "," << theta / 2 << ","
          << triangles << ",per-fragment," << Fixed(t, 2) << ",,,\n";
      std::cerr << count << " lights, " << Name(m) << ": " << t << " ms\n";
    }
    if (count == 1)
    {
      oneLightRounds = AlternatingRounds(*rigs[static_cast<std::size_t>(Mapper::Vtk)],
        *rigs[static_cast<std::size_t>(Mapper::Phong)],
        rounds,
        roundFrames);
    }
    md << "| " << (count == 1 ? "1 distant" : std::to_string(count) + " mixed") << " | "
       << Fixed(ms[0], 1) << " | " << Fixed(ms[1], 1) << " | " << Fixed(ms[2], 1) << " | "
       << Fixed(ms[2] / ms[1], 2) << "x | " << Fixed(ms[3], 1) << " | "
       << Fixed((ms[2] - ms[3]) / (ms[1] - ms[3]), 2) << "x |\n";
  }
  md << "\n*lighting off*: the same mapper and frame with the actor's lighting off (VTK's unlit "
        "shader), the cost of everything but shading: rasterizing ~1M one-pixel triangles on "
        "llvmpipe. *shading cost*: each frame minus that.\n";

  // 1b. The spread of the 1-light comparison, measured in this run.
  if (!oneLightRounds.empty())
  {
    md << "\n## 1 distant light: VTK default / vtkPhongMapper in " << rounds
       << " alternating rounds (median of " << roundFrames
       << " frames of each mapper per round, ms)\n\n| round | first | VTK default | "
          "vtkPhongMapper | VTK default / vtkPhongMapper |\n|---|---|---|---|---|\n";
    std::vector<double> ratios;
    for (std::size_t r = 0; r < oneLightRounds.size(); ++r)
    {
      const auto [vtk, phong] = oneLightRounds[r];
      ratios.push_back(vtk / phong);
      md << "| " << r + 1 << " | " << (r % 2 == 0 ? Name(Mapper::Vtk) : Name(Mapper::Phong))
         << " | " << Fixed(vtk, 1) << " | " << Fixed(phong, 1) << " | " << Fixed(ratios.back(), 3)
         << " |\n";
      for (Mapper m : { Mapper::Vtk, Mapper::Phong })
      {
        csv << "round," << Name(m) << ",1," << theta << "," << theta / 2 << "," << triangles
            << ",per-fragment," << Fixed(m == Mapper::Vtk ? vtk : phong, 2) << ",,," << r + 1
            << "\n";
      }
    }
    md << "\nRatio over the rounds: median " << Fixed(Quantile(ratios, 0.5), 3)
       << ", interquartile range " << Fixed(Quantile(ratios, 0.25), 3) << " to "
       << Fixed(Quantile(ratios, 0.75), 3) << ", min " << Fixed(Quantile(ratios, 0), 3) << ", max "
       << Fixed(Quantile(ratios, 1), 3)
       << " (above 1: vtkPhongMapper is faster). The report calls the 1-light target met only "
          "when the whole interquartile range is at or above 1.\n";
  }

  // 2. Per vertex against per fragment on the analytic sphere, mixed lights.
  const std::vector<int> thetas = !tessellation ? std::vector<int>{}
    : quick                                     ? std::vector<int>{ 16, 64, 256 }
            : std::vector<int>{ 16, 32, 64, 128, 256, 512, 1024 };
  if (!thetas.empty())
  {
    md << "\n## Per-vertex vs per-fragment, mixed scene (8 lights), 512x512, error against the "
          "CPU twin on pixels >= 2 px inside the silhouette\n\n| tessellation | triangles | "
          "per-vertex ms | per-vertex mean/max error (1/255) | per-fragment ms | per-fragment "
          "mean/max error (1/255) |\n|---|---|---|---|---|---|\n";
  }
  for (int theta : thetas)
  {
    std::string cells[2];
    double ms[2];
    for (int perVertex = 1; perVertex >= 0; --perVertex)
    {
      AccuracyScene s = AccuracyScene::Mixed();
      s.theta = theta;
      s.phi = theta / 2;
      s.size = 512;
      s.perVertex = perVertex != 0;
      const li::testing::accuracy::Errors e = li::testing::accuracy::Measure(s, frames);
      const double mean = std::max(e.mean[0], std::max(e.mean[1], e.mean[2])) * 255;
      const double max = std::max(e.max[0], std::max(e.max[1], e.max[2])) * 255;
      ms[perVertex] = e.milliseconds;
      cells[perVertex] = Fixed(mean, 2) + " / " + Fixed(max, 2);
      csv << "tessellation,vtkPhongMapper,8," << theta << "," << theta / 2 << ","
          << 2 * theta * (theta / 2 - 1) << "," << (perVertex ? "per-vertex" : "per-fragment")
          << "," << Fixed(e.milliseconds, 2) << "," << Fixed(mean, 3) << "," << Fixed(max, 3)
          << ",\n";
      std::cerr << theta << (perVertex ? " per-vertex: " : " per-fragment: ") << e.ToString()
                << "\n";
    }
    md << "| " << theta << "x" << theta / 2 << " | " << 2 * theta * (theta / 2 - 1) << " | "
       << Fixed(ms[1], 2) << " | " << cells[1] << " | " << Fixed(ms[0], 2) << " | " << cells[0]
       << " |\n";
  }
  if (!environment.empty())
  {
    vtkNew<vtkOpenImageIOReader> reader; // read once, for both sections
    reader->SetFileName(environment.c_str());
    reader->Update();
    EnvironmentSection(mesh, environment, reader->GetOutput(), rounds, roundFrames, md, csv);
    EnvironmentBoundSection(mesh, reader->GetOutput(), rounds, roundFrames, md, csv);
  }
  std::string lightList;
  for (int count : lightCounts)
  {
    lightList += (lightList.empty() ? " --lights " : ",") + std::to_string(count);
  }
  md << "\nCommand: `xvfb-run -a build/Testing/Benchmarks/BenchPhongMapper --frames " << frames
     << " --rounds " << rounds << " --round-frames " << roundFrames
     << (quick ? " --quick" : lightList) << (tessellation ? "" : " --no-tessellation")
     << (theta != 1002 ? " --theta " + std::to_string(theta) : "")
     << (environment.empty() ? "" : " --environment " + environment)
     << "`. llvmpipe (Mesa, CPU rendering) under Xvfb, 2 cores; "
     << "1-minute load average " << Fixed(loadBefore, 2) << " before, " << Fixed(LoadAverage(), 2)
     << " after (other jobs share the machine: the three mappers' frames are interleaved so that "
        "load slows them alike). Debian's VTK is built with -O0, which affects the CPU side of a "
        "frame, not the shaders. Max errors at coarse tessellations come from geometry, not "
        "shading: the polygon's silhouette and depth differ from the exact sphere's (pixels near "
        "the silhouette, spot cone edges).\n";
  std::cout << md.str();
  if (!out.empty())
  {
    std::ofstream(out + ".md") << md.str();
    std::ofstream(out + ".csv") << csv.str();
  }
  return 0;
}
