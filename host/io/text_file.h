#pragma once
// Small file helpers shared by the readers of text (scene JSON, CSV pairs).
#include <filesystem>
#include <string>

namespace facet {

// The whole file as a string; throws "PATH: cannot open for reading" (or "is a folder").
std::string read_text_file(const std::filesystem::path& path);

// text as UTF-8 without its byte-order mark. Throws naming `name` when the text is UTF-16 or
// UTF-32 (by its BOM) or holds a NUL byte (a binary file, or UTF-16 without a BOM).
std::string utf8_text(const std::string& text, const std::string& name);

// s with control and non-ASCII bytes written as \xNN, for quoting input in a message.
std::string printable(const std::string& s);

}  // namespace facet
