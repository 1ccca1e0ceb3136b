# paraview --script=TestGuiSmoke.py --exit: the GUI loads the plugin (under
# Qt 6 its help pages are then registered with the GUI's help engine: li_help),
# applies Surface Normals to a sphere, shows it as a "Phong Surface" lit by a
# spot light added through the Light Inspector's proxy (the view's
# AdditionalLights, as AddLight and the inspector's "Add Light" do), saves a
# screenshot and compares it with Data/Baselines/ParaView_GuiSmoke.png; a 5%
# tint and flipped normals fail that comparison; then
# Data/Environments/city.exr becomes the view's environment through the
# plugin's route (localillumination.UseEnvironment, an OpenImageIOTexture)
# and its skybox is checked against the EXR's texels. The GUI ignores an
# exception that escapes a --script (and exits 0), so everything but the
# first lines runs under one guard. The test passes only when the last line
# printed is "all checks passed" (CTest's PASS_REGULAR_EXPRESSION); a failed
# check or an exception prints something else and exits 1 (os._exit, through
# li_testing.finish).
import os
import sys
import time
import traceback

# The GUI sends print() to its Python shell; CTest's log wants the terminal.
sys.stdout, sys.stderr = sys.__stdout__, sys.__stderr__
try:  # the GUI runs the script without __file__
    sys.path.insert(0, os.path.join(os.environ["LOCALILLUMINATION_SOURCE_DIR"], "Testing", "ParaView"))
    import li_testing  # noqa: E402
    from li_testing import check, finish  # noqa: E402
    from paraview.simple import *  # noqa: E402,F401,F403

    loaded = time.time()
    LoadPlugin(os.environ["LOCALILLUMINATION_PLUGIN"], remote=False, ns=globals())
    check("WeightedSurfaceNormals" in globals(), "the plugin's Weighted Surface Normals filter is defined after LoadPlugin")
    os.makedirs(li_testing.OUTPUT_DIR, exist_ok=True)

    sphere = Sphere(ThetaResolution=96, PhiResolution=48)
    normals = WeightedSurfaceNormals(Input=sphere)
    normals.Splitting = 0
    normals.UpdatePipeline()
    check(normals.GetDataInformation().GetNumberOfPoints() == 96 * 46 + 2,
          "Surface Normals keeps the sphere's %d points" % (96 * 46 + 2))

    # The plugin's help pages in the GUI's help engine. Under Qt 6 the
    # plugin registers them when it loads (Plugin/ParaView/Help); ParaView
    # 5.11 (Qt 5) registers its own .qch of them when the help window first
    # opens (pqPluginDocumentationBehavior), which a script cannot do, and
    # ParaView.HelpPages checks that .qch.
    import li_help  # noqa: E402
    if os.environ.get("LOCALILLUMINATION_HELP_PAGES_FROM") == "localillumination":
        li_help.check_registered_in_gui(check, os.environ["TMPDIR"], loaded, normals.GetXMLGroup(),
                                        normals.GetXMLName(), normals.GetXMLLabel())
    else:
        print("help engine: ParaView (Qt 5) registers the plugin's help pages when Help opens; not checked here")

    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [300, 300]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.1, 0.1, 0.15]
    view.UseLight = 0
    view.CameraPosition = [0.0, 0.0, 3.0]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraViewAngle = 30.0

    spot = AddLight(view=view)
    spot.Coords = "Scene"
    spot.Type = "Positional"
    spot.Position = [1.0, 1.0, 2.0]
    spot.FocalPoint = [0.0, 0.0, 0.0]
    spot.ConeAngle = 7.0
    spot.SpotExponent = 2.0
    spot.DiffuseColor = [1.0, 0.9, 0.7]
    spot.SeparateSpecularColor = 1  # white, the default Specular Color, instead of the light's colour
    spot.SpecularColor = [1.0, 1.0, 1.0]
    spot.AmbientColor = [0.15, 0.15, 0.2]
    spot.Attenuation = [1.0, 0.05, 0.0]
    check(len(view.AdditionalLights) == 1 and view.AdditionalLights[0] == spot,
          "the spot light is the view's one AdditionalLights proxy (what the Light Inspector lists)")

    display = Show(normals, view)
    display.ColorArrayName = ["POINTS", ""]
    display.Representation = "Phong Surface"
    display.DiffuseColor = [0.3, 0.6, 0.9]
    display.AmbientColor = [0.3, 0.6, 0.9]
    display.Ambient = 1.0
    display.Specular = 0.6
    display.PhongShininess = 60.0
    display.UseGlobalAmbient = 1  # off, G is the renderer's ambient: (1, 1, 1) here, not black
    display.GlobalAmbient = [0.05, 0.05, 0.05]
    check(display.Representation == "Phong Surface", "the display's representation is Phong Surface")

    li_testing.compare_with_baseline(li_testing.screenshot(view, "ParaView_GuiSmoke.actual"), "ParaView_GuiSmoke")
    li_testing.check_wrong_renders_fail("ParaView_GuiSmoke", view, normals, display)

    # The plugin's environment route in the GUI: city.exr (OpenImageIO) as the
    # view's skybox and environment, through localillumination.UseEnvironment;
    # the sphere hidden, the skybox checked against the EXR's texels
    # (li_environment.check_skybox), the texture offered by the GUI's texture
    # lists (registered with the session's textures).
    import li_environment  # noqa: E402
    import localillumination  # noqa: E402
    from paraview import servermanager  # noqa: E402

    city_path = os.path.join(li_testing.SOURCE_DIR, "Data", "Environments", "city.exr")
    city = OpenDataFile(city_path)
    check(city is not None and city.GetXMLName() == "OpenImageIOReader", "the GUI opens city.exr with the OpenImageIO reader")
    texels = li_environment.image_array(servermanager.Fetch(city))
    environment = localillumination.UseEnvironment(city_path, view)
    check(servermanager.ProxyManager().GetProxyName("textures", environment) != "",
          "the environment texture is registered with the session's textures")
    Hide(normals, view)
    li_environment.look(view, [1.0, 0.0, 0.0])
    li_environment.check_skybox(view, texels, "ParaView_GuiSmoke.environment", view.Background)
    check(view.GetClientSideObject().GetRenderer().GetEnvironmentTexture() == environment.GetClientSideObject(),
          "the renderer's environment texture is the EXR's")
except BaseException as error:  # SystemExit and KeyboardInterrupt too: nothing may end the script early
    traceback.print_exc()
    print("FAIL: %s: %s" % (type(error).__name__, error))
    sys.stdout.flush()
    os._exit(1)
finish()
