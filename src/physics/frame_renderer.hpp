#pragma once
// Pictures of a MuJoCo world, drawn off screen: MuJoCo's OpenGL renderer on an OSMesa context
// (Mesa's software GL, no display needed). Private to the physics module.

#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <vector>

struct osmesa_context;  // <GL/osmesa.h>'s OSMesaContext, kept out of this header

namespace llmbt::physics {

/// A free camera: it looks at `lookat` from `distance` metres; azimuth about +z from +x,
/// elevation negative when it looks down (MuJoCo's mjvCamera).
struct View {
  std::array<double, 3> lookat;
  double distance;
  double azimuth_deg;
  double elevation_deg;
};

struct Frame {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< 3 bytes a pixel, rows top to bottom
  /// Metres along the view axis, the same layout; only when asked for. Where nothing was
  /// drawn, the far clipping distance.
  std::vector<float> depth_m;
};

/// Draws frames of one model, `width` x `height` pixels. Several renderers may live in one
/// process: each has its own GL context and makes it current before it draws.
class FrameRenderer {
 public:
  /// Throws std::invalid_argument when the size is below 1 or past the model's offscreen buffer
  /// (`<visual><global offwidth offheight>`), std::runtime_error("cannot draw MuJoCo frames off
  /// screen: ...") when no GL context can be made. `model` must outlive the renderer.
  FrameRenderer(const mjModel* model, int width, int height);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  /// The world in `data` (positions computed, e.g. after mj_forward or mj_step) seen from `view`.
  Frame render(const mjData* data, const View& view, bool with_depth = false);
  /// Whether geoms of `group` (0 to mjNGROUP - 1) are drawn; all are, at first.
  void show_group(int group, bool shown);
  /// Whether lights cast shadows (they do, at first).
  void cast_shadows(bool on);

  /// A view that shows the whole scene from the robot's side: it looks at the centre of the
  /// bounding box of the model's geoms (planes left out, they have no end) from the side where
  /// `robot_base` stands, slightly from above, far enough for the box to fit.
  static View overview(const mjModel* model, const mjData* data, std::array<double, 3> robot_base);

 private:
  bool make_current();  // this renderer's GL context, drawing into window_
  std::vector<float> depth_in_metres(const std::vector<float>& gl_depth) const;

  const mjModel* model_;
  int width_, height_;
  std::array<std::uint8_t, 4> window_{};  // OSMesa's framebuffer: 1 x 1, unused
  osmesa_context* gl_ = nullptr;
  mjvScene scene_;
  mjrContext context_;
  mjvOption option_;
};

}  // namespace llmbt::physics
