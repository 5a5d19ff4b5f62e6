#include "bluefoot/bringup/bringup.h"

#include <cstring>

#include "bluefoot/exi/packets.h"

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
  t.str("BF p=").u32(c.periods).str(" miss=").u32(c.missed_periods).str(" exi=");
  for (int i = 0; i < kLinks; ++i) {
    t.u32(c.echoed_frames[i]).str("/").u32(c.rejected_frames[i]).str("/").u32(c.echo_dropped[i]);
    t.str(i + 1 < kLinks ? "," : "");
  }
  t.str(" ping=").u32(c.servo_pings).str("/").u32(c.servo_reply_bytes);
  t.str(" in=").hex8(inputs_mask).str(" mv=").u32(adc_mv[0]).str(",").u32(adc_mv[1]).str("\r\n");
  return t.len();
}

Bringup::Bringup(const hal::Hal& hal, const Config& config) : hal_(hal), cfg_(config) {
  for (int i = 0; i < kLinks; ++i) {
    links_[i] = Link{this, i};
    decoders_[i].set_handler(on_frame, &links_[i]);
  }
}

void Bringup::on_frame(void* context, const exi::Frame& frame) {
  const Link& link = *static_cast<const Link*>(context);
  Counters& c = link.app->counters_;
  hal::Uart* u = link.app->hal_.uart_for(static_cast<hal::UartId>(link.index));
  const exi::TypeInfo* type = exi::find_type(frame.type_id);
  if (u == nullptr || type == nullptr || frame.payload_len > exi::kMaxPayload) {
    return;
  }
  // Rebuild the frame from what the decoder checked: same type, sequence number and payload.
  uint8_t out[exi::kMaxFrame];
  std::memcpy(out + exi::kHeaderSize, frame.payload, frame.payload_len);
  const size_t n =
      exi::finish_frame(frame.type_id, type->schema_hash, frame.seq, out, frame.payload_len);
  if (u->write(out, n) == n) {
    ++c.echoed_frames[link.index];
  } else {
    ++c.echo_dropped[link.index];  // a partial frame went out: the far end's CRC rejects it
  }
}

void Bringup::echo(hal::UartId id) {
  hal::Uart* u = hal_.uart_for(id);
  if (u == nullptr) {
    return;
  }
  const int i = static_cast<int>(id);
  uint8_t buf[64];
  // Bounded: at most 8 reads of 64 bytes per period (more than 223.4 kbit/s brings in 10 ms).
  for (int k = 0; k < 8; ++k) {
    const size_t n = u->read(buf, sizeof(buf));
    if (n == 0U) {
      break;
    }
    decoders_[i].push(buf, n);
  }
  const exi::DecoderCounters& d = decoders_[i].counters();
  counters_.rejected_frames[i] = d.bad_header_crc + d.version_mismatch + d.oversize +
                                 d.unknown_type + d.schema_mismatch + d.bad_length + d.bad_crc +
                                 d.bad_value;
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
