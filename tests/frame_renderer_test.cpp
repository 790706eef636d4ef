// The physics world's pictures: MuJoCo drawing off screen through OSMesa (FrameRenderer) and
// the pixels as PNG (rgb_to_png). The scene is a floor, a red cube and a light, looked at from
// the front, so the colours and depths where the camera looks are known.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <stdexcept>

#include "../src/physics/frame_renderer.hpp"
#include "llmbt/render/png.hpp"

namespace {

using llmbt::physics::Frame;
using llmbt::physics::FrameRenderer;
using llmbt::physics::View;

// A 20 cm red cube standing at the origin on a grey floor, lit from the front and above.
// Without specular light the cube's face is plain red where the camera looks straight at it.
const char* kCube = R"(<mujoco model="cube">
  <visual><global offwidth="640" offheight="480"/></visual>
  <asset>
    <material name="red" rgba="1 0 0 1" specular="0"/>
    <material name="floor" rgba="0.7 0.7 0.7 1" specular="0"/>
  </asset>
  <worldbody>
    <light pos="-1 0 1.5" dir="1 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="3 3 0.1" material="floor"/>
    <body name="cube" pos="0 0 0.1">
      <geom type="box" size="0.1 0.1 0.1" material="red"/>
    </body>
  </worldbody>
</mujoco>)";

struct ModelFree {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataFree {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// `xml` compiled through MuJoCo's virtual file system; the test fails when it does not compile.
mjModel* load(const char* xml) {
  auto vfs = std::make_unique<mjVFS>();  // about 2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  const int size = static_cast<int>(std::strlen(xml));
  EXPECT_EQ(mj_makeEmptyFileVFS(vfs.get(), "cube.xml", size), 0);
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "cube.xml")], xml, size);
  char error[500] = "";
  mjModel* model = mj_loadXML("cube.xml", vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  EXPECT_NE(model, nullptr) << error;
  return model;
}

struct Pixel {
  int r, g, b;
};
Pixel at(const Frame& f, int x, int y) {
  const std::size_t i = 3 * (static_cast<std::size_t>(y) * f.width + x);
  return {f.rgb[i], f.rgb[i + 1], f.rgb[i + 2]};
}
bool reddish(Pixel p) { return p.r > 100 && p.r > 3 * p.g && p.r > 3 * p.b; }

// Big-endian 32 bits at `at` in `bytes`.
std::uint32_t word(const std::string& bytes, std::size_t at) {
  std::uint32_t w = 0;
  for (std::size_t k = 0; k < 4; ++k) w = w << 8 | static_cast<unsigned char>(bytes[at + k]);
  return w;
}

class FrameRendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_.reset(load(kCube));
    ASSERT_NE(model_, nullptr);
    data_.reset(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());
  }
  std::unique_ptr<mjModel, ModelFree> model_;
  std::unique_ptr<mjData, DataFree> data_;
  // From 1 m in front of the cube (-x side), level with its centre: its face is 0.9 m away.
  const View front_{{0, 0, 0.1}, 1.0, 0, 0};
};

TEST_F(FrameRendererTest, SeesTheRedCubeWhereItLooksAndNotInTheCorners) {
  FrameRenderer renderer(model_.get(), 160, 120);
  const Frame f = renderer.render(data_.get(), front_);
  ASSERT_EQ(f.width, 160);
  ASSERT_EQ(f.height, 120);
  ASSERT_EQ(f.rgb.size(), 160u * 120 * 3);
  EXPECT_TRUE(f.depth_m.empty());
  const Pixel centre = at(f, 80, 60), top = at(f, 2, 2), bottom = at(f, 2, 117);
  EXPECT_TRUE(reddish(centre)) << centre.r << " " << centre.g << " " << centre.b;
  EXPECT_FALSE(reddish(top)) << top.r << " " << top.g << " " << top.b;
  EXPECT_FALSE(reddish(bottom)) << bottom.r << " " << bottom.g << " " << bottom.b;
  // Rows run top to bottom: the empty sky above (black), the grey floor below.
  EXPECT_LT(top.r + top.g + top.b, 30);
  EXPECT_GT(bottom.g, 40);
  EXPECT_NEAR(bottom.r, bottom.g, 10);
}

