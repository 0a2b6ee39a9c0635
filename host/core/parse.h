#pragma once
// Small text parsers shared by the command line, the scene file and the CSV reader.
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace facet {

// The items between separators, empty ones kept: "30," is {"30", ""} and "" is {""}.
std::vector<std::string> split(const std::string& s, char sep);

// s without leading and trailing white space.
std::string trim(const std::string& s);

// split, each item trimmed; "" has no items.
std::vector<std::string> split_trimmed(const std::string& s, char sep);

// A whole string as a finite or non-finite double ("nan", "inf" parse); false for "" or trailing text.
bool parse_number(const std::string& s, double& out);

// Parses "x,y,z" (or a single "x" for all three when allow_scalar), items trimmed; throws
// std::invalid_argument naming `what`.
glm::dvec3 parse_triple(const std::string& s, const std::string& what, bool allow_scalar);

// d scaled to unit length, by its largest component first: the length of (1e200, 0, 1)
// overflows and that of (1e-200, 0, 1e-200) underflows, though both are fine directions.
// False when d is zero or not finite.
bool unit_direction(const glm::dvec3& d, glm::dvec3& out);

// unit_direction, or std::invalid_argument naming `what`.
glm::dvec3 checked_direction(const glm::dvec3& d, const std::string& what);

}  // namespace facet
