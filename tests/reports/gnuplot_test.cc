// reports/gnuplot.h: plots drawn by gnuplot come back as SVG, twice the same bytes; a missing
// or failing gnuplot is reported, not thrown; inlined SVGs get unique ids.

#include "reports/gnuplot.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace robocert::reports {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

PlotSpec Line() {
  PlotSpec spec;
  spec.name = "line";
  spec.caption = "a line";
  spec.data = {{"d.dat", "0 0\n1 1\n2 4\n"}};
  spec.script = "set xlabel '|q̃| [deg]'\nplot 'd.dat' with lines title 'y'";
  return spec;
}

TEST(Gnuplot, DrawsAnSvgDeterministically) {
  const PlotResult a = RenderPlot(Line(), {});
  ASSERT_TRUE(a.svg) << a.error;
  EXPECT_THAT(*a.svg, HasSubstr("<svg"));
  EXPECT_THAT(*a.svg, HasSubstr("</svg>"));
  EXPECT_THAT(*a.svg, HasSubstr("|q̃| [deg]"));  // UTF-8 labels survive
  const PlotResult b = RenderPlot(Line(), {});
  ASSERT_TRUE(b.svg);
  EXPECT_EQ(*a.svg, *b.svg);  // no date, no temporary path in the output
}

TEST(Gnuplot, MissingBinaryIsAnAbsentPlotWithTheReason) {
  GnuplotOptions options;
  options.binary = "/nonexistent/gnuplot";
  const PlotResult r = RenderPlot(Line(), options);
  EXPECT_FALSE(r.svg);
  EXPECT_THAT(r.error, HasSubstr("gnuplot not found"));
  EXPECT_THAT(r.error, HasSubstr("/nonexistent/gnuplot"));
}

TEST(Gnuplot, ScriptErrorIsAnAbsentPlotWithGnuplotsMessage) {
  PlotSpec spec = Line();
  spec.script = "plot 'no-such-file.dat' with lines";
  const PlotResult r = RenderPlot(spec, {});
  EXPECT_FALSE(r.svg);
  EXPECT_THAT(r.error, HasSubstr("failed with exit code"));
  EXPECT_THAT(r.error, HasSubstr("no-such-file.dat"));
}

TEST(InlineSvg, DropsThePrologAndPrefixesEveryIdAndReference) {
  const std::string svg =
      "<?xml version=\"1.0\"?>\n<!DOCTYPE svg>\n<svg><defs><path id='gpPt1'/><path id='gpPt10'/>"
      "<filter id=\"textbox\"/></defs><use xlink:href='#gpPt1'/><use xlink:href='#gpPt10'/>"
      "<text filter=\"url(#textbox)\">gpPt1</text></svg>";
  const std::string out = InlineSvg(svg, "fig3");
  EXPECT_EQ(out.rfind("<svg", 0), 0u);
  EXPECT_THAT(out, HasSubstr("id='fig3-gpPt1'"));
  EXPECT_THAT(out, HasSubstr("id='fig3-gpPt10'"));
  EXPECT_THAT(out, HasSubstr("href='#fig3-gpPt1'"));
  EXPECT_THAT(out, HasSubstr("href='#fig3-gpPt10'"));
  EXPECT_THAT(out, HasSubstr("url(#fig3-textbox)"));
  EXPECT_THAT(out, HasSubstr(">gpPt1</text>"));  // text is not an id
  EXPECT_THAT(out, Not(HasSubstr("fig3-fig3")));
}

}  // namespace
}  // namespace robocert::reports
