#include "bluefoot/bringup/bringup.h"

namespace bluefoot::bringup {
namespace {

class Text {
 public:
  Text(char* out, size_t cap) : out_(out), cap_(cap) {}
  Text& str(const char* s) {
    while (*s != '\0') {
      put(*s++);
    }
    return *this;
  }
  Text& u32(uint32_t v) {
    char tmp[10];
    int n = 0;
    do {
      tmp[n++] = static_cast<char>('0' + v % 10U);
      v /= 10U;
    } while (v != 0U && n < 10);
    while (n > 0) {
      put(tmp[--n]);
    }
    return *this;
  }
  Text& hex8(uint32_t v) {
    constexpr char kDigits[] = "0123456789abcdef";
    put(kDigits[(v >> 4) & 0xFU]);
    put(kDigits[v & 0xFU]);
    return *this;
  }
  size_t len() const { return len_; }

 private:
  void put(char c) {
    if (len_ < cap_) {
      out_[len_++] = c;
    }
  }
  char* out_;
  size_t cap_;
  size_t len_ = 0;
};

}  // namespace

void ax12_ping(uint8_t id, uint8_t out[6]) {
  out[0] = 0xFF;
  out[1] = 0xFF;
  out[2] = id;
  out[3] = 0x02;  // LEN = params (0) + 2
  out[4] = 0x01;  // PING
  out[5] = static_cast<uint8_t>(~(id + 0x02 + 0x01));
}

size_t format_status(const Counters& c, uint32_t inputs_mask, const uint32_t adc_mv[2], char* out,
                     size_t cap) {
  Text t(out, cap);
  t.str("BF p=").u32(c.periods).str(" miss=").u32(c.missed_periods).str(" echo=");
  for (int i = 0; i < static_cast<int>(hal::UartId::kCount); ++i) {
    t.u32(c.echoed_bytes[i]).str(i + 1 < static_cast<int>(hal::UartId::kCount) ? "," : "");
  }
  t.str(" ping=").u32(c.servo_pings).str("/").u32(c.servo_reply_bytes);
  t.str(" in=").hex8(inputs_mask).str(" mv=").u32(adc_mv[0]).str(",").u32(adc_mv[1]).str("\r\n");
  return t.len();
}

void Bringup::echo(hal::UartId id) {
  hal::Uart* u = hal_.uart_for(id);
  if (u == nullptr) {
    return;
  }
  uint8_t buf[64];
  const size_t n = u->read(buf, sizeof(buf));
  const size_t sent = u->write(buf, n);
  counters_.echoed_bytes[static_cast<int>(id)] += static_cast<uint32_t>(sent);
}

void Bringup::servo_bus() {
  hal::Uart* u = hal_.uart_for(hal::UartId::kServoBus);
  if (u == nullptr) {
    return;
  }
  uint8_t buf[64];
  counters_.servo_reply_bytes += static_cast<uint32_t>(u->read(buf, sizeof(buf)));
  if (u->tx_complete()) {
    uint8_t ping[6];
    ax12_ping(1, ping);
    if (u->write(ping, sizeof(ping)) == sizeof(ping)) {
      ++counters_.servo_pings;
    }
  }
}

void Bringup::status() {
  if (hal_.gpio != nullptr) {
    led_ = !led_;
    hal_.gpio->write(hal::DigitalOut::kStatusLed, led_);
  }
  uint32_t inputs = 0;
  if (hal_.gpio != nullptr) {
    for (int i = 0; i < static_cast<int>(hal::DigitalIn::kCount); ++i) {
      inputs |= hal_.gpio->read(static_cast<hal::DigitalIn>(i)) ? (1U << i) : 0U;
    }
  }
  uint32_t mv[2] = {0, 0};
  if (hal_.adc != nullptr) {
    for (int i = 0; i < 2; ++i) {
      const float v = hal_.adc->read_pin_volts(static_cast<hal::AnalogIn>(i));
      mv[i] = v > 0.0F ? static_cast<uint32_t>(v * 1000.0F + 0.5F) : 0U;
    }
  }
  hal::Uart* u = hal_.uart_for(cfg_.status_uart);
  if (u != nullptr) {
    char line[120];
    const size_t n = format_status(counters_, inputs, mv, line, sizeof(line));
    u->write(reinterpret_cast<const uint8_t*>(line), n);
  }
}

void Bringup::step(uint32_t missed) {
  ++counters_.periods;
  counters_.missed_periods += missed;
  for (int i = 0; i < static_cast<int>(hal::UartId::kCount); ++i) {
    if (static_cast<hal::UartId>(i) != hal::UartId::kServoBus) {
      echo(static_cast<hal::UartId>(i));
    }
  }
  servo_bus();
  if (cfg_.status_every_periods != 0U && counters_.periods % cfg_.status_every_periods == 0U) {
    status();
  }
}

}  // namespace bluefoot::bringup
