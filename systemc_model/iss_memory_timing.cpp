#include "systemc_model/iss_memory_timing.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace omninav::sc {

namespace {
double now_ns() { return sc_core::sc_time_stamp().to_seconds() * 1e9; }

uint32_t log2_exact(uint32_t v) {
  uint32_t s = 0;
  while ((1u << s) < v) ++s;
  if ((1u << s) != v) throw std::invalid_argument("iss: the L1D line size must be a power of two");
  return s;
}
}  // namespace

IssMemoryTiming::IssMemoryTiming(const Dm6437Params& params, c64x::Cpu& cpu, L2Sram& l2, Transport transport)
    : params_(params),
      cpu_(cpu),
      l2_(l2),
      transport_(std::move(transport)),
      period_ns_(params.cpu_period_ns()),
      l1d_(static_cast<uint32_t>(params.l1d_cache_bytes), static_cast<uint32_t>(params.l1d_line_bytes)),
      line_shift_(log2_exact(static_cast<uint32_t>(params.l1d_line_bytes))),
      scratch_(static_cast<size_t>(params.l1d_line_bytes)) {}

void IssMemoryTiming::synchronize() {
  const double target = static_cast<double>(cpu_.cycles()) * period_ns_, now = now_ns();
  if (target > now) sc_core::wait(sc_core::sc_time(target - now, sc_core::SC_NS));
}

uint64_t IssMemoryTiming::charge_elapsed() {
  const double behind = now_ns() - static_cast<double>(cpu_.cycles()) * period_ns_;
  if (behind <= 0.0) return 0;
  const auto cycles = static_cast<uint64_t>(std::ceil(behind / period_ns_ - 1e-6));
  cpu_.stall(cycles);
  return cycles;
}

void IssMemoryTiming::note_stall(Counter what, uint64_t cycles) {
  ++events_[what];
  stall_cycles_[what] += cycles;
  static const std::string kNames[kCounters] = {"mem_l1d_miss_l2", "mem_l1d_miss_ddr2", "mem_ddr2_uncached",
                                                "mem_l1p_miss_ddr2", "mem_l1p_miss_l2"};
  if (observer_) observer_(kNames[what], cycles);
}

sc_core::sc_time IssMemoryTiming::transact(uint32_t address, uint32_t bytes) {
  synchronize();
  tlm::tlm_generic_payload trans;
  sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
  trans.set_command(tlm::TLM_READ_COMMAND);
  trans.set_address(address);
  trans.set_data_ptr(scratch_.data());
  trans.set_data_length(bytes);
  trans.set_streaming_width(bytes);
  trans.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  transport_(trans, delay);
  if (trans.get_response_status() != tlm::TLM_OK_RESPONSE) {
    char where[16];
    std::snprintf(where, sizeof where, "0x%08X", address);
    throw c64x::MemoryFault("iss: the bus refused a " + std::to_string(bytes) + "-byte read at " + where);
  }
  return delay;
}

uint64_t IssMemoryTiming::ddr2_read(uint32_t address, uint32_t bytes) {
  sc_core::wait(transact(address, bytes));  // DDR2 serves it in SystemC time (arbitration, rows)
  return charge_elapsed();
}

void IssMemoryTiming::l1d_line_miss(uint32_t line_address, IssMemoryKind kind) {
  if (kind == IssMemoryKind::Ddr2Cached) {
    const uint64_t waited = ddr2_read(line_address, static_cast<uint32_t>(scratch_.size()));
    const auto extra = static_cast<uint64_t>(kL2ControllerCycles);
    cpu_.stall(extra);
    note_stall(kL1dMissDdr2, waited + extra);
    return;
  }
  // L2 SRAM: the fixed miss cost (the line fill's own L2 cycles inside it), plus the wait a bank
  // conflict with an EDMA3 access adds. The fill occupies the banks at the core's time; the core
  // is not held on SystemC time for it, only stalled.
  const uint32_t line = line_address >> line_shift_;
  const double cycles = line == last_miss_line_ + 1 ? params_.l1d_miss_pipelined_cycles : params_.l1d_miss_l2_cycles;
  last_miss_line_ = line;
  const double conflicts_before = l2_.stats().conflict_wait_ns;
  transact(line_address, static_cast<uint32_t>(scratch_.size()));
  const double conflict = l2_.stats().conflict_wait_ns - conflicts_before;
  const auto total = static_cast<uint64_t>(std::ceil(cycles + conflict / period_ns_ - 1e-6));
  cpu_.stall(total);
  note_stall(kL1dMissL2, total);
}

