#include "support/device.h"

namespace facet::test {
Runtime& runtime() {
  static Runtime rt("");
  return rt;
}
ProgramCache& programs() {
  static ProgramCache cache(runtime());
  return cache;
}
Evaluator& evaluator() {
  static Evaluator e(runtime(), programs());
  return e;
}
}  // namespace facet::test
