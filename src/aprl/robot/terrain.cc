#include "aprl/robot/terrain.h"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <vector>

#include "aprl/core/random.h"

namespace aprl {
namespace {

constexpr std::string_view kFieldPrefix = "terrain_";
constexpr std::string_view kPatchPrefix = "terrain_patch_";
// Two octaves of value noise: tussocks about half a metre apart with finer unevenness on top. The scene
// samples it every 25 cm (tools/make_grass_scene.py), so the finer octave shows as irregular sample heights.
constexpr double kCoarseCell = 0.5, kFineCell = 0.3;  // m
constexpr double kCoarseShare = 0.65;
constexpr double kEdgeFade = 0.5;  // m

bool HasPrefix(const char* name, std::string_view prefix) {
  return name != nullptr && std::string_view(name).substr(0, prefix.size()) == prefix;
}

double Smooth(double t) { return t * t * (3 - 2 * t); }

// Values in [0, 1) on a square lattice over a rectangle, interpolated smoothly in between.
class ValueNoise {
 public:
  ValueNoise(double x0, double y0, double x1, double y1, double cell, Rng& rng)
      : x0_(x0),
        y0_(y0),
        cell_(cell),
        nx_(static_cast<int>(std::ceil((x1 - x0) / cell)) + 2),
        ny_(static_cast<int>(std::ceil((y1 - y0) / cell)) + 2),
        values_(static_cast<size_t>(nx_) * ny_) {
    for (double& v : values_) v = rng.Uniform();
  }

  double operator()(double x, double y) const {
    const double u = std::clamp((x - x0_) / cell_, 0.0, nx_ - 1.000001);
    const double v = std::clamp((y - y0_) / cell_, 0.0, ny_ - 1.000001);
    const int i = static_cast<int>(u), j = static_cast<int>(v);
    const double s = Smooth(u - i), t = Smooth(v - j);
    const double bottom = At(i, j) + s * (At(i + 1, j) - At(i, j));
    const double top = At(i, j + 1) + s * (At(i + 1, j + 1) - At(i, j + 1));
    return bottom + t * (top - bottom);
  }

 private:
  double At(int i, int j) const { return values_[static_cast<size_t>(j) * nx_ + i]; }
  double x0_, y0_, cell_;
  int nx_, ny_;
  std::vector<double> values_;
};

struct Field {
  int geom, hfield;
};

}  // namespace

int GenerateTerrain(mjModel* m, const TerrainSettings& settings) {
  std::vector<Field> fields;
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (int g = 0; g < m->ngeom; ++g) {
    const int h = m->geom_dataid[g];
    if (m->geom_type[g] != mjGEOM_HFIELD || h < 0 ||
        !HasPrefix(mj_id2name(m, mjOBJ_HFIELD, h), kFieldPrefix)) {
      continue;
    }
    fields.push_back({g, h});
    const mjtNum* pos = m->geom_pos + 3 * g;
    const mjtNum* size = m->hfield_size + 4 * h;
    x0 = std::min(x0, pos[0] - size[0]);
    x1 = std::max(x1, pos[0] + size[0]);
    y0 = std::min(y0, pos[1] - size[1]);
    y1 = std::max(y1, pos[1] + size[1]);
  }
  Rng rng(settings.seed, "terrain");
  if (!fields.empty()) {
    const ValueNoise coarse(x0, y0, x1, y1, kCoarseCell, rng), fine(x0, y0, x1, y1, kFineCell, rng);
    for (const Field& f : fields) {
      const int rows = m->hfield_nrow[f.hfield], cols = m->hfield_ncol[f.hfield];
      const mjtNum* pos = m->geom_pos + 3 * f.geom;
      const mjtNum* size = m->hfield_size + 4 * f.hfield;
      float* data = m->hfield_data + m->hfield_adr[f.hfield];
      for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < cols; ++c) {
          // MuJoCo's layout: column c spans x, row r spans y, both from -size to +size (geoms are unrotated)
          const double x = pos[0] + (2.0 * c / (cols - 1) - 1.0) * size[0];
          const double y = pos[1] + (2.0 * r / (rows - 1) - 1.0) * size[1];
          const double edge = std::min({x - x0, x1 - x, y - y0, y1 - y});
          const double fade = Smooth(std::clamp(edge / kEdgeFade, 0.0, 1.0));
          const double height = kCoarseShare * coarse(x, y) + (1 - kCoarseShare) * fine(x, y);
          data[r * cols + c] = static_cast<float>(fade * height);
        }
      }
    }
  }
  for (int g = 0; g < m->ngeom; ++g) {
    if (!HasPrefix(mj_id2name(m, mjOBJ_GEOM, g), kPatchPrefix)) continue;
    const double friction = rng.Uniform(settings.friction_min, settings.friction_max);
    m->geom_friction[3 * g] = friction;
    // greener where it grips more, so a video shows the patches
    const double grip = settings.friction_max > settings.friction_min
                            ? (friction - settings.friction_min) / (settings.friction_max - settings.friction_min)
                            : 1.0;
    const float shade[4] = {static_cast<float>(0.45 - 0.25 * grip), static_cast<float>(0.55 - 0.1 * grip),
                            static_cast<float>(0.2 - 0.08 * grip), 1.0f};
    m->geom_matid[g] = -1;
    std::copy(shade, shade + 4, m->geom_rgba + 4 * g);
  }
  return static_cast<int>(fields.size());
}

}  // namespace aprl
