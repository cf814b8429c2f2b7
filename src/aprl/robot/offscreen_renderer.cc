#include "aprl/robot/offscreen_renderer.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <string>

#include "aprl/core/error.h"

namespace aprl {
namespace {

constexpr int kMaxGeoms = 2000;  // scene capacity; the grass scene has about 230 geoms

}  // namespace

OffscreenRenderer::OffscreenRenderer(const mjModel* model, int width, int height,
                                     const CameraSettings& camera)
    : model_(model), width_(width), height_(height) {
  const int max_width = model->vis.global.offwidth, max_height = model->vis.global.offheight;
  if (width < 16 || height < 16 || width > max_width || height > max_height) {
    throw InputError("video size " + std::to_string(width) + "x" + std::to_string(height) +
                     " must be at least 16x16 and fit the scene's offscreen buffer " +
                     std::to_string(max_width) + "x" + std::to_string(max_height) +
                     " (<visual><global offwidth offheight>)");
  }
  OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (context == nullptr) throw InputError("cannot create an OSMesa context (is libosmesa6 installed?)");
  context_ = context;
  gl_buffer_.resize(static_cast<size_t>(width) * height * 4);
  if (!OSMesaMakeCurrent(context, gl_buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(context);
    throw InputError("cannot make the OSMesa context current");
  }
  mjv_defaultScene(&scene_);
  mjv_defaultCamera(&camera_);
  mjv_defaultOption(&option_);
  mjr_defaultContext(&render_context_);
  mjv_makeScene(model, &scene_, kMaxGeoms);
  mjr_makeContext(model, &render_context_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &render_context_);
  camera_.type = mjCAMERA_TRACKING;
  camera_.distance = camera.distance;
  camera_.azimuth = camera.azimuth;
  camera_.elevation = camera.elevation;
  bottom_up_.resize(static_cast<size_t>(width) * height * 3);
  frame_.resize(bottom_up_.size());
}

OffscreenRenderer::~OffscreenRenderer() {
  mjr_freeContext(&render_context_);
  mjv_freeScene(&scene_);
  OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

const std::vector<uint8_t>& OffscreenRenderer::Render(const mjData* data, int body) {
  camera_.trackbodyid = body;
  // mjv_updateScene only reads data; its signature predates const-correctness
  mjv_updateScene(model_, const_cast<mjData*>(data), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_render(viewport, &scene_, &render_context_);
  mjr_readPixels(bottom_up_.data(), nullptr, viewport, &render_context_);
  const size_t row = static_cast<size_t>(width_) * 3;
  for (int r = 0; r < height_; ++r) {
    std::copy_n(bottom_up_.begin() + static_cast<std::ptrdiff_t>((height_ - 1 - r) * row), row,
                frame_.begin() + static_cast<std::ptrdiff_t>(r * row));
  }
  return frame_;
}

}  // namespace aprl
