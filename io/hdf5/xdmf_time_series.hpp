#pragma once
// The time-series .xmf that ParaView opens to step through a run: a
// temporal collection whose members are the per-time .xmf files, pulled in
// with XInclude (each already says its <Time>), so the series stays small
// however many blocks a frame has. Rewritten whole (through AtomicFile) at
// each add(), so it is valid whenever the run stops. Rank 0's job alone.
#include <filesystem>
#include <string>
#include <vector>

namespace velarium::io {

class XdmfTimeSeries {
 public:
  explicit XdmfTimeSeries(std::filesystem::path file, std::string name = "series");

  // frame: a per-time .xmf, named relative to the series file's folder.
  void add(double time, const std::string& frame);
  // After a restart: keeps the frames of an existing series up to lastTime.
  void resume(double lastTime);

  struct Frame {
    double time;
    std::string file;
  };
  const std::vector<Frame>& frames() const { return frames_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  void write() const;

  std::filesystem::path file_;
  std::string name_;
  std::vector<Frame> frames_;
};

}  // namespace velarium::io
