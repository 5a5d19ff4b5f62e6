#include "run/attitude_monitor.h"

#include "bluefoot/exi/packets.h"
#include "link/table2_links.h"
#include "run/simulation.h"

namespace bluefoot::sim {

AttitudeMonitor::AttitudeMonitor(Simulation& sim, double skip_s)
    : sim_(sim), metrics_(skip_s), decoder_(&AttitudeMonitor::on_frame, this) {
  const Table2Link& o = table2_link(hal::UartId::kUpperBrain);
  sub_ = sim_.lcm().subscribe(o.a_to_b, &AttitudeMonitor::on_bytes, this);
  sim_.harness().add_post_step([this](int64_t t_us) {
    const int64_t i = ring_n_ % kRing;
    // The pose after this step is the truth at the next step's start (t + 1 ms).
    ring_t_[static_cast<size_t>(i)] = t_us + sim_.harness().step_us();
    ring_q_[static_cast<size_t>(i)] = Eigen::Quaterniond(sim_.world().trunk_pose().linear());
    ++ring_n_;
  });
}

AttitudeMonitor::~AttitudeMonitor() {
  if (sub_ != nullptr) {
    sim_.lcm().unsubscribe(sub_);
  }
}

bool AttitudeMonitor::truth_at(int64_t t_us, Eigen::Quaterniond* q) const {
  int64_t best = -1;
  for (int64_t k = 0; k < kRing && k < ring_n_; ++k) {
    const int64_t i = (ring_n_ - 1 - k) % kRing;
    if (ring_t_[static_cast<size_t>(i)] <= t_us) {
      best = i;
      break;
    }
  }
  if (best < 0) {
    return false;
  }
  *q = ring_q_[static_cast<size_t>(best)];
  return true;
}

void AttitudeMonitor::on_bytes(const lcm::ReceiveBuffer*, const std::string&,
                               const bluefoot::lcmt_uart_bytes* m) {
  batch_us_ = m->utime;
  decoder_.push(m->data.data(), m->data.size());
}

void AttitudeMonitor::on_frame(void* self, const exi::Frame& frame) {
  auto* me = static_cast<AttitudeMonitor*>(self);
  exi::Rm48ToOdroid p{};
  if (!exi::decode(frame, &p)) {
    return;  // another packet type, or one that does not decode: not an attitude
  }
  ++me->packets_;
  Eigen::Quaterniond truth;
  if (!me->truth_at(me->batch_us_, &truth)) {
    return;
  }
  const Eigen::Vector3d est(p.orientation_rad[0], p.orientation_rad[1], p.orientation_rad[2]);
  const Eigen::Matrix3d R = truth.toRotationMatrix();
  const double s = std::fmax(-1.0, std::fmin(1.0, -R(2, 0)));
  const Eigen::Vector3d tru(std::atan2(R(2, 1), R(2, 2)), std::asin(s),
                            std::atan2(R(1, 0), R(0, 0)));
  me->metrics_.add_rpy(static_cast<double>(me->batch_us_) * 1e-6, est, tru);
}

}  // namespace bluefoot::sim
