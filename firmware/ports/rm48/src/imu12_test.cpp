// The 12-axis IMU driver against the register file with simulated MPU-9250 (+ AK8963 behind its
// I2C master) and ADXL355 SPI slaves: start-up (WHO_AM_I, self-tests, ranges, the magnetometer
// set-up), data-ready handling, scaling and axes, overflow and bus errors.
#include "bluefoot/rm48/imu12.h"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>

#include "bluefoot/mmio/register_file.h"
#include "bluefoot/rm48/regs/imu_parts.h"
#include "bluefoot/rm48/regs/rti.h"
#include "bluefoot/rm48/regs/spi.h"

using bluefoot::mmio::RegisterFile;
using namespace bluefoot::rm48;       // NOLINT
using namespace bluefoot::rm48::reg;  // NOLINT

namespace {

/// An SPI register device: the first byte of a transaction is the address, then data; reads
/// return consecutive registers. `read_bit`/`shift` select the MPU (bit 7) or ADXL (bit 0) form.
struct SpiDevice {
  uint8_t regs[256] = {};
  std::deque<uint32_t> buf;
  int idx = 0;
  uint8_t addr = 0;
  bool read = false;
  bool adxl = false;
  bool dead = false;
  int st_response = 7000;  ///< counts added per axis while self-test is on
  int writes = 0;

