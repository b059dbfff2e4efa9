// Checkpoints of a ground run: one binary file per run holding, at a step boundary, everything the stepping
// carries from step to step (the stepper's state, the records so far, the open block of the block means, the
// snapshots written), so that a resumed run continues bit for bit where the checkpoint was taken (the
// stepping is deterministic: the same operations in the same order). The file starts with a format line and
// the run's identity text (its key: a resumed run must be the same run), ends with the FNV-1a hash of
// everything before it, and is written atomically (FILE.tmp, then renamed over FILE), so that a run killed
// while writing leaves the previous checkpoint whole.
//
// Layout: "roadvib-checkpoint-1\n", then fields in order, each u64 little-endian / IEEE double / u64 length +
// bytes (texts) / u64 count + doubles (vectors); the last 8 bytes: the hash of all bytes before them.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace roadvib::sem {

/// When and where a run checkpoints.
struct CheckpointPolicy {
  std::filesystem::path file;  ///< the checkpoint file (empty: no checkpoints)
  double every_s = 0;          ///< wall-clock seconds between checkpoints (0: only when interrupted)
  std::string key;             ///< the run's identity text, stored and compared on resume
  bool resume = false;         ///< continue from `file` when it exists
  /// At the end of a successful run: true keeps a final checkpoint (records only, no stepper state) for a
  /// later resume of a longer job that includes this run; false removes the file.
  bool keep_final = false;
  bool enabled() const { return !file.empty(); }
};

/// Writes a checkpoint field by field into FILE.tmp; commit() adds the hash and renames it over FILE.
class CheckpointWriter {
 public:
  explicit CheckpointWriter(std::filesystem::path file);
  ~CheckpointWriter();
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;
  void put(std::uint64_t v);
  void put(double v);
  void put(const std::string& text);
  void put(std::span<const double> values);
  /// Finishes the file and moves it into place; std::runtime_error if it cannot be written.
  void commit();

 private:
  void bytes(const void* p, std::size_t n);
  std::filesystem::path file_, tmp_;
  std::FILE* f_ = nullptr;
  std::uint64_t hash_;
};

/// Reads a checkpoint in the order it was written. Damage (a short file, a wrong format line, sizes out
/// of range) is an InputError naming `item` and the file; verify() checks the hash at the end.
class CheckpointReader {
 public:
  CheckpointReader(std::filesystem::path file, std::string item);
  ~CheckpointReader();
  CheckpointReader(const CheckpointReader&) = delete;
  CheckpointReader& operator=(const CheckpointReader&) = delete;
  std::uint64_t get_u64();
  double get_double();
  std::string get_text();
  /// A vector of doubles; `expected` (when not SIZE_MAX) is the length it must have.
  std::vector<double> get_doubles(std::size_t expected = SIZE_MAX);
  /// Reads into `out`, which must already have the stored length.
  void get_into(std::span<double> out);
  /// Checks the hash and that nothing follows it.
  void verify();
  [[noreturn]] void damaged(const std::string& what) const;

 private:
  void bytes(void* p, std::size_t n);
  std::filesystem::path file_;
  std::string item_;
  std::FILE* f_ = nullptr;
  std::uint64_t hash_;
};

/// The identity text a checkpoint file holds (reads its start only); InputError(item) if it is not one.
std::string read_checkpoint_key(const std::filesystem::path& file, const std::string& item);

}  // namespace roadvib::sem
