<?xml version="1.0" encoding="UTF-8"?>
<!-- The properties Reflection Vectors and Phong Shading (CPU) share, those of
     their common superclass vtkLightingAlgorithm, are written once, as the
     entities below, and included in both proxies where they stand
     (&LightingInputs; and so on): one definition, the same names, defaults,
     documentation and panel order in both, and complete help pages (ParaView
     5.11 generates those from this file as written, so properties a proxy
     inherits through base_proxygroup/base_proxyname would be missing from
     them). -->
<!DOCTYPE ServerManagerConfiguration [
<!ENTITY LightingInputs '
      <InputProperty command="SetInputConnection" name="Input">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <InputArrayDomain attribute_type="point" name="input_normals" number_of_components="3" />
        <Documentation>Any dataset with point normals.</Documentation>
      </InputProperty>
      <StringVectorProperty command="SetInputArrayToProcess" element_types="0 0 0 0 2" label="Normals" name="SelectInputNormals" number_of_elements="5">
        <ArrayListDomain attribute_type="Normals" input_domain_name="input_normals" name="array_list">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point normals n (3 components; need not be unit length). Default: the active normals.</Documentation>
      </StringVectorProperty>
      <ProxyProperty clean_command="RemoveAllLights" command="AddLight" name="Lights" repeatable="1">
        <ProxyGroupDomain name="groups">
          <Group name="additional_lights" />
        </ProxyGroupDomain>
        <Documentation>
          The lights, as made by AddLight(view=...) in Python or the Light
          Inspector: pass a view&#39;s lights with Lights=GetLights(view) or
          Lights=view.AdditionalLights. Type, colours (ambient, diffuse,
          specular) times intensity, position, focal point, cone angle, spot
          exponent and attenuation are mapped as the Phong Surface does.
          Default: none.
        </Documentation>
      </ProxyProperty>
      <DoubleVectorProperty command="SetEyePosition" default_values="0 0 1" name="EyePosition" label="Eye Position" number_of_elements="3">
        <Documentation>The viewer&#39;s position (use the view&#39;s CameraPosition). It also places headlights. Default: (0, 0, 1).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetEyeFocalPoint" default_values="0 0 0" name="EyeFocalPoint" label="Eye Focal Point" number_of_elements="3" panel_visibility="advanced">
        <Documentation>Where the viewer looks (the view&#39;s CameraFocalPoint); orients headlights and camera lights. Default: (0, 0, 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetEyeViewUp" default_values="0 1 0" name="EyeViewUp" label="Eye View Up" number_of_elements="3" panel_visibility="advanced">
        <Documentation>The viewer&#39;s up direction (the view&#39;s CameraViewUp), for camera lights. Default: (0, 1, 0).</Documentation>
      </DoubleVectorProperty>
'>
<!ENTITY LightingReportInvalid '
      <IntVectorProperty command="SetReportInvalid" default_values="0" name="ReportInvalid" label="Report Invalid" number_of_elements="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Add uint8 InvalidNormals. Default: off.</Documentation>
      </IntVectorProperty>
'>
<!ENTITY LightingReuseOutputArrays '
      <IntVectorProperty command="SetReuseOutputArrays" default_values="1" name="ReuseOutputArrays" label="Reuse Output Arrays" number_of_elements="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Write a re-execution (a light or the camera moved) into the memory of the arrays of an earlier one once nothing else holds them, instead of allocating new ones: no allocation or page faults. Arrays still in use downstream are never written. Keeps at most the arrays of the last two executions. Default: on.</Documentation>
      </IntVectorProperty>
'>
<!ENTITY LightingEnvironment '
      <InputProperty command="SetInputConnection" port_index="1" name="Environment" label="Environment">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>
          Optional: the environment E, an equirectangular (latitude-longitude)
          2-D image, e.g. an EXR or HDR read as image data, or a .vti. Its
          active point scalars are the texels: 8-bit (unsigned char) values
          are sRGB-encoded and decoded to linear, float and double values are
          linear radiance, other unsigned integers are normalized to [0, 1];
          1 or 2 components are grey (the second, alpha, ignored), 4 are RGBA
          (alpha ignored). NaN and Inf texels count as 0 (with a warning).
          Row 0 is straight down, the centre column looks along Environment
          Right, the top row along Environment Up; longitude wraps, the poles are clamped,
          bilinear between texel centres. A 3-D image, no scalars or more than
          4 components is an error. Default: none.
        </Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>
      <DoubleVectorProperty command="SetEnvironmentUp" default_values="0 1 0" name="EnvironmentUp" label="Environment Up" number_of_elements="3">
        <Documentation>The environment&#39;s up direction (the top row of the image), as vtkRenderer::EnvironmentUp (a ParaView 5.11 view keeps (0, 1, 0); its Environment North and East orient only OSPRay&#39;s path tracer). Must be non-zero. Default: (0, 1, 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetEnvironmentRight" default_values="1 0 0" name="EnvironmentRight" label="Environment Right" number_of_elements="3">
        <Documentation>The direction the centre column of the image looks along, as vtkRenderer::EnvironmentRight (in a ParaView 5.11 view, what the Skybox Rotate camera manipulator turns about the up direction); its component along Environment Up is removed, so it must not be parallel to it. Default: (1, 0, 0).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetMaximumEnvironmentSize" default_values="0" name="MaximumEnvironmentSize" label="Maximum Environment Size" number_of_elements="1" panel_visibility="advanced">
        <IntRangeDomain min="0" name="range" />
        <Documentation>Largest width and height of the environment: a larger image is halved (2x2 average) until it fits, with a warning. Set it to the GPU&#39;s texture limit to sample the texels the Phong Surface samples. 0: no limit. Default: 0.</Documentation>
      </IntVectorProperty>
'>
]>
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- ================================================================ -->
    <SourceProxy class="vtkImplicitNormals" name="ImplicitNormals" label="Implicit Normals">
      <Documentation
        short_help="Point normals from the gradient of an implicit function."
        long_help="Sets the point normals of any dataset to the normalized gradient of an implicit function (sphere, plane, box, cylinder, ...).">
        Implicit Normals sets the point normals of its input to grad f / |grad f|,
        the gradient of an implicit function f evaluated at each point. On the
        surface f = 0 this is the exact surface normal: (p - c)/|p - c| for a
        sphere, the plane's unit normal for a plane (Method I, from
        ax + by + cz + d = 0). The normals point towards increasing f (outward).
        Points where the gradient is zero or not finite get (0, 0, 0) and are
        counted in a warning. The output keeps every input array and adds
        "Normals" as the active normals.
      </Documentation>
      <InputProperty command="SetInputConnection" name="Input">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <Documentation>Any dataset: the function is evaluated at its points.</Documentation>
      </InputProperty>
      <ProxyProperty command="SetImplicitFunction" label="Implicit Function" name="ImplicitFunction">
        <ProxyGroupDomain name="groups">
          <Group name="implicit_functions" />
        </ProxyGroupDomain>
        <ProxyListDomain name="proxy_list">
          <Proxy group="implicit_functions" name="Sphere" />
          <Proxy group="implicit_functions" name="Plane" />
          <Proxy group="implicit_functions" name="Box" />
          <Proxy group="implicit_functions" name="Cylinder" />
        </ProxyListDomain>
        <Documentation>
          The implicit function whose gradient gives the normals. Default: Sphere
          (placed at the centre of the input's bounds).
        </Documentation>
      </ProxyProperty>
      <IntVectorProperty command="SetFlipNormals" default_values="0" name="FlipNormals"
        label="Flip Normals" number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Reverse every normal (point towards decreasing f). Default: off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetReportInvalid" default_values="0" name="ReportInvalid"
        label="Report Invalid" number_of_elements="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Add a point array "InvalidNormals": 1 where the gradient is zero or not finite. Default: off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetOutputPrecision" default_values="2" name="OutputPrecision"
        label="Output Precision" number_of_elements="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry text="Single" value="0" />
          <Entry text="Double" value="1" />
          <Entry text="Same as points" value="2" />
        </EnumerationDomain>
        <Documentation>Precision of the "Normals" array. Default: same as the input points.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Local Illumination" />
      </Hints>
    </SourceProxy>
    <!-- ================================================================ -->
    <!-- Named WeightedSurfaceNormals, not SurfaceNormals: ParaView 5.13 ships a
         filters/SurfaceNormals (its menu's "Surface Normals"), which a plugin
         proxy of that name would replace. -->
    <SourceProxy class="vtkSurfaceNormals" name="WeightedSurfaceNormals" label="Weighted Surface Normals">
      <Documentation
        short_help="Point and cell normals of polygon meshes: four weightings, splitting, orientation."
        long_help="Point normals as weighted sums of face normals (uniform, area, angle or Max 1999), with feature-angle splitting, consistent and outward orientation; never NaN.">
        Weighted Surface Normals (vtkSurfaceNormals) computes point normals of polygon meshes as the
        normalized, weighted sum of the normals of the faces around each point,
        and optionally cell normals. Max weighting (the default) is exact for
        points on a sphere. Sharp edges (above Feature Angle) can split points;
        orientation can be made consistent and outward. Degenerate faces and
        points without a face get (0, 0, 0) and are counted in a warning: no NaN
        ever. Ghost cells take part, and one ghost level is requested, so a
        partitioned mesh (MPI) gets the same normals as the whole one. Input:
        polygonal data; for unstructured grids (e.g. after Redistribute
        DataSet), apply Extract Surface first.
      </Documentation>
      <InputProperty command="SetInputConnection" name="Input">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <Documentation>Polygonal data (or composite data of polydata). Other datasets (the unstructured grids of Redistribute DataSet, say) give an error saying to apply Extract Surface first.</Documentation>
      </InputProperty>
      <IntVectorProperty command="SetWeightingMode" default_values="3" name="WeightingMode" label="Weighting Mode" number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry text="Uniform" value="0" />
          <Entry text="Area" value="1" />
          <Entry text="Angle" value="2" />
          <Entry text="Max" value="3" />
        </EnumerationDomain>
        <Documentation>
          How face normals are weighted at a point: Uniform (as ParaView's Generate
          Surface Normals), Area, Angle (Thurmer and Wuthrich 1998) or Max
          (sin(angle)/(|e1||e2|), Max 1999). Default: Max, the most accurate measured.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetComputePointNormals" default_values="1" name="ComputePointNormals" label="Compute Point Normals" number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Add the point array Normals, set as active. Default: on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetComputeCellNormals" default_values="0" name="ComputeCellNormals" label="Compute Cell Normals" number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Add the cell array Normals. Default: off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetSplitting" default_values="1" name="Splitting" label="Splitting" number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Duplicate points along edges sharper than Feature Angle. Default: on.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetFeatureAngle" default_values="30" name="FeatureAngle" label="Feature Angle" number_of_elements="1">
        <DoubleRangeDomain max="180" min="0" name="range" />
        <Documentation>Edges whose faces meet at more than this angle (degrees) are sharp. Default: 30.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Splitting" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetConsistency" default_values="1" name="Consistency" label="Consistency" number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Reorder polygon points so neighbours have the same orientation. Default: on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetAutoOrientNormals" default_values="0" name="AutoOrientNormals" label="Auto Orient Normals" number_of_elements="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Orient closed pieces outward (by signed volume). Default: off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetFlipNormals" default_values="0" name="FlipNormals" label="Flip Normals" number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Reverse every polygon and normal. Default: off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetNonManifoldTraversal" default_values="1" name="NonManifoldTraversal" label="Non-Manifold Traversal" number_of_elements="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Let Consistency cross edges shared by three or more faces. Default: on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetOutputPrecision" default_values="2" name="OutputPrecision" label="Output Precision" number_of_elements="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry text="Single" value="0" />
          <Entry text="Double" value="1" />
          <Entry text="Same as input" value="2" />
        </EnumerationDomain>
        <Documentation>Precision of the normals. Default: same as the points.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetReportInvalid" default_values="0" name="ReportInvalid" label="Report Invalid" number_of_elements="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Add uint8 arrays InvalidNormals: 1 for points without a normal and degenerate cells. Default: off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetNumberOfThreads" default_values="0" name="NumberOfThreads" label="Number Of Threads" number_of_elements="1" panel_visibility="advanced">
        <IntRangeDomain min="0" max="254" name="range" />
        <Documentation>Threads of every stage (topology, orientation, polygon and point normals, splitting, output); 0 uses VTK's SMP thread count, at most one thread per 32768 polygons. Results are bit-identical for any value. At most 254. Default: 0.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetSeamExchange" default_values="1" name="SeamExchange" label="Seam Exchange" number_of_elements="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>In parallel (MPI), when the input has no ghost cells: the processes exchange the polygons around their shared boundary points and agree on the orientation, so the normals equal the serial ones without a Ghost Cells Generator. With ghost cells the filter uses them and exchanges nothing. Default: on.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetSeamTolerance" default_values="1e-06" name="SeamTolerance" label="Seam Tolerance" number_of_elements="1" panel_visibility="advanced">
        <DoubleRangeDomain min="0" max="0.01" name="range" />
        <Documentation>Seam Exchange without global point ids: two pieces' boundary points are the same point when their coordinates agree within this times the diagonal of the data's bounds (at least 8 units in the last place of the largest coordinate), so that pieces a source or reader makes on its own (the Sphere source's) match although their copies of a point differ in the last bits. 0: exact coordinates. Default: 1e-6.</Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty command="GetLastExchangeBytes" name="LastExchangeBytes" number_of_elements="1" default_values="0" information_only="1" panel_visibility="never">
        <SimpleIdTypeInformationHelper />
        <Documentation>Bytes the first process sent and received in the last seam exchange (0: none ran).</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty command="GetLastExchangeBytesTotal" name="LastExchangeBytesTotal" number_of_elements="1" default_values="0" information_only="1" panel_visibility="never">
        <SimpleIdTypeInformationHelper />
        <Documentation>Bytes sent and received in the last seam exchange, summed over the processes.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty command="GetLastExchangeBytesMax" name="LastExchangeBytesMax" number_of_elements="1" default_values="0" information_only="1" panel_visibility="never">
        <SimpleIdTypeInformationHelper />
        <Documentation>Bytes sent and received in the last seam exchange by the process that moved the most.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty command="GetLastSeamPoints" name="LastSeamPoints" number_of_elements="1" default_values="0" information_only="1" panel_visibility="never">
        <SimpleIdTypeInformationHelper />
        <Documentation>Points of the first process's piece that another process has (last execution).</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty command="GetNumberOfExchanges" name="NumberOfExchanges" number_of_elements="1" default_values="0" information_only="1" panel_visibility="never">
        <SimpleIdTypeInformationHelper />
        <Documentation>Executions that ran the seam exchange (first process).</Documentation>
      </IdTypeVectorProperty>
      <Hints>
        <ShowInMenu category="Local Illumination" />
      </Hints>
    </SourceProxy>
    <!-- ================================================================ -->
    <SourceProxy class="vtkReflectionVectors" name="ReflectionVectors" label="Reflection Vectors">
      <Documentation
        short_help="Reflected light vectors r = 2(l.n)n - l per point and light, with n.l and r.v."
        long_help="For each light, the reflected vector r = 2(l.n)n - l at every point, and the cosines n.l and r.v of the Phong model.">
        Reflection Vectors computes, for each light i that is on, the unit
        reflected vector Reflection_i = 2(l.n)n - l at every point (l points
        from the point to a point or spot light, towards a distant light), and
        the signed cosines NdotL_i = n.l and RdotV_i = r.v with v towards the
        eye; optionally ViewReflection, the eye vector reflected about n, and
        EnvironmentColor, the Environment input&#39;s radiance along it. Zero
        or NaN normals give zero vectors and are counted in a warning.
      </Documentation>
      &LightingInputs;
      <IntVectorProperty command="SetComputeReflection" default_values="1" name="ComputeReflection" label="Compute Reflection" number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Add Reflection_i. Default: on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetComputeNdotL" default_values="1" name="ComputeNdotL" label="Compute NdotL" number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Add NdotL_i. Default: on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetComputeRdotV" default_values="1" name="ComputeRdotV" label="Compute RdotV" number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Add RdotV_i. Default: on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetComputeViewReflection" default_values="0" name="ComputeViewReflection" label="Compute View Reflection" number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Add ViewReflection = 2(v.n)n - v. Default: off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetGenerateEnvironmentColor" default_values="0" name="GenerateEnvironmentColor" label="Generate Environment Color" number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Add EnvironmentColor = E(ViewReflection), the environment&#39;s linear RGB radiance (float, not clamped) that a mirror reflects at each point: what Phong Shading&#39;s term Reflectivity x E adds. Needs the Environment input (an error without it). Default: off.</Documentation>
      </IntVectorProperty>
      &LightingEnvironment;
      &LightingReportInvalid;
      <IntVectorProperty command="SetOutputPrecision" default_values="2" name="OutputPrecision" label="Output Precision" number_of_elements="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry text="Single" value="0" />
          <Entry text="Double" value="1" />
          <Entry text="Same as input" value="2" />
        </EnumerationDomain>
        <Documentation>Precision of the output vectors. Default: that of the normals.</Documentation>
      </IntVectorProperty>
      &LightingReuseOutputArrays;
      <Hints>
        <ShowInMenu category="Local Illumination" />
      </Hints>
    </SourceProxy>
    <!-- ================================================================ -->
    <SourceProxy class="vtkPhongShading" name="PhongShading" label="Phong Shading (CPU)">
      <Documentation
        short_help="The Phong colour per point, computed exactly on the CPU."
        long_help="The lecture's Phong model per point: global ambient, per-light ambient, diffuse and specular colours, attenuation, spot cone and exponent, clamped to [0, 1].">
        Phong Shading (CPU) writes PhongColor, the colour of the lecture's model
        at each point: I = ka G + sum ka La + sum att spot (kd Ld max(0, n.l) +
        ks Ls max(0, r.v)^alpha) + kr E(r_v), per channel, clamped to [0, 1]
        unless Clamp is off. The last term, the mirror reflection of the
        surroundings, adds Reflectivity kr times the Environment input&#39;s
        radiance E along the reflected view vector r_v = 2(n.v)n - v; it is
        0 while Reflectivity is 0. It is the exact twin of the Phong Surface
        representation.
      </Documentation>
      &LightingInputs;
      <DoubleVectorProperty command="SetAmbient" default_values="0" name="Ambient" number_of_elements="1">
        <DoubleRangeDomain min="0" max="1" name="range" />
        <Documentation>ka = Ambient x Ambient Color. Default: 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetAmbientColor" default_values="1 1 1" name="AmbientColor" label="Ambient Color" number_of_elements="3">
        <DoubleRangeDomain min="0 0 0" max="1 1 1" name="range" />
        <Documentation>Default: white.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetDiffuse" default_values="1" name="Diffuse" number_of_elements="1">
        <DoubleRangeDomain min="0" max="1" name="range" />
        <Documentation>kd = Diffuse x Diffuse Color. Default: 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetDiffuseColor" default_values="1 1 1" name="DiffuseColor" label="Diffuse Color" number_of_elements="3">
        <DoubleRangeDomain min="0 0 0" max="1 1 1" name="range" />
        <Documentation>Default: white.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetSpecular" default_values="0" name="Specular" number_of_elements="1">
        <DoubleRangeDomain min="0" max="1" name="range" />
        <Documentation>ks = Specular x Specular Color. Default: 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetSpecularColor" default_values="1 1 1" name="SpecularColor" label="Specular Color" number_of_elements="3">
        <DoubleRangeDomain min="0 0 0" max="1 1 1" name="range" />
        <Documentation>Default: white.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetShininessOverride" default_values="10" name="Shininess" number_of_elements="1">
        <Documentation>Shininess alpha, unbounded (negative: the material's Specular Power, 1). Default: 10.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetReflectivity" default_values="0 0 0" name="Reflectivity" label="Reflectivity" number_of_elements="3">
        <DoubleRangeDomain min="0 0 0" max="1 1 1" name="range" />
        <Documentation>kr per channel: the fraction of the Environment&#39;s radiance E(r_v) mirrored by the surface, added as kr E(r_v) before the clamp. Finite and &gt;= 0. With 0 the environment is not read. Without an Environment input the term is 0 (with a warning). Default: black (no reflection).</Documentation>
      </DoubleVectorProperty>
      &LightingEnvironment;
      <DoubleVectorProperty command="SetGlobalAmbient" default_values="0 0 0" name="GlobalAmbient" label="Global Ambient" number_of_elements="3">
        <DoubleRangeDomain min="0 0 0" max="1 1 1" name="range" />
        <Documentation>The global ambient light G. Default: black.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetSpecularModel" default_values="0" name="SpecularModel" label="Specular Model" number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry text="Phong" value="0" />
          <Entry text="Blinn-Phong" value="1" />
        </EnumerationDomain>
        <Documentation>Phong max(0, r.v)^alpha or Blinn-Phong max(0, n.h)^alpha. Default: Phong.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetClamp" default_values="1" name="Clamp" label="Clamp" number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Clamp the colour to [0, 1] per channel (off for HDR). Default: on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetTwoSided" default_values="0" name="TwoSided" label="Two Sided" number_of_elements="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Flip normals that face away from the eye. Default: off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetGenerateUnsignedCharColors" default_values="1" name="GenerateUnsignedCharColors" label="Generate 8-bit Colors" number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Also add PhongColorRGB (uint8), set as active scalars, for direct display with Map Scalars off. Default: on.</Documentation>
      </IntVectorProperty>
      &LightingReportInvalid;
      &LightingReuseOutputArrays;
      <Hints>
        <ShowInMenu category="Local Illumination" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="sources">
    <!-- ================================================================ -->
    <SourceProxy class="vtkPhongLobeSource" name="PhongLobe" label="Phong Lobe">
      <Documentation
        short_help="The specular lobe (cos phi)^alpha of the Phong model as a surface."
        long_help="The lecture's picture of shininess: the Phong specular term around the reflected vector r = 2(l.n)n - l, drawn as a polar surface.">
        Phong Lobe draws, for a light direction l and a normal n, the polar
        surface whose radius in direction v is max(0, r.v)^alpha, with
        r = 2(l.n)n - l the reflected vector. Raising the shininess alpha
        narrows the lobe around r. The point array "Specular" holds the value;
        field arrays hold l, n and r.
      </Documentation>
      <DoubleVectorProperty command="SetLightDirection" default_values="1 0 1" name="LightDirection"
        label="Light Direction" number_of_elements="3">
        <Documentation>Direction from the surface point towards the light. Default: (1, 0, 1).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetNormal" default_values="0 0 1" name="Normal" number_of_elements="3">
        <Documentation>Surface normal. Default: (0, 0, 1).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetShininess" default_values="10" name="Shininess" number_of_elements="1">
        <DoubleRangeDomain min="0" name="range" />
        <Documentation>Shininess alpha, unbounded. Default: 10.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetOrigin" default_values="0 0 0" name="Origin" number_of_elements="3">
        <Documentation>The surface point the lobe starts from. Default: (0, 0, 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetScale" default_values="1" name="Scale" number_of_elements="1">
        <DoubleRangeDomain min="0" name="range" />
        <Documentation>Length of the lobe along r. Default: 1.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetThetaResolution" default_values="64" name="ThetaResolution"
        label="Theta Resolution" number_of_elements="1" panel_visibility="advanced">
        <IntRangeDomain min="3" max="4096" name="range" />
        <Documentation>Samples around r. Default: 64.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetPhiResolution" default_values="64" name="PhiResolution"
        label="Phi Resolution" number_of_elements="1" panel_visibility="advanced">
        <IntRangeDomain min="3" max="4096" name="range" />
        <Documentation>Samples from r to -r. Default: 64.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetClipBelowSurface" default_values="1" name="ClipBelowSurface"
        label="Clip Below Surface" number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Draw only directions above the surface (v.n >= 0). Default: on.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Local Illumination" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
