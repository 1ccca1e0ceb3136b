#!/usr/bin/env python3
"""HelpPages.py: the plugin's help pages, one HTML page per proxy, from its
server-manager XML, for ParaViews whose Qt has no xmlpatterns (Qt 6).

ParaView 5.11 (Qt 5) makes these pages itself (paraview_client_documentation:
its XSL stylesheets paraview_servermanager_convert_xml.xsl and
paraview_servermanager_convert_html.xsl run by Qt 5's xmlpatterns, then the
reStructuredText-like markup rewritten by ParaViewClient.cmake). ParaView
skips them under Qt 6, which has no xmlpatterns. This script is the same
transformation in plain Python, rule for rule, so that the pages say the same
under both:

  - a page for each CompoundSourceProxy, SourceProxy, Proxy, PWriterProxy,
    WriterProxy and PSWriterProxy of a ProxyGroup, named <group>.<name>.html,
    the name pqHelpReaction::showProxyHelp asks for (the `?` button);
  - on it the proxy's label and name, its brief help (long_help, else
    short_help), its documentation text, and a row for each
    DoubleVector/IntVector/IdTypeVector/StringVector/Input/ProxyProperty:
    label, documentation, default_values and what the XSL says of its
    domains (boolean, enumeration, data types, proxy list, ...);
  - Readers.html (and Writers.html) indexing the proxies with a
    ReaderFactory (WriterFactory) hint, as ParaView's category index.

Two additions: a property's row names the property too (the name Python
uses) beside its label, and index.html lists every page: the help window
opens a documentation's index.html as its home page (pqHelpWindow::
showHomePage), and under ParaView 5.13 the plugin's documentation is the
only one registered.

Usage: HelpPages.py --output-dir DIR [--stamp FILE] [--name NAME] XML...
Every *.html in DIR that this run did not write is removed, so that a proxy
taken out of the XML leaves no page behind. Standard library only: it runs
wherever CMake finds a Python 3, with or without VTK.
"""

import argparse
import html
import os
import re
import sys
import xml.etree.ElementTree as ET

# The elements ParaView's XSL documents, in its order.
PROXY_TAGS = ("CompoundSourceProxy", "SourceProxy", "Proxy", "PWriterProxy", "WriterProxy", "PSWriterProxy")
PROPERTY_TAGS = ("DoubleVectorProperty", "InputProperty", "IntVectorProperty", "StringVectorProperty",
                 "ProxyProperty", "IdTypeVectorProperty")
# WriteDomain's order.
DOMAIN_TAGS = ("ArrayListDomain", "ArrayRangeDomain", "ArraySelectionDomain", "BooleanDomain", "BoundsDomain",
               "DataTypeDomain", "DoubleRangeDomain", "IntRangeDomain", "EnumerationDomain", "ExtentDomain",
               "FieldDataDomain", "FileListDomain", "FixedTypeDomain", "InputArrayDomain", "ProxyGroupDomain",
               "ProxyListDomain", "StringListDomain")


def page_name(group, name):
    """The file pqHelpReaction::showProxyHelp(group, name) looks up."""
    return "%s.%s.html" % (group, name)


def text_of(element):
    """An element's string value (XPath's): all its text, markup removed."""
    return "".join(element.itertext())


def documentation(element):
    """(brief, long) of an element's first Documentation, as the XSL's
    Documentation template: brief is long_help, else short_help."""
    doc = element.find("Documentation")
    if doc is None:
        return "", ""
    brief = doc.get("long_help")
    if brief is None:
        brief = doc.get("short_help", "")
    return brief, text_of(doc)


