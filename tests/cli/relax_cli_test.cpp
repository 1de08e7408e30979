// End-to-end tests of `taut relax`.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "support/cli.hpp"
#include "support/temp_dir.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/relax/tangent_point.hpp"
#include "taut/thickness/thickness.hpp"
#include "taut/topology/identify.hpp"

namespace taut::test {
namespace {

namespace fs = std::filesystem;

TEST(RelaxCli, RelaxesADiagramDrawingKeepingItsTypeAndEdgeLengths) {
  const fs::path dir = fresh_dir("relax-cli");
  fs::create_directories(dir);
  const std::string out = (dir / "r.vect").string();
  const CliResult r = run_cli("relax 'dt:4 10 14 12 2 8 6' -o '" + out + "' --steps 15", "", 120);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("invariants preserved"), std::string::npos) << r.out;
  const geom::Link relaxed = io::read_curve_file(out);
  const CliResult made = run_cli("make 'dt:4 10 14 12 2 8 6' -o '" + (dir / "m.vect").string() + "'");
  ASSERT_EQ(made.code, 0) << made.err;
  const geom::Link start = io::read_curve_file((dir / "m.vect").string());
  EXPECT_LT(relax::tangent_point_energy(relaxed), 0.8 * relax::tangent_point_energy(start));
  EXPECT_NEAR(relaxed.length(), start.length(), 1e-6 * start.length());
  EXPECT_EQ(topology::identify(relaxed).type.value_or(""), "7_2");
  // An existing output is refused; bad input is exit 2.
  EXPECT_EQ(run_cli("relax trefoil -o '" + out + "'").code, 2);
  EXPECT_EQ(run_cli("relax no-such.vect -o '" + (dir / "x.vect").string() + "'").code, 2);
  fs::remove_all(dir);
}

// `make --relax --vertices N` ends relaxed at N vertices; `tighten --relax yes` records the
// relaxation in summary.json and its strategy (a short run: the record, not the tight curve).
TEST(RelaxCli, MakeRelaxesToItsVertexCountAndTightenRecordsTheRelaxation) {
  const fs::path dir = fresh_dir("relax-cli-make");
  fs::create_directories(dir);
  const std::string made = (dir / "m.vect").string();
  const CliResult r = run_cli("make 'dt:4 10 14 12 2 8 6' --relax --vertices 84 -o '" + made + "'", "", 120);
  ASSERT_EQ(r.code, 0) << r.err;
  const geom::Link relaxed = io::read_curve_file(made);
  EXPECT_EQ(relaxed.vertex_count(), 84);
  EXPECT_EQ(topology::identify(relaxed).type.value_or(""), "7_2");
  EXPECT_LT(thickness::measure_thickness(relaxed).ropelength, 2 * 63.8684);  // Ashton et al. Table 3

  const std::string run = (dir / "run").string();
  const CliResult t = run_cli("tighten 'dt:4 6 2' --relax yes --max-steps 20 --resolution 0 -o '" + run + "'", "", 120);
  ASSERT_EQ(t.code, 0) << t.err;
  const auto summary = nlohmann::json::parse(std::ifstream(dir / "run" / "summary.json"));
  ASSERT_TRUE(summary.contains("relax")) << summary.dump();
  EXPECT_GT(summary["relax"]["steps"].get<int>(), 0);
  EXPECT_LT(summary["relax"]["ropelength_after"].get<double>(), summary["relax"]["ropelength_before"].get<double>());
  EXPECT_NE(summary["strategy"].get<std::string>().find("relaxed first (as given)"), std::string::npos);
  // The player starts with the relaxation, at negative steps up to -1 (its end, the tightening's
  // start), then the run's steps.
  const auto frames = nlohmann::json::parse(std::ifstream(dir / "run" / "frames.json"))["frames"];
  ASSERT_GT(frames.size(), 2u);
  EXPECT_LT(frames.front()["step"].get<long>(), -1);
  long previous = frames.front()["step"].get<long>() - 1;
  bool lead_in_ends = false;
  for (const auto& f : frames) {
    EXPECT_GT(f["step"].get<long>(), previous);
    previous = f["step"].get<long>();
    lead_in_ends = lead_in_ends || previous == -1;
  }
  EXPECT_TRUE(lead_in_ends);
  EXPECT_GT(previous, 0);
  EXPECT_EQ(run_cli("tighten trefoil --relax maybe -o '" + (dir / "x").string() + "'").code, 2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace taut::test
