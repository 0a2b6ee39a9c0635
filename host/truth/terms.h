#pragma once
// Names of the terms of FACET_TERM_LIST (shared/model.h), for reports.
#include <string>

#include "model/material.h"

namespace facet::truth {

inline const char* term_name(facet_term t) {
#define FACET_TERM_NAME_(e, s) s,
  static const char* const names[FACET_TERM_COUNT] = {FACET_TERM_LIST(FACET_TERM_NAME_)};
#undef FACET_TERM_NAME_
  return names[t];
}

// F and f are colours: "F.r" is channel 0 of "F". The scalar terms are their own group, channel 0.
inline std::string term_group(facet_term t) {
  const std::string n = term_name(t);
  return n.substr(0, n.find('.'));
}
inline int term_channel(facet_term t) {
  const std::string n = term_name(t);
  const size_t dot = n.find('.');
  return dot == std::string::npos ? 0 : int(std::string("rgb").find(n[dot + 1]));
}

// Below the horizon only f is defined (it is 0): the other terms are not compared there.
inline bool defined_below_horizon(facet_term t) { return t >= FACET_TERM_BRDF_R; }

}  // namespace facet::truth
