<?xml version="1.0" encoding="UTF-8"?>
<!-- Images through OpenImageIO: a reader (File > Open, OpenDataFile) and a
     texture for a view's Background Texture / environment. ParaView 5.11's
     own ImageTexture reads through vtkNetworkImageSource, whose reader list
     is fixed (bmp, jpg, png, ppm, tif, hdr); OpenImageIOTexture is the same
     arrangement (a vtkTexture whose input is a "Source" subproxy, bound by
     ParaView's vtkSIImageTextureProxy) with the OpenImageIO reader in the
     source, vtkOpenImageIONetworkSource (vtkNetworkImageSource's reading on
     the client and sending to the render server). -->
<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <!-- ================================================================ -->
    <SourceProxy class="vtkOpenImageIOReader" name="OpenImageIOReader" label="OpenImageIO Image Reader">
      <Documentation
        short_help="Reads an image through OpenImageIO (OpenEXR, Radiance HDR, DPX, Targa, ...)."
        long_help="Reads an image file through OpenImageIO as image data: the file's channels, 8-bit files as unsigned char, everything else as float.">
        Reads one image file through OpenImageIO as image data of the
        file's width x height (x depth), origin 0, spacing 1, with one point
        array ImageScalars holding the file's channels in its order (the
        components named after the channels: R, G, B, A, ...). 8-bit files
        give unsigned char values unchanged (an sRGB image stays
        sRGB-encoded); every other pixel type gives float: float and half
        as stored (linear radiance in OpenEXR and HDR), 16- and 32-bit
        integers normalized to [0, 1]. Alpha is read as stored, not
        premultiplied. Row 0 is the image's bottom row (VTK's convention).
        Of several subimages or MIP levels, the first subimage at its finest
        level is read. A missing or unreadable file is an error naming the
        file and carrying OpenImageIO's message, and gives no output.
        The extensions claimed are those of formats ParaView 5.11 has no
        reader for (OpenEXR, DPX, Targa, PSD, SGI, IFF, DDS, WebP, HEIF,
        JPEG 2000, FITS, ...). Radiance .hdr, PNG, JPEG, TIFF, BMP and PNM
        stay with ParaView's readers (claiming them would make File > Open
        ask which reader to use every time); this reader reads them too:
        choose it in File > Open's reader list, or
        OpenImageIOImageReader(FileName=...) in Python.
      </Documentation>
      <StringVectorProperty command="SetFileName" name="FileName" number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The image file. Default: none.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory
          extensions="exr sxr mxr rgbe dpx cin tga tpic psd pdd psb sgi rgb rgba bw int inta iff rla dds webp heic heif avif jp2 j2k j2c ico fits"
          file_description="OpenImageIO images (OpenEXR, DPX, Targa, ...)" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="localillumination_texture_sources">
    <!-- The image of an OpenImageIOTexture, as ImageTexture's
         NetworkImageSource: read on the client, sent to the render server
         (UpdateImage, after each push); not a pipeline source. -->
    <SourceProxy class="vtkOpenImageIONetworkSource" name="OpenImageIOTextureSource"
                 post_push="UpdateImage" processes="client|renderserver">
      <StringVectorProperty command="SetFileName" name="FileName" number_of_elements="1">
        <FileListDomain name="files" />
        <Documentation>The image file of the texture, read where the client runs.</Documentation>
      </StringVectorProperty>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="textures">
    <!-- ================================================================ -->
    <Proxy class="vtkTexture" name="OpenImageIOTexture" label="OpenImageIO Texture"
           si_class="vtkSIImageTextureProxy" processes="client|renderserver|dataserver">
      <Documentation
        short_help="A texture read through OpenImageIO (an OpenEXR or HDR environment for the view's skybox)."
        long_help="A vtkTexture whose image is read through OpenImageIO, for a view's Background Texture (Skybox, environment lighting) or a display's texture.">
        A texture whose image is read by the OpenImageIO Image Reader (the
        same data: float for OpenEXR and HDR, unsigned char for 8-bit
        files). ParaView's own textures (Load ... in a texture list, or
        CreateTexture in Python) cannot read OpenEXR. Create one in Python
        with localillumination.CreateEnvironmentTexture(filename) (or
        localillumination.UseEnvironment(filename, view), which also sets
        the view's Background to Skybox); it is registered with the
        session's textures, so the Background Texture list of every render
        view then offers it. The render view declares float textures linear
        and 8-bit ones sRGB when they are its skybox or environment.
      </Documentation>
      <SubProxy>
        <Proxy name="Source" proxygroup="localillumination_texture_sources" proxyname="OpenImageIOTextureSource" />
        <ExposedProperties>
          <Property name="FileName" />
        </ExposedProperties>
      </SubProxy>
      <IntVectorProperty command="SetRestrictPowerOf2ImageSmaller" default_values="0" name="RestrictPowerOf2ImageSmaller" number_of_elements="1" animateable="0">
        <BooleanDomain name="bool" />
        <Documentation>Shrink an image whose sides are not powers of 2 to the next smaller ones. Default: off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetColorMode" default_values="2" name="ColorMode" number_of_elements="1" animateable="0">
        <EnumerationDomain name="enum">
          <Entry text="Default" value="0" />
          <Entry text="Map Scalars" value="1" />
          <Entry text="Direct Scalars" value="2" />
        </EnumerationDomain>
        <Documentation>How scalars become texels, as ParaView's ImageTexture: Direct Scalars uses the values as colours (float values unchanged). Default: Direct Scalars.</Documentation>
      </IntVectorProperty>
    </Proxy>
  </ProxyGroup>
</ServerManagerConfiguration>
