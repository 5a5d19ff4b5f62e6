#include "harness/lockstep.h"

#include <chrono>
#include <cstdio>
#include <map>
#include <set>

#include <bluefoot/lcmt_sim_ack.hpp>
#include <bluefoot/lcmt_sim_clock.hpp>

namespace bluefoot::sim {

namespace {

// Timeouts only: the simulated time never depends on the wall clock.
using WallClock = std::chrono::steady_clock;

bool wait_until(lcm::LCM& lcm, int timeout_ms, const std::function<bool()>& done) {
  const auto deadline = WallClock::now() + std::chrono::milliseconds(timeout_ms);
  while (!done()) {
    if (WallClock::now() > deadline) {
      return false;
    }
    lcm.handleTimeout(50);
  }
  return true;
}

// LCM 1.3 subscribes member functions only: small handler objects.
struct AckCollector {
  std::map<std::string, int64_t> acked;      // node -> last tick acknowledged
  std::map<std::string, int64_t> published;  // channel -> messages published so far
  void on_ack(const lcm::ReceiveBuffer*, const std::string&, const bluefoot::lcmt_sim_ack* a) {
    auto it = acked.find(a->node);
    if (it == acked.end()) {
      return;
    }
    if (a->tick > it->second) {
      it->second = a->tick;
    }
    for (int i = 0; i < a->num_channels; ++i) {
      int64_t& p = published[a->channel[static_cast<size_t>(i)]];
      p = std::max(p, a->published[static_cast<size_t>(i)]);
    }
  }
};

struct ClockListener {
  bool have_clock = false;
  bluefoot::lcmt_sim_clock clock;
  void on_clock(const lcm::ReceiveBuffer*, const std::string&, const bluefoot::lcmt_sim_clock* c) {
    if (!have_clock || c->tick > clock.tick) {
      clock = *c;
      have_clock = true;
    }
  }
};

}  // namespace

bool lcm_url_is_local(const std::string& url) {
  if (url.rfind("memq://", 0) == 0) {
    return true;
  }
  return url.rfind("udpm://", 0) == 0 && url.find("ttl=0") != std::string::npos &&
         url.find("ttl=0", url.find("ttl=0") + 1) == std::string::npos;
}

bool run_clock_master(lcm::LCM& lcm, const std::vector<std::string>& nodes, int64_t ticks,
                      int64_t step_us, int timeout_ms) {
  AckCollector col;
  std::map<std::string, int64_t>& acked = col.acked;
  std::map<std::string, int64_t>& published = col.published;
  for (const auto& n : nodes) {
    acked[n] = -2;
  }
  lcm::Subscription* sub = lcm.subscribe(kAckChannel, &AckCollector::on_ack, &col);
  // Nodes say hello (tick -1) until they see the first clock: then all are subscribed.
  auto all_at = [&](int64_t tick) {
    for (const auto& kv : acked) {
      if (kv.second < tick) {
        return false;
      }
    }
    return true;
  };
  bool ok = wait_until(lcm, timeout_ms, [&] { return all_at(-1); });
  for (int64_t k = 0; ok && k <= ticks; ++k) {
    bluefoot::lcmt_sim_clock c;
    c.utime = k * step_us;
    c.tick = k;
    c.step_us = step_us;
    c.stop = (k == ticks);
    c.num_channels = static_cast<int32_t>(published.size());
    for (const auto& kv : published) {
      c.channel.push_back(kv.first);
      c.published.push_back(kv.second);
    }
    lcm.publish(kClockChannel, &c);
    if (c.stop) {
      break;
    }
    ok = wait_until(lcm, timeout_ms, [&] { return all_at(k); });
    if (!ok) {
      std::fprintf(stderr, "lockstep: no answer from every node at tick %lld\n",
                   static_cast<long long>(k));
    }
  }
  lcm.unsubscribe(sub);
  return ok;
}

bool run_lockstep_node(SilHarness& harness, const std::string& name, int timeout_ms) {
  lcm::LCM& lcm = harness.lcm();
  ClockListener listener;
  bool& have_clock = listener.have_clock;
  bluefoot::lcmt_sim_clock& clock = listener.clock;
  lcm::Subscription* sub = lcm.subscribe(kClockChannel, &ClockListener::on_clock, &listener);
  auto ack = [&](int64_t tick) {
    bluefoot::lcmt_sim_ack a;
    a.utime = tick * harness.step_us();
    a.tick = tick;
    a.node = name;
    for (const auto& s : harness.senders()) {
      a.channel.push_back(s->channel());
      a.published.push_back(s->published());
    }
    a.num_channels = static_cast<int32_t>(a.channel.size());
    lcm.publish(kAckChannel, &a);
  };
  // Hello until the first clock arrives.
  const auto deadline = WallClock::now() + std::chrono::milliseconds(timeout_ms);
  while (!have_clock) {
    if (WallClock::now() > deadline) {
      std::fprintf(stderr, "lockstep node %s: no clock\n", name.c_str());
      lcm.unsubscribe(sub);
      return false;
    }
    ack(-1);
    lcm.handleTimeout(100);
  }
  int64_t expected_tick = 0;
  bool ok = true;
  while (ok) {
    ok = wait_until(lcm, timeout_ms, [&] { return have_clock && clock.tick >= expected_tick; });
    if (!ok) {
      std::fprintf(stderr, "lockstep node %s: clock stopped at tick %lld\n", name.c_str(),
                   static_cast<long long>(expected_tick));
      break;
    }
    if (clock.tick != expected_tick || clock.utime != harness.now_us()) {
      std::fprintf(stderr, "lockstep node %s: clock tick %lld, expected %lld\n", name.c_str(),
                   static_cast<long long>(clock.tick), static_cast<long long>(expected_tick));
      ok = false;
      break;
    }
    if (clock.stop) {
      break;
    }
    // Every message the senders had published before this tick must be here first.
    std::map<std::string, int64_t> need;
    for (int i = 0; i < clock.num_channels; ++i) {
      need[clock.channel[static_cast<size_t>(i)]] = clock.published[static_cast<size_t>(i)];
    }
    ok = wait_until(lcm, timeout_ms, [&] {
      for (const auto& r : harness.receivers()) {
        auto it = need.find(r->channel());
        if (it != need.end() && r->received() < it->second) {
          return false;
        }
      }
      return true;
    });
    if (!ok) {
      std::fprintf(stderr, "lockstep node %s: line messages missing at tick %lld\n", name.c_str(),
                   static_cast<long long>(expected_tick));
      break;
    }
    harness.deliver_and_step_processors();
    harness.pump_lines();
    harness.run_post_hooks();
    ack(expected_tick);
    harness.advance();
    ++expected_tick;
  }
  lcm.unsubscribe(sub);
  return ok;
}

}  // namespace bluefoot::sim
