#include "app/commands.hpp"
#include "app/validations.hpp"

#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <memory>

namespace velarium::app {

namespace {
struct ValidateArgs {
  std::string name;
  bool json = false, full = false, list = false;
};

std::string jsonString(const std::string& s) {
  std::string r = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') r += '\\';
    r += c;
  }
  return r + "\"";
}

std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}
}  // namespace

void addValidateCommand(CLI::App& cli, int& exitCode) {
  auto a = std::make_shared<ValidateArgs>();
  auto* cmd = cli.add_subcommand("validate", "Run validations against analytic or published references");
  cmd->add_option("name", a->name, "validation name, or 'all'")->required();
  cmd->add_flag("--json", a->json, "one JSON object per checked quantity, one per line");
  cmd->add_flag("--full", a->full, "the long versions");
  cmd->callback([a, &exitCode] {
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    const auto all = allValidations();
    bool found = false, pass = true;
    for (const auto& v : all) {
      if (a->name != "all" && a->name != v.name) continue;
      found = true;
      io::ValidationOptions o;
      o.full = a->full;
      const auto results = v.run(o);
      if (rank != 0) continue;
      if (!a->json) std::printf("%s: %s\n", v.name.c_str(), v.description.c_str());
      for (const auto& r : results) {
        pass = pass && r.pass;
        if (a->json)
          std::printf("{\"name\": %s, \"quantity\": %s, \"value\": %s, \"reference\": %s, \"error\": %s, \"tolerance\": %s, \"pass\": %s}\n",
                      jsonString(r.name).c_str(), jsonString(r.quantity).c_str(), jsonNumber(r.value).c_str(),
                      jsonNumber(r.reference).c_str(), jsonNumber(r.error).c_str(), jsonNumber(r.tolerance).c_str(),
                      r.pass ? "true" : "false");
        else
          std::printf("  %-4s %-48s value %-12.6g reference %-12.6g error %-10.3g tolerance %.3g\n",
                      r.pass ? "ok" : "FAIL", r.quantity.c_str(), r.value, r.reference, r.error, r.tolerance);
      }
      std::fflush(stdout);
    }
    if (!found) {
      std::string names;
      for (const auto& v : all) names += (names.empty() ? "" : ", ") + v.name;
      if (rank == 0) std::fprintf(stderr, "velarium validate: unknown validation '%s'; known: all, %s\n", a->name.c_str(), names.c_str());
      exitCode = 2;
      return;
    }
    int p = pass ? 1 : 0;
    MPI_Bcast(&p, 1, MPI_INT, 0, MPI_COMM_WORLD);
    exitCode = p ? 0 : 1;
  });
}

}  // namespace velarium::app
