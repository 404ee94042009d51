// What `fb76 fidelity` computes: the least-squares line, the ratio of two jobs' times and its
// range over the cost table, the plot's picture, and the command as a user runs it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "emu/commands/fidelity_report.hpp"
#include "emu/commands/line_fit.hpp"
#include "emu/commands/plot.hpp"
#include "emu/commands/time_ratio.hpp"
#include "framebuffer/output_file.hpp"
#include "support/picture_file.hpp"
#include "support/program.hpp"
#include "support/temp_dir.hpp"

namespace fb76 {
namespace {

// ---- the line ----

TEST(FidelityLineFit, PointsOnALineGiveItExactly) {
  const std::vector<double> x{0, 1, 2, 3, 4}, y{3, 5, 7, 9, 11};  // y = 3 + 2 x
  const LineFit f = fit_line(x, y);
  EXPECT_DOUBLE_EQ(f.slope, 2);
  EXPECT_DOUBLE_EQ(f.intercept, 3);
  EXPECT_DOUBLE_EQ(f.r_squared, 1);
  ASSERT_EQ(f.residuals.size(), 5u);
  for (const double r : f.residuals) EXPECT_NEAR(r, 0, 1e-12);
}

// The textbook set: means 3 and 4, Sxy = 6, Sxx = 10, so slope 0.6 and intercept 2.2; the
// residuals -0.8, 0.6, 1.0, -0.6, -0.2 square to 2.4 against a total of 6: R² = 0.6.
TEST(FidelityLineFit, ANoisySetGivesTheTextbookNumbers) {
  const std::vector<double> x{1, 2, 3, 4, 5}, y{2, 4, 5, 4, 5};
  const LineFit f = fit_line(x, y);
  EXPECT_NEAR(f.slope, 0.6, 1e-12);
  EXPECT_NEAR(f.intercept, 2.2, 1e-12);
  EXPECT_NEAR(f.r_squared, 0.6, 1e-12);
  const double expected[] = {-0.8, 0.6, 1.0, -0.6, -0.2};
  for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(f.residuals[k], expected[k], 1e-12) << k;
  EXPECT_NEAR(f.at(10), 8.2, 1e-12);
}

TEST(FidelityLineFit, TooFewOrDegeneratePointsAreRefused) {
  EXPECT_THROW(fit_line(std::vector<double>{1}, std::vector<double>{1}), std::invalid_argument);
  EXPECT_THROW(fit_line(std::vector<double>{1, 2}, std::vector<double>{1}), std::invalid_argument);
  EXPECT_THROW(fit_line(std::vector<double>{2, 2, 2}, std::vector<double>{1, 2, 3}), std::invalid_argument);
}

// ---- the ratio and its range ----

// Counts in every part and of every kind.
JobCounts busy_job() {
  JobCounts j;
  std::uint64_t n = 1000;
  for (PartCounts& p : j.parts) {
    p.ops = FloatOps{n, 2 * n, 3, 5, 7, 11};
    for (std::uint64_t& e : p.events) e = n / 10 + 1;
    p.bus_cycles = 3 * n;
    n += 777;
  }
  return j;
}

TEST(FidelityRatio, ColumnsOfTheTableTimeAJobAsTheClockDoes) {
  const JobCounts j = busy_job();
  const Span t = emulated_time(j).total();
  EXPECT_NEAR(job_seconds(j, cost_column(&CostEntry::nominal)), t.nominal, 1e-12 * t.nominal);
  EXPECT_NEAR(job_seconds(j, cost_column(&CostEntry::low)), t.low, 1e-12 * t.low);
  EXPECT_NEAR(job_seconds(j, cost_column(&CostEntry::high)), t.high, 1e-12 * t.high);
}

// A job of adds against one of multiplies: each table gives add / multiply, and the extremes
// are the add's low over the multiply's high and the add's high over the multiply's low.
TEST(FidelityRatio, AddsAgainstMultipliesWorkedOutByHand) {
  JobCounts adds, muls;
  adds[Part::shading].ops.add = 3000;
  muls[Part::subdivision].ops.mul = 1000;
  const CostEntry &a = cost(Cost::fp_add), &m = cost(Cost::fp_mul);
  const RatioRange r = time_ratio(adds, muls);
  EXPECT_NEAR(r.nominal, 3 * a.nominal / m.nominal, 1e-12);
  EXPECT_NEAR(r.low_table, 3 * a.low / m.low, 1e-12);
  EXPECT_NEAR(r.high_table, 3 * a.high / m.high, 1e-12);
  EXPECT_NEAR(r.least, 3 * a.low / m.high, 1e-12);
  EXPECT_NEAR(r.most, 3 * a.high / m.low, 1e-12);
  // So the two tables' ratios are not its bounds.
  EXPECT_LT(r.least, std::min(r.low_table, r.high_table));
  EXPECT_GT(r.most, std::max(r.low_table, r.high_table));
}

// An event's time is its instruction count times the instruction's time: both at their high
// values make the greatest ratio.
TEST(FidelityRatio, AnEventsCornerTakesBothOfItsEntries) {
  JobCounts visits, adds;
  visits[Part::subdivision][Cost::visit_instructions] = 100;
  adds[Part::shading].ops.add = 100;
  const CostEntry &v = cost(Cost::visit_instructions), &i = cost(Cost::instruction), &a = cost(Cost::fp_add);
  const RatioRange r = time_ratio(visits, adds);
  EXPECT_NEAR(r.most, v.high * i.high / a.low, 1e-12);
  EXPECT_NEAR(r.least, v.low * i.low / a.high, 1e-12);
}

TEST(FidelityRatio, AJobAgainstItselfIsOneEverywhere) {
  const RatioRange r = time_ratio(busy_job(), busy_job());
  for (const double q : {r.nominal, r.low_table, r.high_table, r.least, r.most}) EXPECT_NEAR(q, 1, 1e-12);
}

TEST(FidelityRatio, ARatioLiesInItsRange) {
  JobCounts more = busy_job();
  more[Part::texture].ops.trig += 5000;
  more[Part::texture][Cost::texel_instructions] += 90000;
  const RatioRange r = time_ratio(more, busy_job());
  EXPECT_GT(r.nominal, 1);
  for (const double q : {r.nominal, r.low_table, r.high_table}) {
    EXPECT_LE(r.least, q);
    EXPECT_GE(r.most, q);
  }
}

TEST(FidelityRatio, AReferenceThatTakesNoTimeIsRefused) {
  EXPECT_THROW(time_ratio(busy_job(), JobCounts{}), std::invalid_argument);
}

// ---- the plot ----

TEST(FidelityPlot, AxesEndOnARoundNumber) {
  const Axis a = axis_to(72.2, "x");
  EXPECT_DOUBLE_EQ(a.max, 80);
  EXPECT_DOUBLE_EQ(a.step, 10);
  const Axis b = axis_to(57.1, "y");
  EXPECT_DOUBLE_EQ(b.max, 60);
  EXPECT_DOUBLE_EQ(b.step, 10);
  const Axis c = axis_to(0.9, "z");
  EXPECT_NEAR(c.max, 0.9, 1e-12);
  EXPECT_NEAR(c.step, 0.1, 1e-12);
  for (const double largest : {0.013, 1.0, 7.7, 31.0, 99.0, 4.2e5}) {
    const Axis d = axis_to(largest, "");
    EXPECT_GE(d.max, largest);
    EXPECT_GE(d.max / d.step, 4 - 1e-9) << largest;
    EXPECT_LE(d.max / d.step, 10 + 1e-9) << largest;
  }
}

ScatterPlot sample_plot() {
  ScatterPlot p;
  p.title = "test";
  p.x = axis_to(80, "x");
  p.y = axis_to(60, "y");
  p.points = {{10, 40}, {40, 20}, {70, 55}};
  p.line = PlotLine{5, 0.5};  // well away from the points but for where it crosses them
  p.width = 640, p.height = 480;
  return p;
}

struct Picture {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> bytes;
  Rgb at(Pixel q) const {
    const std::size_t i = (static_cast<std::size_t>(q.y) * width + q.x) * 3;
    return {bytes[i], bytes[i + 1], bytes[i + 2]};
  }
};

Picture read_png(const std::filesystem::path& path) {
  const test::PictureFile file = test::read_picture_file(path);
  return {file.layout.width, file.layout.height, file.layout.channels, file.integers<std::uint8_t>()};
}

TEST(FidelityPlot, ThePngShowsThePointsAndTheLineWhereTheyBelong) {
  test::TempDir dir;
  const ScatterPlot plot = sample_plot();
  write_scatter_plot(plot, dir / "plot.png");
  const Picture png = read_png(dir / "plot.png");
  ASSERT_EQ(png.width, 640);
  ASSERT_EQ(png.height, 480);
  ASSERT_EQ(png.channels, 3);
  for (const PlotPoint& q : plot.points) {
    const Pixel at = plot_pixel(plot, q.x, q.y);
    EXPECT_EQ(png.at(at), kPointColour) << q.x << ", " << q.y;
    EXPECT_EQ(png.at({at.x + 3, at.y}), kPointColour) << "the marker is a disc, not a dot";
  }
  // On the line, x = 25 and x = 60: y = 17.5 and 35.
  EXPECT_EQ(png.at(plot_pixel(plot, 25, 17.5)), kLineColour);
  EXPECT_EQ(png.at(plot_pixel(plot, 60, 35)), kLineColour);
  // Off both, between grid lines.
  EXPECT_EQ(png.at(plot_pixel(plot, 55, 45)), kPlotBackground);
  EXPECT_EQ(png.at(plot_pixel(plot, 35, 5)), kPlotBackground);
  // The origin is on both axes.
  EXPECT_EQ(png.at(plot_pixel(plot, 0, 0)), kPlotInk);
}

TEST(FidelityPlot, TheTickLabelsAreDrawn) {
  const ScatterPlot plot = sample_plot();
  const std::vector<std::uint8_t> bytes = draw_scatter_plot(plot);
  // Below the x axis's tick at 40: the label "40" in dark ink.
  const Pixel tick = plot_pixel(plot, 40, 0);
  int dark = 0;
  for (int y = tick.y + 8; y < tick.y + 30; ++y)
    for (int x = tick.x - 12; x <= tick.x + 12; ++x) dark += bytes[(static_cast<std::size_t>(y) * plot.width + x) * 3] < 100;
  EXPECT_GT(dark, 10);
}

TEST(FidelityPlot, AMissingFontIsAClearErrorAndWritesNothing) {
  test::TempDir dir;
  ScatterPlot plot = sample_plot();
  plot.font = (dir / "no-such-font.ttf").string();
  try {
    write_scatter_plot(plot, dir / "plot.png");
    FAIL() << "no error";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("fonts-dejavu-core"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

// ---- the report ----

TEST(FidelityReport, TheRatiosNeedThePlainTeapotFirst) {
  TimedJob textured;
  textured.textured = true;
  textured.counts[Part::texture].ops.add = 1;
  std::ostringstream os;
  EXPECT_THROW(print_ratios(os, {textured}), std::invalid_argument);
}

TEST(FidelityReport, TheCostTableHasEveryEntry) {
  std::ostringstream os;
  print_cost_table(os);
  for (const CostEntry& e : cost_table()) EXPECT_NE(os.str().find(e.name), std::string::npos) << e.name;
}

// ---- the command ----

TEST(FidelityCli, QuickRunWritesThePlotAndTheTables) {
  test::TempDir dir;
  const test::ProgramRun r = test::run_fb76("fidelity --quick --out " + dir.path().string() + " --fixtures " +
                                            FB76_SOURCE_DIR "/fixtures --markdown " + (dir / "t.md").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const Picture png = read_png(dir / "fidelity-area.png");
  EXPECT_EQ(png.width, 800);
  EXPECT_EQ(png.height, 560);
  const Picture host = read_png(dir / "host-time-area.png");
  EXPECT_EQ(host.width, 800);
  EXPECT_EQ(host.height, 560);
  std::ifstream in(dir / "t.md");
  const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* text : {"| teapot | neither |", "| fig2 | texture |", "| fig8 | reflection |",
                           "Least-squares line", "| FP multiply |", "fidelity-area.png",
                           "| fig2, texture point |", "| fig8, environment point |"})
    EXPECT_NE(md.find(text), std::string::npos) << text << "\n" << md;
  EXPECT_NE(r.output.find("| fig2 | texture |"), std::string::npos) << "the tables go to standard output";
}

TEST(FidelityCli, HelpNamesTheOptions) {
  const test::ProgramRun r = test::run_fb76("fidelity --help");
  EXPECT_EQ(r.status, 0);
  for (const char* option : {"--out", "--fixtures", "--sizes", "--quick", "--markdown", "--font"})
    EXPECT_NE(r.output.find(option), std::string::npos) << option;
}

}  // namespace
}  // namespace fb76
