#pragma once
// Outputs are written to a temporary name beside the target and renamed when complete,
// so a killed or failed stage never leaves a half-written file at the output path.
#include <filesystem>
#include <string_view>
#include <vector>

namespace animconv {

// A temporary path beside `target` ("x.json" -> ".x.json.tmp-<host>-<pid>", unique among the
// processes of every machine that mounts the folder): rename it into place with commit(); the
// destructor removes it if it was never committed.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& tempPath() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  // Renames the temporary into place, or, while an OutputBatch is open, hands it to the batch.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

// A stage's outputs committed together. While a batch is open, AtomicFile::commit() only
// queues its rename and removeOutput() queues its removal; commit() then renames and removes
// them all, and a batch closed without commit() deletes the temporaries it was handed. A stage
// that fails halfway (a full disk on its third file) so leaves its run folder as it was.
// One batch at a time per process; the CLI opens one around each stage but render, whose
// frames are committed one by one so that a killed render resumes.
class OutputBatch {
 public:
  OutputBatch();
  ~OutputBatch();
  OutputBatch(const OutputBatch&) = delete;
  OutputBatch& operator=(const OutputBatch&) = delete;
  void commit();
};

// Writes bytes atomically, creating parent folders; a failed write (a full disk, a file size
// limit) is an Error naming the file and the system's reason, and leaves no temporary.
void writeFileAtomic(const std::filesystem::path& target, std::string_view bytes);
// The same for bytes in several parts, written one after another (arrays of tens of
// megabytes, not copied into one string first).
void writeFileAtomic(const std::filesystem::path& target, const std::vector<std::string_view>& parts);

// Removes what a killed writer of `target` left beside it: its temporaries
// (".x.json.tmp-<host>-<pid>") of any host and process. Only for a target that no running
// process may be writing (a mux's output, a segment of this task, the plates job's plates).
void removeStaleTemporaries(const std::filesystem::path& target);

// Removes an output that a stage no longer makes (a stale turn's file), with the batch's
// commit when one is open.
void removeOutput(const std::filesystem::path& path);

// Reads a whole file; throws Error naming the file when it cannot.
std::string readFile(const std::filesystem::path& path);

}  // namespace animconv
