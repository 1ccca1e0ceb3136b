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
