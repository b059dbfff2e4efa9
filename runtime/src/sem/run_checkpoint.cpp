// Checkpoint files of ground runs: field-by-field binary I/O with a running FNV-1a hash (see the header).
#include "roadvib/sem/run_checkpoint.hpp"

#include <bit>
#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <stdexcept>

#include "roadvib/common/error.hpp"
#include "roadvib/common/text_key.hpp"

namespace roadvib::sem {

namespace fs = std::filesystem;

namespace {
// Format 2: the band-limited damping's state is its two low-pass stages (format 1 had one).
constexpr char kFormat[] = "roadvib-checkpoint-2\n";
constexpr char kFormat1[] = "roadvib-checkpoint-1\n";
static_assert(std::endian::native == std::endian::little, "checkpoints are written little-endian");
}  // namespace

CheckpointWriter::CheckpointWriter(fs::path file) : file_(std::move(file)), hash_(kFnv1aBasis) {
  std::error_code ec;
  if (file_.has_parent_path()) fs::create_directories(file_.parent_path(), ec);
  tmp_ = file_;
  tmp_ += ".tmp";
  f_ = std::fopen(tmp_.c_str(), "wb");
  if (!f_) throw std::runtime_error("cannot write the checkpoint " + tmp_.string() + ": " + std::strerror(errno));
  bytes(kFormat, sizeof kFormat - 1);
}

CheckpointWriter::~CheckpointWriter() {
  if (!f_) return;
  std::fclose(f_);
  std::error_code ec;
  fs::remove(tmp_, ec);  // not committed: the previous checkpoint stays
}

void CheckpointWriter::bytes(const void* p, std::size_t n) {
  if (n && std::fwrite(p, 1, n, f_) != n)
    throw std::runtime_error("cannot write the checkpoint " + tmp_.string() + ": " + std::strerror(errno));
  hash_ = fnv1a_update(hash_, p, n);
}

void CheckpointWriter::put(std::uint64_t v) { bytes(&v, sizeof v); }
void CheckpointWriter::put(double v) { bytes(&v, sizeof v); }
void CheckpointWriter::put(const std::string& text) {
  put(std::uint64_t(text.size()));
  bytes(text.data(), text.size());
}
void CheckpointWriter::put(std::span<const double> values) {
  put(std::uint64_t(values.size()));
  bytes(values.data(), values.size() * sizeof(double));
}

void CheckpointWriter::commit() {
  const std::uint64_t h = hash_;
  if (std::fwrite(&h, 1, sizeof h, f_) != sizeof h || std::fflush(f_) != 0)
    throw std::runtime_error("cannot write the checkpoint " + tmp_.string() + ": " + std::strerror(errno));
  const bool closed = std::fclose(f_) == 0;
  f_ = nullptr;
  std::error_code ec;
  if (closed) fs::rename(tmp_, file_, ec);
  if (!closed || ec) {
    fs::remove(tmp_, ec);
    throw std::runtime_error("cannot write the checkpoint " + file_.string());
  }
}

CheckpointReader::CheckpointReader(fs::path file, std::string item)
    : file_(std::move(file)), item_(std::move(item)), hash_(kFnv1aBasis) {
  f_ = std::fopen(file_.c_str(), "rb");
  if (!f_) throw InputError(item_, "cannot read the checkpoint " + file_.string() + ": " + std::strerror(errno));
  char head[sizeof kFormat - 1];
  const bool read = std::fread(head, 1, sizeof head, f_) == sizeof head;
  if (read && std::memcmp(head, kFormat1, sizeof head) == 0)
    throw InputError(item_, "the checkpoint " + file_.string() +
                                " was written by an older roadvib (checkpoint format 1), whose state this one cannot "
                                "continue: start the run again without --resume");
  if (!read || std::memcmp(head, kFormat, sizeof head) != 0)
    damaged("it does not start with the format line of a roadvib checkpoint");
  hash_ = fnv1a_update(hash_, head, sizeof head);
}

CheckpointReader::~CheckpointReader() {
  if (f_) std::fclose(f_);
}

void CheckpointReader::damaged(const std::string& what) const {
  throw InputError(item_, fmt::format("the checkpoint {} is damaged or not a checkpoint: {}", file_.string(), what));
}

void CheckpointReader::bytes(void* p, std::size_t n) {
  if (n && std::fread(p, 1, n, f_) != n) damaged("it ends early");
  hash_ = fnv1a_update(hash_, p, n);
}

std::uint64_t CheckpointReader::get_u64() {
  std::uint64_t v;
  bytes(&v, sizeof v);
  return v;
}
double CheckpointReader::get_double() {
  double v;
  bytes(&v, sizeof v);
  return v;
}
std::string CheckpointReader::get_text() {
  const auto n = get_u64();
  if (n > (std::uint64_t(1) << 30)) damaged("a text of impossible length");
  std::string s(std::size_t(n), '\0');
  bytes(s.data(), s.size());
  return s;
}
std::vector<double> CheckpointReader::get_doubles(std::size_t expected) {
  const auto n = get_u64();
  if (expected != SIZE_MAX && n != expected)
    damaged(fmt::format("a vector of {} values where this run has {}", n, expected));
  if (n > (std::uint64_t(1) << 36)) damaged("a vector of impossible length");
  std::vector<double> v(static_cast<std::size_t>(n));
  bytes(v.data(), v.size() * sizeof(double));
  return v;
}
void CheckpointReader::get_into(std::span<double> out) {
  const auto n = get_u64();
  if (n != out.size()) damaged(fmt::format("a vector of {} values where this run has {}", n, out.size()));
  bytes(out.data(), out.size() * sizeof(double));
}

void CheckpointReader::verify() {
  const std::uint64_t expected = hash_;
  std::uint64_t stored;
  if (std::fread(&stored, 1, sizeof stored, f_) != sizeof stored) damaged("it ends early");
  if (stored != expected) damaged("its checksum does not match its content");
  if (std::fgetc(f_) != EOF) damaged("bytes follow its checksum");
}

std::string read_checkpoint_key(const fs::path& file, const std::string& item) {
  CheckpointReader r(file, item);
  return r.get_text();
}

}  // namespace roadvib::sem
