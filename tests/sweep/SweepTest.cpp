// Sweeps: the config product and includes, selection by glob and seeds, resuming (finished cells with the same config
// hash are skipped, changed ones recomputed), and results identical to single-cell runs.
#include "sweep/SmallSweep.hpp"

#include "hscot/core/AtomicFile.hpp"
#include "hscot/report/Report.hpp"
#include "hscot/results/CellResultJson.hpp"
#include "hscot/run/CellRun.hpp"
#include "hscot/sweep/Sweep.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace hscot {
namespace {

using testing::freshFolder;
using testing::kSmallSweep;

TEST(Sweep, ConfigIsTheProductOfModalitiesAndSeeds) {
  const SweepConfig sweep = parseSweepConfig(kSmallSweep, "s.toml", ".");
  ASSERT_EQ(sweep.cells.size(), 6U);
  EXPECT_EQ(cellName(sweep.cells[0]), "gridworld-demonstration");
  EXPECT_EQ(sweep.cells[0].base.seed, 5U);
  EXPECT_EQ(sweep.cells[1].base.seed, 6U);
  EXPECT_EQ(cellName(sweep.cells[4]), "gridworld-demonstration+estop");
  EXPECT_EQ(sweep.cells[4].base.feedback.modalities, (std::vector<Modality>{Modality::Demonstration, Modality::EStop}));
  // Without [sweep]: one cell.
  EXPECT_EQ(parseSweepConfig("[environment]\nseed = 9\n", "c.toml", ".").cells.size(), 1U);
  EXPECT_FALSE(parseSweepConfig("[environment]\nseed = 9\n", "c.toml", ".").hasSweepTable);
  // A [sweep] table that selects one cell is still a sweep: one seed, or an empty table.
  for (const char* text : {"[sweep]\nseeds = [4]\n", "[sweep]\n"}) {
    const SweepConfig one = parseSweepConfig(text, "one.toml", ".");
    EXPECT_TRUE(one.hasSweepTable) << text;
    EXPECT_EQ(one.cells.size(), 1U) << text;
  }
}

TEST(Sweep, IncludesConcatenateAndDuplicatesAreErrors) {
  const std::filesystem::path folder = freshFolder("sweep-test-include");
  std::filesystem::create_directories(folder);
  writeFileAtomically(folder / "a.toml", kSmallSweep);
  writeFileAtomically(folder / "b.toml", "[environment]\nfamily = \"lavaworld\"\n[sweep]\nseeds = [1, 2]\n");
  writeFileAtomically(folder / "all.toml", "[sweep]\ninclude = [\"a.toml\", \"b.toml\"]\n");
  const SweepConfig sweep = readSweepConfig(folder / "all.toml");
  ASSERT_EQ(sweep.cells.size(), 8U);
  EXPECT_EQ(cellName(sweep.cells[6]), "lavaworld-demonstration");
  writeFileAtomically(folder / "twice.toml", "[sweep]\ninclude = [\"a.toml\", \"a.toml\"]\n");
  EXPECT_THROW((void)readSweepConfig(folder / "twice.toml"), std::invalid_argument);
  EXPECT_THROW((void)parseSweepConfig("[sweep]\ninclude = [\"a.toml\"]\n[environment]\nseed = 1\n", "x.toml", folder),
               std::invalid_argument);
  EXPECT_THROW((void)parseSweepConfig("[sweep]\nmodalities = [[\"demo\"]]\n", "x.toml", folder), std::invalid_argument);
  EXPECT_THROW((void)parseSweepConfig("[sweep]\nseed = [1]\n", "x.toml", folder), std::invalid_argument);
  EXPECT_THROW((void)parseSweepConfig("[cell]\nname = \"n\"\n[sweep]\nmodalities = [[\"estop\"], [\"comparison\"]]\n",
                                      "x.toml", folder),
               std::invalid_argument);
  std::filesystem::remove_all(folder);
}

TEST(Sweep, ShippedPaperSweepsHaveTheirCells) {
  const std::filesystem::path configs = std::filesystem::path(HSCOT_SOURCE_DIR) / "configs";
  for (const char* profile : {"paper", "paper-reference"}) {
    SCOPED_TRACE(profile);
    const SweepConfig all = readSweepConfig(configs / profile / "all.toml");
    ASSERT_EQ(all.cells.size(), 140U);  // 2 domains × 7 settings × 10 seeds
    EXPECT_EQ(all.cells.front().base.seed, 1337U);
    EXPECT_EQ(all.cells.back().base.seed, 1346U);
  }
}

TEST(Sweep, SelectionBySeedsAndGlob) {
  EXPECT_EQ(parseSeedList("1337-1339,1345"), (std::vector<std::uint64_t>{1337, 1338, 1339, 1345}));
  EXPECT_THROW((void)parseSeedList("13a"), std::invalid_argument);
  EXPECT_THROW((void)parseSeedList("5-3"), std::invalid_argument);
  EXPECT_TRUE(globMatch("grid*-demo*", "gridworld-demonstration+estop"));
  EXPECT_TRUE(globMatch("*estop", "gridworld-demonstration+estop"));
  EXPECT_FALSE(globMatch("lava*", "gridworld-estop"));
  EXPECT_TRUE(globMatch("g?idworld-*", "gridworld-x"));
  const SweepConfig sweep = parseSweepConfig(kSmallSweep, "s.toml", ".");
  SweepOptions options;
  options.only = "*demonstration*";
  options.seeds = {6};
  const std::vector<CellConfig> cells = selectCells(sweep, options);
  ASSERT_EQ(cells.size(), 2U);
  EXPECT_EQ(cells[0].base.seed, 6U);
  EXPECT_EQ(cellName(cells[1]), "gridworld-demonstration+estop");
}

TEST(Sweep, TeachersAndLearnersMultiplyTheCellsAndTheReportKeepsThemApart) {
  std::string text(kSmallSweep);
  text.replace(text.find("modalities = [[\"demonstration\"], [\"comparison\"], [\"demonstration\", \"estop\"]]"),
               std::string("modalities = [[\"demonstration\"], [\"comparison\"], [\"demonstration\", \"estop\"]]").size(),
               "modalities = [[\"comparison\"]]\nteachers = [\"rational\", \"mistake:0.2\"]\n"
               "learners = [\"max-margin\", \"soft-margin\"]");
  text += "[learner]\npenalty = 2\n";
  const SweepConfig sweep = parseSweepConfig(text, "s.toml", ".");
  ASSERT_EQ(sweep.cells.size(), 8U);  // 1 modality × 2 teachers × 2 learners × 2 seeds
  EXPECT_EQ(cellName(sweep.cells[0]), "gridworld-comparison-rational-max-margin");
  EXPECT_EQ(cellName(sweep.cells[6]), "gridworld-comparison-mistake-0.2-soft-margin");
  EXPECT_EQ(sweep.cells[6].base.feedback.teacher[Modality::Comparison], TeacherModel::mistake(0.2));
  EXPECT_EQ(sweep.cells[6].learnerName, "soft-margin");
  EXPECT_EQ(sweep.cells[6].learner.softMarginPenalty, 2.0);

  SweepOptions options;
  options.out = freshFolder("sweep-test-robustness");
  options.threads = 2;
  (void)runSweep(sweep, options);
  (void)writeReport(options.out, /*drawFigures=*/false);
  const std::string csv = readTextFile(options.out / "summary.csv");
  for (const char* setting : {",comparison / max-margin,", ",comparison / soft-margin,",
                              ",comparison @mistake:0.2 / max-margin,", ",comparison @mistake:0.2 / soft-margin,"})
    EXPECT_NE(csv.find(std::string("gridworld") + setting + "hscot,heldout_regret,"), std::string::npos) << setting;

  const auto error = [&](const std::string& sweepLines) {
    try {
      (void)parseSweepConfig(std::string(kSmallSweep).substr(0, std::string(kSmallSweep).find("[sweep]")) +
                                 "[sweep]\n" + sweepLines,
                             "s.toml", ".");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("teachers = [\"mistake:2\"]\n").find("s.toml: sweep.teachers: mistake: p must be in [0, 1)"),
            std::string::npos);
  EXPECT_NE(error("learners = [\"bayes\"]\n").find("sweep.learners: unknown learner \"bayes\""), std::string::npos);
  EXPECT_NE(error("teachers = []\n").find("sweep.teachers: expected a non-empty array"), std::string::npos);
  // The same rule as a single config: the authors' E-stop rule has its own β, so only rational or Boltzmann.
  EXPECT_NE(error("teachers = [\"skip:1\"]\n[feedback.estop]\nrule = \"reference\"\n")
                .find("sweep.teachers: FeedbackSettings.teacher[estop]: \"skip:1\" cannot answer under"),
            std::string::npos);
}

TEST(Sweep, ResumeSkipsFinishedCellsAndResultsEqualSingleCellRuns) {
  const std::filesystem::path folder = freshFolder("sweep-test-resume");
  SweepConfig sweep = parseSweepConfig(kSmallSweep, "s.toml", ".");
  SweepOptions options;
  options.out = folder;
  options.threads = 2;
  const SweepResult first = runSweep(sweep, options);
  EXPECT_EQ(first.computed, 6U);
  EXPECT_EQ(first.skipped, 0U);
  const std::string resultOfCell = readTextFile(first.cells[3].file);
  EXPECT_EQ(resultOfCell, toJson(runCell(sweep.cells[3])).dump() + "\n");  // a sweep cell = the cell alone

  const SweepResult second = runSweep(sweep, options);
  EXPECT_EQ(second.computed, 0U);
  EXPECT_EQ(second.skipped, 6U);

  // A changed setting changes the hash: that cell is recomputed; a corrupt file is recomputed too.
  std::filesystem::remove(first.cells[0].file);
  writeFileAtomically(first.cells[1].file, "{\"truncated\": ");
  sweep.cells[2].teaching.uniformTrials = 3;
  const SweepResult third = runSweep(sweep, options);
  EXPECT_EQ(third.computed, 3U);
  EXPECT_EQ(readTextFile(first.cells[3].file), resultOfCell);
  EXPECT_TRUE(std::filesystem::exists(folder / kSweepManifest));

  options.only = "nothing*";
  EXPECT_THROW((void)runSweep(sweep, options), std::invalid_argument);
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace hscot
