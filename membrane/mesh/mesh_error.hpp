#pragma once
// Bad mesh input (unreadable file, malformed line, degenerate generator
// arguments). One type so callers (the case check, `velarium check`) can catch
// mesh problems and exit 2 with the message, which already names the file,
// line or argument at fault.
#include <stdexcept>
#include <string>

namespace velarium::membrane {

class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace velarium::membrane
