"""Python helpers of the LocalIllumination plugin, importable after LoadPlugin:

    import localillumination
    localillumination.UseViewLighting(reflection, view)

UseViewLighting gives a Reflection Vectors or Phong Shading (CPU) filter the
lights and the camera of a render view: its additional lights (the Light
Inspector's), and its camera as the eye (position, focal point, view up), so
the filter sees what the Phong Surface in that view renders. Call it again
after the camera or the lights change: a filter, unlike a representation, is
not told when the view moves."""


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
