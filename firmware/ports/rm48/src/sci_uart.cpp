#include "bluefoot/rm48/sci_uart.h"

#include "bluefoot/mmio/mmio.h"
#include "bluefoot/rm48/regs/sci.h"
#include "bluefoot/rm48/vim.h"

namespace bluefoot::rm48 {

using namespace reg;  // NOLINT: register names as the datasheet spells them

void Rm48Sci::init() {
  const uint32_t b = cfg_.base;
  BF_MMIO32(b + SCIGCR0) = 0U;  // module in reset
  BF_MMIO32(b + SCIGCR0) = SCIGCR0_RESET_OUT;
  BF_MMIO32(b + SCIGCR1) &= ~SCIGCR1_SWNRST;  // hold the state machine while configuring
  BF_MMIO32(b + SCIGCR1) = SCIGCR1_TXENA | SCIGCR1_RXENA | SCIGCR1_CLOCK | SCIGCR1_TIMING;
  BF_MMIO32(b + SCIBRS) = sci_baud_value(vclk_hz_, cfg_.baud);
  BF_MMIO32(b + SCIFORMAT) = 8U - 1U;  // 8 data bits
  BF_MMIO32(b + SCIPIO0) = SCIPIO0_RX_FUNC | SCIPIO0_TX_FUNC;
  BF_MMIO32(b + SCICLEARINTLVL) = 0xFFFFFFFFU;  // every interrupt on line 0 (IRQ)
  BF_MMIO32(b + SCICLEARINT) = 0xFFFFFFFFU;
  BF_MMIO32(b + SCISETINT) = SCIINT_RX | SCIINT_ERRORS;
  vim_enable(cfg_.vim_channel);
  BF_MMIO32(b + SCIGCR1) |= SCIGCR1_SWNRST;  // start last
}

void Rm48Sci::send_next() {
  uint8_t byte = 0;
  if (!blocked_ && tx_.pop(byte)) {
    BF_MMIO32(cfg_.base + SCITD) = byte;
    BF_MMIO32(cfg_.base + SCISETINT) = SCIINT_TX;
  } else {
    BF_MMIO32(cfg_.base + SCICLEARINT) = SCIINT_TX;
  }
}

void Rm48Sci::isr() {
  const uint32_t b = cfg_.base;
  const uint32_t flr = BF_MMIO32(b + SCIFLR);
  if ((flr & SCIINT_ERRORS) != 0U) {
    if ((flr & SCIFLR_OE) != 0U) {
      ++overruns_;
    } else {
      ++rx_errors_;
    }
    BF_MMIO32(b + SCIFLR) = flr & SCIINT_ERRORS;  // write 1 to clear
  }
  if ((flr & SCIFLR_RXRDY) != 0U) {
    const uint8_t byte = static_cast<uint8_t>(BF_MMIO32(b + SCIRD) & 0xFFU);  // clears RXRDY
    if (!rx_.push(byte)) {
      ++overruns_;
    }
  }
  if ((flr & SCIFLR_TXRDY) != 0U) {
    send_next();
  }
}

size_t Rm48Sci::write(const uint8_t* data, size_t len) {
  if (blocked_) {
    return 0U;
  }
  const size_t n = tx_.write(data, len);
  // The ISR pops the ring too: mask the SCI's channel while this context starts the transfer.
  vim_disable(cfg_.vim_channel);
  if ((BF_MMIO32(cfg_.base + SCIFLR) & SCIFLR_TXRDY) != 0U) {
    send_next();
  } else {
    BF_MMIO32(cfg_.base + SCISETINT) = SCIINT_TX;
  }
  vim_enable(cfg_.vim_channel);
  return n;
}

size_t Rm48Sci::read(uint8_t* out, size_t max_len) {
  return rx_.read(out, max_len);
}

size_t Rm48Sci::available() const {
  return rx_.size();
}

bool Rm48Sci::tx_complete() const {
  return tx_.empty() && (BF_MMIO32(cfg_.base + SCIFLR) & SCIFLR_TXEMPTY) != 0U;
}

}  // namespace bluefoot::rm48
