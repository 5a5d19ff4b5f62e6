#include "bluefoot/rm48/imu12.h"

#include <cmath>
#include <limits>

#include "bluefoot/rm48/regs/imu_parts.h"

namespace bluefoot::rm48 {

namespace {

constexpr int kSelfTestSamples = 20;

int16_t be16(const uint8_t* p) {
  return static_cast<int16_t>(static_cast<uint16_t>(p[0] << 8) | p[1]);
}
int16_t le16(const uint8_t* p) {
  return static_cast<int16_t>(static_cast<uint16_t>(p[1] << 8) | p[0]);
}
/// ADXL355 20-bit two's complement, left-justified in 3 bytes.
int32_t adxl20(const uint8_t* p) {
  const uint32_t u = (static_cast<uint32_t>(p[0]) << 12) | (static_cast<uint32_t>(p[1]) << 4) |
                     (static_cast<uint32_t>(p[2]) >> 4);
  return (u & 0x80000U) != 0U ? static_cast<int32_t>(u) - 0x100000 : static_cast<int32_t>(u);
}

}  // namespace

bool Imu12::mpu_write(uint8_t reg, uint8_t value) {
  const uint8_t tx[2] = {reg, value};
  return mpu_.transfer(tx, nullptr, 2);
}

bool Imu12::mpu_read(uint8_t reg, uint8_t* out, int n) {
  uint8_t tx[1 + mpu9250::kBurst] = {};
  uint8_t rx[1 + mpu9250::kBurst] = {};
  if (n > mpu9250::kBurst) {
    return false;
  }
  tx[0] = static_cast<uint8_t>(reg | mpu9250::READ);
  if (!mpu_.transfer(tx, rx, static_cast<size_t>(n + 1))) {
    return false;
  }
  for (int i = 0; i < n; ++i) {
    out[i] = rx[i + 1];
  }
  return true;
}

bool Imu12::adxl_write(uint8_t reg, uint8_t value) {
  const uint8_t tx[2] = {adxl355::write_addr(reg), value};
  return adxl_.transfer(tx, nullptr, 2);
}

bool Imu12::adxl_read(uint8_t reg, uint8_t* out, int n) {
  uint8_t tx[10] = {};
  uint8_t rx[10] = {};
  if (n > 9) {
    return false;
  }
  tx[0] = adxl355::read_addr(reg);
  if (!adxl_.transfer(tx, rx, static_cast<size_t>(n + 1))) {
    return false;
  }
  for (int i = 0; i < n; ++i) {
    out[i] = rx[i + 1];
  }
  return true;
}

// Mean accel and gyro counts over kSelfTestSamples data-ready samples (bounded waits).
bool Imu12::mpu_average(int32_t acc[3], int32_t gyr[3]) {
  for (int i = 0; i < 3; ++i) {
    acc[i] = 0;
    gyr[i] = 0;
  }
  for (int k = 0; k < kSelfTestSamples; ++k) {
    delay_us_(1000U);
    uint8_t b[15];
    if (!mpu_read(mpu9250::INT_STATUS, b, 15)) {
      return false;
    }
    for (int i = 0; i < 3; ++i) {
      acc[i] += be16(&b[1 + 2 * i]);
      gyr[i] += be16(&b[9 + 2 * i]);
    }
  }
  for (int i = 0; i < 3; ++i) {
    acc[i] /= kSelfTestSamples;
    gyr[i] /= kSelfTestSamples;
  }
  return true;
}

// Self-test of AN-MPU-9250A-03: at +-250 deg/s and +-2 g, the response to the self-test
// actuation (ST on minus ST off) against the factory value ST_OTP = 2620 * 1.01^(code - 1):
// gyro ratio > 0.5, accelerometer ratio in (0.5, 1.5).
bool Imu12::mpu_self_test() {
  uint8_t codes[6];
  if (!mpu_read(mpu9250::SELF_TEST_X_GYRO, codes, 3) ||
      !mpu_read(mpu9250::SELF_TEST_X_ACCEL, codes + 3, 3)) {
    return false;
  }
  int32_t a0[3], g0[3], a1[3], g1[3];
  if (!mpu_write(mpu9250::GYRO_CONFIG, 0x00) || !mpu_write(mpu9250::ACCEL_CONFIG, 0x00) ||
      !mpu_average(a0, g0) || !mpu_write(mpu9250::GYRO_CONFIG, mpu9250::SELF_TEST_XYZ) ||
      !mpu_write(mpu9250::ACCEL_CONFIG, mpu9250::SELF_TEST_XYZ)) {
    return false;
  }
  delay_us_(20000U);  // settle
  if (!mpu_average(a1, g1)) {
    return false;
  }
  bool ok = true;
  for (int i = 0; i < 3; ++i) {
    const uint8_t cg = codes[i];
    const uint8_t ca = codes[3 + i];
    if (cg == 0U || ca == 0U) {
      ok = false;  // no factory trim: cannot judge
      continue;
    }
    const float otp_g = 2620.0F * std::pow(1.01F, static_cast<float>(cg) - 1.0F);
    const float otp_a = 2620.0F * std::pow(1.01F, static_cast<float>(ca) - 1.0F);
    const float rg = static_cast<float>(g1[i] - g0[i]) / otp_g;
    const float ra = static_cast<float>(a1[i] - a0[i]) / otp_a;
    ok = ok && rg > 0.5F && ra > 0.5F && ra < 1.5F;
  }
  return ok;
}

bool Imu12::mpu_init() {
  uint8_t who = 0;
  // I2C_IF_DIS first: the part then listens on SPI only (register map 4.28).
  if (!mpu_write(mpu9250::PWR_MGMT_1, mpu9250::PWR_MGMT_1_H_RESET)) {
    return false;
  }
  delay_us_(100000U);
  if (!mpu_write(mpu9250::USER_CTRL, mpu9250::USER_CTRL_I2C_IF_DIS) ||
      !mpu_read(mpu9250::WHO_AM_I, &who, 1) || who != mpu9250::kWhoAmI) {
    return false;
  }
  status_.mpu_present = true;
  if (!mpu_write(mpu9250::PWR_MGMT_1, mpu9250::PWR_MGMT_1_CLKSEL_PLL) ||
      !mpu_write(mpu9250::CONFIG, 0x02) ||         // gyro DLPF 92 Hz
      !mpu_write(mpu9250::ACCEL_CONFIG2, 0x02) ||  // accel DLPF 99 Hz
      !mpu_write(mpu9250::SMPLRT_DIV, 0x04)) {     // 1 kHz / 5 = 200 Hz
    return false;
  }
  delay_us_(20000U);
  status_.mpu_self_test = mpu_self_test();
  // Operating ranges, data-ready flag, the AK8963 behind the I2C master (reset, 16 bit, 100 Hz
  // continuous), then SLV0 reading its 7 data bytes into EXT_SENS_DATA at every sample.
  const bool ok =
      mpu_write(mpu9250::GYRO_CONFIG, mpu9250::GYRO_FS_2000DPS) &&
      mpu_write(mpu9250::ACCEL_CONFIG, mpu9250::ACCEL_FS_8G) &&
      mpu_write(mpu9250::INT_PIN_CFG, 0x10) &&  // INT_ANYRD_2CLEAR: reading clears status
      mpu_write(mpu9250::INT_ENABLE, mpu9250::INT_STATUS_RAW_DATA_RDY) &&
      mpu_write(mpu9250::USER_CTRL,
                mpu9250::USER_CTRL_I2C_IF_DIS | mpu9250::USER_CTRL_I2C_MST_EN) &&
      mpu_write(mpu9250::I2C_MST_CTRL, 0x0D) &&  // 400 kHz
      mpu_write(mpu9250::I2C_SLV0_ADDR, ak8963::I2C_ADDR) &&
      mpu_write(mpu9250::I2C_SLV0_REG, ak8963::CNTL2) &&
      mpu_write(mpu9250::I2C_SLV0_DO, ak8963::CNTL2_SRST) &&
      mpu_write(mpu9250::I2C_SLV0_CTRL, mpu9250::I2C_SLV_EN | 1U);
  delay_us_(10000U);
  const bool mag = ok && mpu_write(mpu9250::I2C_SLV0_REG, ak8963::CNTL1) &&
                   mpu_write(mpu9250::I2C_SLV0_DO, ak8963::CNTL1_16BIT_100HZ) &&
                   mpu_write(mpu9250::I2C_SLV0_CTRL, mpu9250::I2C_SLV_EN | 1U);
  delay_us_(10000U);
  return mag && mpu_write(mpu9250::I2C_SLV0_ADDR, mpu9250::I2C_READ | ak8963::I2C_ADDR) &&
         mpu_write(mpu9250::I2C_SLV0_REG, ak8963::HXL) &&
         mpu_write(mpu9250::I2C_SLV0_CTRL, mpu9250::I2C_SLV_EN | 7U);
}

// ADXL355: reset, DEVID_AD/PARTID, self-test (Z response to ST1+ST2 between 0.5 g and 3 g
// [U: datasheet table to be checked]), +-8 g at 250 Hz, measurement mode.
bool Imu12::adxl_init() {
  uint8_t id[3] = {};
  if (!adxl_write(adxl355::RESET, adxl355::RESET_CODE)) {
    return false;
  }
  delay_us_(10000U);
  if (!adxl_read(adxl355::DEVID_AD, id, 3) || id[0] != adxl355::kDevIdAd ||
      id[2] != adxl355::kPartId) {
    return false;
  }
  status_.adxl_present = true;
  if (!adxl_write(adxl355::RANGE, adxl355::RANGE_8G) ||
      !adxl_write(adxl355::FILTER, adxl355::FILTER_ODR_250HZ) ||
      !adxl_write(adxl355::POWER_CTL, 0x00)) {
    return false;
  }
  delay_us_(100000U);
  uint8_t b0[9], b1[9];
  if (!adxl_read(adxl355::XDATA3, b0, 9) ||
      !adxl_write(adxl355::SELF_TEST, adxl355::SELF_TEST_ST1 | adxl355::SELF_TEST_ST2)) {
    return false;
  }
  delay_us_(20000U);
  const bool read = adxl_read(adxl355::XDATA3, b1, 9);
  if (!adxl_write(adxl355::SELF_TEST, 0x00) || !read) {
    return false;
  }
  const float dz_g = static_cast<float>(adxl20(&b1[6]) - adxl20(&b0[6])) / 64000.0F;
  status_.adxl_self_test = dz_g > 0.5F && dz_g < 3.0F;
  return true;
}

bool Imu12::init() {
  const bool m = mpu_init();
  const bool a = adxl_init();
  return m && a && status_.mpu_self_test && status_.adxl_self_test;
}

void Imu12::request_sample() {
  constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
  uint8_t b[mpu9250::kBurst];
  if (!status_.mpu_present) {
    return;
  }
  if (!mpu_read(mpu9250::INT_STATUS, b, mpu9250::kBurst)) {
    ++status_.bus_errors;
    sample_.valid = false;
    fresh_ = true;
    return;
  }
  if ((b[0] & mpu9250::INT_STATUS_RAW_DATA_RDY) == 0U) {
    ++status_.not_ready;
    return;
  }
  hal::ImuSample s{};
  s.stamp_us = clock_.now_us();
  s.valid = true;
  for (int i = 0; i < 3; ++i) {
    s.accel1_mps2[i] = static_cast<float>(be16(&b[1 + 2 * i])) * kAccelMps2PerLsb;
    s.gyro_radps[i] = static_cast<float>(be16(&b[9 + 2 * i])) * kGyroRadpsPerLsb;
  }
  // AK8963 axes: x_mag = y_body, y_mag = x_body, z_mag = -z_body (register map 9.1 figure).
  const uint8_t* mag = &b[15];
  if ((mag[6] & ak8963::ST2_HOFL) != 0U) {
    ++status_.mag_overflows;
    s.mag_T[0] = s.mag_T[1] = s.mag_T[2] = kNan;
  } else {
    s.mag_T[0] = static_cast<float>(le16(&mag[2])) * kMagTPerLsb;
    s.mag_T[1] = static_cast<float>(le16(&mag[0])) * kMagTPerLsb;
    s.mag_T[2] = -static_cast<float>(le16(&mag[4])) * kMagTPerLsb;
  }
  // The second accelerometer: its newest data (it samples at 250 Hz, faster than we read).
  uint8_t st = 0;
  uint8_t a[9];
  if (status_.adxl_present && adxl_read(adxl355::STATUS, &st, 1) &&
      adxl_read(adxl355::XDATA3, a, 9)) {
    for (int i = 0; i < 3; ++i) {
      s.accel2_mps2[i] = static_cast<float>(adxl20(&a[3 * i])) * kAdxlMps2PerLsb;
    }
  } else {
    if (status_.adxl_present) {
      ++status_.bus_errors;
    }
    s.accel2_mps2[0] = s.accel2_mps2[1] = s.accel2_mps2[2] = kNan;
  }
  sample_ = s;
  fresh_ = true;
  ++status_.samples;
}

bool Imu12::read_sample(hal::ImuSample& out) {
  if (!fresh_) {
    return false;
  }
  out = sample_;
  fresh_ = false;
  return true;
}

}  // namespace bluefoot::rm48
