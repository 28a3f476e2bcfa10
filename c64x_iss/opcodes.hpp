// The C64x+ operations the simulator executes (SPRU732 chapter 3, one entry per instruction form
// that differs in semantics). Operands are kept in assembly order: for "SUB .D2 B4, B5, B6" the
// decoder stores B4 as operand a and B5 as operand b whatever fields they came from, so each
// operation reads as SPRU732's syntax line (dst = a - b).
#pragma once

#include <cstdint>

namespace omninav::c64x {

#define OMNINAV_C64X_OPS(X)                                                                          \
  /* arithmetic and logic, one cycle */                                                             \
  X(ADD) X(SUB) X(ADD2) X(SUB2) X(ADD4) X(SUB4) X(AND) X(ANDN) X(OR) X(XOR)                        \
  X(ADDAB) X(ADDAH) X(ADDAW) X(ADDAD) X(SUBAB) X(SUBAH) X(SUBAW)                                   \
  X(CMPEQ) X(CMPGT) X(CMPGTU) X(CMPLT) X(CMPLTU) X(CMPEQ2) X(CMPEQ4) X(CMPGT2) X(CMPGTU4)          \
  X(ABS) X(ABS2) X(MAX2) X(MIN2) X(MAXU4) X(MINU4) X(LMBD) X(NORM) X(SADD) X(SSUB) X(SADD2)         \
  X(SADDUS2) X(SADDU4) X(SSUB2) X(SUBC) X(SUBABS4) X(ADDU) X(SUBU) X(ADDL) X(SUBL)                     \
  X(PACK2) X(PACKH2) X(PACKHL2) X(PACKLH2) X(PACKH4) X(PACKL4) X(SPACK2) X(SPACKU4) X(SHLMB)       \
  X(SHRMB) X(SWAP4) X(UNPKHU4) X(UNPKLU4) X(MVK) X(MVKH) X(ADDK) X(ADDKPC)                          \
  X(SHL) X(SHR) X(SHRU) X(SSHL) X(SHR2) X(SHRU2) X(EXT) X(EXTU) X(SET) X(CLR)                       \
  X(ADDSUB) X(ADDSUB2) X(SADDSUB) X(SADDSUB2) X(DPACK2) X(DMV) X(RPACK2)                            \
  /* M unit, one delay slot (16 x 16 multiplies and the "1616_m" group) */                          \
  X(MPY) X(MPYU) X(MPYUS) X(MPYSU) X(MPYH) X(MPYHU) X(MPYHUS) X(MPYHSU) X(MPYHL) X(MPYHLU)         \
  X(MPYHULS) X(MPYHSLU) X(MPYLH) X(MPYLHU) X(MPYLUHS) X(MPYLSHU) X(SMPY) X(SMPYH) X(SMPYHL)         \
  X(SMPYLH) X(AVG2) X(AVGU4) X(BITC4) X(BITR) X(DEAL) X(SHFL) X(ROTL) X(SSHVL) X(SSHVR) X(XPND2)    \
  X(XPND4)                                                                                          \
  /* M unit, three delay slots */                                                                   \
  X(MPY32) X(MPY32LL) X(MPY32U) X(MPY32US) X(MPY32SU) X(MPY2) X(SMPY2) X(MPYU4) X(MPYSU4)           \
  X(MPYHI) X(MPYLI) X(MPYHIR) X(MPYLIR) X(DOTP2) X(DOTP2LL) X(DOTPN2) X(DOTPRSU2) X(DOTPNRSU2)      \
  X(DOTPU4) X(DOTPSU4) X(MVD)                                                                       \
  /* loads (four delay slots) and stores */                                                         \
  X(LDB) X(LDBU) X(LDH) X(LDHU) X(LDW) X(LDNW) X(LDDW) X(LDNDW)                                     \
  X(STB) X(STH) X(STW) X(STNW) X(STDW) X(STNDW)                                                     \
  /* control: branches (five delay slots), control registers, loop buffer, no-ops */                \
  X(B) X(BREG) X(BIRP) X(BNRP) X(BNOP) X(BNOPREG) X(CALLP) X(BDEC) X(BPOS) X(MVCFROM) X(MVCTO)      \
  X(NOP) X(IDLE) X(SPLOOP) X(SPLOOPD) X(SPLOOPW) X(SPKERNEL) X(SPKERNELR) X(SPMASK) X(SPMASKR)      \
  X(DINT) X(RINT) X(SWE) X(SWENR)

enum class Op : uint8_t {
#define OMNINAV_C64X_ENUM(name) name,
  OMNINAV_C64X_OPS(OMNINAV_C64X_ENUM)
#undef OMNINAV_C64X_ENUM
      kCount
};

// Lower-case mnemonic as binutils' tic6x disassembler prints it ("mpy32" for both MPY32 forms).
const char* op_mnemonic(Op op);

enum class Unit : uint8_t { L1, L2, S1, S2, M1, M2, D1, D2, None };
const char* unit_name(Unit unit);  // ".L1" ... ; "" for None

}  // namespace omninav::c64x