def domain(element):
    """(text, items) the XSL writes for one domain, or None where it writes
    nothing inside a <domain> (range domains, ProxyGroupDomain, other
    ArrayListDomains), which the HTML then leaves out."""
    tag = element.tag
    attribute = element.get
    if tag == "ArrayListDomain":
        kind = attribute("attribute_type")
        if kind == "Scalars":
            return "An array of scalars is required.", []
        if kind == "Vectors":
            return "An array of vectors is required.", []
        return None
    if tag == "ArrayRangeDomain":
        return "The value must lie within the range of the selected data array.", []
    if tag == "ArraySelectionDomain":
        return "The list of array names is provided by the reader.", []
    if tag == "BooleanDomain":
        return "Accepts boolean values (0 or 1).", []
    if tag == "BoundsDomain":
        mode = attribute("mode")
        if mode == "normal":
            text = "The value must lie within the bounding box of the dataset."
            if attribute("default_mode") is not None:
                text += " It will default to the %s in each dimension." % attribute("default_mode")
            return text, []
        if mode == "magnitude":
            return ("Determine the length of the dataset's diagonal. The value must lie within "
                    "-diagonal length to +diagonal length."), []
        if mode == "scaled_extent":
            return ("The value must be less than the largest dimension of the dataset multiplied by a "
                    "scale factor of %s." % attribute("scale_factor", "")), []
        return None
    if tag == "DataTypeDomain":
        return "Accepts input of following types:", [d.get("value", "") for d in element.findall("DataType")]
    if tag == "EnumerationDomain":
        return ("The value(s) is an enumeration of the following:",
                ["%s (%s)" % (e.get("text", ""), e.get("value", "")) for e in element.findall("Entry")])
    if tag == "ExtentDomain":
        return "The value(s) must lie within the structured-extents of the input dataset.", []
    if tag == "FieldDataDomain":
        return "The value must be field array name.", []
    if tag == "FileListDomain":
        return "The value(s) must be a filename (or filenames).", []
    if tag == "FixedTypeDomain":
        return "Once set, the input dataset cannot be changed.", []
    if tag == "InputArrayDomain":
        text = "The dataset must contain a field array (%s)" % attribute("attribute_type", "")
        if attribute("number_of_components") is not None:
            text += " with %s component(s)." % attribute("number_of_components")
        return text, []
    if tag == "ProxyListDomain":
        return ("The value can be one of the following:",
                ["%s (%s)" % (p.get("name", ""), p.get("group", "")) for p in element.findall("Proxy")])
    if tag == "StringListDomain":
        return "The value(s) can be one of the following:", [s.get("value", "") for s in element.findall("String")]
    return None  # DoubleRangeDomain, IntRangeDomain, ProxyGroupDomain


def read_property(element):
    name = element.get("name", "")
    domains = []
    for tag in DOMAIN_TAGS:
        for child in element.findall(tag):
            described = domain(child)
            if described is not None:
                domains.append(described)
    return {
        "name": name,
        "label": element.get("label", name),
        "documentation": documentation(element)[1],
        "defaults": element.get("default_values", ""),
        "domains": domains,
    }


def read_proxies(xml_files):
    """Every documented proxy of the files, in their order."""
    proxies = []
    for path in xml_files:
        root = ET.parse(path).getroot()
        for group in root.findall("ProxyGroup"):
            for element in group:
                if element.tag not in PROXY_TAGS:
                    continue
                name = element.get("name", "")
                brief, long = documentation(element)
                # {"ReaderFactory" and/or "WriterFactory": their extensions}
                factories = {}
                for kind in ("ReaderFactory", "WriterFactory"):
                    factory = element.find("Hints/" + kind)
                    if factory is not None:
                        factories[kind] = factory.get("extensions", "")
                proxies.append({
                    "group": group.get("name", ""),
                    "name": name,
                    "label": element.get("label", name),
                    "brief": brief,
                    "long": long,
                    "properties": [read_property(p) for p in element if p.tag in PROPERTY_TAGS],
                    "factories": factories,
                })
    return proxies


def markup(page):
    """ParaViewClient.cmake's rewriting of the generated pages, in its order:
    **bold**, *emphasis*, "- " lists and blank-line paragraphs. (CMake's '.'
    matches a newline too: DOTALL.)"""
    page = re.sub(r"\*\*([^*]+)\*\*", r"<b>\1</b>", page)
    page = re.sub(r"\*([^*]+)\*", r"<em>\1</em>", page)
    page = re.sub(r"\n\n- ", "\n<ul><li>", page)
    page = re.sub(r"\n-", "\n<li>", page)
    page = re.sub(r"<li>(.*)\n\n([^-])", r"<li>\1</ul>\n\2", page, flags=re.DOTALL)
    page = re.sub(r"\n\n", "\n<p>\n", page)
    return page


def escape(text):
    return html.escape(text, quote=False)


def head(title, extra=""):
    return ('<html>\n<head>\n<meta http-equiv="Content-Type" content="text/html; charset=utf-8"/>\n'
            "<title>%s</title>\n%s</head>\n<body>\n" % (escape(title), extra))


