<ServerManagerConfiguration>
  <!-- Extends ParaView's Light proxy (Light Inspector, AddLight in Python)
       with the fields of the lecture's model that VTK's own lighting ignores. -->
  <ProxyGroup name="additional_lights">
    <Extension name="Light">
      <DoubleVectorProperty command="SetAmbientColor" default_values="0 0 0" name="AmbientColor"
        label="Ambient Color" number_of_elements="3">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>La. Default: black.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SeparateSpecularColor" label="Separate Specular Color"
        si_class="vtkSILightSeparateSpecularColorProperty"
        default_values="0" number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Off: the highlights take the light's colour (Diffuse Color), as in VTK and
          ParaView's Surface. On: they take Specular Color, and a later Diffuse Color change keeps it.
          Setting Specular Color to a new value turns it on. Default: off.</Documentation>
      </IntVectorProperty>
      <LightSpecularColorProperty default_values="1 1 1" name="SpecularColor"
        si_class="vtkSILightSpecularColorProperty" panel_widget="color_selector"
        label="Specular Color" number_of_elements="3">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>Ls, used when Separate Specular Color is on. While it is off this follows
          Diffuse Color (the colour the highlights then take), so setting any other colour, white
          included, is a change and turns it on. Default: white (the default Diffuse Color).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="SeparateSpecularColor" value="1" />
        </Hints>
      </LightSpecularColorProperty>
      <DoubleVectorProperty command="SetAttenuationValues" default_values="1 0 0" name="AttenuationValues"
        label="Attenuation" number_of_elements="3">
        <Documentation>1/(a + b q + c q^2) for positional lights: a, b, c finite, non-negative and
          not all zero (checked where the light is used, with an error naming the light). Default: (1, 0, 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetExponent" default_values="1" name="Exponent"
        label="Spot Exponent" number_of_elements="1">
        <DoubleRangeDomain name="range" min="0" max="128" />
        <Documentation>cos^e inside a spot's cone (vtkLight clamps to [0, 128]). Default: 1.</Documentation>
      </DoubleVectorProperty>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
