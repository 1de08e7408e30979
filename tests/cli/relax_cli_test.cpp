// End-to-end tests of `taut relax`.

#include <gtest/gtest.h>

#include <filesystem>

#include "support/cli.hpp"
#include "support/temp_dir.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/relax/tangent_point.hpp"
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

}  // namespace
}  // namespace taut::test
