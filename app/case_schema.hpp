#pragma once
// The whole case-file schema, assembled from each room's own sections.
#include "io/case/schema.hpp"

namespace velarium::app {
io::Schema caseSchema();
}
