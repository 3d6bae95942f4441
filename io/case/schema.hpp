#pragma once
// The whole case-file schema: the root section, whose sections are the
// top-level keys of a case file, plus a title for the reference page.
#include "io/case/section_schema.hpp"

#include <string>

namespace velarium::io {

class Schema : public SectionSchema {
 public:
  explicit Schema(std::string title = "Case file reference",
                  std::string intro = "Every key of a velarium case file, with its SI unit.")
      : SectionSchema("", std::move(intro)), title_(std::move(title)) {}
  const std::string& title() const { return title_; }

 private:
  std::string title_;
};

}  // namespace velarium::io
