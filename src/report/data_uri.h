#pragma once
// data: URIs, so the report inlines its images and opens offline.
#include <string>

namespace ig::report {

std::string base64(const std::string& bytes);  // RFC 4648, with padding
std::string data_uri(const std::string& mime, const std::string& bytes);  // "data:<mime>;base64,..."

}  // namespace ig::report
