// SPDX-License-Identifier: MIT
#include "figures/IndexHtml.h"

#include "figures/SvgWriter.h"

namespace shadelab::figures {

std::string indexHtml(const std::string& pageTitle, const std::vector<IndexEntry>& entries) {
    // XML escaping is also correct HTML escaping, and void elements are closed with " />", so
    // the page is well-formed XML as well as HTML5 (the tests check it as XML).
    std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\" />\n";
    html += "<title>" + escapeXml(pageTitle) + "</title>\n";
    html += "<style>body{font-family:'DejaVu Sans',sans-serif;max-width:1000px;margin:2em auto;"
            "padding:0 1em}figure{margin:0 0 2em}img{max-width:100%;height:auto}"
            "figcaption{color:#333}</style>\n</head>\n<body>\n";
    html += "<h1>" + escapeXml(pageTitle) + "</h1>\n";
    for (const IndexEntry& e : entries) {
        html += "<figure>\n<img src=\"" + escapeXml(e.image) + "\" alt=\"" + escapeXml(e.title) +
                "\" />\n<figcaption><b>" + escapeXml(e.title) + ".</b> " + escapeXml(e.caption) +
                "</figcaption>\n</figure>\n";
    }
    html += "</body>\n</html>\n";
    return html;
}

} // namespace shadelab::figures
