#pragma once
// One OpenCL runtime, program cache and evaluator per test process.
#include "cl/program_cache.h"
#include "eval/evaluator.h"

namespace facet::test {
Runtime& runtime();
ProgramCache& programs();
Evaluator& evaluator();
}  // namespace facet::test
