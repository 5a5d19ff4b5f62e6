#include "firmware/firmware_rig.h"

#include <chrono>

#include "bluefoot/lcmt_motion_brain.hpp"
#include "link/table2_links.h"
#include "run/line_faults.h"
#include "run/simulation.h"
#include "support/rng.h"

namespace bluefoot::sim {

FirmwareRig::FirmwareRig(Simulation& sim)
    : sim_(sim),
      metrics_(0.5 * sim.scenario().duration_s,
               static_cast<double>(bluefoot_default_model().total_mass_kg),
               static_cast<double>(bluefoot_default_model().gravity_mps2)) {
  const RobotModel& model = bluefoot_default_model();
  SilHarness& h = sim_.harness();
  const int64_t step_us = h.step_us();
  const auto period = [step_us](float hz) {
    const int64_t p = static_cast<int64_t>(std::llround(1e6 / static_cast<double>(hz)));
    return std::max<int64_t>(step_us, (p / step_us) * step_us);
  };
  rm48_ = &h.add_processor("rm48", period(model.rates.rm48_hz));
  // Table 2: RM48 SCI2 -> ODROID over USB-serial (no upper brain runs here: its end is silent).
  const Table2Link& o = table2_link(hal::UartId::kUpperBrain);
  LineConfig od;
  od.baud_bps = o.baud_bps;
  od.latency_ns = o.latency_ns;
  od.seed = derive_seed(sim_.scenario().seed, o.a_to_b);
  apply_link_faults(sim_.scenario().faults, "rm48_odroid", od);
  h.connect_device(o.a_to_b, o.b_to_a, *rm48_, o.a_uart, od);
  sim_.wire_motion_brain(*rm48_);
  // The TM4C, its ground station, the servo bus and the TM4C-RM48 link (with the faults).
  lower_ = std::make_unique<LowerBrainSil>(sim_, *rm48_);
  // The parameter table with the scenario's values (checked when the scenario was read).
  params_ = params::kParamDefaults;
  for (const auto& [name, value] : sim_.scenario().firmware_params) {
    const params::ParamInfo* info = params::param_find(name.c_str());
    if (info != nullptr) {
      params::param_set(params_, info->id, static_cast<float>(value));
    }
  }
  app_ = std::make_unique<apps::MotionBrainApp>(rm48_->board.hal(), model, params_);
  lower_->attach_rm48(*app_);
  rm48_->step = [this] {
    // Wall time of the application's steps, for the benchmark only (never reaches the run).
    const auto t0 = std::chrono::steady_clock::now();
    app_->step();
    app_wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    publish(static_cast<int64_t>(rm48_->board.clock.now_us()));
  };
  // What the simulator reads of the application each step (multi-process: it crosses).
  rm48_->status = [this] { return standing() ? 1 : 0; };
  // After the physics of each tick (hooks run in the order added: the world steps first).
  h.add_post_step([this](int64_t) {
    metrics_.sample(sim_.world(), sim_.battery().state(), sim_.world().config().physics.step_s);
  });
}

FirmwareRig::~FirmwareRig() = default;

bool FirmwareRig::standing() const {
  if (!rm48_->local) {
    return rm48_->remote_status != 0;  // multi-process: as the node's application said
  }
  const apps::MotionState s = app_->state();
  return s == apps::MotionState::kStand || s == apps::MotionState::kWalk;
}

void FirmwareRig::publish(int64_t t_us) {
  bluefoot::lcmt_motion_brain m;
  m.utime = t_us;
  const apps::MotionBrainApp& a = *app_;
  m.state = static_cast<int8_t>(a.state());
  m.fault = static_cast<int8_t>(a.fault_reason());
  m.gait = static_cast<int8_t>(a.command().gait);
  const apps::GaitPhases& ph = a.walk().phases();
  for (int i = 0; i < kLegCount; ++i) {
    m.phase[i] = ph.phase(i);
    m.swing[i] = ph.leg(i).swing ? 1 : 0;
    m.cpg_y1[i] = 0.0f;
    m.cpg_y2[i] = 0.0f;
  }
  m.twist[0] = a.walk().twist().vx_mps;
  m.twist[1] = a.walk().twist().vy_mps;
  m.twist[2] = a.walk().twist().wz_radps;
  m.stride_frequency_hz = a.walk().stride_frequency_hz();
  m.duty = ph.duty();
  for (int i = 0; i < 3; ++i) {
    m.trunk_shift_m[i] = a.walk().trunk_shift_m()[i];
    m.attitude_rad[i] = a.attitude()[i];
  }
  for (int k = 0; k < kJointCount; ++k)
    m.q_target_rad[k] = a.joint_targets()[k];
  m.contacts = static_cast<int8_t>(a.contacts());
  sim_.lcm().publish("MOTION_BRAIN", &m);
}

}  // namespace bluefoot::sim
