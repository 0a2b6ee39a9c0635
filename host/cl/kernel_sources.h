#pragma once
// OpenCL C programs embedded at build time (see embed_tool.cpp), with their includes resolved.
#include <string>
#include <string_view>

namespace facet {
// The full text of an embedded program, such as "eval.cl". Throws for an unknown name.
std::string_view kernel_source(std::string_view name);
}  // namespace facet
