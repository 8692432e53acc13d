#pragma once
// Text as an XML attribute value: & < > " ' replaced by their entities (array names in the VTK writers).
#include <string>

namespace op {

std::string xmlEscape(const std::string& s);

}  // namespace op
