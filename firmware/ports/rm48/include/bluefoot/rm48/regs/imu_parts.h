// Registers of the AutoPilot's assumed IMU parts (docs/firmware.md "IMU"): the InvenSense
// MPU-9250 (gyro + accelerometer on SPI, AK8963 magnetometer behind its I2C master) and the
// Analog Devices ADXL355 (the second accelerometer). Names as the datasheets spell them:
// MPU-9250 Register Map RM-MPU-9250A-00 rev 1.6, AK8963 datasheet MS1356, ADXL355 rev. B.
#pragma once

#include <cstdint>

namespace bluefoot::rm48::mpu9250 {

constexpr uint8_t SELF_TEST_X_GYRO = 0x00;   ///< factory self-test codes, 0x00-0x02
constexpr uint8_t SELF_TEST_X_ACCEL = 0x0D;  ///< 0x0D-0x0F
constexpr uint8_t SMPLRT_DIV = 0x19;
constexpr uint8_t CONFIG = 0x1A;
constexpr uint8_t GYRO_CONFIG = 0x1B;
constexpr uint8_t ACCEL_CONFIG = 0x1C;
constexpr uint8_t ACCEL_CONFIG2 = 0x1D;
constexpr uint8_t I2C_MST_CTRL = 0x24;
constexpr uint8_t I2C_SLV0_ADDR = 0x25;
constexpr uint8_t I2C_SLV0_REG = 0x26;
constexpr uint8_t I2C_SLV0_CTRL = 0x27;
constexpr uint8_t INT_PIN_CFG = 0x37;
constexpr uint8_t INT_ENABLE = 0x38;
constexpr uint8_t INT_STATUS = 0x3A;  ///< burst start: status, accel, temp, gyro, ext sensor
constexpr uint8_t I2C_SLV0_DO = 0x63;
constexpr uint8_t USER_CTRL = 0x6A;
constexpr uint8_t PWR_MGMT_1 = 0x6B;
constexpr uint8_t WHO_AM_I = 0x75;

constexpr uint8_t kWhoAmI = 0x71;
constexpr uint8_t READ = 0x80;  ///< SPI: bit 7 of the address byte
constexpr uint8_t PWR_MGMT_1_H_RESET = 0x80;
constexpr uint8_t PWR_MGMT_1_CLKSEL_PLL = 0x01;
constexpr uint8_t USER_CTRL_I2C_MST_EN = 0x20;
constexpr uint8_t USER_CTRL_I2C_IF_DIS = 0x10;
constexpr uint8_t INT_STATUS_RAW_DATA_RDY = 0x01;
constexpr uint8_t GYRO_FS_2000DPS = 0x18;
constexpr uint8_t ACCEL_FS_8G = 0x10;
constexpr uint8_t SELF_TEST_XYZ =
    0xE0;  ///< XG/YG/ZG_ST (GYRO_CONFIG), aX/aY/aZ_ST_EN (ACCEL_CONFIG)
constexpr uint8_t I2C_SLV_EN = 0x80;
constexpr uint8_t I2C_READ = 0x80;  ///< I2C_SLVx_ADDR bit 7

/// Burst from INT_STATUS: 1 status + 6 accel + 2 temp + 6 gyro + 7 AK8963 (HXL..ST2).
constexpr int kBurst = 22;

}  // namespace bluefoot::rm48::mpu9250

namespace bluefoot::rm48::ak8963 {
constexpr uint8_t I2C_ADDR = 0x0C;
constexpr uint8_t HXL = 0x03;
constexpr uint8_t CNTL1 = 0x0A;
constexpr uint8_t CNTL2 = 0x0B;
constexpr uint8_t CNTL1_16BIT_100HZ = 0x16;
constexpr uint8_t CNTL2_SRST = 0x01;
constexpr uint8_t ST2_HOFL = 0x08;  ///< magnetic sensor overflow
}  // namespace bluefoot::rm48::ak8963

namespace bluefoot::rm48::adxl355 {
constexpr uint8_t DEVID_AD = 0x00;  ///< 0xAD
constexpr uint8_t PARTID = 0x02;    ///< 0xED
constexpr uint8_t STATUS = 0x04;
constexpr uint8_t XDATA3 = 0x08;  ///< 9 bytes X, Y, Z (20 bit, left-justified)
constexpr uint8_t FILTER = 0x28;
constexpr uint8_t RANGE = 0x2C;
constexpr uint8_t POWER_CTL = 0x2D;
constexpr uint8_t SELF_TEST = 0x2E;
constexpr uint8_t RESET = 0x2F;

constexpr uint8_t kDevIdAd = 0xAD;
constexpr uint8_t kPartId = 0xED;
constexpr uint8_t STATUS_DATA_RDY = 0x01;
constexpr uint8_t RANGE_8G = 0x03;
constexpr uint8_t FILTER_ODR_250HZ = 0x04;
constexpr uint8_t POWER_CTL_STANDBY = 0x01;
constexpr uint8_t SELF_TEST_ST1 = 0x01;
constexpr uint8_t SELF_TEST_ST2 = 0x02;
constexpr uint8_t RESET_CODE = 0x52;
/// SPI address byte: register << 1, bit 0 = read.
constexpr uint8_t read_addr(uint8_t reg) {
  return static_cast<uint8_t>((reg << 1) | 1U);
}
constexpr uint8_t write_addr(uint8_t reg) {
  return static_cast<uint8_t>(reg << 1);
}
}  // namespace bluefoot::rm48::adxl355