def proxy_page(proxy):
    group, name = proxy["group"], proxy["name"]
    lines = [head(proxy["label"],
                  '<meta name="proxy_name" contents="%s.%s"/>\n<meta name="filename" contents="%s"/>\n'
                  % (html.escape(group), html.escape(name), html.escape(page_name(group, name)))),
             "<h2>%s (%s)</h2>\n" % (escape(proxy["label"]), escape(name)),
             "<i><p>%s</p></i>\n" % escape(proxy["brief"]),
             '<div class="description">%s</div>\n' % escape(proxy["long"]),
             '<table width="97%" border="2px">\n',
             '<tr bgcolor="#9acd32"><th>Property</th><th width="60%">Description</th>'
             '<th width="5%">Default(s)</th><th width="20%">Restrictions</th></tr>\n']
    for prop in proxy["properties"]:
        restrictions = ""
        for text, items in prop["domains"]:
            restrictions += "<p>%s" % escape(text)
            if items:
                restrictions += "<ul>%s</ul>" % "".join("<li>%s</li>" % escape(item) for item in items)
            restrictions += "</p>"
        lines.append('<tr><th>%s<br/><span class="property_name">(%s)</span></th><td>%s</td><td>%s<span/></td>'
                     "<td>%s</td></tr>\n"
                     % (escape(prop["label"]), escape(prop["name"]), escape(prop["documentation"]),
                        escape(prop["defaults"]), restrictions))
    lines.append("</table>\n</body>\n</html>\n")
    return markup("".join(lines))


def index_rows(proxies, extension_kind=None):
    rows = ""
    for proxy in sorted(proxies, key=lambda p: p["label"]):
        rows += '<tr><td><a href="%s">%s<span/></a></td><td>%s</td>' % (
            html.escape(page_name(proxy["group"], proxy["name"])), escape(proxy["label"]), escape(proxy["brief"]))
        if extension_kind:
            rows += "<td>%s</td>" % escape(proxy["factories"].get(extension_kind, ""))
        rows += "</tr>\n"
    return rows


def category_page(label, proxies, extension_kind):
    """ParaView's category index (Readers, Writers)."""
    return markup(head("%s Index" % label, '<meta name="filename" contents="%s.html"/>\n' % label)
                  + "<h2>%s</h2>\n<hr/>\n" % label
                  + '<table class="index_table">\n<tr><th>Name</th><th>Description</th><th>Extension</th></tr>\n'
                  + index_rows(proxies, extension_kind) + "</table>\n</body>\n</html>\n")


def index_page(name, proxies):
    """The documentation's home page, a category index of every proxy."""
    return markup(head("%s Index" % name) + "<h2>%s</h2>\n" % escape(name)
                  + "<p>The help pages of the plugin's filters, sources, readers and other proxies.</p>\n"
                  + '<table class="index_table">\n<tr><th>Name</th><th>Description</th></tr>\n'
                  + index_rows(proxies) + "</table>\n</body>\n</html>\n")


def pages(proxies, name):
    """{file name: HTML} of the whole documentation."""
    result = {}
    for proxy in proxies:
        result[page_name(proxy["group"], proxy["name"])] = proxy_page(proxy)
    # The category index's rules: readers of the group 'sources', writers of
    # the first writer's group.
    readers = [p for p in proxies if "ReaderFactory" in p["factories"] and p["group"] == "sources"]
    if readers:
        result["Readers.html"] = category_page("Readers", readers, "ReaderFactory")
    writers = [p for p in proxies if "WriterFactory" in p["factories"]]
    if writers:
        writers = [p for p in writers if p["group"] == writers[0]["group"]]
        result["Writers.html"] = category_page("Writers", writers, "WriterFactory")
    result["index.html"] = index_page(name, proxies)
    return result


def main(argv):
    parser = argparse.ArgumentParser(description="The help pages (HTML) of a ParaView plugin's server-manager XML.")
    parser.add_argument("--output-dir", required=True)
    parser.add_argument("--stamp", help="file touched when the pages are written (the build's dependency)")
    parser.add_argument("--name", default="LocalIllumination", help="the plugin, as index.html names it")
    parser.add_argument("xml", nargs="+")
    args = parser.parse_args(argv)

    try:
        proxies = read_proxies(args.xml)
    except (OSError, ET.ParseError) as error:
        sys.exit("HelpPages.py: %s" % error)
    names = [page_name(p["group"], p["name"]) for p in proxies]
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        sys.exit("HelpPages.py: proxies declared twice: %s" % ", ".join(duplicates))
    written = pages(proxies, args.name)

    os.makedirs(args.output_dir, exist_ok=True)
    for stale in os.listdir(args.output_dir):
        if stale.endswith(".html") and stale not in written:
            os.remove(os.path.join(args.output_dir, stale))
    for name, text in written.items():
        with open(os.path.join(args.output_dir, name), "w", encoding="utf-8") as page:
            page.write(text)
    if args.stamp:
        with open(args.stamp, "w", encoding="utf-8") as stamp:
            stamp.write("\n".join(sorted(written)) + "\n")


if __name__ == "__main__":
    main(sys.argv[1:])
