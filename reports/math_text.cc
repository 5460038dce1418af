#include "reports/math_text.h"

#include <map>
#include <vector>

#include "reports/utf8.h"
#include "reports/xml_escape.h"

namespace robocert::reports {
namespace {

bool IsGreek(char32_t c) { return (c >= 0x391 && c <= 0x3A9) || (c >= 0x3B1 && c <= 0x3C9); }
bool IsLetter(char32_t c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || IsGreek(c); }
bool IsLetterOrDigit(char32_t c) { return IsLetter(c) || (c >= '0' && c <= '9'); }
bool IsCombining(char32_t c) { return c >= 0x300 && c <= 0x36F; }  // q̃: q and a tilde

/// A piece of text: plain, or a subscript (without its underscore and braces).
struct Piece {
  std::u32string text;
  bool subscript{false};
  bool braced{false};
};

/// Splits `text` into plain text and subscripts (math_text.h says which underscores count).
std::vector<Piece> Split(const std::u32string& text) {
  std::vector<Piece> pieces(1);
  for (size_t i = 0; i < text.size(); ++i) {
    const char32_t c = text[i];
    size_t base = i;  // the symbol before '_', over its combining marks
    while (base > 0 && IsCombining(text[base - 1])) --base;
    const bool one_letter =
        c == '_' && base > 0 && IsLetter(text[base - 1]) &&
        (base < 2 || (!IsLetterOrDigit(text[base - 2]) && text[base - 2] != '_'));
    if (!one_letter || i + 1 >= text.size()) {
      pieces.back().text += c;
      continue;
    }
    size_t end = i + 1;
    Piece sub{{}, true, text[i + 1] == '{'};
    if (sub.braced) {
      end = text.find(U'}', i + 2);
      if (end == std::u32string::npos) {
        pieces.back().text += c;
        continue;
      }
      sub.text = text.substr(i + 2, end - i - 2);
      ++end;
    } else {
      while (end < text.size() && IsLetterOrDigit(text[end])) ++end;
      if (end == i + 1) {
        pieces.back().text += c;
        continue;
      }
      sub.text = text.substr(i + 1, end - i - 1);
    }
    pieces.push_back(sub);
    pieces.push_back({});
    i = end - 1;
  }
  return pieces;
}

const std::map<char32_t, char32_t>& Subscripts() {
  static const std::map<char32_t, char32_t> table = {
      {'0', U'₀'},  {'1', U'₁'},  {'2', U'₂'},  {'3', U'₃'}, {'4', U'₄'}, {'5', U'₅'}, {'6', U'₆'},
      {'7', U'₇'},  {'8', U'₈'},  {'9', U'₉'},  {'a', U'ₐ'}, {'e', U'ₑ'}, {'h', U'ₕ'}, {'i', U'ᵢ'},
      {'j', U'ⱼ'},  {'k', U'ₖ'},  {'l', U'ₗ'},  {'m', U'ₘ'}, {'n', U'ₙ'}, {'o', U'ₒ'}, {'p', U'ₚ'},
      {'r', U'ᵣ'},  {'s', U'ₛ'},  {'t', U'ₜ'},  {'u', U'ᵤ'}, {'v', U'ᵥ'}, {'x', U'ₓ'}, {U'β', U'ᵦ'},
      {U'γ', U'ᵧ'}, {U'ρ', U'ᵨ'}, {U'φ', U'ᵩ'}, {U'χ', U'ᵪ'}};
  return table;
}

}  // namespace

std::string MathHtml(const std::string& text) {
  std::string out;
  for (const Piece& p : Split(DecodeUtf8(text))) {
    const std::string escaped = XmlEscape(EncodeUtf8(p.text));
    out += p.subscript ? "<sub>" + escaped + "</sub>" : escaped;
  }
  return out;
}

std::string MathUnicode(const std::string& text) {
  std::u32string out;
  for (const Piece& p : Split(DecodeUtf8(text))) {
    std::u32string sub;
    bool all = p.subscript;
    for (const char32_t c : p.text) {
      const auto s = Subscripts().find(c);
      all = all && s != Subscripts().end();
      if (all) sub += s->second;
    }
    if (all)
      out += sub;
    else if (p.subscript)
      out += U"_" + (p.braced ? U"{" + p.text + U"}" : p.text);
    else
      out += p.text;
  }
  return EncodeUtf8(out);
}

}  // namespace robocert::reports
