#pragma once
// Just enough XML reading to check what the XDMF writers produce: tags
// balance, attributes are quoted, and the HDF5 references can be listed.
#include <regex>
#include <string>
#include <vector>

namespace velarium::io::test {

// "" when well-formed, else what is wrong.
inline std::string xmlProblem(const std::string& xml) {
  std::vector<std::string> open;
  std::size_t pos = 0;
  while ((pos = xml.find('<', pos)) != std::string::npos) {
    const std::size_t end = xml.find('>', pos);
    if (end == std::string::npos) return "unterminated tag at " + std::to_string(pos);
    const std::string tag = xml.substr(pos + 1, end - pos - 1);
    pos = end + 1;
    if (tag.rfind("?", 0) == 0 || tag.rfind("!--", 0) == 0) continue;
    if (tag.rfind("/", 0) == 0) {
      const std::string name = tag.substr(1);
      if (open.empty() || open.back() != name) return "</" + name + "> closes " + (open.empty() ? "nothing" : open.back());
      open.pop_back();
      continue;
    }
    const bool selfClosing = !tag.empty() && tag.back() == '/';
    const std::string name = tag.substr(0, tag.find_first_of(" /"));
    if (name.empty()) return "empty tag name";
    // Attributes: name="value" pairs only.
    const std::string rest = tag.substr(name.size(), tag.size() - name.size() - (selfClosing ? 1 : 0));
    static const std::regex attributes(R"re(^(\s+[A-Za-z_:][-A-Za-z0-9_:.]*="[^"<]*")*\s*$)re");
    if (!std::regex_match(rest, attributes)) return "bad attributes in <" + name + ">: " + rest;
    if (!selfClosing) open.push_back(name);
  }
  if (!open.empty()) return "<" + open.back() + "> never closed";
  return "";
}

struct HdfReference {
  std::string file;
  std::string dataset;
};

inline std::vector<HdfReference> hdfReferences(const std::string& xml) {
  std::vector<HdfReference> refs;
  static const std::regex ref(R"re(>\s*([^<>\s]+\.h5):/([^<\s]+)\s*<)re");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), ref); it != std::sregex_iterator(); ++it)
    refs.push_back({(*it)[1].str(), (*it)[2].str()});
  return refs;
}

inline std::size_t countOf(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
  return n;
}

}  // namespace velarium::io::test
