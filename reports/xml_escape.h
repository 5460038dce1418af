#pragma once
/// @file
/// Text as XML character data or attribute values: the JUnit output and the XHTML report.

#include <string>

namespace robocert::reports {

/// `text` with &, <, >, " and ' replaced by XML entities, and control characters other than tab,
/// newline and carriage return dropped (XML 1.0 cannot carry them), and invalid UTF-8 replaced
/// by U+FFFD.
std::string XmlEscape(const std::string& text);

}  // namespace robocert::reports
