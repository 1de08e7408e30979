// End-to-end tests of `taut atlas` that need no shared data (tests/atlas/atlas_cli_test.sh runs
// the stick-knot atlas): a database on a disk that fills up.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/cli.hpp"
#include "support/shared_data.hpp"
#include "support/temp_dir.hpp"
#include "taut/atlas/shipped.hpp"
#include "taut/atlas/store.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/thickness/thickness.hpp"

namespace taut::test {
namespace {

namespace fs = std::filesystem;

// The disk fills up while rows are stored (a small tmpfs, as root): exit code 1 with a clear
// error, the rows stored before intact (integrity_check ok), and once there is room again the same
// command finishes the atlas.
TEST(AtlasCli, AFullDiskStopsTheAtlasWithItsRowsIntactAndARerunFinishesIt) {
  const fs::path dir = fresh_dir("atlas-full");
  fs::create_directories(dir / "in");
  const std::vector<std::string> specs = {"trefoil:24", "trefoil:27", "trefoil:30", "figure-eight:36", "hopf",
                                          "unknot:20",  "torus:2,5",  "trefoil:33", "figure-eight:40"};
  for (size_t k = 0; k < specs.size(); ++k)
    ASSERT_EQ(run_cli("make " + specs[k] + " -o '" + (dir / "in" / ("k" + std::to_string(k) + ".vect")).string() + "'").code, 0);
  const fs::path mnt = dir / "disk";
  fs::create_directories(mnt);
  if (std::system(("mount -t tmpfs -o size=256k tmpfs '" + mnt.string() + "' 2> /dev/null").c_str()) != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs here (needs root)";
  std::ofstream(mnt / "filler") << std::string(180 * 1024, 'x');  // room for the schema and a row or two
  const std::string db = (mnt / "atlas.sqlite").string();
  const std::string command = "atlas '" + (dir / "in").string() + "' --db '" + db + "' --runs '" +
                              (dir / "runs").string() + "' --jobs 2 --max-steps-per-run 20 --coarsen 1 --resolution 0";
  const CliResult full = run_cli(command, "", 300);
  size_t stored = 0;
  std::string integrity;
  {
    const atlas::Store store(db);
    integrity = store.integrity();
    stored = store.rows().size();
  }
  fs::remove(mnt / "filler");
  const CliResult again = run_cli(command, "", 300);
  size_t rows_after = 0;
  {
    const atlas::Store store(db);
    rows_after = store.rows().size();
    EXPECT_EQ(store.integrity(), "ok");
  }
  std::system(("umount '" + mnt.string() + "'").c_str());
  EXPECT_EQ(full.code, 1) << full.err;
  EXPECT_NE(full.err.find("database or disk is full"), std::string::npos) << full.err;
  EXPECT_NE(full.err.find("run the same command again"), std::string::npos) << full.err;
  EXPECT_EQ(full.err.find("terminate"), std::string::npos) << full.err;
  EXPECT_EQ(integrity, "ok");
  EXPECT_LT(stored, specs.size());
  EXPECT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(rows_after, specs.size());
  fs::remove_all(dir);
}

// `--table` names rows of the reference table; `--against` it compares Rop_p and the smooth bound
// (the Hopf link: Rop_p 25.1415 and Rop 25.1334 = 8 pi in the paper).
TEST(AtlasCli, TheTableSelectionRunsThePapersLinksAndComparesBothFigures) {
  TAUT_REQUIRE_SHARED(table, "reference_values/ashton2011_ropelength.csv");
  setenv("TAUT_SHARED", fs::absolute(shared_dir()).c_str(), 1);  // the children look names up there
  const fs::path dir = fresh_dir("atlas-table");
  fs::create_directories(dir);
  const std::string db = (dir / "a.db").string();
  const CliResult r = run_cli("atlas --table 'links<3' --db '" + db + "'", "", 300);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("1 inputs"), std::string::npos) << r.out;
  const CliResult s =
      run_cli("atlas --summary --format csv --db '" + db + "' --against '" + fs::absolute(table).string() + "'");
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_NE(s.out.find("\n2^2_1,2^2_1,"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find(",25.1415,1.00"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find(",25.1334,"), std::string::npos) << s.out;
  EXPECT_EQ(run_cli("atlas --table 'links<=x' --db '" + db + "'").code, 2);

  // Shipped: the final curve at thickness 1/2 and its row, measured again from the file.
  const fs::path shipped = dir / "shipped";
  const CliResult e = run_cli("atlas --db '" + db + "' --export '" + shipped.string() + "'");
  ASSERT_EQ(e.code, 0) << e.out << e.err;
  const auto rows = atlas::read_shipped(shipped.string());
  ASSERT_EQ(rows.size(), 1u);
  const atlas::ShippedRow& row = rows[0];
  EXPECT_EQ(row.name, "2^2_1");
  EXPECT_EQ(row.components, 2);
  const geom::Link curve = io::read_curve_file((shipped / row.curve).string());
  const auto measured = thickness::measure_thickness(curve);
  EXPECT_NEAR(measured.thickness, 0.5, 1e-9);
  EXPECT_NEAR(measured.ropelength, row.rop_p, 1e-9 * row.rop_p);
  EXPECT_NEAR(row.rop_p, 25.1648, 0.01);
  EXPECT_GT(row.struts, 0);
  EXPECT_NE(row.command.find("taut atlas '2^2_1' --db atlas.sqlite"), std::string::npos) << row.command;
  EXPECT_NE(row.machine.find("cores"), std::string::npos) << row.machine;
  EXPECT_FALSE(row.finished_at.empty());
  // A folder that is not a shipped atlas is not written into.
  const fs::path other = dir / "other";
  fs::create_directories(other);
  std::ofstream(other / "mine.txt") << "a user's file\n";
  EXPECT_EQ(run_cli("atlas --db '" + db + "' --export '" + other.string() + "'").code, 2);
  EXPECT_FALSE(fs::exists(other / "atlas.csv"));
  // Imported into a new database, the row is not run again.
  const std::string db2 = (dir / "b.db").string();
  ASSERT_EQ(run_cli("atlas --db '" + db2 + "' --import '" + shipped.string() + "'").code, 0);
  const CliResult again = run_cli("atlas --table 'links<3' --db '" + db2 + "'", "", 300);
  ASSERT_EQ(again.code, 0) << again.out << again.err;
  EXPECT_NE(again.out.find("1 done earlier, 0 to run"), std::string::npos) << again.out;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace taut::test
