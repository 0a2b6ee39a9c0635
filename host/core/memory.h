#pragma once
// Memory budgets: sizes with suffixes, and what the machine has.
#include <cstddef>
#include <string>

namespace facet {

// The machine's physical memory in bytes (0 if unknown).
size_t physical_memory_bytes();

// "512M", "8G", "1.5G", "65536" (bytes; K, M, G, T are powers of 1024). Throws FieldError naming
// `what` when it is not a positive size.
size_t parse_memory_size(const std::string& text, const std::string& what);

// "1.50 GB" (powers of 1024).
std::string format_bytes(double bytes);

}  // namespace facet
