<ServerManagerConfiguration>
  <!-- ParaView 5.11 only (Plugin/ParaView/CMakeLists.txt): the name the
       filter had before ParaView 5.13 shipped a filters/SurfaceNormals, so
       that 5.11 scripts and state files that call SurfaceNormals keep working.
       Hidden from the menus; the filter is Weighted Surface Normals. On
       ParaView 5.13 and later SurfaceNormals is ParaView's own filter. -->
  <ProxyGroup name="filters">
    <SourceProxy class="vtkSurfaceNormals" name="SurfaceNormals" label="Surface Normals"
      base_proxygroup="filters" base_proxyname="WeightedSurfaceNormals">
      <Documentation short_help="Deprecated name of Weighted Surface Normals (ParaView 5.11 only).">
        The name Weighted Surface Normals had before ParaView 5.13; kept on
        ParaView 5.11 for scripts and state files. Use Weighted Surface Normals.
      </Documentation>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
