// FrameRenderer (frame_renderer.hpp): MuJoCo's renderer drawing into its offscreen framebuffer
// on an OSMesa GL context, then reading the pixels back.
#include "frame_renderer.hpp"

#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace llmbt::physics {
namespace {

// Room for the model's geoms and the decorations MuJoCo adds (contact points, frames, ...).
constexpr int kMaxSceneGeoms = 4000;

[[noreturn]] void cannot(const std::string& why) {
  throw std::runtime_error("cannot draw MuJoCo frames off screen: " + why);
}

// GL's rows run bottom to top; a Frame's top to bottom.
template <typename T>
void flip_rows(std::vector<T>& pixels, std::size_t row_length) {
  const std::size_t rows = pixels.size() / row_length;
  for (std::size_t top = 0, bottom = rows - 1; top < bottom; ++top, --bottom)
    std::swap_ranges(pixels.begin() + top * row_length, pixels.begin() + (top + 1) * row_length,
                     pixels.begin() + bottom * row_length);
}

std::string size_text(int width, int height) {
  return std::to_string(width) + " x " + std::to_string(height);
}

}  // namespace

FrameRenderer::FrameRenderer(const mjModel* model, int width, int height)
    : model_(model), width_(width), height_(height) {
  const int most_wide = model->vis.global.offwidth, most_high = model->vis.global.offheight;
  if (width < 1 || height < 1 || width > most_wide || height > most_high)
    throw std::invalid_argument("a frame of " + size_text(width, height) +
                                " pixels does not fit the model's offscreen buffer of " +
                                size_text(most_wide, most_high) +
                                " (<visual><global offwidth offheight>)");
  // MuJoCo draws into a framebuffer of its own, with depth and stencil; OSMesa's, which it needs
  // to make the context current, stays unused: one pixel of colour alone.
  gl_ = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (!gl_) cannot("OSMesa made no GL context");
  if (!make_current()) {
    OSMesaDestroyContext(gl_);
    cannot("OSMesa could not make its GL context current");
  }
  mjv_defaultOption(&option_);
  mjv_defaultScene(&scene_);
  mjv_makeScene(model, &scene_, kMaxSceneGeoms);
  mjr_defaultContext(&context_);
  // MuJoCo loads the GL functions itself, through OSMesaGetProcAddress when OSMesa is linked.
  mjr_makeContext(model, &context_, mjFONTSCALE_100);
}

FrameRenderer::~FrameRenderer() {
  // The context's GL objects belong to this renderer's GL context: free them while it is
  // current (another renderer may have drawn since).
  if (make_current()) mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
  OSMesaDestroyContext(gl_);
}

bool FrameRenderer::make_current() {
  return OSMesaMakeCurrent(gl_, window_.data(), GL_UNSIGNED_BYTE, 1, 1) == GL_TRUE;
}

void FrameRenderer::show_group(int group, bool shown) {
  if (group >= 0 && group < mjNGROUP) option_.geomgroup[group] = shown ? 1 : 0;
}

void FrameRenderer::cast_shadows(bool on) { scene_.flags[mjRND_SHADOW] = on ? 1 : 0; }

Frame FrameRenderer::render(const mjData* data, const View& view, bool with_depth) {
  if (!make_current()) cannot("OSMesa could not make its GL context current");
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  std::copy(view.lookat.begin(), view.lookat.end(), camera.lookat);
  camera.distance = view.distance;
  camera.azimuth = view.azimuth_deg;
  camera.elevation = view.elevation_deg;
  mjvPerturb perturb;
  mjv_defaultPerturb(&perturb);
  // mjv_updateScene takes mjData* for scratch space (its stack); it leaves the simulation state
  // as it was.
  mjv_updateScene(model_, const_cast<mjData*>(data), &option_, &perturb, &camera, mjCAT_ALL,
                  &scene_);
  const mjrRect viewport{0, 0, width_, height_};
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  mjr_render(viewport, &scene_, &context_);

  const std::size_t pixels = static_cast<std::size_t>(width_) * height_;
  Frame frame{width_, height_, std::vector<std::uint8_t>(pixels * 3), {}};
  std::vector<float> gl_depth(with_depth ? pixels : 0);
  mjr_readPixels(frame.rgb.data(), with_depth ? gl_depth.data() : nullptr, viewport, &context_);
  flip_rows(frame.rgb, static_cast<std::size_t>(width_) * 3);
  if (with_depth) {
    flip_rows(gl_depth, static_cast<std::size_t>(width_));
    frame.depth_m = depth_in_metres(gl_depth);
  }
  return frame;
}

// GL's depth buffer holds d in [0, 1], not linear in distance: with the near and far planes n
// and f of MuJoCo's perspective projection, the distance along the view axis is
// n f / (f - d (f - n)).
std::vector<float> FrameRenderer::depth_in_metres(const std::vector<float>& gl_depth) const {
  const double extent = model_->stat.extent;
  const double near = model_->vis.map.znear * extent, far = model_->vis.map.zfar * extent;
  std::vector<float> metres(gl_depth.size());
  std::transform(gl_depth.begin(), gl_depth.end(), metres.begin(), [&](float d) {
    return static_cast<float>(near * far / (far - d * (far - near)));
  });
  return metres;
}

View FrameRenderer::overview(const mjModel* model, const mjData* data,
                             std::array<double, 3> robot_base) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::array<double, 3> low{inf, inf, inf}, high{-inf, -inf, -inf};
  for (int g = 0; g < model->ngeom; ++g) {
    if (model->geom_type[g] == mjGEOM_PLANE) continue;
    const double radius = model->geom_rbound[g];  // the geom's bounding sphere
    for (int k = 0; k < 3; ++k) {
      low[k] = std::min(low[k], data->geom_xpos[3 * g + k] - radius);
      high[k] = std::max(high[k], data->geom_xpos[3 * g + k] + radius);
    }
  }
  // A model of planes alone: MuJoCo's own estimate of its centre and size.
  std::array<double, 3> centre{model->stat.center[0], model->stat.center[1], model->stat.center[2]};
  double radius = model->stat.extent;
  if (low[0] <= high[0]) {
    for (int k = 0; k < 3; ++k) centre[k] = (low[k] + high[k]) / 2;
    radius = std::hypot(high[0] - low[0], high[1] - low[1], high[2] - low[2]) / 2;
  }
  // The camera stands on the robot's side and looks past the robot at the centre, from 30
  // degrees above, where the sphere around the box fills the vertical field of view with a
  // margin (frames are wider than high).
  const double half_fov = model->vis.global.fovy / 2 * std::numbers::pi / 180;
  View view{centre, 1.1 * radius / std::sin(half_fov), 0, -30};
  view.azimuth_deg =
      std::atan2(centre[1] - robot_base[1], centre[0] - robot_base[0]) * 180 / std::numbers::pi;
  return view;
}

}  // namespace llmbt::physics
