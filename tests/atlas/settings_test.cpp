// The settings of an atlas's runs: the database key (a contract with every stored row), its
// inverse, the command that repeats a row.

#include "taut/atlas/settings.hpp"

#include <gtest/gtest.h>

namespace taut::atlas {
namespace {

TEST(AtlasSettings, TheDefaultKeyIsTheStoredOne) {
  EXPECT_EQ(RunSettings{}.key(), "refine=;stop_residual=0.001;time_limit=60;max_steps=0;sticks=redrawn:3/32;pipeline=auto-3");
}

TEST(AtlasSettings, AKeyGivesBackItsSettings) {
  RunSettings s;
  s.refine = {0, 2, 4};
  s.stop_residual = 1e-4;
  s.time_limit = 45;
  s.stage_time_limit = 15;
  s.max_steps = 300;
  s.coarsen = 3;
  s.resolution = 8;
  s.relax = "no";
  const RunSettings back = RunSettings::from_key(s.key());
  EXPECT_EQ(back.key(), s.key());
  EXPECT_EQ(back.refine, s.refine);
  EXPECT_EQ(back.time_limit, 45);
  EXPECT_EQ(back.relax, "no");
  const tighten::PipelineOptions o = back.pipeline_options();
  EXPECT_EQ(o.tighten.time_limit, 45);
  EXPECT_EQ(o.tighten.max_steps, 300);
  ASSERT_TRUE(o.coarsen && o.resolution && o.relax);
  EXPECT_EQ(*o.coarsen, 3);
  EXPECT_EQ(*o.relax, false);
}

TEST(AtlasSettings, KeysOfAnotherStrategyOrMalformedAreRefused) {
  EXPECT_THROW(RunSettings::from_key("refine=;stop_residual=0.001;time_limit=60;max_steps=0;sticks=redrawn:3/32;pipeline=auto-2"),
               std::invalid_argument);
  EXPECT_THROW(RunSettings::from_key("refine=;time_limit=x"), std::invalid_argument);
  EXPECT_THROW(RunSettings::from_key("colour=blue"), std::invalid_argument);
  RunSettings bad;
  bad.relax = "maybe";
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(AtlasSettings, TheCommandSpellsEverySetting) {
  RunSettings s;
  s.refine = {2, 4};
  const std::string c = command_of("6^3_2", s);
  EXPECT_EQ(c, "taut atlas '6^3_2' --db atlas.sqlite --refine 2,4 --stop-residual 0.001 --time-limit-per-run 60 "
               "--max-steps-per-run 0 --relax auto");
  EXPECT_NE(machine_description().find("cores"), std::string::npos);
}

}  // namespace
}  // namespace taut::atlas
