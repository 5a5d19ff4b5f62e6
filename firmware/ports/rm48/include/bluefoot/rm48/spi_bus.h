// RM48 SPI master for the IMU bus (MibSPI1 in compatibility mode, assumption: see the board
// file). One transfer is a bounded polled loop: with a 1 MHz clock a 20-byte IMU burst takes
// about 0.2 ms, which the port's IMU sampling does once per tick. It is the bus only: the sensor
// parts (and so the hal::Imu scaling) are not known, see docs/firmware.md.
#pragma once

#include <cstddef>
#include <cstdint>

namespace bluefoot::rm48 {

struct SpiConfig {
  uint32_t base;     ///< MIBSPI1_BASE
  uint32_t sck_hz;   ///< bus clock (at most; the prescaler rounds down the speed)
  bool cpol;         ///< clock idle high
  bool cpha;         ///< sample on the second edge
  uint8_t cs_index;  ///< SCS pin 0..7
};

class Rm48SpiBus {
 public:
  Rm48SpiBus(const SpiConfig& config, uint32_t vclk_hz) : cfg_(config), vclk_hz_(vclk_hz) {}

  /// Out of reset, master with internal clock, compatibility mode, 8-bit format 0, pins to SPI,
  /// chip select inactive high; SPIEN last.
  void init();
  /// Full-duplex transfer of `n` bytes with the chip select held across them; `rx` may be null.
  /// False on a receive error or if a byte does not arrive within `max_polls` reads (the chip
  /// select is released in every case).
  bool transfer(const uint8_t* tx, uint8_t* rx, size_t n, uint32_t max_polls = 10000U);
  uint32_t errors() const { return errors_; }

 private:
  SpiConfig cfg_;
  uint32_t vclk_hz_;
  uint32_t errors_ = 0;
};

}  // namespace bluefoot::rm48
