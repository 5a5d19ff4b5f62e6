#include "harness/hal_demo_setup.h"

#include "support/rng.h"

namespace bluefoot::sim {

namespace {

nlohmann::json app_json(const apps::HalDemoApp& app, const SimProcessor& p) {
  const apps::DemoCounters& c = app.counters();
  const exi::DecoderCounters& d = app.decoder_counters();
  nlohmann::json j;
  j["steps"] = c.steps;
  j["frames_sent"] = c.frames_sent;
  j["bytes_refused"] = c.bytes_refused;
  j["frames_received"] = c.frames_received;
  j["content_errors"] = c.content_errors;
  j["wrong_type"] = c.wrong_type;
  j["last_battery_dV"] = c.last_battery_dV;
  j["last_contacts"] = c.last_contacts;
  j["led_toggles"] = p.board.gpio.toggles(hal::DigitalOut::kStatusLed);
  j["exi"] = {{"delivered", d.delivered},
              {"bad_header_crc", d.bad_header_crc},
              {"version_mismatch", d.version_mismatch},
              {"oversize", d.oversize},
              {"unknown_type", d.unknown_type},
              {"schema_mismatch", d.schema_mismatch},
              {"bad_length", d.bad_length},
              {"bad_crc", d.bad_crc},
              {"bad_value", d.bad_value},
              {"seq_gaps", d.seq_gaps},
              {"seq_resets", d.seq_resets},
              {"discarded_bytes", d.discarded_bytes}};
  return j;
}

}  // namespace

HalDemo::HalDemo(SilHarness& harness, const HalDemoOptions& options, bool tm4c_local,
                 bool rm48_local)
    : harness_(harness), options_(options) {
  tm4c_ = &harness_.add_processor("tm4c", options_.period_us, tm4c_local);
  rm48_ = &harness_.add_processor("rm48", options_.period_us, rm48_local);
  LineConfig a = options_.tm4c_to_rm48;
  LineConfig b = options_.rm48_to_tm4c;
  a.seed = derive_seed(options_.seed, kDemoChannelTm4cToRm48);
  b.seed = derive_seed(options_.seed, kDemoChannelRm48ToTm4c);
  harness_.connect(kDemoChannelTm4cToRm48, "tm4c", hal::UartId::kMotionBrain, "rm48",
                   hal::UartId::kLowerBrain, a);
  harness_.connect(kDemoChannelRm48ToTm4c, "rm48", hal::UartId::kLowerBrain, "tm4c",
                   hal::UartId::kMotionBrain, b);
  if (tm4c_local) {
    tm4c_app_ = std::make_unique<apps::HalDemoApp>(tm4c_->board.hal(), apps::DemoRole::kLowerBrain,
                                                   options_.divider);
    tm4c_->step = [this] { tm4c_app_->step(); };
    // The simulator side of the TM4C board: battery on the ADC, foot switches on GPIO.
    harness_.add_pre_step([this](int64_t t_us) {
      tm4c_->board.adc.set_pin_volts(hal::AnalogIn::kBatteryMotorNet,
                                     static_cast<float>(battery_volts(t_us)) * options_.divider);
      const uint8_t bits = contact_bits(t_us);
      for (int leg = 0; leg < 4; ++leg) {
        tm4c_->board.gpio.set_input(
            static_cast<hal::DigitalIn>(static_cast<int>(hal::DigitalIn::kFootContact1) + leg),
            (bits >> leg) & 1u);
      }
    });
  }
  if (rm48_local) {
    rm48_app_ = std::make_unique<apps::HalDemoApp>(rm48_->board.hal(), apps::DemoRole::kMotionBrain,
                                                   options_.divider);
    rm48_->step = [this] { rm48_app_->step(); };
  }
}

double HalDemo::battery_volts(int64_t t_us) {
  // 12.4 V falling by 0.1 V every second.
  return 12.4 - 0.1 * static_cast<double>(t_us / 1000000);
}

uint8_t HalDemo::contact_bits(int64_t t_us) {
  // A walking-like pattern: one foot lifted at a time, 250 ms each.
  const int lifted = static_cast<int>((t_us / 250000) % 4);
  return static_cast<uint8_t>(0x0F & ~(1u << lifted));
}

nlohmann::json HalDemo::metrics() const {
  nlohmann::json j;
  if (tm4c_app_) {
    j["tm4c"] = app_json(*tm4c_app_, *tm4c_);
    j["tm4c"]["rx_overruns"] = tm4c_->board.uart_at(hal::UartId::kMotionBrain).rx_overruns();
  }
  if (rm48_app_) {
    j["rm48"] = app_json(*rm48_app_, *rm48_);
    j["rm48"]["rx_overruns"] = rm48_->board.uart_at(hal::UartId::kLowerBrain).rx_overruns();
  }
  for (const auto& s : harness_.senders()) {
    const LineStats& l = s->line().stats();
    j["links"][s->channel()] = {
        {"bytes_sent", l.bytes_sent},     {"bytes_dropped", l.bytes_dropped},
        {"bytes_cut", l.bytes_cut},       {"bytes_corrupted", l.bytes_corrupted},
        {"bits_flipped", l.bits_flipped}, {"messages", s->published()}};
  }
  for (const auto& r : harness_.receivers()) {
    j["receivers"][r->channel()] = {{"messages", r->received()}, {"gaps", r->sequence_gaps()}};
  }
  return j;
}

}  // namespace bluefoot::sim
