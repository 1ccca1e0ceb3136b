// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class pqLocalIlluminationHelpPages
 * @brief Registers the plugin's help pages with the GUI's help engine where
 * ParaView does not: under Qt 6 (ParaView 5.13).
 *
 * Under Qt 5, ParaView embeds the plugin's LocalIllumination.qch in the
 * plugin (vtkPVPlugin::GetBinaryResources) and pqPluginDocumentationBehavior
 * registers it when the help window opens. Under Qt 6 ParaView makes no .qch
 * (Qt 6 has no xmlpatterns), so Help/HelpPages.cmake makes it and embeds it
 * as LocalIllumination_qch(), and this auto-start interface
 * (paraview_plugin_add_auto_start) registers it when the plugin loads in the
 * GUI: namespace LocalIllumination.org, virtual folder LocalIllumination,
 * pages <group>.<name>.html, what pqHelpReaction::showProxyHelp asks for, so
 * that *Help* lists the pages and each proxy's `?` button shows its page.
 *
 * ParaView 5.13 creates its help engine read-only (Qt 6's default for
 * QHelpEngineCore::readOnly; later ParaViews call setReadOnly(false)), on a
 * collection file that does not exist yet, and such an engine registers no
 * documentation at all ("Cannot register namespace"). A read-only engine is
 * given a writable collection of its own (a temporary file), and keeps the
 * documentation it had.
 *
 * Failures are Qt warnings (the Output Messages window), starting with
 * "LocalIllumination help:".
 *
 * @sa pqHelpReaction, pqPluginDocumentationBehavior,
 * pqApplicationCore::helpEngine, pqAutoStartInterface
 */
#ifndef pqLocalIlluminationHelpPages_h
#define pqLocalIlluminationHelpPages_h

#include <memory>

class QTemporaryDir;

class pqLocalIlluminationHelpPages
{
public:
  pqLocalIlluminationHelpPages();
  ~pqLocalIlluminationHelpPages();
  pqLocalIlluminationHelpPages(const pqLocalIlluminationHelpPages&) = delete;
  pqLocalIlluminationHelpPages& operator=(const pqLocalIlluminationHelpPages&) = delete;

  /**
   * Writes the embedded .qch into a temporary directory and registers it
   * with pqApplicationCore's help engine (nothing when the namespace is
   * registered already), then sets the engine up again and reindexes its
   * full-text search, as pqPluginDocumentationBehavior does for a plugin's
   * documentation.
   */
  void startup();

  /**
   * Removes the temporary directory (the .qch, and the collection and search
   * index given to a read-only engine).
   */
  void shutdown();

private:
  std::unique_ptr<QTemporaryDir> Directory;
};

#endif
