// PlotScript: a missing interpreter is reported in one line, never thrown; module names are checked.
#include "hscot/report/PlotScript.hpp"



#include <gtest/gtest.h>

namespace hscot {
namespace {

TEST(PlotScript, MissingInterpreterSkipsFigures) {
  PlotScriptOptions options;
  options.interpreter = "/nonexistent/python3";
  const PlotScriptResult r = runPlotScript("analysis", {"two-mdp", "."}, options);
  EXPECT_FALSE(r.drawn);
  EXPECT_NE(r.message.find("not found"), std::string::npos);
  EXPECT_EQ(r.message.find('\n'), std::string::npos);
}

TEST(PlotScript, RejectsBadModuleNames) {
  EXPECT_THROW((void)runPlotScript("", {}), std::invalid_argument);
  EXPECT_THROW((void)runPlotScript("a;rm", {}), std::invalid_argument);
  PlotScriptOptions options;
  options.pythonDir = "somewhere";
  EXPECT_EQ(plotPythonDir(options), std::filesystem::path("somewhere"));
}

}  // namespace
}  // namespace hscot
