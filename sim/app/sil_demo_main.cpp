// bluefoot_sil_demo: the HAL demo (two processors, EXI over a simulated UART pair) in one process
// or split into a clock master and two processor nodes over LCM UDP multicast (ttl=0).
//   bluefoot_sil_demo [--mode inproc|clock|node] [--node tm4c|rm48] [--url URL]
//                     [--duration-ms N] [--seed N] [--ber P] [--drop P]
//                     [--cut-start-ms T --cut-end-ms T] [--latency-us T]
// Prints the counters of its local processors and lines as one JSON object.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "harness/hal_demo_setup.h"
#include "harness/lockstep.h"
#include "support/stop_request.h"

namespace {

int usage(const std::string& why) {
  std::fprintf(stderr,
               "bluefoot_sil_demo: %s\nusage: bluefoot_sil_demo [--mode inproc|clock|node] "
               "[--node tm4c|rm48] [--url URL] [--duration-ms N] [--seed N] [--ber P] [--drop P] "
               "[--cut-start-ms T --cut-end-ms T] [--latency-us T]\n",
               why.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace bluefoot::sim;
  // Nothing to flush: SIGTERM/SIGINT keep their default action; the parent's death ends it too
  // (SIGHUP), so a node never waits on alone for a clock master that is gone (issue 14).
  die_with_parent();
  std::string mode = "inproc", node, url = "udpm://239.255.76.67:7667?ttl=0";
  double duration_ms = 2000, seed = 1, ber = 0, drop = 0, cut0 = 0, cut1 = 0, latency_us = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) {
      return usage("missing value after " + a);
    }
    const std::string v = argv[++i];
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    const bool is_num = end != v.c_str() && *end == '\0';
    if (a == "--mode") {
      mode = v;
    } else if (a == "--node") {
      node = v;
    } else if (a == "--url") {
      url = v;
    } else if (!is_num) {
      return usage(a + " needs a number");
    } else if (a == "--duration-ms") {
      duration_ms = x;
    } else if (a == "--seed") {
      seed = x;
    } else if (a == "--ber") {
      ber = x;
    } else if (a == "--drop") {
      drop = x;
    } else if (a == "--cut-start-ms") {
      cut0 = x;
    } else if (a == "--cut-end-ms") {
      cut1 = x;
    } else if (a == "--latency-us") {
      latency_us = x;
    } else {
      return usage("unknown option " + a);
    }
  }
  if (mode != "inproc" && mode != "clock" && mode != "node") {
    return usage("--mode must be inproc, clock or node");
  }
  if (mode == "node" && node != "tm4c" && node != "rm48") {
    return usage("--node must be tm4c or rm48");
  }
  // Fault rates are probabilities, times are finite and not negative (NaN fails every test here).
  const auto in = [](double x, double lo, double hi) { return x >= lo && x <= hi; };
  if (!in(ber, 0.0, 1.0) || !in(drop, 0.0, 1.0)) {
    return usage("--ber and --drop must be probabilities in [0, 1]");
  }
  if (!in(duration_ms, 1.0, 86400e3) || !in(latency_us, 0.0, 1e6) || !in(cut0, 0.0, 86400e3) ||
      !in(cut1, 0.0, 86400e3)) {
    return usage(
        "--duration-ms must be in 1..86400000, --latency-us in 0..1e6, the cut window "
        "in 0..86400000 ms");
  }
  if (!in(seed, 0.0, 9007199254740992.0) || seed != std::floor(seed)) {
    return usage("--seed must be an integer in 0..2^53");
  }
  if (mode != "inproc" && !lcm_url_is_local(url)) {
    return usage("the LCM URL must be memq:// or udpm:// with ttl=0: " + url);
  }
  HalDemoOptions opt;
  opt.seed = static_cast<uint64_t>(seed);
  for (LineConfig* l : {&opt.tm4c_to_rm48, &opt.rm48_to_tm4c}) {
    l->baud_bps =
        table2_link(bluefoot::hal::UartId::kMotionBrain).baud_bps;  // TM4C UART1 <-> RM48 LIN
    l->latency_ns = static_cast<int64_t>(latency_us * 1000.0);
    l->faults.bit_error_rate = ber;
    l->faults.drop_probability = drop;
    l->faults.cut_start_ns = static_cast<int64_t>(cut0 * 1e6);
    l->faults.cut_end_ns = static_cast<int64_t>(cut1 * 1e6);
  }
  const int64_t step_us = 1000;
  const int64_t ticks = static_cast<int64_t>(duration_ms);
  lcm::LCM lcm(mode == "inproc" ? std::string("memq://") : url);
  if (!lcm.good()) {
    std::fprintf(stderr, "bluefoot_sil_demo: cannot open LCM at %s\n", url.c_str());
    return 1;
  }
  if (mode == "clock") {
    const bool ok = run_clock_master(lcm, {"tm4c", "rm48"}, ticks, step_us);
    std::cout << nlohmann::json{{"ticks", ticks}, {"ok", ok}}.dump() << std::endl;
    return ok ? 0 : 1;
  }
  SilHarness harness(lcm, step_us);
  const bool tm4c_local = mode == "inproc" || node == "tm4c";
  const bool rm48_local = mode == "inproc" || node == "rm48";
  HalDemo demo(harness, opt, tm4c_local, rm48_local);
  bool ok = true;
  if (mode == "inproc") {
    for (int64_t k = 0; k < ticks; ++k) {
      harness.step();
    }
  } else {
    ok = run_lockstep_node(harness, node);
  }
  nlohmann::json j = demo.metrics();
  j["ok"] = ok;
  std::cout << j.dump() << std::endl;
  return ok ? 0 : 1;
}
