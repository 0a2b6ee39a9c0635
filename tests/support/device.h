#pragma once
// One device session and evaluator per test process.
#include "cl/session.h"
#include "eval/evaluator.h"

namespace facet::test {
Session& session();
Runtime& runtime();
ProgramCache& programs();
Evaluator& evaluator();
}  // namespace facet::test
