#pragma once
// Whitespace-separated tokens of a text file with the line each came from, so
// a reader can say "mesh.msh:42: expected a node tag, got 'x'".
#include <istream>
#include <string>
#include <vector>

namespace velarium::membrane::detail {

class LineTokens {
 public:
  LineTokens(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}

  // Next token, reading further lines as needed; throws MeshError at the end.
  std::string next(const char* what);
  // Next token parsed as a number; throws MeshError naming `what` otherwise.
  long long nextInt(const char* what);
  double nextDouble(const char* what);
  // The rest of the current line (after the tokens already taken), trimmed.
  std::string restOfLine();
  // Skip lines until one equals `marker` (the end of an unknown section).
  void skipTo(const std::string& marker);
  // False at the end of the input (no more tokens).
  bool more();

  int line() const { return line_; }
  const std::string& source() const { return source_; }
  // "source:line: message" as a MeshError.
  [[noreturn]] void fail(const std::string& message) const;

 private:
  bool fill();

  std::istream& in_;
  std::string source_;
  std::vector<std::string> tokens_;
  std::string text_;  // current line
  size_t pos_ = 0;    // next token in tokens_
  int line_ = 0;
};

}  // namespace velarium::membrane::detail
