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
      <DoubleVectorProperty command="SetSpecularColor" default_values="1 1 1" name="SpecularColor"
        si_class="vtkSILightSpecularColorProperty"
        label="Specular Color" number_of_elements="3">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>Ls. Default: white.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetAttenuationValues" default_values="1 0 0" name="AttenuationValues"
        label="Attenuation" number_of_elements="3">
        <DoubleRangeDomain name="range" min="0 0 0" />
        <Documentation>1/(a + b q + c q^2) for positional lights. Default: (1, 0, 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetExponent" default_values="1" name="Exponent"
        label="Spot Exponent" number_of_elements="1">
        <DoubleRangeDomain name="range" min="0" max="128" />
        <Documentation>cos^e inside a spot's cone (vtkLight clamps to [0, 128]). Default: 1.</Documentation>
      </DoubleVectorProperty>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
