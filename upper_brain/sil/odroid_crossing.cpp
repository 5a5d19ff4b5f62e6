#include "sil/odroid_crossing.h"

#include <algorithm>

namespace bluefoot::upper {

OdroidCrossing::OdroidCrossing(lcm::LCM& net, bool simulator, SimSerialPort& urg_port)
    : net_(net), simulator_(simulator), port_(urg_port) {
  if (simulator_) {
    subs_.push_back(net_.subscribe(kOdroidToUrgChannel, &OdroidCrossing::on_urg, this));
  } else {
    subs_.push_back(net_.subscribe(kUrgToOdroidChannel, &OdroidCrossing::on_urg, this));
    subs_.push_back(net_.subscribe(kCameraExposureChannel, &OdroidCrossing::on_exposure, this));
  }
}

OdroidCrossing::~OdroidCrossing() {
  for (lcm::Subscription* s : subs_) {
    net_.unsubscribe(s);
  }
}

void OdroidCrossing::publish_bytes(const char* channel, const std::vector<sim::LineByte>& bytes,
                                   int64_t utime) {
  if (bytes.empty()) {
    return;
  }
  bluefoot::lcmt_uart_bytes m;
  m.utime = utime;
  m.seq = urg_sent_++;
  m.num_bytes = static_cast<int32_t>(bytes.size());
  for (const sim::LineByte& b : bytes) {
    m.data.push_back(b.value);
    m.arrival_ns.push_back(b.arrival_ns);
  }
  net_.publish(channel, &m);
  if (note_) {
    note_(channel, urg_sent_);
  }
}

void OdroidCrossing::send_urg(const std::vector<sim::LineByte>& bytes, int64_t utime) {
  publish_bytes(kUrgToOdroidChannel, bytes, utime);
}

void OdroidCrossing::send_commands(int64_t utime) {
  std::vector<sim::LineByte>& out = port_.outbound();
  publish_bytes(kOdroidToUrgChannel, out, utime);
  out.clear();
}

void OdroidCrossing::send_exposure(int64_t utime, const Eigen::Isometry3d& T_WB) {
  bluefoot::lcmt_camera_exposure m;
  m.utime = utime;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      m.R_WB[3 * r + c] = T_WB.linear()(r, c);
    }
    m.p_WB_m[r] = T_WB.translation()(r);
  }
  net_.publish(kCameraExposureChannel, &m);
  ++exposures_sent_;
  if (note_) {
    note_(kCameraExposureChannel, exposures_sent_);
  }
}

void OdroidCrossing::on_urg(const lcm::ReceiveBuffer*, const std::string&,
                            const bluefoot::lcmt_uart_bytes* m) {
  ++urg_received_;
  std::vector<sim::LineByte> bytes;
  const size_t n = std::min(m->data.size(), m->arrival_ns.size());
  for (size_t i = 0; i < n; ++i) {
    bytes.push_back(sim::LineByte{m->data[i], m->arrival_ns[i]});
  }
  if (simulator_) {
    // The driver's commands, on their way to the URG (the emulator takes them as they arrive).
    port_.outbound().insert(port_.outbound().end(), bytes.begin(), bytes.end());
  } else {
    port_.arrive(bytes);
  }
}

void OdroidCrossing::on_exposure(const lcm::ReceiveBuffer*, const std::string&,
                                 const bluefoot::lcmt_camera_exposure* m) {
  ++exposures_received_;
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      R(r, c) = m->R_WB[3 * r + c];
    }
  }
  exposure_T_WB_.linear() = R;
  exposure_T_WB_.translation() = Eigen::Vector3d(m->p_WB_m[0], m->p_WB_m[1], m->p_WB_m[2]);
  have_exposure_ = true;
}

bool OdroidCrossing::exposure(Eigen::Isometry3d* T_WB) const {
  if (have_exposure_) {
    *T_WB = exposure_T_WB_;
  }
  return have_exposure_;
}

ChannelCounts OdroidCrossing::published() const {
  if (simulator_) {
    return {{kUrgToOdroidChannel, urg_sent_}, {kCameraExposureChannel, exposures_sent_}};
  }
  return {{kOdroidToUrgChannel, urg_sent_}};
}

ChannelCounts OdroidCrossing::received() const {
  if (simulator_) {
    return {{kOdroidToUrgChannel, urg_received_}};
  }
  return {{kUrgToOdroidChannel, urg_received_}, {kCameraExposureChannel, exposures_received_}};
}

}  // namespace bluefoot::upper
