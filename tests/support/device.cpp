#include "support/device.h"

namespace facet::test {
Session& session() {
  static Session s;
  return s;
}
Runtime& runtime() { return session().rt; }
ProgramCache& programs() { return session().cache; }
Evaluator& evaluator() {
  static Evaluator e(runtime(), programs());
  return e;
}
}  // namespace facet::test
