#include "harness/lockstep.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>

namespace bluefoot::sim {

namespace {

// Timeouts only: the simulated time never depends on the wall clock.
using WallClock = std::chrono::steady_clock;

using Key = std::pair<int64_t, int64_t>;  // (tick, sub_us): the order of clocks and answers

Key key_of(const bluefoot::lcmt_sim_clock& c) {
  return {c.tick, c.sub_us};
}

bool wait_until(lcm::LCM& lcm, int timeout_ms, const std::function<bool()>& done,
                const std::function<bool()>& abort) {
  const auto deadline = WallClock::now() + std::chrono::milliseconds(timeout_ms);
  while (!done()) {
    if (WallClock::now() > deadline || (abort && abort())) {
      return false;
    }
    lcm.handleTimeout(50);
  }
  return true;
}

// LCM 1.3 subscribes member functions only: a small handler object.
struct ClockListener {
  bool have_clock = false;
  bool stopped = false;  ///< a stop clock came (whatever its tick: a master that failed mid-step)
  bluefoot::lcmt_sim_clock clock;
  void on_clock(const lcm::ReceiveBuffer*, const std::string&, const bluefoot::lcmt_sim_clock* c) {
    stopped = stopped || c->stop;
    if (!have_clock || key_of(*c) > key_of(clock)) {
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

// --- clock master ---

LockstepClock::LockstepClock(lcm::LCM& net, std::vector<std::string> nodes, int64_t step_us,
                             int timeout_ms)
    : net_(net), step_us_(step_us), timeout_ms_(timeout_ms) {
  for (const auto& n : nodes) {
    acked_[n] = {-2, 0};
  }
  sub_ = net_.subscribe(kAckChannel, &LockstepClock::on_ack, this);
}

LockstepClock::~LockstepClock() {
  net_.unsubscribe(sub_);
}

void LockstepClock::on_ack(const lcm::ReceiveBuffer*, const std::string&,
                           const bluefoot::lcmt_sim_ack* a) {
  auto it = acked_.find(a->node);
  if (it == acked_.end()) {
    return;
  }
  const Key k{a->tick, a->sub_us};
  if (k <= it->second) {
    return;  // a repeated hello
  }
  it->second = k;
  for (int i = 0; i < a->num_channels; ++i) {
    int64_t& p = published_[a->channel[static_cast<size_t>(i)]];
    p = std::max(p, a->published[static_cast<size_t>(i)]);
  }
  outputs_.insert(outputs_.end(), a->boards.begin(), a->boards.end());
  for (const bluefoot::lcmt_link_stats& st : a->link_stats) {
    link_stats_[st.link] = st;
  }
  for (int i = 0; i < a->num_rx; ++i) {
    rx_overruns_[a->rx_channel[static_cast<size_t>(i)]] = a->rx_overruns[static_cast<size_t>(i)];
  }
}

void LockstepClock::note_published(const std::string& channel, int64_t count) {
  int64_t& p = published_[channel];
  p = std::max(p, count);
}

bool LockstepClock::answered(const std::string& node, int64_t tick, int64_t sub_us) const {
  auto it = acked_.find(node);
  return it != acked_.end() && it->second >= Key{tick, sub_us};
}

bool LockstepClock::wait(const std::function<bool()>& done, const char* what) {
  if (wait_until(net_, timeout_ms_, done, abort_)) {
    return true;
  }
  std::fprintf(stderr, "lockstep: %s\n", what);
  return false;
}

bool LockstepClock::connect() {
  return wait(
      [this] {
        for (const auto& kv : acked_) {
          if (kv.second < Key{-1, 0}) {
            return false;
          }
        }
        return true;
      },
      "not every node said hello");
}

void LockstepClock::publish_clock(int64_t tick, int64_t sub_us, const std::string& target,
                                  bool stop, const std::vector<bluefoot::lcmt_board_io>& boards) {
  bluefoot::lcmt_sim_clock c;
  c.utime = tick * step_us_;
  c.tick = tick;
  c.step_us = step_us_;
  c.stop = stop;
  c.sub_us = sub_us;
  c.target = target;
  c.num_channels = static_cast<int32_t>(published_.size());
  for (const auto& kv : published_) {
    c.channel.push_back(kv.first);
    c.published.push_back(kv.second);
  }
  c.boards = boards;
  c.num_boards = static_cast<int32_t>(c.boards.size());
  outputs_.clear();
  net_.publish(kClockChannel, &c);
}

bool LockstepClock::step(int64_t tick, const std::vector<bluefoot::lcmt_board_io>& boards) {
  publish_clock(tick, 0, "", false, boards);
  return wait(
      [&] {
        for (const auto& kv : acked_) {
          if (!answered(kv.first, tick, 0)) {
            return false;
          }
        }
        return true;
      },
      ("no answer from every node at tick " + std::to_string(tick)).c_str());
}

bool LockstepClock::substep(int64_t tick, int64_t sub_us, const std::string& node) {
  publish_clock(tick, sub_us, node, false, {});
  return wait(
      [&] { return answered(node, tick, sub_us); },
      ("no answer from " + node + " at sub-step " + std::to_string(sub_us) + " us").c_str());
}

void LockstepClock::stop(int64_t tick) {
  publish_clock(tick, 0, "", true, {});
}

// --- node ---

bool run_lockstep_node(SilHarness& harness, const std::string& name, const LockstepNodeHooks& hooks,
                       const std::function<bool()>& stop, int timeout_ms) {
  lcm::LCM& lcm = harness.lcm();
  ClockListener listener;
  lcm::Subscription* sub = lcm.subscribe(kClockChannel, &ClockListener::on_clock, &listener);
  auto ack = [&](int64_t tick, int64_t sub_us, std::vector<bluefoot::lcmt_board_io> boards,
                 bool line_stats) {
    bluefoot::lcmt_sim_ack a;
    a.utime = tick * harness.step_us();
    a.tick = tick;
    a.sub_us = sub_us;
    a.node = name;
    for (const auto& s : harness.senders()) {
      a.channel.push_back(s->channel());
      a.published.push_back(s->published());
    }
    if (hooks.more_published) {
      for (const auto& [ch, n] : hooks.more_published()) {
        a.channel.push_back(ch);
        a.published.push_back(n);
      }
    }
    a.num_channels = static_cast<int32_t>(a.channel.size());
    a.boards = std::move(boards);
    a.num_boards = static_cast<int32_t>(a.boards.size());
    if (line_stats) {
      const int64_t end_us = (tick + 1) * harness.step_us();
      for (const auto& s : harness.senders()) {
        a.link_stats.push_back(s->stats(end_us, 0));
      }
      for (const auto& r : harness.receivers()) {
        a.rx_channel.push_back(r->channel());
        a.rx_overruns.push_back(static_cast<int64_t>(r->uart().rx_overruns()));
      }
    }
    a.num_link_stats = static_cast<int32_t>(a.link_stats.size());
    a.num_rx = static_cast<int32_t>(a.rx_channel.size());
    lcm.publish(kAckChannel, &a);
  };
  const auto fail = [&](const std::string& why) {
    std::fprintf(stderr, "lockstep node %s: %s\n", name.c_str(), why.c_str());
    lcm.unsubscribe(sub);
    return false;
  };
  // Hello until the first clock arrives.
  const auto deadline = WallClock::now() + std::chrono::milliseconds(timeout_ms);
  while (!listener.have_clock && !listener.stopped) {
    if (WallClock::now() > deadline || (stop && stop())) {
      return fail("no clock");
    }
    ack(-1, 0, {}, false);
    lcm.handleTimeout(100);
  }
  int64_t expected_tick = 0;
  Key done{-1, 0};
  for (;;) {
    const auto next = [&] {
      return listener.stopped || (listener.have_clock && key_of(listener.clock) > done);
    };
    if (!wait_until(lcm, timeout_ms, next, stop)) {
      return fail("clock stopped after tick " + std::to_string(expected_tick - 1));
    }
    if (listener.stopped) {
      break;
    }
    const bluefoot::lcmt_sim_clock c = listener.clock;
    done = key_of(c);
    const bool is_sub = c.sub_us != 0;
    if (is_sub && c.target != name) {
      continue;  // another node's sub-step
    }
    if (is_sub ? (c.tick != expected_tick - 1 || !hooks.substep)
               : (c.tick != expected_tick || c.utime != harness.now_us())) {
      return fail("clock tick " + std::to_string(c.tick) + " sub-step " + std::to_string(c.sub_us) +
                  ", expected tick " + std::to_string(expected_tick));
    }
    // Every message the senders had published before this clock must be here first.
    std::map<std::string, int64_t> need;
    for (int i = 0; i < c.num_channels; ++i) {
      need[c.channel[static_cast<size_t>(i)]] = c.published[static_cast<size_t>(i)];
    }
    const bool arrived = wait_until(
        lcm, timeout_ms,
        [&] {
          for (const auto& r : harness.receivers()) {
            auto it = need.find(r->channel());
            if (it != need.end() && r->received() < it->second) {
              return false;
            }
          }
          if (hooks.more_received) {
            for (const auto& [ch, n] : hooks.more_received()) {
              auto it = need.find(ch);
              if (it != need.end() && n < it->second) {
                return false;
              }
            }
          }
          return true;
        },
        stop);
    if (!arrived) {
      return fail("line messages missing at tick " + std::to_string(c.tick));
    }
    std::vector<bluefoot::lcmt_board_io> out = is_sub ? hooks.substep(c) : hooks.step(c);
    ack(c.tick, c.sub_us, std::move(out), hooks.with_line_stats && hooks.with_line_stats(c));
    if (!is_sub) {
      harness.advance();
      ++expected_tick;
    }
  }
  lcm.unsubscribe(sub);
  return true;
}

bool run_lockstep_node(SilHarness& harness, const std::string& name, int timeout_ms) {
  LockstepNodeHooks hooks;
  hooks.step = [&harness](const bluefoot::lcmt_sim_clock&) {
    harness.deliver_and_step_processors();
    harness.pump_lines();
    harness.run_post_hooks();
    return std::vector<bluefoot::lcmt_board_io>{};
  };
  return run_lockstep_node(harness, name, hooks, nullptr, timeout_ms);
}

bool run_clock_master(lcm::LCM& lcm, const std::vector<std::string>& nodes, int64_t ticks,
                      int64_t step_us, int timeout_ms) {
  LockstepClock clock(lcm, nodes, step_us, timeout_ms);
  bool ok = clock.connect();
  for (int64_t k = 0; ok && k < ticks; ++k) {
    ok = clock.step(k, {});
  }
  if (ok) {
    clock.stop(ticks);
  }
  return ok;
}

}  // namespace bluefoot::sim
