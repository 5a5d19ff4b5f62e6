#include "harness/board_io.h"

namespace bluefoot::sim {

namespace {
constexpr int kInputs = static_cast<int>(hal::DigitalIn::kCount);
constexpr int kOutputs = static_cast<int>(hal::DigitalOut::kCount);
constexpr int kAdc = static_cast<int>(hal::AnalogIn::kCount);
static_assert(kInputs <= 31 && kOutputs <= 31, "the signals are bits of an int32");

bluefoot::lcmt_board_io empty(const std::string& processor, int64_t utime) {
  bluefoot::lcmt_board_io io{};
  io.utime = utime;
  io.processor = processor;
  io.num_adc = 0;
  io.num_edges = 0;
  return io;
}

void copy3(const float* from, float* to) {
  for (int i = 0; i < 3; ++i) {
    to[i] = from[i];
  }
}
}  // namespace

bluefoot::lcmt_board_io capture_board_inputs(const std::string& processor,
                                             ports::host::HostBoard& proxy, int64_t utime) {
  bluefoot::lcmt_board_io io = empty(processor, utime);
  for (int i = 0; i < kInputs; ++i) {
    if (proxy.gpio.read(static_cast<hal::DigitalIn>(i))) {
      io.inputs |= 1 << i;
    }
  }
  io.num_adc = kAdc;
  for (int i = 0; i < kAdc; ++i) {
    io.adc_pin_volts.push_back(proxy.adc.read_pin_volts(static_cast<hal::AnalogIn>(i)));
  }
  hal::ImuSample s{};
  io.imu_fresh = proxy.imu.read_sample(s);
  if (io.imu_fresh) {
    io.imu_stamp_us = static_cast<int64_t>(s.stamp_us);
    copy3(s.gyro_radps, io.imu_gyro_radps);
    copy3(s.accel1_mps2, io.imu_accel1_mps2);
    copy3(s.accel2_mps2, io.imu_accel2_mps2);
    copy3(s.mag_T, io.imu_mag_T);
    io.imu_valid = s.valid;
  }
  return io;
}

void apply_board_inputs(const bluefoot::lcmt_board_io& io, ports::host::HostBoard& board) {
  for (int i = 0; i < kInputs; ++i) {
    board.gpio.set_input(static_cast<hal::DigitalIn>(i), ((io.inputs >> i) & 1) != 0);
  }
  for (int i = 0; i < io.num_adc && i < kAdc; ++i) {
    board.adc.set_pin_volts(static_cast<hal::AnalogIn>(i),
                            io.adc_pin_volts[static_cast<size_t>(i)]);
  }
  if (io.imu_fresh) {
    hal::ImuSample s{};
    s.stamp_us = static_cast<uint64_t>(io.imu_stamp_us);
    copy3(io.imu_gyro_radps, s.gyro_radps);
    copy3(io.imu_accel1_mps2, s.accel1_mps2);
    copy3(io.imu_accel2_mps2, s.accel2_mps2);
    copy3(io.imu_mag_T, s.mag_T);
    s.valid = io.imu_valid;
    board.imu.set_sample(s);
  }
}

bluefoot::lcmt_board_io capture_board_outputs(const std::string& processor,
                                              ports::host::HostBoard& board, int64_t utime) {
  bluefoot::lcmt_board_io io = empty(processor, utime);
  for (int i = 0; i < kOutputs; ++i) {
    if (board.gpio.output_state(static_cast<hal::DigitalOut>(i))) {
      io.outputs |= 1 << i;
    }
  }
  ports::host::OutputEdge e{};
  while (board.gpio.pop_edge(e)) {
    io.edge_t_ns.push_back(static_cast<int64_t>(e.t_ns));
    io.edge_value.push_back(e.value);
  }
  io.num_edges = static_cast<int32_t>(io.edge_t_ns.size());
  io.safe_state = board.safe_state.active();
  io.safe_reason = static_cast<int8_t>(board.safe_state.reason());
  return io;
}

void apply_board_outputs(const bluefoot::lcmt_board_io& io, ports::host::HostBoard& proxy) {
  // The watched pin's changes at their own times (the proxy logs them for the servo bus, which
  // takes them as it would from the real board); only the watched pin has a log.
  for (int k = 0; k < io.num_edges; ++k) {
    proxy.gpio.write_at(hal::DigitalOut::kServoBusTxEnable, io.edge_value[static_cast<size_t>(k)],
                        static_cast<uint64_t>(io.edge_t_ns[static_cast<size_t>(k)]));
  }
  const auto now_ns = static_cast<uint64_t>(io.utime) * 1000U;
  for (int i = 0; i < kOutputs; ++i) {
    const auto pin = static_cast<hal::DigitalOut>(i);
    const bool level = ((io.outputs >> i) & 1) != 0;
    if (proxy.gpio.output_state(pin) != level) {
      proxy.gpio.write_at(pin, level, now_ns);
    }
  }
  if (io.safe_state && !proxy.safe_state.active()) {
    proxy.safe_state.enter(static_cast<hal::PanicReason>(io.safe_reason));
  }
}

bluefoot::lcmt_board_io capture_processor_outputs(SimProcessor& p, int64_t utime) {
  bluefoot::lcmt_board_io io = capture_board_outputs(p.name, p.board, utime);
  io.status = p.status ? p.status() : 0;
  return io;
}

void apply_processor_outputs(const bluefoot::lcmt_board_io& io, SimProcessor& proxy) {
  apply_board_outputs(io, proxy.board);
  proxy.remote_status = io.status;
}

}  // namespace bluefoot::sim
