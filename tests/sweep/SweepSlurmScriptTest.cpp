// The sbatch script of a sweep: its #SBATCH header, the quoted hscot run line per shard, the time-limit parser and
// the one-line errors for bad options.
#include "hscot/sweep/SweepSlurmScript.hpp"



#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <vector>

namespace hscot {
namespace {

SlurmScriptOptions sampleOptions() {
  SlurmScriptOptions options;
  options.hscot = "/opt/hscot/bin/hscot";
  options.config = "/home/me/my configs/all.toml";
  options.out = "/scratch/results/paper";
  options.shards = 3;
  options.cpus = 4;
  options.time = "2:00:00";
  options.jobName = "hscot-all";
  return options;
}

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string errorOf(const SlurmScriptOptions& options) {
  try {
    (void)slurmArrayScript(options);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "no error";
}

TEST(SweepSlurmScript, HeaderAndCommandOfAJobArray) {
  const std::string script = slurmArrayScript(sampleOptions());
  const std::vector<std::string> lines = linesOf(script);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.front(), "#!/bin/bash");
  const std::vector<std::string> header = {
      "#SBATCH --job-name=hscot-all", "#SBATCH --array=0-2",     "#SBATCH --ntasks=1",
      "#SBATCH --cpus-per-task=4",    "#SBATCH --time=2:00:00",
      "#SBATCH --output=/scratch/results/paper/slurm/shard-%a-%A.out"};
  for (const std::string& line : header)
    EXPECT_NE(std::find(lines.begin(), lines.end(), line), lines.end()) << line << "\n" << script;
  // sbatch reads #SBATCH lines only before the first command.
  bool command = false;
  for (const std::string& line : lines) {
    if (line.rfind("#SBATCH", 0) == 0) {
      EXPECT_FALSE(command) << line;
    }
    if (!line.empty() && line[0] != '#') command = true;
  }
  EXPECT_EQ(script.find("--partition"), std::string::npos);
  EXPECT_EQ(script.find("--only"), std::string::npos);
  EXPECT_NE(script.find("exec '/opt/hscot/bin/hscot' run '/home/me/my configs/all.toml' \\\n"
                        "  --out '/scratch/results/paper' \\\n"
                        "  --shard \"${SLURM_ARRAY_TASK_ID:?submit this script with sbatch}/3\" \\\n"
                        "  --threads 4 --quiet\n"),
            std::string::npos)
      << script;
}

TEST(SweepSlurmScript, PartitionSelectionAndEscapes) {
  SlurmScriptOptions options = sampleOptions();
  options.partition = "short,long";
  options.only = "lava*";
  options.seeds = "1337-1339";
  options.shards = 1;
  options.out = "/scratch/100%/it's";
  options.jobName = "hscot-my all";
  EXPECT_EQ(errorOf(options).find("--out: '/scratch/100%/it's' holds whitespace, a quote"), 0U) << errorOf(options);
  options.out = "/scratch/100%";
  const std::string script = slurmArrayScript(options);
  EXPECT_NE(script.find("#SBATCH --partition=short,long\n"), std::string::npos);
  EXPECT_NE(script.find("#SBATCH --array=0-0\n"), std::string::npos);
  EXPECT_NE(script.find("#SBATCH --job-name=hscot-my_all\n"), std::string::npos);
  EXPECT_NE(script.find("#SBATCH --output=/scratch/100%%/slurm/shard-%a-%A.out\n"), std::string::npos) << script;
  EXPECT_NE(script.find("--out '/scratch/100%'"), std::string::npos);
  EXPECT_NE(script.find("/1\" \\\n  --threads 4 --quiet --only 'lava*' --seeds '1337-1339'\n"), std::string::npos)
      << script;
  // The tasks run under the cost limits hscot slurm was given.
  options.maxMemoryGib = 16;
  options.maxWork = 5e12;
  EXPECT_NE(slurmArrayScript(options).find("--seeds '1337-1339' --max-memory 16 --max-work 5000000000000\n"), std::string::npos)
      << slurmArrayScript(options);
  EXPECT_EQ(shellQuote("it's"), "'it'\\''s'");
  EXPECT_EQ(shellQuote(""), "''");
  EXPECT_EQ(slurmScriptPath("/r"), std::filesystem::path("/r/slurm/sweep.sbatch"));
}

TEST(SweepSlurmScript, BadOptionsAreOneLineErrors) {
  SlurmScriptOptions options = sampleOptions();
  options.shards = 0;
  EXPECT_EQ(errorOf(options), "--array 0 must be at least 1");
  options = sampleOptions();
  options.cpus = 0;
  EXPECT_EQ(errorOf(options), "--cpus 0 must be at least 1");
  options = sampleOptions();
  options.time = "1h";
  EXPECT_EQ(errorOf(options),
            "--time: expected a positive limit as minutes, M:S, H:M:S, D-H, D-H:M or D-H:M:S, got '1h'");
  options = sampleOptions();
  options.partition = "a b";
  EXPECT_EQ(errorOf(options), "--partition: 'a b' is not a partition name (letters, digits, '_', '-', '.', ',')");
  options = sampleOptions();
  options.config = "configs/all.toml";
  EXPECT_EQ(errorOf(options), "slurm: the config 'configs/all.toml' must be an absolute path");
  options = sampleOptions();
  options.out = "/scratch/my results";
  EXPECT_NE(errorOf(options).find("which an #SBATCH line cannot hold"), std::string::npos);
}

TEST(SweepSlurmScript, TimeLimitsAsSbatchReadsThem) {
  EXPECT_EQ(parseSlurmTime("30"), 1800U);
  EXPECT_EQ(parseSlurmTime("5:30"), 330U);
  EXPECT_EQ(parseSlurmTime("90:00"), 5400U);
  EXPECT_EQ(parseSlurmTime("1:00:00"), 3600U);
  EXPECT_EQ(parseSlurmTime("2-0"), 172'800U);
  EXPECT_EQ(parseSlurmTime("1-2:30"), 86'400U + 7'200U + 1'800U);
  EXPECT_EQ(parseSlurmTime("1-2:3:4"), 86'400U + 7'200U + 180U + 4U);
  for (const char* bad : {"", "0", "0:00", "0-0", "1:60", "1:2:60", "1:2:3:4", "a", "-5", "1-", "1-24", "1--2",
                          "1:-2", " 5", "5 ", "1::2", "1-2:3:4:5", "1234567890", "infinite"})
    EXPECT_THROW((void)parseSlurmTime(bad), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace hscot
