#pragma once
// What the self-contained HTML reports share: their page head and style, escaping, and images
// embedded as data URIs.
#include <string>

namespace facet {

std::string html_escape(const std::string& s);
// "<!DOCTYPE html>..." up to and including <body>, with the reports' style.
std::string html_head(const std::string& title);
// A file's bytes as base64 (RFC 4648), for <img src="data:image/png;base64,...">.
std::string base64_file(const std::string& path);

}  // namespace facet
