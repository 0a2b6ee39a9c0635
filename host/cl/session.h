#pragma once
// What every command, benchmark and test opens first: the runtime on one device and its
// program cache.
#include <string>

#include "cl/program_cache.h"

namespace facet {

struct Session {
  Runtime rt;
  ProgramCache cache;
  // device: as select_device takes it ("" = the first CPU device, else the first device).
  explicit Session(const std::string& device = "") : rt(device), cache(rt) {}
};

}  // namespace facet
