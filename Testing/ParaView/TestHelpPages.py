"""The plugin's help pages, as the GUI's help engine gets them: the .qch
(paraview_help/LocalIllumination.qch) holds, under the namespace and virtual
folder pqHelpReaction::showProxyHelp looks in, a page for every proxy the
plugin's XML declares (every kind ParaView documents: SourceProxy, Proxy,
the writers), named <group>.<name>.html, listed in the table of contents,
titled with the proxy's label, and saying what the XML says: label and name,
brief help (long_help, else short_help), documentation, and for each
property its label, documentation and default (and, in the plugin's own
pages, its name). No other page.

  TestHelpPages.py --qch FILE --pages-from paraview|localillumination XML...
  TestHelpPages.py --same-as-qt5 HelpPages.py --qch FILE XML...

--pages-from says who made the .qch: ParaView under Qt 5 (5.11:
XML_DOCUMENTATION) or the plugin's Help/HelpPages.py under Qt 6 (5.13).
--same-as-qt5 (where ParaView made the .qch) runs HelpPages.py on the same XML
and checks that its pages say what ParaView's say, cell for cell.

Python's sqlite3 reads the .qch (li_help.py): no Qt, no ParaView.
"""

import argparse
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import li_help  # noqa: E402

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL: %s" % message)
    return condition


def expected_file(group, name, pages_from):
    """The file name of a proxy's page. ParaView's own documentation step
    (paraview_client_documentation, ParaView 5.11) escapes '_' as '_u' in the
    file names it writes (its CMake list escaping leaks into them), so a
    group such as localillumination_settings gets
    localillumination_usettings.<name>.html, which pqHelpReaction cannot
    find; the plugin's own pages use the name it asks for."""
    if pages_from == "paraview":
        group = group.replace("_", "_u")
    return "%s.%s.html" % (group, name)


def check_page(qch, path, proxy, pages_from):
    group, name, label, brief, documentation, properties = proxy
    text = qch.page(path)
    page = li_help.Page(text)
    where = "%s (%s.%s)" % (path, group, name)
    check(page.title == " ".join(label.split()), "%s: title %r, expected the label %r" % (where, page.title, label))
    check(page.heading == "%s (%s)" % (" ".join(label.split()), name),
          "%s: heading %r, expected 'label (name)'" % (where, page.heading))
    check(page.brief == li_help.normalized(brief), "%s: brief help %r, expected %r" % (where, page.brief, brief))
    check(page.description == li_help.normalized(documentation),
          "%s: documentation %r, expected %r" % (where, page.description[:80], li_help.normalized(documentation)[:80]))
    rows = page.rows[1:]  # after the header row
    check(len(page.rows) >= 1 and page.rows[0][:4] == ["Property", "Description", "Default(s)", "Restrictions"],
          "%s: no property table header" % where)
    if not check(len(rows) == len(properties), "%s: %d property rows, the XML has %d properties (%s)"
                 % (where, len(rows), len(properties), ", ".join(p[0] for p in properties))):
        return
    for row, shown_name, (prop_name, prop_label, prop_doc, defaults) in zip(rows, page.row_names[1:], properties):
        at = "%s: property %s" % (where, prop_name)
        if not check(len(row) >= 4, "%s: row %r has fewer than 4 cells" % (at, row)):
            continue
        check(row[0] == " ".join(prop_label.split()), "%s: label %r, expected %r" % (at, row[0], prop_label))
        if pages_from == "localillumination":
            check(shown_name == "(%s)" % prop_name, "%s: the row names %r, expected (%s)" % (at, shown_name, prop_name))
        check(row[1] == li_help.normalized(prop_doc), "%s: documentation %r, expected %r"
              % (at, row[1][:80], li_help.normalized(prop_doc)[:80]))
        check(row[2] == " ".join(defaults.split()), "%s: default %r, expected %r" % (at, row[2], defaults))


