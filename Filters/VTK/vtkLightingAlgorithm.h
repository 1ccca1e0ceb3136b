// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkLightingAlgorithm
 * @brief   superclass of the filters that evaluate the lighting model at points:
 * lights, a viewer and point normals
 *
 * vtkLightingAlgorithm holds what vtkReflectionVectors and vtkPhongShading
 * both take: the lights (a vtkLightCollection, lights added one by one, or
 * the lights of a vtkRenderer), the viewer (a vtkCamera, the renderer's
 * active camera, or an eye frame for pipelines without a view, as in
 * pvbatch), the point normals (input array 0, by default the active point
 * normals) and the report of points without a usable normal. Lights are mapped
 * to the model by li::vtk::ConvertLight (PhongMapping.h). The output is the
 * input (any vtkDataSet or composite dataset) with the subclass's arrays
 * added; every input array is kept. Output arrays are recycled across
 * executions (ReuseOutputArrays).
 *
 * It also holds the environment of the mirror term kr E(r_v) (li/Environment.h),
 * used only when the subclass needs it (vtkPhongShading with a non-zero
 * Reflectivity, vtkReflectionVectors with GenerateEnvironmentColor): the first
 * of
 * 1. an equirectangular vtkImageData on the optional input port 1 (the
 *    ParaView route: SetEnvironmentConnection or SetEnvironmentData),
 * 2. EnvironmentTexture, a vtkTexture (equirectangular, or a cube map with
 *    six inputs),
 * 3. the Renderer's environment texture (vtkRenderer::GetEnvironmentTexture),
 *    oriented by the Renderer's EnvironmentUp and EnvironmentRight;
 * 1 and 2 are oriented by EnvironmentUp and EnvironmentRight. The texels are
 * converted by li::vtk::EnvironmentFromImage/EnvironmentFromTexture (8-bit =
 * sRGB, float = linear; see EnvironmentInput.h), downsampled to
 * MaximumEnvironmentSize when set, and kept between executions until the
 * image, texture or size limit change.
 *
 * @sa vtkReflectionVectors vtkPhongShading li::vtk::ConvertLight
 */
#ifndef vtkLightingAlgorithm_h
#define vtkLightingAlgorithm_h

#include "LocalIlluminationFiltersModule.h" // for export macro
#include "vtkPassInputTypeAlgorithm.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer
#include "vtkWeakPointer.h"  // for vtkWeakPointer

#include <functional> // for std::function
#include <memory>     // for std::unique_ptr
#include <string>     // for std::string

class vtkAlgorithmOutput;
class vtkCamera;
class vtkImageData;
class vtkTexture;
class vtkDataArray;
class vtkDataSet;
class vtkLight;
class vtkLightCollection;
class vtkRenderer;
namespace li
{
class EnvironmentImage;
template<typename T>
struct EnvironmentFrame;
namespace vtk
{
class EnvironmentCache;
namespace detail
{
class ArrayRecycler;
struct Execution;
struct PointInputs;
}
}
}

