#pragma once
// Reading a case: YAML file (or text) + `--set key.path=value` overrides,
// checked against a Schema. Every problem is an InputError with one line
// that names the file and line (or the --set), the key and the reason.
#include "io/case/config.hpp"
#include "io/case/schema.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace velarium::io {

// Relative file names in the case are looked up beside the case file.
Config loadCase(const std::filesystem::path& file, const Schema& schema,
                const std::vector<std::string>& overrides = {});

// The same for YAML held in memory (the built-in default case); `label`
// names it in messages, relative file names are looked up in baseDir.
Config loadCaseText(std::string_view yaml, std::string_view label, const Schema& schema,
                    const std::vector<std::string>& overrides = {},
                    const std::filesystem::path& baseDir = std::filesystem::current_path());

}  // namespace velarium::io
