// Offscreen MuJoCo rendering without a display or GPU: an OSMesa (software OpenGL) context and MuJoCo's
// offscreen buffer, with a camera that follows the trunk. One renderer per thread (OpenGL contexts are
// bound to the thread that made them current).
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <vector>

namespace aprl {

struct CameraSettings {
  double distance = 1.6;     // m from the tracked body
  double azimuth = 130.0;    // deg, 90 looks along +y (from the robot's right side)
  double elevation = -20.0;  // deg, negative looks down
};

class OffscreenRenderer {
 public:
  // A renderer for `model` (which must outlive it) drawing width x height frames; InputError when the size
  // exceeds the scene's offscreen buffer (<visual><global offwidth offheight>) or no context can be made.
  OffscreenRenderer(const mjModel* model, int width, int height, const CameraSettings& camera = {});
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Draws `data` with the camera tracking `body` and returns the frame: RGB, 8 bits each, top row first.
  const std::vector<uint8_t>& Render(const mjData* data, int body);
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  const mjModel* model_;
  int width_, height_;
  void* context_ = nullptr;  // OSMesaContext, kept opaque so the GL headers stay out of this header
  std::vector<uint8_t> gl_buffer_;
  mjvScene scene_;
  mjvCamera camera_;
  mjvOption option_;
  mjrContext render_context_;
  std::vector<uint8_t> bottom_up_, frame_;
};

}  // namespace aprl
