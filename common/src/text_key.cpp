// Identity texts of runs: their hash and their first difference (see the header).
#include "roadvib/common/text_key.hpp"

#include <cstdint>
#include <fmt/format.h>
#include <sstream>

namespace roadvib {

std::string text_hash(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char ch : text) h = (h ^ ch) * 1099511628211ull;
  return fmt::format("{:016x}", h);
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
