// SPDX-License-Identifier: BSD-3-Clause
#include "LocalIlluminationPythonImport.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPythonInterpreter.h"
#include "vtkSmartPointer.h"

#include <dlfcn.h>

#include <string>

#ifndef LOCALILLUMINATION_PYTHON_RELATIVE_DIR
#error "LOCALILLUMINATION_PYTHON_RELATIVE_DIR: site-packages relative to the plugin's directory"
#endif

namespace
{

/// The directory of the plugin's shared library.
std::string PluginDirectory()
{
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&LocalIlluminationImportPython), &info) == 0 ||
    info.dli_fname == nullptr)
  {
    return std::string();
  }
  const std::string path = info.dli_fname;
  const std::string::size_type slash = path.rfind('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

/// A Python string literal of `text` (backslashes and quotes escaped).
std::string PythonString(const std::string& text)
{
  std::string quoted = "'";
  for (const char c : text)
  {
    if (c == '\\' || c == '\'')
    {
      quoted += '\\';
    }
    quoted += c;
  }
  return quoted + "'";
}

void RunImport()
{
  const std::string directory = PluginDirectory();
  if (directory.empty())
  {
    return;
  }
  // A function, deleted after the call: __main__ keeps no names.
  const std::string script = "def _localillumination_import(plugin_dir, relative):\n"
                             "    import os, sys\n"
                             "    path = os.path.normpath(os.path.join(plugin_dir, relative))\n"
                             "    if os.path.isfile(os.path.join(path, 'localillumination', "
                             "'__init__.py')) and path not in sys.path:\n"
                             "        sys.path.append(path)\n"
                             "    try:\n"
                             "        import localillumination\n"
                             "    except ImportError as error:\n"
                             "        sys.stderr.write('LocalIllumination plugin: the Python "
                             "package localillumination was not imported (%s)\\n' % error)\n"
                             "_localillumination_import(" +
    PythonString(directory) + ", " + PythonString(LOCALILLUMINATION_PYTHON_RELATIVE_DIR) +
    ")\n"
    "del _localillumination_import\n";
  vtkPythonInterpreter::RunSimpleString(script.c_str());
}

void OnPythonStart(vtkObject*, unsigned long, void*, void*)
{
  RunImport();
}

} // namespace

void LocalIlluminationImportPython()
{
  if (vtkPythonInterpreter::IsInitialized())
  {
    RunImport();
    return;
  }
  // vtkPythonInterpreter tells its instances when Python starts (EnterEvent);
  // this one lives as long as the plugin.
  static vtkSmartPointer<vtkPythonInterpreter> interpreter;
  static vtkNew<vtkCallbackCommand> callback;
  if (!interpreter)
  {
    interpreter = vtkSmartPointer<vtkPythonInterpreter>::New();
    callback->SetCallback(&OnPythonStart);
    interpreter->AddObserver(vtkCommand::EnterEvent, callback);
  }
}
