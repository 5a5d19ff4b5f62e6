// A camera image of a simple scene by ray casting: a textured ground plane, box obstacles and the
// coloured goal (a sphere on the ground), Lambertian shading with an ambient term, a lighting gain
// and seeded sensor noise. Rendered at low resolution (160 x 120 by default) and scaled up to the
// camera's 640 x 480: a CPU ray caster costs per pixel and per object, 19 200 rays render a frame
// in about a millisecond and the detector still sees a goal of several hundred pixels; an
// off-screen GL renderer from Debian (OSMesa, EGL) would add a graphics stack whose output
// depends on the driver, so frames would not be bit-identical across machines
// (docs/upper_brain.md).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

namespace bluefoot::upper {

struct SceneBox {
  Eigen::Vector3d centre_m, half_m;
  cv::Vec3b bgr;
};

struct Scene {
  bool has_goal = true;
  Eigen::Vector3d goal_centre_m{1.0, 0.0, 0.06};
  double goal_radius_m = 0.06;
  cv::Vec3b goal_bgr{30, 20, 210};  ///< red: its hue straddles 0/180 in OpenCV's HSV
  std::vector<SceneBox> boxes;
};

struct CameraModel {
  int width = 640, height = 480;  ///< delivered image (Logitech 9000 at 640 x 480, thesis 2.3.1)
  int render_scale = 4;           ///< rays cast at width / scale x height / scale
  double hfov_rad = 1.05;         ///< ~60 deg
  Eigen::Vector3d p_BC_m{0.10, 0.0, 0.10};  ///< camera in the trunk frame
  double pitch_down_rad = 0.25;
  /// Horizontal angle of pixel column u from the optical axis (left positive), rad.
  double bearing_of(double u) const;
};

struct RenderOptions {
  double light_gain = 1.0;  ///< 0.5 .. 1.5 for the +-50 % lighting set
  double noise_std = 4.0;   ///< per channel, 8-bit counts
  uint64_t seed = 1;
};

/// Renders the scene from trunk pose T_WB into `out` (CV_8UC3, BGR, width x height).
void render_scene(const Scene& scene, const CameraModel& cam, const Eigen::Isometry3d& T_WB,
                  const RenderOptions& opt, cv::Mat* out);

}  // namespace bluefoot::upper
