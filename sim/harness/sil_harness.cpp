#include "harness/sil_harness.h"

namespace bluefoot::sim {

SilHarness::SilHarness(lcm::LCM& lcm, int64_t step_us) : lcm_(lcm), step_us_(step_us) {}

SimProcessor& SilHarness::add_processor(const std::string& name, int64_t period_us, bool local) {
  auto p = std::make_unique<SimProcessor>();
  p->name = name;
  p->period_us = period_us > step_us_ ? period_us : step_us_;
  p->local = local && (!is_local_ || is_local_(name));
  processors_.push_back(std::move(p));
  return *processors_.back();
}

SimProcessor* SilHarness::processor(const std::string& name) {
  for (auto& p : processors_) {
    if (p->name == name) {
      return p.get();
    }
  }
  return nullptr;
}

void SilHarness::connect(const std::string& channel, const std::string& from, hal::UartId from_uart,
                         const std::string& to, hal::UartId to_uart, const LineConfig& config) {
  SimProcessor* a = processor(from);
  SimProcessor* b = processor(to);
  if (a == nullptr || b == nullptr) {
    return;
  }
  a->board.enable_uart(from_uart, config.baud_bps);
  b->board.enable_uart(to_uart, config.baud_bps);
  if (a->local) {
    senders_.push_back(
        std::make_unique<LcmUartSender>(lcm_, channel, config, &a->board.uart_at(from_uart)));
  }
  if (b->local) {
    receivers_.push_back(
        std::make_unique<LcmUartReceiver>(lcm_, channel, &b->board.uart_at(to_uart)));
  }
  connections_.push_back(UartConnection{from, to, from_uart, to_uart, channel, config});
}

SilHarness::DeviceLink SilHarness::connect_device(const std::string& to_device,
                                                  const std::string& from_device, SimProcessor& p,
                                                  hal::UartId uart, const LineConfig& config) {
  p.board.enable_uart(uart, config.baud_bps);
  connections_.push_back(UartConnection{p.name, "", uart, uart, to_device, config});
  connections_.push_back(UartConnection{"", p.name, uart, uart, from_device, config});
  if (!p.local) {
    return DeviceLink{nullptr, nullptr};
  }
  senders_.push_back(
      std::make_unique<LcmUartSender>(lcm_, to_device, config, &p.board.uart_at(uart)));
  receivers_.push_back(
      std::make_unique<LcmUartReceiver>(lcm_, from_device, &p.board.uart_at(uart)));
  return DeviceLink{senders_.back().get(), receivers_.back().get()};
}

LcmUartSender* SilHarness::sender(const std::string& channel) {
  for (auto& s : senders_) {
    if (s->channel() == channel) {
      return s.get();
    }
  }
  return nullptr;
}

LcmUartReceiver* SilHarness::receiver(const std::string& channel) {
  for (auto& r : receivers_) {
    if (r->channel() == channel) {
      return r.get();
    }
  }
  return nullptr;
}

void SilHarness::deliver_bytes() {
  const int64_t now_ns = now_us_ * 1000;
  for (auto& r : receivers_) {
    r->deliver(now_ns);
  }
}

void SilHarness::run_pre_hooks() {
  for (auto& hook : pre_) {
    hook(now_us_);
  }
}

void SilHarness::step_processors() {
  for (auto& p : processors_) {
    if (!p->local || now_us_ % p->period_us != 0 || !p->step) {
      continue;
    }
    if (p->board.safe_state.active()) {
      continue;  // a processor in its safe state has stopped (safe_state.h)
    }
    p->board.clock.set_now_us(static_cast<uint64_t>(now_us_));
    p->step();
    ++p->steps;
  }
}

void SilHarness::deliver_and_step_processors() {
  deliver_bytes();
  run_pre_hooks();
  step_processors();
}

void SilHarness::pump_lines() {
  const int64_t now_ns = now_us_ * 1000;
  for (auto& s : senders_) {
    s->pump(now_ns, now_ns + step_us_ * 1000);
  }
}

void SilHarness::run_post_hooks() {
  for (auto& hook : post_) {
    hook(now_us_);
  }
}

void SilHarness::handle_pending_messages() {
  while (lcm_.handleTimeout(0) > 0) {
  }
}

void SilHarness::step() {
  deliver_and_step_processors();
  pump_lines();
  run_post_hooks();
  handle_pending_messages();
  advance();
}

void SilHarness::publish_link_stats() {
  for (auto& s : senders_) {
    int64_t overruns = 0;
    for (auto& r : receivers_) {
      if (r->channel() == s->channel()) {
        overruns = r->uart().rx_overruns();
      }
    }
    const bluefoot::lcmt_link_stats msg = s->stats(now_us_, overruns);
    lcm_.publish("LINK_STATS", &msg);
  }
}

}  // namespace bluefoot::sim
