"""Reading Qt help files for the tests of the plugin's help pages
(TestHelpPages.py, TestGuiSmoke.py): a compressed help file (.qch) and a help
collection (.qhc) are SQLite databases; Python's sqlite3 reads them, so the
tests need neither Qt nor ParaView. Also the tests' own reading of the
server-manager XML (what the pages must say) and of the pages' HTML.
"""

import html.parser
import os
import re
import sqlite3
import struct
import xml.etree.ElementTree as ET
import zlib

NAMESPACE = "LocalIllumination.org"


def folder_of(namespace):
    """The virtual folder pqHelpReaction::showProxyHelp looks in:
    QFileInfo(namespace).baseName(), the name up to its first dot."""
    return os.path.basename(namespace).split(".")[0]


def help_url(namespace, group, name):
    """The page pqHelpReaction::showProxyHelp(group, name) shows, the `?`
    button of the Properties panel."""
    return "qthelp://%s/%s/%s.%s.html" % (namespace, folder_of(namespace), group, name)


class QchFile:
    """A .qch's namespace, files (by folder/name) and table of contents."""

    def __init__(self, path):
        if not os.path.isfile(path):
            raise FileNotFoundError("no help file %s" % path)
        # Read-only, never creating a file.
        self.db = sqlite3.connect("file:%s?mode=ro" % path, uri=True)
        self.path = path

    def namespaces(self):
        return [name for (name,) in self.db.execute("SELECT Name FROM NamespaceTable")]

    def folders(self):
        return [name for (name,) in self.db.execute("SELECT Name FROM FolderTable")]

    def files(self):
        """{"folder/name": (title, file id)}."""
        rows = self.db.execute("SELECT FolderTable.Name, FileNameTable.Name, FileNameTable.Title, FileNameTable.FileId "
                               "FROM FileNameTable JOIN FolderTable ON FileNameTable.FolderId = FolderTable.Id")
        return {"%s/%s" % (folder, name): (title, file_id) for folder, name, title, file_id in rows}

    def data(self, file_id):
        """A file's bytes: stored as qCompress(), a 4-byte big-endian size
        and a zlib stream."""
        (blob,) = self.db.execute("SELECT Data FROM FileDataTable WHERE Id = ?", (file_id,)).fetchone()
        data = zlib.decompress(blob[4:])
        if len(data) != struct.unpack(">I", blob[:4])[0]:
            raise ValueError("%s: file %d: wrong size" % (self.path, file_id))
        return data

    def page(self, folder_and_name):
        files = self.files()
        if folder_and_name not in files:
            return None
        return self.data(files[folder_and_name][1]).decode("utf-8")

    def contents(self):
        """The table of contents, [(depth, ref, title)]: a QDataStream of
        (qint32 depth, QString ref, QString title) entries, QString being a
        quint32 byte length and UTF-16BE."""
        entries = []
        for (blob,) in self.db.execute("SELECT Data FROM ContentsTable"):
            offset = 0

            def string():
                nonlocal offset
                (length,) = struct.unpack_from(">I", blob, offset)
                offset += 4
                if length == 0xFFFFFFFF:
                    return ""
                text = blob[offset:offset + length].decode("utf-16-be")
                offset += length
                return text

            while offset < len(blob):
                (depth,) = struct.unpack_from(">i", blob, offset)
                offset += 4
                ref = string()
                title = string()
                entries.append((depth, ref, title))
        return entries