class LOCALILLUMINATIONFILTERS_EXPORT vtkLightingAlgorithm : public vtkPassInputTypeAlgorithm
{
public:
  vtkTypeMacro(vtkLightingAlgorithm, vtkPassInputTypeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The lights. When null, the Renderer's lights are used. Default: nullptr.
   */
  virtual void SetLights(vtkLightCollection* lights);
  vtkGetObjectMacro(Lights, vtkLightCollection);
  ///@}

  ///@{
  /**
   * Add a light to Lights (created on first use), or empty it. For ParaView,
   * whose light proxies are set one by one. RemoveAllLights leaves Lights an
   * empty collection: no lights, not the Renderer's.
   */
  void AddLight(vtkLight* light);
  void RemoveAllLights();
  ///@}

  ///@{
  /**
   * A renderer supplying the lights (when Lights is null) and the camera
   * (when Camera is null and the renderer has an active camera);
   * vtkPhongShading also takes its global ambient from it. Default: nullptr.
   *
   * Held by a weak reference: the filter does not keep the renderer alive,
   * and GetRenderer() returns nullptr once the renderer is deleted. The
   * renderer usually holds, through an actor and its mapper, this filter;
   * vtkRenderer and vtkActor do not take part in VTK's garbage collection,
   * so a strong reference here would make a cycle that is never freed.
   */
  virtual void SetRenderer(vtkRenderer* renderer);
  vtkRenderer* GetRenderer();
  ///@}

  ///@{
  /**
   * The camera: eye position (or view direction for a parallel projection),
   * and the frame of headlights and camera lights. Default: nullptr.
   */
  virtual void SetCamera(vtkCamera* camera);
  vtkGetObjectMacro(Camera, vtkCamera);
  ///@}

  ///@{
  /**
   * The viewer when there is no camera (neither Camera nor an active camera
   * of Renderer): a perspective camera at EyePosition looking at
   * EyeFocalPoint with EyeViewUp. It also places headlights and camera
   * lights. Defaults: (0, 0, 1), (0, 0, 0) and (0, 1, 0), a default vtkCamera.
   */
  vtkSetVector3Macro(EyePosition, double);
  vtkGetVector3Macro(EyePosition, double);
  vtkSetVector3Macro(EyeFocalPoint, double);
  vtkGetVector3Macro(EyeFocalPoint, double);
  vtkSetVector3Macro(EyeViewUp, double);
  vtkGetVector3Macro(EyeViewUp, double);
  ///@}

  ///@{
  /**
   * Add a uint8 point array "InvalidNormals", 1 at points whose normal,
   * coordinates or eye vector are unusable (zero or not finite). Default:
   * false.
   */
  vtkSetMacro(ReportInvalid, bool);
  vtkGetMacro(ReportInvalid, bool);
  vtkBooleanMacro(ReportInvalid, bool);
  ///@}

  /**
   * Number of points without a usable normal, position or eye vector in the
   * last execution (summed over composite leaves).
   */
  vtkGetMacro(NumberOfInvalidPoints, vtkIdType);

  ///@{
  /**
   * Reuse the memory of output arrays from earlier executions once nothing
   * else references them. These filters re-execute whenever a light or the
   * camera moves, with outputs of the same shape; a reused array is already
   * mapped, so re-executing pays no allocation and no first-touch page
   * faults, which on a large output cost more than the pass itself (see the
   * benchmark). Arrays still used elsewhere (a downstream filter's output, a
   * shallow copy sharing their memory, a user's smart pointer) are never
   * written to. The filter keeps at most the arrays of its last two
   * executions; between executions that can include one set of arrays nothing
   * else uses (in ParaView, those the representation released after the last
   * execution). Turning this off releases the arrays kept for reuse. Default:
   * true.
   */
  virtual void SetReuseOutputArrays(bool reuse);
  vtkGetMacro(ReuseOutputArrays, bool);
  vtkBooleanMacro(ReuseOutputArrays, bool);
  ///@}

  /**
   * Output arrays whose memory was reused since this filter was created (see
   * ReuseOutputArrays).
   */
  vtkIdType GetNumberOfReusedArrays() const;

  ///@{
  /**
   * The environment as an equirectangular image on input port 1 (optional):
   * the first choice when connected. Default: none.
   */
  void SetEnvironmentConnection(vtkAlgorithmOutput* output);
  void SetEnvironmentData(vtkImageData* image);
  ///@}

  ///@{
  /**
   * The environment as a texture, used when input port 1 is not connected:
   * an equirectangular image (input 0), or a cube map (CubeMap on, six
   * inputs in OpenGL's order +X, -X, +Y, -Y, +Z, -Z). Default: nullptr (then
   * the Renderer's environment texture, if any).
   */
  virtual void SetEnvironmentTexture(vtkTexture* texture);
  vtkGetObjectMacro(EnvironmentTexture, vtkTexture);
  ///@}

  ///@{
  /**
   * The orientation of the environment of input port 1 or EnvironmentTexture
   * (the Renderer's environment uses the Renderer's EnvironmentUp and
   * EnvironmentRight): the environment's up (the top row of an
   * equirectangular image) and right (the direction its centre column
   * looks along); right loses its component along up.
   * Must be finite, up non-zero and right not parallel to it. Defaults:
   * (0, 1, 0) and (1, 0, 0), vtkRenderer's.
   */
  vtkSetVector3Macro(EnvironmentUp, double);
  vtkGetVector3Macro(EnvironmentUp, double);
  vtkSetVector3Macro(EnvironmentRight, double);
  vtkGetVector3Macro(EnvironmentRight, double);
  ///@}

  ///@{
  /**
   * Largest width and height of the environment's texels: a larger image is
   * halved (2x2 box average) until it fits, with a warning. Set it to the
   * GPU's texture size limit to sample the data the Phong mapper samples.
   * Default: 0, no limit.
   */
  vtkSetClampMacro(MaximumEnvironmentSize, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaximumEnvironmentSize, int);
  ///@}

  /**
   * Includes the lights', renderer's and camera's modification times and,
   * while the subclass uses the environment, EnvironmentTexture's and its
   * inputs'.
   */
  vtkMTimeType GetMTime() override;

protected:
  vtkLightingAlgorithm();
  ~vtkLightingAlgorithm() override;

  /// Port 0: any vtkDataSet, or a vtkCompositeDataSet of them; port 1
  /// (optional): the environment, a vtkImageData.
  int FillInputPortInformation(int port, vtkInformation* info) override;

  /// Asks for the whole environment image on port 1 (one piece).
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Whether this execution needs the environment (see the class comment).
  virtual bool UsesEnvironment() { return false; }

  /**
   * The environment of this execution: input port 1, else EnvironmentTexture,
   * else the Renderer's environment texture (see the class comment), with its
   * frame. `image` is null when there is none (not an error: the caller
   * decides); returns false with `error` naming the source and the problem
   * when there is one but it cannot be used. `warning` is empty or says what
   * was replaced or downsampled, for the caller to report. `image` stays
   * valid until the next call.
   */
  bool ResolveEnvironment(vtkInformationVector** inputVector,
    const li::EnvironmentImage*& image,
    li::EnvironmentFrame<double>& frame,
    std::string& error,
    std::string& warning);

  /**
   * Computes a subclass's arrays for one dataset (the input, or one leaf of
   * a composite input) and adds them to `output`, a shallow copy of `input`.
   * `inputs` are its point normals and coordinates as float or double
   * arrays; `normals` is the normals array selected in the input (null for a
   * dataset without points). Progress runs from progressBase over
   * progressScale. The function adds its invalid points to the execution's
   * count and sets its `aborted` flag; it returns false on failure.
   */
  using DataSetFunction = std::function<bool(vtkDataSet* input,
    vtkDataSet* output,
    const li::vtk::detail::PointInputs& inputs,
    vtkDataArray* normals,
    double progressBase,
    double progressScale)>;

  /**
   * The opening of a subclass's RequestData: fetches the input and output,
   * resets NumberOfInvalidPoints and resolves the lights and the viewer into
   * run.scene. `result` names what the subclass computes in messages (e.g.
   * "PhongColor"). Returns false, with an error, when there is no input or
   * output or the lighting parameters are invalid (the output is then the
   * input, without new arrays).
   */
  bool BeginExecution(vtkInformationVector** inputVector,
    vtkInformationVector* outputVector,
    const char* result,
    li::vtk::detail::Execution& run);

  /**
   * Ends an execution that the subclass refuses for an invalid parameter of
   * its own: the output is the input and `message` is reported as an error.
   * Returns 0, RequestData's status.
   */
  int RefuseExecution(const li::vtk::detail::Execution& run, const std::string& message);

  /**
   * The rest of RequestData: applies `process` to the input dataset or to
   * each dataset leaf of a composite input (see DataSetFunction), after
   * fetching its point normals and coordinates (an error naming the result
   * when they are unusable). Then records the invalid points in
   * NumberOfInvalidPoints and, unless the run was aborted or failed, warns
   * "<count> points <invalidWhat>" (and where they are flagged) and reports
   * progress 1. Returns RequestData's status.
   */
  int ExecuteDataSets(li::vtk::detail::Execution& run,
    const DataSetFunction& process,
    const char* invalidWhat);

  /**
   * A point array for the output, of `dataType` (VTK_FLOAT, VTK_DOUBLE or
   * VTK_UNSIGNED_CHAR): reused from an earlier execution when
   * ReuseOutputArrays is on and a free array of that shape exists, else new.
   * The caller must write every element. Null, with an error, when the
   * memory cannot be allocated.
   */
  vtkSmartPointer<vtkDataArray> NewOutputArray(int dataType,
    const char* name,
    int components,
    vtkIdType tuples);

  vtkLightCollection* Lights = nullptr;
  vtkWeakPointer<vtkRenderer> Renderer;
  vtkCamera* Camera = nullptr;
  double EyePosition[3] = { 0.0, 0.0, 1.0 };
  double EyeFocalPoint[3] = { 0.0, 0.0, 0.0 };
  double EyeViewUp[3] = { 0.0, 1.0, 0.0 };
  bool ReportInvalid = false;
  vtkIdType NumberOfInvalidPoints = 0;
  bool ReuseOutputArrays = true;
  vtkTexture* EnvironmentTexture = nullptr;
  double EnvironmentUp[3] = { 0.0, 1.0, 0.0 };
  double EnvironmentRight[3] = { 1.0, 0.0, 0.0 };
  int MaximumEnvironmentSize = 0;

private:
  /**
   * The normals of `input`: input array 0 as selected with
   * SetInputArrayToProcess. A selection that names no array (an empty name,
   * which ParaView sends while the input has no data yet) means the default,
   * the active point normals. Null when there are none.
   */
  vtkDataArray* GetInputNormals(vtkDataSet* input, int& association);

  std::unique_ptr<li::vtk::detail::ArrayRecycler> Recycler;
  std::unique_ptr<li::vtk::EnvironmentCache> Environment;

  vtkLightingAlgorithm(const vtkLightingAlgorithm&) = delete;
  void operator=(const vtkLightingAlgorithm&) = delete;
};

#endif
