// The offscreen renderer: colours and thicknesses where MODEL.md section 8 puts them, periodic images,
// empty states, bad input, PNG metadata, and a golden image against rendering changes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "host/pictures/network_picture.hpp"
#include "host/pictures/state_picture.hpp"
#include "render/gl_renderer.hpp"
#include "render/png_writer.hpp"
#include "state_builder.hpp"

namespace cohdem {
namespace {

namespace fs = std::filesystem;
using render::Image;
using render::Picture;

// Disks (reduced x, y, diameter) in an L x L cell and contacts (i, j, F_N).
SystemState small_state(double l, const std::vector<std::array<double, 3>>& disks,
                        const std::vector<std::tuple<int, int, double>>& pairs) {
  SystemState st = test::disks_in_cell(l, disks, true);
  for (const auto& [i, j, f] : pairs) test::add_pair(st, i, j, f);
  return st;
}

// Pixel (column, row from the top) of a world point.
std::pair<int, int> pixel_of(const Picture& p, double x, double y) {
  const double u = (x - p.world[0]) / (p.world[2] - p.world[0]), v = (y - p.world[1]) / (p.world[3] - p.world[1]);
  return {int(p.viewport[0] + u * p.viewport[2]), int(p.viewport[1] + (1 - v) * p.viewport[3])};
}

bool reddish(const std::uint8_t* c) { return c[0] > 150 && c[1] < 90 && c[2] < 90; }
bool greenish(const std::uint8_t* c) { return c[1] > 120 && c[0] < 90 && c[2] < 90; }

// Pixels of a colour along a vertical line through (column, row), within `reach` rows.
int run_length(const Image& im, int col, int row, int reach, bool (*is)(const std::uint8_t*)) {
  int n = 0;
  for (int r = row - reach; r <= row + reach; ++r) n += is(im.pixel(col, r));
  return n;
}

pictures::NetworkStyle style_of(int width) {
  pictures::NetworkStyle s;
  s.width_px = width;
  s.zero_force = 1e-9;
  s.title = "test";
  return s;
}

TEST(Render, CompressiveRedTensileGreenThickerForTheLargerForce) {
  // Three disks in a row: 0-1 compressive (F_N = 2), 1-2 tensile (F_N = -1).
  const SystemState st =
      small_state(10, {{{0.2, 0.5, 1.0}}, {{0.3, 0.5, 1.0}}, {{0.4, 0.5, 1.0}}}, {{0, 1, 2.0}, {1, 2, -1.0}});
  const Picture p = pictures::force_network(st, style_of(400));
  const Image im = render::render_picture(p);
  const auto [x01, y01] = pixel_of(p, 2.5, 5.0);
  const auto [x12, y12] = pixel_of(p, 3.5, 5.0);
  EXPECT_TRUE(reddish(im.pixel(x01, y01)));
  EXPECT_TRUE(greenish(im.pixel(x12, y12)));
  const int red = run_length(im, x01, y01, 20, reddish), green = run_length(im, x12, y12, 20, greenish);
  EXPECT_GT(red, green);  // twice the force: about twice as thick
  EXPECT_GE(green, 2);
  // Nothing coloured far from the disks.
  const auto [xf, yf] = pixel_of(p, 8.0, 2.0);
  EXPECT_FALSE(reddish(im.pixel(xf, yf)) || greenish(im.pixel(xf, yf)));
}

TEST(Render, AContactAcrossThePeriodicBoundaryAppearsAtBothSides) {
  const SystemState st = small_state(10, {{{0.03, 0.5, 1.0}}, {{0.97, 0.5, 1.0}}}, {{0, 1, 1.0}});
  const Picture p = pictures::force_network(st, style_of(400));
  const Image im = render::render_picture(p);
  const auto [xl, yl] = pixel_of(p, 0.1, 5.0);  // inside the left edge
  const auto [xr, yr] = pixel_of(p, 9.9, 5.0);  // inside the right edge
  const auto [xm, ym] = pixel_of(p, 5.0, 5.0);  // not across the middle of the cell
  EXPECT_TRUE(reddish(im.pixel(xl, yl)));
  EXPECT_TRUE(reddish(im.pixel(xr, yr)));
  EXPECT_FALSE(reddish(im.pixel(xm, ym)));
}

TEST(Render, AnEmptyStateRendersItsCellOnly) {
  const SystemState st = small_state(5, {}, {});
  const Picture p = pictures::force_network(st, style_of(200));
  const Image im = render::render_picture(p);
  ASSERT_EQ(im.width, 200);
  const auto [x, y] = pixel_of(p, 2.5, 2.5);
  const std::uint8_t* c = im.pixel(x, y);
  EXPECT_EQ(int(c[0]) + c[1] + c[2], 3 * 255);  // white inside
}

TEST(Render, ASizeOfZeroIsRefusedWithTheReason) {
  Picture p;
  p.width = 0;
  try {
    render::render_picture(p);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not positive"), std::string::npos) << e.what();
  }
  EXPECT_THROW(pictures::force_network(small_state(5, {}, {}), style_of(0)), std::invalid_argument);
}

class RenderFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("cohdem_render_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// A run file with one small state under the default scene.
std::string small_run(const fs::path& dir, Scene* scene) {
  *scene = parse_scene("[program]\nP_star = 0.1\n", "test.toml");
  const std::string file = (dir / "run.h5").string();
  RunFile::create(file, "");
  StateRecord r;
  r.state = small_state(10, {{{0.2, 0.5, 1.0}}, {{0.3, 0.5, 1.0}}, {{0.4, 0.5, 1.0}}}, {{0, 1, 2.0}, {1, 2, -1.0}});
  r.state.pressure = 0.1;
  r.label = "compression P*=0.1";
  r.summary.phi = 0.0236;
  RunFile::append(file, r, {});
  return file;
}

TEST_F(RenderFiles, ThePngCarriesTheStateInItsMetadata) {
  Scene scene;
  const std::string file = small_run(dir_, &scene);
  const std::string png = (dir_ / "net.png").string();
  PictureRequest request;
  request.style.width_px = 300;
  write_state_picture(file, scene, 0, request, png);
  std::vector<std::pair<std::string, std::string>> meta;
  const Image im = render::read_png(png, &meta);
  EXPECT_EQ(im.width, 300);
  std::map<std::string, std::string> m(meta.begin(), meta.end());
  EXPECT_EQ(m["N"], "3");
  EXPECT_EQ(m["P*"], "0.1");
  EXPECT_EQ(m["Phi"], "0.023600");
  EXPECT_FALSE(fs::exists(png + ".tmp"));
}

TEST_F(RenderFiles, BadInputNamesTheProblemAndWritesNothing) {
  Scene scene;
  const std::string file = small_run(dir_, &scene);
  const std::string png = (dir_ / "bad.png").string();
  EXPECT_THROW(write_state_picture((dir_ / "missing.h5").string(), scene, 0, {}, png), std::runtime_error);
  EXPECT_THROW(write_state_picture(file, scene, 3, {}, png), std::out_of_range);
  PictureRequest next;
  next.kind = PictureKind::displacements;  // the only state has no next one
  EXPECT_THROW(write_state_picture(file, scene, 0, next, png), std::out_of_range);
  PictureRequest increments;
  increments.kind = PictureKind::increments;  // no moduli stored
  EXPECT_THROW(write_state_picture(file, scene, 0, increments, png), std::runtime_error);
  EXPECT_FALSE(fs::exists(png));
}

// A golden image of a small fixed state: a change in rendering shows up here. Regenerate with
// COHDEM_UPDATE_GOLDEN=1 after an intended change, and look at the picture.
TEST(Render, GoldenImageOfASmallFixedState) {
  std::vector<std::array<double, 3>> disks;
  std::vector<std::tuple<int, int, double>> pairs;
  for (int k = 0; k < 12; ++k) {
    const double a = 2 * M_PI * k / 12;
    disks.push_back({{0.5 + 0.3 * std::cos(a), 0.5 + 0.3 * std::sin(a), 0.8 + 0.2 * (k % 3) / 2.0}});
    pairs.emplace_back(k, (k + 1) % 12, k % 4 == 3 ? -0.5 : (k % 4 == 2 ? 0.0 : 0.3 * (k + 1)));
  }
  disks.push_back({{0.02, 0.5, 0.5}});
  disks.push_back({{0.98, 0.5, 0.5}});
  pairs.emplace_back(12, 13, 2.0);  // across the boundary
  pictures::NetworkStyle style = style_of(256);
  style.title = "golden";
  const Image im = render::render_picture(pictures::force_network(small_state(6, disks, pairs), style));
  const std::string golden = COHDEM_TEST_DATA "/golden_network.png";
  if (std::getenv("COHDEM_UPDATE_GOLDEN")) render::write_png(golden, im, {});
  const Image ref = render::read_png(golden);
  ASSERT_EQ(ref.width, im.width);
  ASSERT_EQ(ref.height, im.height);
  // Budget: rasterizers may differ by a level here and there on edges, not in what is drawn.
  long total = 0, far = 0;
  for (std::size_t k = 0; k < im.rgba.size(); ++k) {
    const int d = std::abs(int(im.rgba[k]) - int(ref.rgba[k]));
    total += d;
    far += d > 64;
  }
  EXPECT_LT(double(total) / im.rgba.size(), 1.0) << "mean difference per channel";
  EXPECT_LT(double(far) / im.rgba.size(), 0.002) << "share of channels off by more than 64";
}

}  // namespace
}  // namespace cohdem
