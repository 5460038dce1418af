#pragma once
/// @file
/// The papers' inline notation in report text, e.g. "λ_m{K_vσl}" or "∂g_i/∂q_j": a subscript is
/// an underscore after a one-letter symbol (a letter not preceded by another letter or digit,
/// so key names such as `certify.rel_gap` stay as they are), followed by a run of letters and
/// digits or by a braced group. Rendered as HTML <sub> for the page, as Unicode subscripts in
/// Markdown where every character has one (else left as typed). Both replace invalid UTF-8 by
/// U+FFFD (utf8.h).

#include <string>

namespace robocert::reports {

/// `text` as escaped XHTML character data with the subscripts as <sub>…</sub>.
std::string MathHtml(const std::string& text);

/// `text` with each subscript in Unicode subscript characters when all of them exist
/// ("k_p" → "kₚ", "λ_m" → "λₘ"), otherwise as typed ("K_vσl").
std::string MathUnicode(const std::string& text);

}  // namespace robocert::reports
