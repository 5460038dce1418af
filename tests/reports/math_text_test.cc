// reports/math_text.h and reports/utf8.h: the papers' subscripts as HTML and as Unicode, key
// names left alone, and invalid UTF-8 replaced by U+FFFD (U+FFFD is EF BF BD in UTF-8).

#include "reports/math_text.h"

#include <gtest/gtest.h>

#include "reports/utf8.h"
#include "reports/xml_escape.h"

namespace robocert::reports {
namespace {

TEST(MathText, SubscriptsAsHtml) {
  EXPECT_EQ(MathHtml("λ_m{K_vσl}"), "λ<sub>m</sub>{K<sub>vσl</sub>}");
  EXPECT_EQ(MathHtml("Σ_j max|∂g_1/∂q_j|"), "Σ<sub>j</sub> max|∂g<sub>1</sub>/∂q<sub>j</sub>|");
  EXPECT_EQ(MathHtml("k_{iu} < 1 & q̃_2"), "k<sub>iu</sub> &lt; 1 &amp; q̃<sub>2</sub>");
}

TEST(MathText, SubscriptsAsUnicodeWhereEveryCharacterHasOne) {
  EXPECT_EQ(MathUnicode("λ_m{K_vσl}"), "λₘ{K_vσl}");             // σ has no subscript form
  EXPECT_EQ(MathUnicode("k_p, k_c α, M_12"), "kₚ, k_c α, M₁₂");  // nor has c
}

TEST(MathText, KeyNamesAndPlainUnderscoresStayAsTyped) {
  for (const std::string text :
       {"certify.rel_gap", "bounds_source", "snake_case_name", "a _ b", "x_"}) {
    EXPECT_EQ(MathHtml(text), text);
    EXPECT_EQ(MathUnicode(text), text);
  }
}

TEST(Utf8, InvalidSequencesBecomeReplacementCharacters) {
  EXPECT_EQ(ValidUtf8("pend\xff\x80ulum"), "pend\xEF\xBF\xBD\xEF\xBF\xBDulum");
  EXPECT_EQ(ValidUtf8("\xC0\xAF"), "\xEF\xBF\xBD\xEF\xBF\xBD");                  // overlong '/'
  EXPECT_EQ(ValidUtf8("\xED\xA0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // a surrogate
  EXPECT_EQ(ValidUtf8("\xE2\x82"), "\xEF\xBF\xBD\xEF\xBF\xBD");                  // truncated
  EXPECT_EQ(ValidUtf8("λ ‖∂g/∂q‖₂ 𝔼"), "λ ‖∂g/∂q‖₂ 𝔼");  // 2-, 3- and 4-byte sequences kept
  EXPECT_EQ(XmlEscape("a\xff<"), "a\xEF\xBF\xBD&lt;");
}

}  // namespace
}  // namespace robocert::reports
