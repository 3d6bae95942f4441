#include "io/hdf5/xdmf_time_series.hpp"

#include "io/case/text.hpp"
#include "io/output/atomic_file.hpp"

#include <fstream>
#include <regex>

namespace velarium::io {

XdmfTimeSeries::XdmfTimeSeries(std::filesystem::path file, std::string name)
    : file_(std::move(file)), name_(std::move(name)) {}

void XdmfTimeSeries::add(double time, const std::string& frame) {
  frames_.push_back({time, frame});
  write();
}

void XdmfTimeSeries::resume(double lastTime) {
  // Reads back our own format: one include per line, its time in the comment.
  std::ifstream in(file_);
  const std::regex entry(R"re(href="([^"]+)".*<!-- t = ([^ ]+) -->)re");
  std::string line;
  frames_.clear();
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, entry)) continue;
    const double t = std::stod(m[2].str());
    if (t <= lastTime) frames_.push_back({t, m[1].str()});
  }
  write();
}

void XdmfTimeSeries::write() const {
  AtomicFile out(file_);
  out << "<?xml version=\"1.0\" ?>\n"
      << "<Xdmf Version=\"2.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
      << "  <Domain>\n"
      << "    <Grid Name=\"" << name_ << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& f : frames_) {
    out << "      <xi:include href=\"" << f.file << "\" xpointer=\"xpointer(//Xdmf/Domain/Grid)\"/>"
        << " <!-- t = " << formatReal(f.time) << " -->\n";
  }
  out << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  out.commit();
}

}  // namespace velarium::io