def check_qch(qch_path, pages_from, xmls):
    qch = li_help.QchFile(qch_path)
    namespace = li_help.NAMESPACE
    folder = li_help.folder_of(namespace)
    check(qch.namespaces() == [namespace], "namespaces %r, expected [%r]" % (qch.namespaces(), namespace))
    check(folder in qch.folders(), "virtual folders %r, expected %r (pqHelpReaction: QFileInfo(namespace).baseName())"
          % (qch.folders(), folder))
    files = qch.files()
    contents = qch.contents()
    refs = {ref for _, ref, _ in contents}
    check(any(depth == 0 and title == "LocalIllumination" for depth, _, title in contents),
          "no table of contents titled LocalIllumination: %r" % contents[:1])

    proxies = li_help.declared_proxies(xmls)
    check(len(proxies) > 0, "no proxies in %s" % xmls)
    expected = set()
    for proxy in proxies:
        group, name = proxy[0], proxy[1]
        page = expected_file(group, name, pages_from)
        path = "%s/%s" % (folder, page)
        expected.add(path)
        if not check(path in files, "no page %s for the proxy %s.%s" % (path, group, name)):
            continue
        check(page in refs, "%s is not in the table of contents" % page)
        check_page(qch, path, proxy, pages_from)
        if pages_from == "localillumination":
            url = li_help.help_url(namespace, group, name)
            check(url == "qthelp://%s/%s" % (namespace, path), "the ? button asks for %s, the page is %s" % (url, path))

    # The index pages: ParaView's category index of readers (and writers);
    # the plugin's own pages add index.html, the help window's home page.
    readers = [p for p in proxies if p[0] == "sources" and p[1] in reader_names(xmls)]
    extra = set()
    if readers:
        extra.add("%s/Readers.html" % folder)
        check("%s/Readers.html" % folder in files, "no Readers.html for %s" % [p[1] for p in readers])
    if pages_from == "localillumination":
        index = "%s/index.html" % folder
        extra.add(index)
        if check(index in files, "no index.html (the help window's home page)"):
            links = set(li_help.Page(qch.page(index)).links)
            for proxy in proxies:
                check("%s.%s.html" % (proxy[0], proxy[1]) in links, "index.html does not link %s.%s" % proxy[:2])
    unexpected = sorted(set(p for p in files if p.endswith(".html")) - expected - extra)
    check(not unexpected, "pages no proxy of the XML declares: %s" % unexpected)
    print("%s: %d proxy pages checked (%s)" % (qch_path, len(proxies), pages_from))


def reader_names(xmls):
    import xml.etree.ElementTree as ET
    names = set()
    for path in xmls:
        for group in ET.parse(path).getroot().findall("ProxyGroup"):
            for proxy in group:
                if proxy.find("Hints/ReaderFactory") is not None:
                    names.add(proxy.get("name"))
    return names


def check_same_as_qt5(generator, qch_path, xmls):
    """HelpPages.py's pages against ParaView's own (Qt 5), cell for cell
    (the property names, which only the plugin's pages show, apart)."""
    qch = li_help.QchFile(qch_path)
    folder = li_help.folder_of(li_help.NAMESPACE)
    with tempfile.TemporaryDirectory() as directory:
        subprocess.run([sys.executable, generator, "--output-dir", directory] + xmls, check=True)
        ours = sorted(f for f in os.listdir(directory) if f.endswith(".html"))
        theirs = {path.split("/", 1)[1]: path for path in qch.files() if path.startswith(folder + "/")
                  and path.endswith(".html")}
        # ParaView's '_u' file names (expected_file) are the same pages.
        theirs = {name.replace("_u", "_"): path for name, path in theirs.items()}
        check(sorted(theirs) == sorted(set(ours) - {"index.html"}),
              "HelpPages.py writes %s, ParaView %s" % (ours, sorted(theirs)))
        for name in sorted(set(ours) & set(theirs)):
            with open(os.path.join(directory, name), encoding="utf-8") as page:
                mine = li_help.Page(page.read())
            paraview = li_help.Page(qch.page(theirs[name]))
            for field in ("title", "heading", "brief", "description", "rows", "links"):
                check(getattr(mine, field) == getattr(paraview, field), "%s: %s differs from ParaView's:\n  %r\n  %r"
                      % (name, field, getattr(mine, field), getattr(paraview, field)))
        print("%d pages of HelpPages.py compared with ParaView's (Qt 5)" % len(set(ours) & set(theirs)))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--qch", required=True)
    parser.add_argument("--pages-from", choices=("paraview", "localillumination"))
    parser.add_argument("--same-as-qt5", metavar="HelpPages.py")
    parser.add_argument("xml", nargs="+")
    args = parser.parse_args()
    if args.same_as_qt5:
        check_same_as_qt5(args.same_as_qt5, args.qch, args.xml)
    else:
        check_qch(args.qch, args.pages_from, args.xml)
    if failures:
        print("%d failures" % len(failures))
        sys.exit(1)
    print("all checks passed")


if __name__ == "__main__":
    main()