def registered_documentation(collection):
    """{namespace: .qch path} registered in a help engine's collection
    (.qhc): the engine's own record of registerDocumentation(). The paths
    are stored relative to the collection's directory where they can be."""
    db = sqlite3.connect("file:%s?mode=ro" % collection, uri=True)
    try:
        tables = {name for (name,) in db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
        if "NamespaceTable" not in tables:
            return {}
        return {name: os.path.normpath(os.path.join(os.path.dirname(collection), path))
                for name, path in db.execute("SELECT Name, FilePath FROM NamespaceTable")}
    finally:
        db.close()


def normalized(text):
    """Text as a reader sees it: whitespace collapsed, and the markup the
    generators rewrite (**bold**, *emphasis*, "- " items) taken away."""
    text = re.sub(r"\*\*([^*]+)\*\*", r"\1", text)
    text = re.sub(r"\*([^*]+)\*", r"\1", text)
    text = re.sub(r"\n-", "\n", text)
    return " ".join(text.split())


# The proxies ParaView's documentation stylesheet
# (paraview_servermanager_convert_xml.xsl) makes pages for, and their
# documented properties: the pages the `?` button and the Help window find.
PROXY_TAGS = ("CompoundSourceProxy", "SourceProxy", "Proxy", "PWriterProxy", "WriterProxy", "PSWriterProxy")
PROPERTY_TAGS = ("DoubleVectorProperty", "InputProperty", "IntVectorProperty", "StringVectorProperty",
                 "ProxyProperty", "IdTypeVectorProperty")


def declared_proxies(xml_files):
    """[(group, name, label, brief, documentation, [(name, label,
    documentation, defaults)])] of the plugin's XML files."""
    proxies = []
    for path in xml_files:
        for group in ET.parse(path).getroot().findall("ProxyGroup"):
            for proxy in group:
                if proxy.tag not in PROXY_TAGS:
                    continue
                doc = proxy.find("Documentation")
                brief = ""
                if doc is not None:
                    brief = doc.get("long_help", doc.get("short_help", ""))
                properties = []
                for prop in proxy:
                    if prop.tag in PROPERTY_TAGS:
                        prop_doc = prop.find("Documentation")
                        properties.append((prop.get("name"), prop.get("label", prop.get("name")),
                                           "".join(prop_doc.itertext()) if prop_doc is not None else "",
                                           prop.get("default_values", "")))
                proxies.append((group.get("name"), proxy.get("name"), proxy.get("label", proxy.get("name")), brief,
                                "".join(doc.itertext()) if doc is not None else "", properties))
    return proxies


class Page(html.parser.HTMLParser):
    """A proxy's help page as a reader sees it: title, heading, brief,
    description, and the property table's rows as lists of cell texts, each
    row's property name (the span.property_name) apart."""

    def __init__(self, text):
        super().__init__(convert_charrefs=True)
        self.title = self.heading = self.brief = self.description = ""
        self.rows = []  # [[cells...]]
        self.row_names = []  # the property name shown in each row, or ""
        self.links = []  # every href
        self._in_name = 0
        self._stack = []
        self.feed(text)
        self.close()
        self.title, self.heading = " ".join(self.title.split()), " ".join(self.heading.split())
        self.brief, self.description = " ".join(self.brief.split()), " ".join(self.description.split())
        self.rows = [[" ".join(cell.split()) for cell in row] for row in self.rows]
        self.row_names = [" ".join(name.split()) for name in self.row_names]

    # Tags that separate words where a browser shows them.
    BREAKS = ("br", "div", "h2", "hr", "li", "p", "table", "td", "th", "tr", "ul")

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag in self.BREAKS:
            self.handle_data(" ")
        if tag in ("br", "meta", "hr"):
            return
        self._stack.append((tag, attrs))
        if tag == "a" and "href" in attrs:
            self.links.append(attrs["href"])
        if tag == "tr":
            self.rows.append([])
            self.row_names.append("")
        elif tag in ("th", "td") and self.rows and self._open("table"):
            self.rows[-1].append("")
        elif tag == "span" and attrs.get("class") == "property_name":
            self._in_name += 1

    def handle_startendtag(self, tag, attrs):
        # <span/>, <br/>, <meta/>, <p/>: no text; <td/>: an empty cell.
        if tag in self.BREAKS:
            self.handle_data(" ")
        if tag in ("th", "td") and self.rows and self._open("table"):
            self.rows[-1].append("")

    def handle_endtag(self, tag):
        if tag in self.BREAKS:
            self.handle_data(" ")
        for index in range(len(self._stack) - 1, -1, -1):
            if self._stack[index][0] == tag:
                if tag == "span" and self._stack[index][1].get("class") == "property_name":
                    self._in_name -= 1
                del self._stack[index:]
                return

    def _open(self, tag):
        return any(t == tag for t, _ in self._stack)

    def handle_data(self, data):
        tags = [t for t, _ in self._stack]
        if "title" in tags:
            self.title += data
        elif "h2" in tags:
            self.heading += data
        elif "table" in tags and self.rows and self.rows[-1]:
            if self._in_name:
                self.row_names[-1] += data
            else:
                self.rows[-1][-1] += data
        elif "i" in tags:
            self.brief += data
        elif any(t == "div" and a.get("class") == "description" for t, a in self._stack):
            self.description += data


def check_registered_in_gui(check, directory, since, group, name, label):
    """In the GUI, after LoadPlugin: the help engine (pqApplicationCore::
    helpEngine) has the plugin's documentation registered. Its own record
    of that is its collection, a .qhc under the process's temporary
    directory (ParaView's, or the writable one the plugin gives a read-only
    engine: pqLocalIlluminationHelpPages): one written since `since`
    registers LocalIllumination.org, the registered .qch exists, and it has
    the page the `?` button of the proxy group/name asks for, titled with
    its label, and index.html, the help window's home page."""
    import glob
    collections = [path for path in glob.glob(os.path.join(directory, "**", "*.qhc"), recursive=True)
                   if os.path.getmtime(path) >= since]
    registered = {}
    for collection in collections:
        registered.update(registered_documentation(collection))
    qch_path = registered.get(NAMESPACE)
    if not check(qch_path is not None and os.path.isfile(qch_path),
                 "the GUI's help engine registered %s (collections written since LoadPlugin: %s, registering %s)"
                 % (NAMESPACE, collections, registered)):
        return
    qch = QchFile(qch_path)
    url = help_url(NAMESPACE, group, name)
    path = url[len("qthelp://%s/" % NAMESPACE):]
    text = qch.page(path)
    check(text is not None and Page(text).title == label,
          "the help engine's %s has %s, the page the ? button of %s.%s shows, titled %r"
          % (os.path.basename(qch_path), url, group, name, label))
    check(qch.page("%s/index.html" % folder_of(NAMESPACE)) is not None,
          "the help engine's %s has index.html, the help window's home page" % os.path.basename(qch_path))
    print("help engine: %s registered (%s), %s found" % (NAMESPACE, qch_path, url))
