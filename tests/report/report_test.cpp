#include "taut/report/report.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "support/cli.hpp"
#include "support/temp_dir.hpp"
#include "taut/catalog/builtin.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/report/frames.hpp"
#include "taut/tighten/run_directory.hpp"

namespace taut::report {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// The JSON the page's viewer reads.
nlohmann::json embedded_data(const std::string& html) {
  const std::string open = "<script id=\"taut-data\" type=\"application/json\">";
  const size_t a = html.find(open);
  EXPECT_NE(a, std::string::npos);
  const size_t b = html.find("</script>", a);
  std::string text = html.substr(a + open.size(), b - a - open.size());
  return nlohmann::json::parse(text);
}

// Nothing in the page may load from elsewhere: no src/href attributes, no URLs but the SVG
// namespace.
void expect_self_contained(const std::string& html) {
  EXPECT_NE(html.find("Content-Security-Policy\" content=\"default-src 'none'"), std::string::npos);
  EXPECT_EQ(html.find(" src="), std::string::npos);
  EXPECT_EQ(html.find(" href="), std::string::npos);
  const std::string without_namespace =
      std::regex_replace(html, std::regex("http://www\\.w3\\.org/[0-9]+/svg"), "");
  EXPECT_EQ(without_namespace.find("https://"), std::string::npos);
  EXPECT_EQ(without_namespace.find("<link"), std::string::npos);
}

TEST(Report, TightenRunHasTubeStrutsFramesPlotsAndSummary) {
  const fs::path dir = test::fresh_dir("report-tighten");
  const geom::Link trefoil = catalog::builtin_curve("trefoil:90");
  io::write_curve_file((dir / "final.vect").string(), trefoil, io::CurveFormat::vect, true);
  write(
      dir / "summary.json",
      R"({"input": "builtin:trefoil:90", "ropelength": 40.5, "stages": [{"steps": 3, "vertices": 90}],
                                  "options": "tau=1 </script> stays text"})");
  write(dir / "log.csv",
        "step,wall_s,cpu_s,length,thickness,ropelength,residual\n1,0.1,0.1,41,1,41,0.5\n2,0.2,0.2,"
        "40.5,1,40.5,0.01\n");
  FrameRecorder frames;
  frames.record(0, trefoil);
  frames.record(2, trefoil);
  write(dir / "frames.json", frames.to_json("step"));

  const Report r = build_report(dir.string());
  EXPECT_EQ(r.kind, RunKind::tighten);
  EXPECT_EQ(r.frames, 2);
  EXPECT_GT(r.struts, 0);
  EXPECT_EQ(r.html.rfind("<!DOCTYPE html>", 0), 0u);
  expect_self_contained(r.html);
  // The summary is a table; the text of a field cannot close the script or inject markup.
  EXPECT_NE(r.html.find("<h3>stages</h3>"), std::string::npos);
  EXPECT_NE(r.html.find("<th>ropelength</th><td>40.5</td>"), std::string::npos);
  EXPECT_NE(r.html.find("&lt;/script&gt; stays text"), std::string::npos);
  // Contact map, curvature and four convergence plots, inline (in the page, not the viewer's script).
  const std::string page = r.html.substr(0, r.html.find("<script"));
  size_t svgs = 0;
  for (size_t at = 0; (at = page.find("<svg ", at)) != std::string::npos; ++at) ++svgs;
  EXPECT_EQ(svgs, 6u);
  const nlohmann::json data = embedded_data(r.html);
  EXPECT_EQ(data["kind"], "tighten");
  EXPECT_EQ(data["curve"]["components"][0]["points"].size(), 3u * 90);
  EXPECT_EQ(data["curve"]["curvature"][0].size(), 90u);
  EXPECT_EQ(data["struts"].size(), 6u * static_cast<size_t>(r.struts));
  EXPECT_EQ(data["frames"].size(), 2u);
  EXPECT_TRUE(data["surface"].is_null());
  EXPECT_GT(data["radius"].get<double>(), 0);
  fs::remove_all(dir);
}