TEST_F(FrameRendererTest, DepthIsTheDistanceAlongTheViewAxisInMetres) {
  FrameRenderer renderer(model_.get(), 160, 120);
  const Frame f = renderer.render(data_.get(), front_, true);
  ASSERT_EQ(f.depth_m.size(), 160u * 120);
  EXPECT_NEAR(f.depth_m[60 * 160 + 80], 0.9, 0.02);
  // Off the centre the face is as far along the view axis (not along the ray).
  EXPECT_NEAR(f.depth_m[60 * 160 + 90], 0.9, 0.02);
  // Where nothing was drawn: the far clipping distance.
  const double far = model_->vis.map.zfar * model_->stat.extent;
  EXPECT_NEAR(f.depth_m[2 * 160 + 2], far, 0.01 * far);
}

TEST_F(FrameRendererTest, AFrameMustFitTheModelsOffscreenBuffer) {
  EXPECT_THROW(FrameRenderer(model_.get(), 641, 120), std::invalid_argument);
  EXPECT_THROW(FrameRenderer(model_.get(), 160, 481), std::invalid_argument);
  EXPECT_THROW(FrameRenderer(model_.get(), 0, 120), std::invalid_argument);
  FrameRenderer largest(model_.get(), 640, 480);
  EXPECT_TRUE(reddish(at(largest.render(data_.get(), front_), 320, 240)));
}

TEST_F(FrameRendererTest, SeveralRenderersTakeTurns) {
  FrameRenderer small(model_.get(), 160, 120);
  const Frame first = small.render(data_.get(), front_);
  {
    FrameRenderer other(model_.get(), 200, 100);
    const View beside{{0, 0, 0.1}, 1.0, 90, -20};  // from the -y side, a little above
    EXPECT_TRUE(reddish(at(other.render(data_.get(), beside), 100, 50)));
    EXPECT_EQ(small.render(data_.get(), front_).rgb, first.rgb);
  }
  EXPECT_EQ(small.render(data_.get(), front_).rgb, first.rgb);
}

TEST_F(FrameRendererTest, TheOverviewLooksAtTheSceneFromTheRobotsSide) {
  // The floor has no end and is left out: the box around the scene is the cube's sphere.
  const View from_west = FrameRenderer::overview(model_.get(), data_.get(), {-2, 0, 0});
  EXPECT_NEAR(from_west.lookat[0], 0, 1e-9);
  EXPECT_NEAR(from_west.lookat[1], 0, 1e-9);
  EXPECT_NEAR(from_west.lookat[2], 0.1, 1e-9);
  EXPECT_NEAR(from_west.azimuth_deg, 0, 1e-9);
  EXPECT_LT(from_west.elevation_deg, 0);  // from above
  EXPECT_GT(from_west.distance, std::sqrt(3) * 0.1);
  EXPECT_LT(from_west.distance, 2);
  const View from_south = FrameRenderer::overview(model_.get(), data_.get(), {0, -3, 0});
  EXPECT_NEAR(from_south.azimuth_deg, 90, 1e-9);

  FrameRenderer renderer(model_.get(), 160, 120);
  const Frame f = renderer.render(data_.get(), from_west);
  EXPECT_TRUE(reddish(at(f, 80, 60)));
  EXPECT_FALSE(reddish(at(f, 2, 2)));  // all of the cube fits, with room around it
  EXPECT_FALSE(reddish(at(f, 157, 117)));
}

TEST_F(FrameRendererTest, AFrameBecomesAPngOfItsSize) {
  FrameRenderer renderer(model_.get(), 160, 120);
  const Frame f = renderer.render(data_.get(), front_);
  const std::string png = llmbt::render::rgb_to_png(f.rgb, f.width, f.height);
  ASSERT_GT(png.size(), 33u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(word(png, 16), 160u);
  EXPECT_EQ(word(png, 20), 120u);
}

TEST(RgbToPng, RefusesPixelsThatAreNotThePictureSize) {
  using llmbt::render::rgb_to_png;
  const std::vector<std::uint8_t> six(6, 255);
  EXPECT_EQ(word(rgb_to_png(six, 2, 1), 16), 2u);
  EXPECT_EQ(word(rgb_to_png(six, 1, 2), 20), 2u);
  EXPECT_THROW(rgb_to_png(six, 3, 1), std::invalid_argument);
  EXPECT_THROW(rgb_to_png(six, 0, 2), std::invalid_argument);
  EXPECT_THROW(rgb_to_png({}, 0, 0), std::invalid_argument);
  EXPECT_THROW(rgb_to_png(std::vector<std::uint8_t>(std::size_t{3} * 32768), 32768, 1),
               std::invalid_argument);
  EXPECT_THROW(rgb_to_png(six, -2, -1), std::invalid_argument);
}

}  // namespace
