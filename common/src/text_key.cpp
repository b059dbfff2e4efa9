// Identity texts of runs: their hash and their first difference (see the header).
#include "roadvib/common/text_key.hpp"

#include <fmt/format.h>
#include <sstream>

namespace roadvib {

std::uint64_t fnv1a_update(std::uint64_t h, const void* p, std::size_t n) {
  const auto* b = static_cast<const unsigned char*>(p);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * kFnv1aPrime;
  return h;
}

std::string text_hash(const std::string& text) {
  return fmt::format("{:016x}", fnv1a_update(kFnv1aBasis, text.data(), text.size()));
}

std::string first_difference(const std::string& stored, const std::string& current) {
  std::istringstream sa(stored), sb(current);
  std::string la, lb;
  while (true) {
    const bool ga = bool(std::getline(sa, la)), gb = bool(std::getline(sb, lb));
    if (!ga && !gb) return "none";
    if (!ga) la = "(end)";
    if (!gb) lb = "(end)";
    if (la != lb) return fmt::format("'{}' where this run has '{}'", la, lb);
  }
}

}  // namespace roadvib