TEST(Report, AdsorbRunShowsItsSurface) {
  const fs::path dir = test::fresh_dir("report-adsorb");
  geom::Link circle = catalog::builtin_curve("circle:60");
  for (int i = 0; i < 60; ++i) circle.components[0].vertices.row(i) *= 1.3;
  io::write_curve_file((dir / "final.vect").string(), circle, io::CurveFormat::vect, true);
  write(dir / "summary.json",
        R"({"input": "a circle", "surface": "sphere:1.3,0,0,0", "thickness": 0.2})");
  write(dir / "log.csv",
        "stage,iteration,bending,proximity,attraction,B_inf,C_inf,step,zeta\n1,1,3,0.1,0,1e-3,1e-2,"
        "0.01,1\n");
  Report r = build_report(dir.string());
  EXPECT_EQ(r.kind, RunKind::adsorb);
  EXPECT_GT(r.surface_triangles, 1000);
  EXPECT_NE(r.html.find("rho_G along the curve (min"), std::string::npos);
  EXPECT_EQ(r.frames, 0);
  EXPECT_FALSE(r.notes.empty());  // no frames.json
  expect_self_contained(r.html);
  const nlohmann::json data = embedded_data(r.html);
  EXPECT_EQ(data["surface"]["triangles"].size(), 3u * static_cast<size_t>(r.surface_triangles));
  EXPECT_DOUBLE_EQ(data["radius"].get<double>(), 0.2);
  // A surface the report cannot make is a note, not a failure.
  write(dir / "summary.json",
        R"({"input": "a circle", "surface": "klein-bottle", "thickness": 0.2})");
  r = build_report(dir.string());
  EXPECT_EQ(r.surface_triangles, 0);
  ASSERT_GE(r.notes.size(), 1u);
  EXPECT_NE(r.notes.front().find("klein-bottle"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Report, MissingOrMalformedFilesAreNamed) {
  const fs::path dir = test::fresh_dir("report-bad");
  auto message = [&] {
    try {
      build_report(dir.string());
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message().find("log.csv"), std::string::npos);
  write(dir / "log.csv",
        "step,wall_s,cpu_s,length,thickness,ropelength,residual\n1,0.1,0.1,41,1,41,0.5\n");
  EXPECT_NE(message().find("summary.json"), std::string::npos);
  write(dir / "summary.json", "{ not json");
  EXPECT_NE(message().find("summary.json: expected JSON"), std::string::npos);
  write(dir / "summary.json", "{}");
  EXPECT_NE(message().find("final.vect"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Report, OptionsAreValidated) {
  EXPECT_THROW(ReportOptions{.surface_cells = 2}.validate(), std::invalid_argument);
  EXPECT_NO_THROW(ReportOptions{}.validate());
}

// The headline says what the run found, with summary.json's own figures; the stages come next
// and every field is folded away below.
TEST(Report, TheHeadlineHasTheRunsFiguresFromItsSummary) {
  const fs::path dir = test::fresh_dir("report-headline");
  tighten::RunRequest request;
  request.input = catalog::builtin_curve("trefoil:60");
  request.input_name = "trefoil:60";
  request.dir = dir.string();
  tighten::tighten_in_directory(request);
  const nlohmann::json summary = nlohmann::json::parse(test::slurp(dir / "summary.json"));
  const Report r = build_report(dir.string());
  auto field = [&](const std::string& key) {
    const std::string open = "<dd data-field=\"" + key + "\">";
    const size_t at = r.html.find(open);
    if (at == std::string::npos) return std::string("(missing)");
    return r.html.substr(at + open.size(), r.html.find("</dd>", at) - at - open.size());
  };
  EXPECT_EQ(field("type_final"), "3_1 (preserved)");
  EXPECT_EQ(field("ropelength"), fmt::format("{:.6g}", summary["ropelength"].get<double>()));
  EXPECT_EQ(field("residual"), fmt::format("{:.6g}", summary["residual"].get<double>()));
  EXPECT_EQ(field("vertices"), std::to_string(summary["vertices"].get<int>()));
  EXPECT_EQ(field("termination").rfind(summary["termination"].get<std::string>(), 0), 0u) << field("termination");
  const double smooth = std::stod(field("smooth_ropelength"));
  EXPECT_LT(smooth, summary["ropelength"].get<double>());  // the rounded curve is shorter per thickness
  EXPECT_GT(smooth, 0.98 * summary["ropelength"].get<double>());
  EXPECT_LT(r.html.find("dl class=\"headline\""), r.html.find("<h2>Stages</h2>"));
  EXPECT_LT(r.html.find("<h2>Stages</h2>"), r.html.find("All fields of summary.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace taut::report
