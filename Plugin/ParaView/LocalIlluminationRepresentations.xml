<ServerManagerConfiguration>
  <ProxyGroup name="localillumination_settings">
    <!-- The settings of the Phong mappers (vtkPhongSettings): one object that
         the Phong Surface representation gives to all of its mappers; the
         representation exposes these properties (PhongSettings subproxy). -->
    <Proxy name="PhongSettings" class="vtkPhongSettings" processes="client|renderserver|dataserver">
      <Documentation>The Phong Surface's lighting settings.</Documentation>
      <DoubleVectorProperty name="Shininess" label="Phong Shininess" command="SetShininess"
        number_of_elements="1" default_values="-1">
        <Documentation>
          Shininess alpha of the specular term, unbounded (the Specular Power of
          the Lighting section stops at 128). Negative: use Specular Power.
          Default: -1.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SpecularModel" label="Specular Model" command="SetSpecularModel"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry text="Phong" value="0" />
          <Entry text="Blinn-Phong" value="1" />
        </EnumerationDomain>
        <Documentation>Phong max(0, r.v)^alpha or Blinn-Phong max(0, n.h)^alpha. Default: Phong.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Interpolation" label="Phong Interpolation" command="SetInterpolation"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry text="Per Fragment" value="0" />
          <Entry text="Per Vertex" value="1" />
        </EnumerationDomain>
        <Documentation>Evaluate the model per fragment (Phong shading) or per vertex (Gouraud). Default: Per Fragment.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Clamp" label="Clamp Color" command="SetClamp"
        number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry text="Off" value="0" />
          <Entry text="On" value="1" />
          <Entry text="Automatic" value="2" />
        </EnumerationDomain>
        <Documentation>
          Where the colour is clamped to [0, 1] per channel. Automatic: in the shader while the view
          draws opaque geometry into an 8-bit frame (where the clamp is what the frame does anyway),
          and not in the shader while it draws into a floating-point frame, as with Tone Mapping or
          Use Ambient Occlusion, or draws translucent geometry (Opacity or Block Opacities below 1):
          those passes and depth peeling then see the model's unclamped colour, as they see
          ParaView's own Surface's, and the frame is clamped where it becomes 8-bit. On: always in the shader (the
          lecture's model; the passes then see values in [0, 1]). Off: never in the shader.
          Default: Automatic.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseGlobalAmbient" label="Use Global Ambient" command="SetUseGlobalAmbient"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Use Global Ambient as the global ambient light G instead of the renderer's Ambient, which ParaView leaves white (1, 1, 1). Default: off.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="GlobalAmbient" label="Global Ambient" command="SetGlobalAmbient"
        number_of_elements="3" default_values="0 0 0">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>The global ambient light G = [GR GG GB]. Default: black.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="UseGlobalAmbient" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Reflectivity" label="Reflectivity" command="SetReflectivity"
        number_of_elements="3" default_values="0 0 0">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>
          Reflectivity kr = [KR KG KB] of the mirror reflection I = Phong + kr E(r_v): the view's
          environment E (the Background texture when Background is Skybox, oriented as the
          skybox is: up +Y, turned about it by the Skybox Rotate camera manipulator) seen along the reflected view vector r_v = 2(n.v)n - v,
          added before the clamp. Default: 0 0 0 (no reflection, no extra shader code).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Specialization" label="Shader Specialization" command="SetSpecialization"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Generate only the shader code the scene needs (on), or one all-features shader (off). Default: on.</Documentation>
      </IntVectorProperty>
    </Proxy>
  </ProxyGroup>
  <ProxyGroup name="representations">
    <!-- The "Phong Surface" representation: ParaView's Surface with its
         mappers replaced by vtkCompositePhongMapper. -->
    <RepresentationProxy name="PhongSurfaceRepresentation" class="vtkPhongSurfaceRepresentation"
      processes="client|renderserver|dataserver" base_proxygroup="representations"
      base_proxyname="SurfaceRepresentation">
      <Documentation>
        The surface lit by the lecture's Phong model on the GPU: global ambient,
        ambient-only, point, distant and spot lights with separate ambient,
        diffuse and specular colours (see the extended Light Inspector),
        attenuation 1/(a + b q + c q^2), spot exponent, unbounded shininess,
        clamped to [0, 1]; optionally the mirror reflection of the view's environment
        (Reflectivity).
      </Documentation>
      <SubProxy command="SetPhongSettings">
        <Proxy name="PhongSettings" proxygroup="localillumination_settings" proxyname="PhongSettings" />
        <ExposedProperties>
          <Property name="Shininess" exposed_name="PhongShininess" />
          <Property name="SpecularModel" />
          <Property name="Interpolation" exposed_name="PhongInterpolation" />
          <Property name="Clamp" exposed_name="ClampColor" />
          <Property name="UseGlobalAmbient" />
          <Property name="GlobalAmbient" />
          <Property name="Reflectivity" />
          <Property name="Specialization" exposed_name="ShaderSpecialization" />
        </ExposedProperties>
      </SubProxy>
    </RepresentationProxy>

    <Extension name="GeometryRepresentation">
      <Documentation>Adds the "Phong Surface" representation type.</Documentation>
      <RepresentationType subproxy="PhongSurfaceRepresentation" text="Phong Surface" />
      <SubProxy>
        <Proxy name="PhongSurfaceRepresentation" proxygroup="representations" proxyname="PhongSurfaceRepresentation" />
        <ShareProperties subproxy="SurfaceRepresentation" />
        <ExposedProperties>
          <PropertyGroup label="Phong Surface">
            <Property name="PhongShininess" />
            <Property name="SpecularModel" />
            <Property name="PhongInterpolation" />
            <Property name="ClampColor" />
            <Property name="UseGlobalAmbient" />
            <Property name="GlobalAmbient" />
            <Property name="Reflectivity" />
            <Property name="ShaderSpecialization" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Phong Surface" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>

    <Extension name="UnstructuredGridRepresentation">
      <Documentation>Adds the "Phong Surface" representation type.</Documentation>
      <RepresentationType subproxy="PhongSurfaceRepresentation" text="Phong Surface" />
      <SubProxy>
        <Proxy name="PhongSurfaceRepresentation" proxygroup="representations" proxyname="PhongSurfaceRepresentation" />
        <ShareProperties subproxy="SurfaceRepresentation" />
        <ExposedProperties>
          <PropertyGroup label="Phong Surface">
            <Property name="PhongShininess" />
            <Property name="SpecularModel" />
            <Property name="PhongInterpolation" />
            <Property name="ClampColor" />
            <Property name="UseGlobalAmbient" />
            <Property name="GlobalAmbient" />
            <Property name="Reflectivity" />
            <Property name="ShaderSpecialization" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Phong Surface" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>

    <Extension name="UniformGridRepresentation">
      <Documentation>Adds the "Phong Surface" representation type.</Documentation>
      <RepresentationType subproxy="PhongSurfaceRepresentation" text="Phong Surface" />
      <SubProxy>
        <Proxy name="PhongSurfaceRepresentation" proxygroup="representations" proxyname="PhongSurfaceRepresentation" />
        <ShareProperties subproxy="SurfaceRepresentation" />
        <ExposedProperties>
          <PropertyGroup label="Phong Surface">
            <Property name="PhongShininess" />
            <Property name="SpecularModel" />
            <Property name="PhongInterpolation" />
            <Property name="ClampColor" />
            <Property name="UseGlobalAmbient" />
            <Property name="GlobalAmbient" />
            <Property name="Reflectivity" />
            <Property name="ShaderSpecialization" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Phong Surface" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>

    <Extension name="StructuredGridRepresentation">
      <Documentation>Adds the "Phong Surface" representation type.</Documentation>
      <RepresentationType subproxy="PhongSurfaceRepresentation" text="Phong Surface" />
      <SubProxy>
        <Proxy name="PhongSurfaceRepresentation" proxygroup="representations" proxyname="PhongSurfaceRepresentation" />
        <ShareProperties subproxy="SurfaceRepresentation" />
        <ExposedProperties>
          <PropertyGroup label="Phong Surface">
            <Property name="PhongShininess" />
            <Property name="SpecularModel" />
            <Property name="PhongInterpolation" />
            <Property name="ClampColor" />
            <Property name="UseGlobalAmbient" />
            <Property name="GlobalAmbient" />
            <Property name="Reflectivity" />
            <Property name="ShaderSpecialization" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Phong Surface" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
