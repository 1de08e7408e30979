#include "taut/atlas/store.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "support/temp_dir.hpp"

namespace taut::atlas {
namespace {

namespace fs = std::filesystem;

TEST(AtlasStore, OneRowPerInputAndSettingsThatSurvivesReopening) {
  const fs::path dir = test::fresh_dir("atlas-store");
  const std::string db = (dir / "a.sqlite").string();
  {
    Store store(db);
    Row r;
    r.input = "k.vect";
    r.name = "k";
    r.settings = "s1";
    r.knot_type = "3_1";
    r.ropelength = 33.5;
    r.steps = 10;
    r.type_preserved = true;
    store.put(r);
    r.ropelength = 32.9;  // the same run again replaces its row
    store.put(r);
    r.settings = "s2";
    store.put(r);
    EXPECT_EQ(store.rows().size(), 2u);
  }
  const Store again(db);
  const auto row = again.find("k.vect", "s1");
  ASSERT_TRUE(row.has_value());
  EXPECT_DOUBLE_EQ(row->ropelength, 32.9);
  EXPECT_EQ(row->knot_type, "3_1");
  EXPECT_TRUE(row->type_preserved);
  EXPECT_FALSE(again.find("k.vect", "s3").has_value());
  EXPECT_THROW(Store((dir / "no" / "such" / "dir.sqlite").string()), std::runtime_error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace taut::atlas
