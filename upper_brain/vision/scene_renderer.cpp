#include "vision/scene_renderer.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <random>

namespace bluefoot::upper {

double CameraModel::bearing_of(double u) const {
  const double f = 0.5 * width / std::tan(0.5 * hfov_rad);
  return std::atan2(0.5 * width - u, f);
}

namespace {

bool hit_sphere(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& c,
                double r, double* t, Eigen::Vector3d* n) {
  const Eigen::Vector3d oc = o - c;
  const double b = oc.dot(d);
  const double disc = b * b - (oc.squaredNorm() - r * r);
  if (disc < 0.0)
    return false;
  const double tt = -b - std::sqrt(disc);
  if (tt <= 1e-6 || tt >= *t)
    return false;
  *t = tt;
  *n = (o + tt * d - c) / r;
  return true;
}

bool hit_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const SceneBox& b, double* t,
             Eigen::Vector3d* n) {
  double t0 = 1e-6, t1 = *t;
  int axis = -1;
  double sign = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double lo = b.centre_m[k] - b.half_m[k], hi = b.centre_m[k] + b.half_m[k];
    if (std::abs(d[k]) < 1e-12) {
      if (o[k] < lo || o[k] > hi)
        return false;
      continue;
    }
    double a = (lo - o[k]) / d[k], c = (hi - o[k]) / d[k];
    double s = -1.0;
    if (a > c) {
      std::swap(a, c);
      s = 1.0;
    }
    if (a > t0) {
      t0 = a;
      axis = k;
      sign = s;
    }
    t1 = std::min(t1, c);
    if (t0 > t1)
      return false;
  }
  if (axis < 0)
    return false;
  *t = t0;
  *n = Eigen::Vector3d::Zero();
  (*n)[axis] = sign;
  return true;
}

}  // namespace

void render_scene(const Scene& scene, const CameraModel& cam, const Eigen::Isometry3d& T_WB,
                  const RenderOptions& opt, cv::Mat* out) {
  const int w = cam.width / cam.render_scale, h = cam.height / cam.render_scale;
  cv::Mat small(h, w, CV_8UC3);
  Eigen::Isometry3d T_BC = Eigen::Isometry3d::Identity();
  T_BC.translate(cam.p_BC_m);
  T_BC.rotate(Eigen::AngleAxisd(cam.pitch_down_rad, Eigen::Vector3d::UnitY()));
  const Eigen::Isometry3d T_WC = T_WB * T_BC;
  const Eigen::Vector3d o = T_WC.translation();
  const double f = 0.5 * w / std::tan(0.5 * cam.hfov_rad);
  const Eigen::Vector3d light = Eigen::Vector3d(0.3, 0.2, 1.0).normalized();
  std::mt19937_64 rng(opt.seed);
  std::normal_distribution<double> noise(0.0, opt.noise_std);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      // Camera frame x forward, y left, z up (REP-103), pixel (u, v) from the top left.
      const Eigen::Vector3d d_C(f, 0.5 * w - (u + 0.5), 0.5 * h - (v + 0.5));
      const Eigen::Vector3d d = (T_WC.linear() * d_C).normalized();
      double t = 1e9;
      Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
      cv::Vec3d base(235, 206, 135);  // sky
      bool lit = false;
      if (d.z() < -1e-9) {
        t = -o.z() / d.z();
        const Eigen::Vector3d p = o + t * d;
        const bool dark = (static_cast<long>(std::floor(p.x() / 0.2)) +
                           static_cast<long>(std::floor(p.y() / 0.2))) &
                          1;
        base = dark ? cv::Vec3d(95, 105, 110) : cv::Vec3d(140, 150, 155);  // grey-brown floor
        lit = true;
      }
      for (const SceneBox& b : scene.boxes) {
        if (hit_box(o, d, b, &t, &n)) {
          base = cv::Vec3d(b.bgr[0], b.bgr[1], b.bgr[2]);
          lit = true;
        }
      }
      if (scene.has_goal && hit_sphere(o, d, scene.goal_centre_m, scene.goal_radius_m, &t, &n)) {
        base = cv::Vec3d(scene.goal_bgr[0], scene.goal_bgr[1], scene.goal_bgr[2]);
        lit = true;
      }
      const double shade = lit ? 0.45 + 0.55 * std::max(0.0, n.dot(light)) : 1.0;
      cv::Vec3b& px = small.at<cv::Vec3b>(v, u);
      for (int c = 0; c < 3; ++c) {
        px[c] = cv::saturate_cast<uint8_t>(base[c] * shade * opt.light_gain + noise(rng));
      }
    }
  }
  cv::resize(small, *out, cv::Size(cam.width, cam.height), 0, 0, cv::INTER_LINEAR);
}

}  // namespace bluefoot::upper