void IssMemoryTiming::load(uint32_t address, unsigned size, IssMemoryKind kind) {
  ++loads_[static_cast<unsigned>(kind)];
  switch (kind) {
    case IssMemoryKind::L1dSram: return;
    case IssMemoryKind::Ddr2Uncached: {
      const uint64_t waited = ddr2_read(address, size);
      const auto extra = static_cast<uint64_t>(kL2ControllerCycles);
      cpu_.stall(extra);
      note_stall(kUncachedLoad, waited + extra);
      return;
    }
    case IssMemoryKind::L2Sram:
    case IssMemoryKind::Ddr2Cached: {
      const uint32_t first = address >> line_shift_, last = (address + size - 1) >> line_shift_;
      if (first == last_line_ && last == first) return;  // the line the previous load hit: resident
      for (uint32_t line = first; line <= last; ++line)
        if (l1d_.touch(line << line_shift_, 1) != 0) l1d_line_miss(line << line_shift_, kind);
      last_line_ = last;
      return;
    }
  }
}

void IssMemoryTiming::fetch(uint32_t fetch_packet, IssMemoryKind kind) {
  ++fetches_;
  if (l1p_.fetch(fetch_packet)) return;
  if (kind == IssMemoryKind::L2Sram || kind == IssMemoryKind::L1dSram) {
    const auto cycles = static_cast<uint64_t>(params_.l1d_miss_l2_cycles);
    cpu_.stall(cycles);
    note_stall(kL1pMissL2, cycles);
    return;
  }
  const uint64_t waited = ddr2_read(fetch_packet, IssL1pCache::kLineBytes);
  const auto extra = static_cast<uint64_t>(kL2ControllerCycles);
  cpu_.stall(extra);
  note_stall(kL1pMissDdr2, waited + extra);
}

void IssMemoryTiming::invalidate_l1d(uint32_t address, uint32_t bytes) {
  l1d_.invalidate(address, bytes);
  last_line_ = 0xFFFFFFFFu;
}

nlohmann::json IssMemoryTiming::summary() const {
  const auto kind = [&](unsigned k) { return nlohmann::json{{"loads", loads_[k]}, {"stores", stores_[k]}}; };
  const auto miss = [&](Counter c) { return nlohmann::json{{"count", events_[c]}, {"stall_cycles", stall_cycles_[c]}}; };
  uint64_t total = 0;
  for (const uint64_t c : stall_cycles_) total += c;
  return {{"l2_sram", kind(static_cast<unsigned>(IssMemoryKind::L2Sram))},
          {"l1d_sram", kind(static_cast<unsigned>(IssMemoryKind::L1dSram))},
          {"ddr2_cached", kind(static_cast<unsigned>(IssMemoryKind::Ddr2Cached))},
          {"ddr2_uncached", kind(static_cast<unsigned>(IssMemoryKind::Ddr2Uncached))},
          {"fetch_packets_entered", fetches_},
          {"l1d_miss_l2", miss(kL1dMissL2)},
          {"l1d_miss_ddr2", miss(kL1dMissDdr2)},
          {"ddr2_uncached_loads", miss(kUncachedLoad)},
          {"l1p_miss_ddr2", miss(kL1pMissDdr2)},
          {"l1p_miss_l2", miss(kL1pMissL2)},
          {"stall_cycles", total}};
}

}  // namespace omninav::sc
