// The atlas page: a panel per shipped row, the table's rows naming their panels, the published
// figures where given, an empty atlas refused.

#include "taut/report/atlas_page.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/temp_dir.hpp"
#include "taut/atlas/settings.hpp"
#include "taut/atlas/shipped.hpp"
#include "taut/catalog/builtin.hpp"

namespace taut::report {
namespace {

namespace fs = std::filesystem;

atlas::Row row_named(const std::string& name) {
  atlas::Row r;
  r.input = r.name = name;
  r.settings = atlas::RunSettings{}.key();
  r.termination = "converged";
  r.type_preserved = true;
  r.rundir = "runs/" + name;
  return r;
}

TEST(AtlasPage, APanelPerRowWithThePublishedFigures) {
  const fs::path dir = test::fresh_dir("atlas-page");
  atlas::write_shipped(dir.string(), {atlas::ship(row_named("3_1"), catalog::builtin_curve("trefoil:80")),
                                      atlas::ship(row_named("2^2_1"), catalog::builtin_curve("hopf:40"))});
  std::map<std::string, atlas::Published> published;
  published["3_1"] = {32.7437, 32.7436, true};
  const AtlasPage page = build_atlas_page(dir.string(), published);
  EXPECT_EQ(page.types, 2);
  const std::string& h = page.html;
  EXPECT_NE(h.find("<tr data-index=\"0\"><td>2^2_1</td>"), std::string::npos);
  EXPECT_NE(h.find("<tr data-index=\"1\"><td>3_1</td>"), std::string::npos);
  EXPECT_EQ(h.find("data-index=\"2\""), std::string::npos);
  EXPECT_NE(h.find("\"published Rop_p\",\"32.7437\""), std::string::npos);
  EXPECT_NE(h.find("id=\"taut-atlas\""), std::string::npos);
  EXPECT_NE(h.find("id=\"taut-data\""), std::string::npos);
  EXPECT_NE(h.find("\"contacts\""), std::string::npos);
  EXPECT_NE(h.find("Content-Security-Policy"), std::string::npos);

  const fs::path empty = test::fresh_dir("atlas-page-empty");
  fs::create_directories(empty);
  std::ofstream(empty / "atlas.csv") << "";
  EXPECT_THROW(build_atlas_page(empty.string()), std::invalid_argument);
  fs::remove_all(dir);
  fs::remove_all(empty);
}

}  // namespace
}  // namespace taut::report
