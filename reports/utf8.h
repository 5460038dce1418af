#pragma once
/// @file
/// UTF-8 as the reports need it: text read from files (a robot name) may hold any bytes, while
/// JSON, XML and the report pages must be valid UTF-8.

#include <string>

namespace robocert::reports {

/// The code points of `text`; a byte that does not start a valid UTF-8 sequence (overlong,
/// surrogate, truncated, beyond U+10FFFF) becomes U+FFFD and decoding resumes after it.
std::u32string DecodeUtf8(const std::string& text);

/// The UTF-8 encoding of `text` (code points up to U+10FFFF).
std::string EncodeUtf8(const std::u32string& text);

/// `text` with every byte sequence that is not UTF-8 replaced by U+FFFD.
std::string ValidUtf8(const std::string& text);

}  // namespace robocert::reports
