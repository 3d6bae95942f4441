#include "membrane/mesh/detail/line_tokens.hpp"

#include "membrane/mesh/mesh_error.hpp"

#include <charconv>
#include <sstream>

namespace velarium::membrane::detail {

bool LineTokens::fill() {
  while (pos_ >= tokens_.size()) {
    if (!std::getline(in_, text_)) return false;
    ++line_;
    if (!text_.empty() && text_.back() == '\r') text_.pop_back();  // files from Windows
    tokens_.clear();
    pos_ = 0;
    std::istringstream words(text_);
    for (std::string w; words >> w;) tokens_.push_back(w);
  }
  return true;
}

bool LineTokens::more() { return fill(); }

std::string LineTokens::next(const char* what) {
  if (!fill()) fail(std::string("unexpected end of file, expected ") + what);
  return tokens_[pos_++];
}

long long LineTokens::nextInt(const char* what) {
  const std::string t = next(what);
  long long v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size())
    fail(std::string("expected ") + what + " (an integer), got '" + t + "'");
  return v;
}

double LineTokens::nextDouble(const char* what) {
  const std::string t = next(what);
  double v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size())
    fail(std::string("expected ") + what + " (a number), got '" + t + "'");
  return v;
}

std::string LineTokens::restOfLine() {
  if (pos_ >= tokens_.size()) return {};
  // Find where token pos_ starts in the line: skip the tokens already taken.
  size_t at = 0;
  for (size_t k = 0; k < pos_; ++k) at = text_.find(tokens_[k], at) + tokens_[k].size();
  pos_ = tokens_.size();
  const size_t first = text_.find_first_not_of(" \t", at);
  const size_t last = text_.find_last_not_of(" \t");
  return first == std::string::npos ? std::string() : text_.substr(first, last - first + 1);
}

void LineTokens::skipTo(const std::string& marker) {
  while (true) {
    const std::string t = next(marker.c_str());
    if (t == marker) {
      pos_ = tokens_.size();
      return;
    }
  }
}

void LineTokens::fail(const std::string& message) const {
  throw MeshError(source_ + ":" + std::to_string(line_) + ": " + message);
}

}  // namespace velarium::membrane::detail