  uint8_t value(uint8_t reg) const {
    uint8_t v = regs[reg];
    if (!adxl && st_response != 0 && (regs[mpu9250::GYRO_CONFIG] & 0xE0) != 0 && reg >= 0x3B &&
        reg <= 0x48 && reg != 0x41 && reg != 0x42) {
      // Self-test on: the data registers (big-endian pairs) read st_response more.
      const uint8_t base = static_cast<uint8_t>(reg - ((reg - 0x3B) % 2));
      const int16_t raw = static_cast<int16_t>((regs[base] << 8) | regs[base + 1]);
      const int16_t st = static_cast<int16_t>(raw + st_response);
      v = reg == base ? static_cast<uint8_t>(st >> 8) : static_cast<uint8_t>(st & 0xFF);
    }
    if (adxl && (regs[adxl355::SELF_TEST] & 0x03) == 0x03 && reg >= 0x0E && reg <= 0x10) {
      const int32_t z = 96000;  // +1.5 g at +-8 g, 20 bit left-justified
      const uint32_t u = static_cast<uint32_t>(z) & 0xFFFFFU;
      v = reg == 0x0E ? static_cast<uint8_t>(u >> 12)
                      : (reg == 0x0F ? static_cast<uint8_t>(u >> 4) : static_cast<uint8_t>(u << 4));
    }
    return v;
  }
  void on_byte(uint32_t word) {
    const uint8_t b = static_cast<uint8_t>(word & 0xFF);
    uint8_t out = 0;
    if (idx == 0) {
      read = adxl ? (b & 1U) != 0 : (b & 0x80U) != 0;
      addr = adxl ? static_cast<uint8_t>(b >> 1) : static_cast<uint8_t>(b & 0x7F);
    } else if (read) {
      out = value(static_cast<uint8_t>(addr + idx - 1));
      if (!adxl && addr == mpu9250::INT_STATUS && idx == 1) {
        regs[mpu9250::INT_STATUS] = 0;  // INT_ANYRD_2CLEAR
      }
    } else if (idx == 1) {
      regs[addr] = b;
      ++writes;
    }
    ++idx;
    if ((word & SPIDAT1_CSHOLD) == 0U) {
      idx = 0;
    }
    if (!dead) {
      buf.push_back(out);
    }
  }
  static void on_dat1(void* ctx, uint32_t, uint32_t v, uint32_t* stored) {
    static_cast<SpiDevice*>(ctx)->on_byte(v);
    *stored = v;
  }
  static uint32_t on_buf(void* ctx, uint32_t, uint32_t) {
    auto* d = static_cast<SpiDevice*>(ctx);
    if (d->buf.empty())
      return SPIBUF_RXEMPTY;
    const uint32_t v = d->buf.front();
    d->buf.pop_front();
    return v;
  }
};

constexpr uint32_t kMibspi3 = 0xFFF7F800U;
uint64_t g_delay_us = 0;
void count_delay(uint32_t us) {
  g_delay_us += us;
}

struct Rig {
  SpiDevice mpu, adxl;
  Rm48SpiBus mpu_bus{SpiConfig{MIBSPI1_BASE, 1000000U, true, false, 0}, 110000000U};
  Rm48SpiBus adxl_bus{SpiConfig{kMibspi3, 1000000U, false, false, 0}, 110000000U};
  bluefoot::rm48::RtiClock clock;  // reads RTIFRC0 of the register file
  Imu12 imu{mpu_bus, adxl_bus, count_delay, clock};
  Rig() {
    RegisterFile::reset();
    mpu.regs[mpu9250::WHO_AM_I] = mpu9250::kWhoAmI;
    for (int i = 0; i < 6; ++i)
      mpu.regs[i < 3 ? i : 0x0D + i - 3] = 100;  // factory ST codes
    adxl.adxl = true;
    adxl.regs[adxl355::DEVID_AD] = adxl355::kDevIdAd;
    adxl.regs[adxl355::PARTID] = adxl355::kPartId;
    RegisterFile::set_write_hook(MIBSPI1_BASE + SPIDAT1, SpiDevice::on_dat1, &mpu);
    RegisterFile::set_read_hook(MIBSPI1_BASE + SPIBUF, SpiDevice::on_buf, &mpu);
    RegisterFile::set_write_hook(kMibspi3 + SPIDAT1, SpiDevice::on_dat1, &adxl);
    RegisterFile::set_read_hook(kMibspi3 + SPIBUF, SpiDevice::on_buf, &adxl);
    mpu_bus.init();
    adxl_bus.init();
  }
};

void put16be(uint8_t* r, int v) {
  r[0] = static_cast<uint8_t>((v >> 8) & 0xFF);
  r[1] = static_cast<uint8_t>(v & 0xFF);
}

TEST(Imu12, StartUpChecksIdentitySelfTestsAndConfigures) {
  Rig rig;
  g_delay_us = 0;
  ASSERT_TRUE(rig.imu.init());
  const Imu12Status& s = rig.imu.status();
  EXPECT_TRUE(s.mpu_present && s.adxl_present && s.mpu_self_test && s.adxl_self_test);
  EXPECT_EQ(rig.mpu.regs[mpu9250::GYRO_CONFIG], mpu9250::GYRO_FS_2000DPS);  // self-test off
  EXPECT_EQ(rig.mpu.regs[mpu9250::ACCEL_CONFIG], mpu9250::ACCEL_FS_8G);
  EXPECT_EQ(rig.mpu.regs[mpu9250::INT_ENABLE], mpu9250::INT_STATUS_RAW_DATA_RDY);
  EXPECT_EQ(rig.mpu.regs[mpu9250::SMPLRT_DIV], 4);  // 200 Hz
  // The AK8963 last: SLV0 reads its 7 bytes from HXL at every sample.
  EXPECT_EQ(rig.mpu.regs[mpu9250::I2C_SLV0_ADDR], 0x80 | ak8963::I2C_ADDR);
  EXPECT_EQ(rig.mpu.regs[mpu9250::I2C_SLV0_REG], ak8963::HXL);
  EXPECT_EQ(rig.mpu.regs[mpu9250::I2C_SLV0_CTRL], 0x87);
  EXPECT_EQ(rig.mpu.regs[mpu9250::USER_CTRL], 0x30);
  EXPECT_EQ(rig.adxl.regs[adxl355::RANGE], adxl355::RANGE_8G);
  EXPECT_EQ(rig.adxl.regs[adxl355::POWER_CTL], 0);  // measuring
  EXPECT_EQ(rig.adxl.regs[adxl355::SELF_TEST], 0);  // self-test off again
  EXPECT_GE(g_delay_us, 200000U);                   // resets waited for
}

TEST(Imu12, AWrongWhoAmIOrADeadBusIsNotAnImu) {
  Rig rig;
  rig.mpu.regs[mpu9250::WHO_AM_I] = 0x68;  // an MPU-6050, not our part
  EXPECT_FALSE(rig.imu.init());
  EXPECT_FALSE(rig.imu.status().mpu_present);
  rig.imu.request_sample();
  bluefoot::hal::ImuSample out{};
  EXPECT_FALSE(rig.imu.read_sample(out));

  Rig dead;
  dead.adxl.dead = true;
  EXPECT_FALSE(dead.imu.init());
  EXPECT_FALSE(dead.imu.status().adxl_present);
  EXPECT_TRUE(dead.imu.status().mpu_present);
}

TEST(Imu12, SelfTestWithoutResponseFails) {
  Rig rig;
  rig.mpu.st_response = 1000;  // far below 0.5 x 2620 x 1.01^99
  EXPECT_FALSE(rig.imu.init());
  EXPECT_FALSE(rig.imu.status().mpu_self_test);
  EXPECT_TRUE(rig.imu.status().adxl_self_test);
}

TEST(Imu12, SamplesOnDataReadyInSiUnitsAndBodyAxes) {
  Rig rig;
  ASSERT_TRUE(rig.imu.init());
  uint8_t* r = rig.mpu.regs;
  put16be(&r[0x3B], 0);
  put16be(&r[0x3D], -2048);  // -0.5 g
  put16be(&r[0x3F], 4096);   // 1 g
  put16be(&r[0x43], 164);    // 10 deg/s
  put16be(&r[0x45], 0);
  put16be(&r[0x47], -328);
  // AK8963 little-endian HX, HY, HZ, ST2.
  r[0x49] = 100;
  r[0x4A] = 0;
  r[0x4B] = 200;
  r[0x4C] = 0;
  r[0x4D] = 0x2C;
  r[0x4E] = 0x01;
  r[0x4F] = 0;
  const uint32_t z = 64000U;  // ADXL355: 1 g
  rig.adxl.regs[0x0E] = static_cast<uint8_t>(z >> 12);
  rig.adxl.regs[0x0F] = static_cast<uint8_t>(z >> 4);
  rig.adxl.regs[0x10] = static_cast<uint8_t>(z << 4);

  bluefoot::hal::ImuSample s{};
  rig.imu.request_sample();  // no data ready yet
  EXPECT_FALSE(rig.imu.read_sample(s));
  EXPECT_EQ(rig.imu.status().not_ready, 1U);

  r[mpu9250::INT_STATUS] = mpu9250::INT_STATUS_RAW_DATA_RDY;
  RegisterFile::poke(bluefoot::rm48::reg::RTIFRC0, 123456U);
  rig.imu.request_sample();
  ASSERT_TRUE(rig.imu.read_sample(s));
  EXPECT_FALSE(rig.imu.read_sample(s));  // each sample once
  EXPECT_TRUE(s.valid);
  EXPECT_EQ(s.stamp_us, 123456U);
  EXPECT_NEAR(s.accel1_mps2[1], -0.5F * 9.80665F, 1e-4F);
  EXPECT_NEAR(s.accel1_mps2[2], 9.80665F, 1e-4F);
  EXPECT_NEAR(s.gyro_radps[0], 10.0F * 3.14159265F / 180.0F, 1e-5F);
  EXPECT_NEAR(s.gyro_radps[2], -20.0F * 3.14159265F / 180.0F, 1e-5F);
  // Body x = AK8963 y, body y = AK8963 x, body z = -AK8963 z.
  EXPECT_NEAR(s.mag_T[0], 200 * 0.15e-6F, 1e-9F);
  EXPECT_NEAR(s.mag_T[1], 100 * 0.15e-6F, 1e-9F);
  EXPECT_NEAR(s.mag_T[2], -300 * 0.15e-6F, 1e-9F);
  EXPECT_NEAR(s.accel2_mps2[2], 9.80665F, 1e-4F);
  EXPECT_EQ(rig.imu.status().samples, 1U);
}

TEST(Imu12, MagnetometerOverflowAndBusErrorsAreFlagged) {
  Rig rig;
  ASSERT_TRUE(rig.imu.init());
  rig.mpu.regs[0x4F] = ak8963::ST2_HOFL;
  rig.mpu.regs[mpu9250::INT_STATUS] = mpu9250::INT_STATUS_RAW_DATA_RDY;
  rig.imu.request_sample();
  bluefoot::hal::ImuSample s{};
  ASSERT_TRUE(rig.imu.read_sample(s));
  EXPECT_TRUE(std::isnan(s.mag_T[0]) && std::isnan(s.mag_T[2]));
  EXPECT_FALSE(std::isnan(s.gyro_radps[0]));
  EXPECT_EQ(rig.imu.status().mag_overflows, 1U);

  rig.adxl.dead = true;
  rig.mpu.regs[mpu9250::INT_STATUS] = mpu9250::INT_STATUS_RAW_DATA_RDY;
  rig.imu.request_sample();
  ASSERT_TRUE(rig.imu.read_sample(s));
  EXPECT_TRUE(std::isnan(s.accel2_mps2[0]));
  EXPECT_EQ(rig.imu.status().bus_errors, 1U);

  rig.mpu.dead = true;
  rig.imu.request_sample();
  ASSERT_TRUE(rig.imu.read_sample(s));
  EXPECT_FALSE(s.valid);
  EXPECT_EQ(rig.imu.status().bus_errors, 2U);
}

}  // namespace
