#pragma once
/// @file
/// A cheap pre-parse check of XML nesting, because the XML parsers urdfdom uses recurse once per
/// level and overflow the stack on a document nested tens of thousands deep.

#include <string>

namespace robocert::models {

/// The deepest element nesting any real URDF needs is about four (robot, link, visual,
/// geometry, mesh): 100 leaves room for any exporter.
constexpr int kMaxXmlNesting = 100;

/// Scans `xml` once, counting open elements (skipping comments, CDATA, declarations and quoted
/// attribute values), and throws InputError naming `source` and the line where the nesting
/// exceeds `max_depth`. Says nothing about well-formedness: the parser checks that afterwards.
void CheckXmlNesting(const std::string& xml, const std::string& source,
                     int max_depth = kMaxXmlNesting);

}  // namespace robocert::models
