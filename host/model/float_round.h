#pragma once
// round_to_float lives in core/float_round.h; this include stays until host/check/stability.cpp
// names that header.
#include "core/float_round.h"
