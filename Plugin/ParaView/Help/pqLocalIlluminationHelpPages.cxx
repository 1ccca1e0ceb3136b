// SPDX-License-Identifier: BSD-3-Clause
#include "pqLocalIlluminationHelpPages.h"

#include "LocalIllumination_qch.h" // LocalIllumination_qch(): the .qch, base64 (HelpPages.cmake)

#include "pqApplicationCore.h"

#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QHelpEngine>
#include <QHelpSearchEngine>
#include <QStringList>
#include <QTemporaryDir>
#include <QtDebug>

namespace
{
const QString HelpNamespace = QStringLiteral("LocalIllumination.org");

// The embedded LocalIllumination.qch.
QByteArray EmbeddedQch()
{
  const std::unique_ptr<char[]> base64(LocalIllumination_qch());
  auto decoded = QByteArray::fromBase64Encoding(
    QByteArray(base64.get()), QByteArray::AbortOnBase64DecodingErrors);
  return decoded ? *decoded : QByteArray();
}

// A writable engine on a collection of its own in `directory` for an engine
// that is read-only, re-registering the documentation it had. False, with a
// warning, when that fails.
bool MakeWritable(QHelpEngine* engine, const QTemporaryDir& directory)
{
  if (!engine->isReadOnly())
  {
    return true;
  }
  QStringList registered;
  for (const QString& name : engine->registeredDocumentations())
  {
    registered << engine->documentationFileName(name);
  }
  const QString collection = directory.filePath(QStringLiteral("LocalIllumination.qhc"));
  engine->setReadOnly(false);
  engine->setCollectionFile(collection);
  if (!engine->setupData())
  {
    qWarning().noquote() << "LocalIllumination help: the help engine is read-only, and a writable "
                            "collection"
                         << collection << "could not be set up:" << engine->error();
    return false;
  }
  for (const QString& file : registered)
  {
    if (!engine->registerDocumentation(file))
    {
      qWarning().noquote() << "LocalIllumination help: could not register" << file
                           << "again in the writable collection:" << engine->error();
    }
  }
  return true;
}
}

//------------------------------------------------------------------------------
pqLocalIlluminationHelpPages::pqLocalIlluminationHelpPages() = default;

//------------------------------------------------------------------------------
pqLocalIlluminationHelpPages::~pqLocalIlluminationHelpPages() = default;

//------------------------------------------------------------------------------
void pqLocalIlluminationHelpPages::startup()
{
  pqApplicationCore* core = pqApplicationCore::instance();
  QHelpEngine* engine = core ? core->helpEngine() : nullptr;
  if (!engine)
  {
    qWarning().noquote() << "LocalIllumination help: this ParaView has no help engine (built "
                            "without Qt Help); the plugin's help pages are not registered";
    return;
  }
  if (engine->registeredDocumentations().contains(HelpNamespace))
  {
    return;
  }
  this->Directory =
    std::make_unique<QTemporaryDir>(QDir::tempPath() + "/LocalIllumination-help-XXXXXX");
  if (!this->Directory->isValid())
  {
    qWarning().noquote() << "LocalIllumination help: no temporary directory for the help pages:"
                         << this->Directory->errorString();
    this->Directory.reset();
    return;
  }
  if (!MakeWritable(engine, *this->Directory))
  {
    return;
  }

  const QByteArray qch = EmbeddedQch();
  const QString fileName = this->Directory->filePath(QStringLiteral("LocalIllumination.qch"));
  QFile file(fileName);
  if (qch.isEmpty() || !file.open(QIODevice::WriteOnly) || file.write(qch) != qch.size() ||
    !file.flush())
  {
    qWarning().noquote() << "LocalIllumination help: could not write the help pages to" << fileName
                         << (qch.isEmpty() ? "(no embedded .qch)" : file.errorString());
    return;
  }
  file.close();
  if (!engine->registerDocumentation(fileName))
  {
    qWarning().noquote() << "LocalIllumination help: the help engine did not register" << fileName
                         << ":" << engine->error();
    return;
  }
  // What pqPluginDocumentationBehavior::refreshHelpEngine does after
  // registering a plugin's documentation: the contents (and a help window
  // already open) list the pages, and the full-text search finds them.
  engine->setupData();
  engine->searchEngine()->reindexDocumentation();
}

//------------------------------------------------------------------------------
void pqLocalIlluminationHelpPages::shutdown()
{
  this->Directory.reset();
}
