// UART transmitter carrying the pose frames (firmware/app/pose_frame.h: 32 bytes, 115200 8N1).
// The pose is DMA'd: the UART raises its TX event towards EDMA3 whenever its FIFO has room and
// TX DMA is armed; each event moves one byte (an A-sync channel, ACNT = 1) into the THR. When the
// event finds the channel's set exhausted (null), the UART disarms until the core arms it for the
// next frame. The shifter sends each byte in uart_bits_per_byte bit times.
//
// Register level (firmware in the loop, dm6437_regs.h: cslr_uart.h, SPRU997): THR (+0x00, a store
// puts a byte in the TX FIFO), LSR (+0x14: THRE bit 5 = TX FIFO empty with the FIFO on, THR empty
// without it; TEMT bit 6 = FIFO and shifter empty), FCR (+0x08, FIFOEN bit 0), LCR (+0x0C, DLAB
// bit 7), DLL/DLH (+0x20/+0x24, the divisor), PWREMU_MGMT (+0x30, UTRST bit 14 takes the
// transmitter out of reset). The bit time follows the programmed divisor: 16 x divisor cycles of
// uart_clock_mhz. Flagged: a byte written into a full FIFO (lost), a byte written while the
// transmitter is in reset or before the divisor is set, a rate a 115200-baud receiver cannot read
// (off by more than uart_rx_tolerance_pct).
#pragma once

#include "systemc_model/dm6437_params.hpp"
#include "systemc_model/edma3_channel_controller.hpp"
#include "systemc_model/model_flags.hpp"
#include "systemc_model/trace_recorder.hpp"

#include <systemc>
#include <tlm>
#include <tlm_utils/multi_passthrough_target_socket.h>

#include <cstdint>
#include <deque>
#include <vector>

namespace omninav::sc {

constexpr uint64_t kUart0Base = 0x01C20000u;  // ASSUMPTION: DM6437 UART0 register window (THR at +0)
constexpr unsigned kUartTxEdmaChannel = 13;   // ASSUMPTION: UART0 transmit event number

class Uart : public sc_core::sc_module {
 public:
  tlm_utils::multi_passthrough_target_socket<Uart> socket;  // every bus master's router binds it
  sc_core::sc_signal<bool> txd_busy;  // high while a byte is on the wire (VCD)

  // flags == nullptr: the models' test bench (Dm6437Top) drives the UART by TX DMA without
  // programming its registers (the bit time is then uart_baud); otherwise the registers decide and
  // are checked.
  Uart(sc_core::sc_module_name name, const Dm6437Params& params, TraceRecorder& trace, Edma3ChannelController& cc,
       ModelFlags* flags = nullptr);

  // The core arms TX DMA after programming the channel's PaRAM set with the frame.
  void arm_tx_dma();

  double byte_ns() const;
  double baud() const;  // as programmed (uart_baud before the registers are used)
  const std::vector<uint8_t>& sent() const { return sent_; }
  // Start of each byte's start bit, in order.
  const std::vector<double>& byte_start_ns() const { return byte_start_ns_; }
  const std::vector<double>& byte_end_ns() const { return byte_end_ns_; }

 private:
  void b_transport(int id, tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
  void register_write(uint32_t offset, uint32_t value);
  uint32_t register_read(uint32_t offset) const;
  void push_byte(uint8_t byte, const sc_core::sc_time& delay);
  void dma_requests();
  void shifter();

  const Dm6437Params& params_;
  TraceRecorder& trace_;
  Edma3ChannelController& cc_;
  std::deque<uint8_t> fifo_;
  bool armed_ = false;
  ModelFlags* flags_;
  uint32_t lcr_ = 0, fcr_ = 0, dll_ = 0, dlh_ = 0, pwremu_ = 0;
  bool shifting_ = false;
  bool rate_checked_ = false;
  uint64_t received_ = 0;  // bytes written into the THR
  sc_core::sc_event armed_event_, byte_written_, room_;
  std::vector<uint8_t> sent_;
  std::vector<double> byte_start_ns_, byte_end_ns_;
};

}  // namespace omninav::sc
