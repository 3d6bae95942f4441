#pragma once
// The case-file reference page, generated from the schema's own doc strings
// (the app writes it to docs/config.md), so the page cannot drift from what
// the validator accepts.
#include "io/case/schema.hpp"

#include <string>

namespace velarium::io {

// One table per section (key, type, unit, range, default, description);
// nested sections, lists of sections and their variants follow in order.
std::string markdownReference(const Schema& schema);

}  // namespace velarium::io
