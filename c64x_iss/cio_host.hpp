// The host side of C I/O (CIO) semihosting, the protocol TI's debuggers and simulators serve and
// newlib's libgloss for tic6x speaks: the target fills the buffer _CIOBUF_ (length, command,
// eight parameter bytes, data) and reaches the label C$$IO$$; the host performs the request and
// writes the reply (length, eight parameter bytes, data) into the same buffer. Implemented:
// open (read-only: the simulated program may not write host files), close, read, write (to the
// given stream for stdout/stderr only), lseek; others answer -1.
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <ostream>
#include <string>

#include "c64x_iss/memory.hpp"

namespace omninav::c64x {

class CioHost {
 public:
  // Relative paths are resolved against root; stdout and stderr of the program go to out.
  CioHost(std::string root, std::ostream& out);
  ~CioHost();
  CioHost(const CioHost&) = delete;
  CioHost& operator=(const CioHost&) = delete;

  void serve(Memory& memory, uint32_t buffer);

 private:
  std::string root_;
  std::ostream& out_;
  std::map<int, std::FILE*> files_;  // by the target's file descriptor
};

}  // namespace omninav::c64x
