"""Python helpers of the LocalIllumination plugin, importable after LoadPlugin:

    import localillumination
    localillumination.UseViewLighting(reflection, view)
    localillumination.UseEnvironment("city.exr", view)

UseViewLighting gives a Reflection Vectors or Phong Shading (CPU) filter the
lights and the camera of a render view: its additional lights (the Light
Inspector's), and its camera as the eye (position, focal point, view up), so
the filter sees what the Phong Surface in that view renders. Call it again
after the camera or the lights change: a filter, unlike a representation, is
not told when the view moves.

UseEnvironment makes an image (an OpenEXR or any file OpenImageIO reads)
the view's environment: its skybox background and the renderer's environment
texture, through the plugin's OpenImageIOTexture (CreateEnvironmentTexture
makes one). ParaView's own CreateTexture cannot read OpenEXR."""


def UseViewLighting(proxy, view=None):
    """Sets proxy.Lights and the eye frame from `view` (default: the active view)."""
    from paraview import simple

    view = view or simple.GetActiveView()
    if view is None:
        raise ValueError("UseViewLighting: no view given and no active view")
    proxy.Lights = list(view.AdditionalLights)
    proxy.EyePosition = list(view.CameraPosition)
    proxy.EyeFocalPoint = list(view.CameraFocalPoint)
    proxy.EyeViewUp = list(view.CameraViewUp)
    return proxy


def CreateEnvironmentTexture(filename):
    """An OpenImageIOTexture of filename (any image OpenImageIO reads: OpenEXR,
    Radiance HDR, TIFF, PNG, ...), registered with the session's textures
    under the file's name without extension ("city", then "city1", ...), as
    the GUI's "Load ..." registers ParaView's own, so the GUI's texture lists
    (the view's Background Texture, a display's Texture) offer it. Raises ValueError
    when filename is not a file; an unreadable file is an error of the
    reader when the texture is first drawn. The file is read on the client
    and the image sent to a separate render server, as ParaView's own
    textures are."""
    import os
    from paraview import servermanager

    if not filename or not os.path.isfile(filename):
        raise ValueError("CreateEnvironmentTexture: no such file: %r" % (filename,))
    manager = servermanager.ProxyManager()
    texture = manager.NewProxy("textures", "OpenImageIOTexture")
    # Named after the file, as the GUI's "Load ..." names ParaView's own textures.
    stem = os.path.splitext(os.path.basename(filename))[0]
    manager.RegisterProxy("textures", manager.SMProxyManager.GetUniqueProxyName("textures", stem, False), texture)
    texture.GetProperty("FileName").SetElement(0, os.path.abspath(filename))
    texture.UpdateVTKObjects()
    return servermanager._getPyProxy(texture)


def UseEnvironment(environment, view=None):
    """Makes environment (a file name, or a texture proxy such as
    CreateEnvironmentTexture's) the render view's environment: its Background
    becomes 'Skybox' showing the image (equirectangular: the centre column
    along Environment East, the top row along Environment North), which
    vtkPVRenderView also sets as the renderer's environment texture.
    UseColorPaletteForBackground is turned off (the palette would override
    the background). Returns the texture. `view` defaults to the active
    view. A file name that is not a file raises ValueError and leaves the
    view unchanged."""
    from paraview import simple

    view = view or simple.GetActiveView()
    if view is None:
        raise ValueError("UseEnvironment: no view given and no active view")
    texture = CreateEnvironmentTexture(environment) if isinstance(environment, str) else environment
    view.UseColorPaletteForBackground = 0
    view.BackgroundColorMode = "Skybox"
    view.BackgroundTexture = texture
    return texture
