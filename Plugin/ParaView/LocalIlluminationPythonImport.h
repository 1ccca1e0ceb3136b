// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LocalIlluminationPythonImport.h
 * @brief The plugin's initializer (paraview_add_plugin INITIALIZERS): imports
 * the Python package `localillumination` when the plugin loads in a process
 * with Python.
 */
#ifndef LocalIlluminationPythonImport_h
#define LocalIlluminationPythonImport_h

/**
 * Adds the directory holding the package `localillumination` (the build or
 * install tree's site-packages, found relative to the plugin's library) to
 * sys.path and imports the package, which imports the wrapped modules and so
 * registers vtkSurfaceNormals, vtkPhongMapper and the rest with VTK's Python
 * layer. Without that, a proxy's GetClientSideObject() would be an object of
 * the nearest wrapped base class (vtkPassInputTypeAlgorithm), and would stay
 * so. When Python is not running yet (the GUI starts it on first use), the
 * import runs when it starts. A failed import prints one warning.
 */
void LocalIlluminationImportPython();

#endif
