// Identity texts ("keys") of runs and cached results: the canonical text of everything a result depends on,
// one "name = value" per line; its FNV-1a hash names files, and the first line where two keys differ says why
// a stored result is not this run's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace roadvib {

/// FNV-1a 64-bit offset basis and prime (Fowler, Noll and Vo).
inline constexpr std::uint64_t kFnv1aBasis = 14695981039346656037ull;
inline constexpr std::uint64_t kFnv1aPrime = 1099511628211ull;

/// The FNV-1a hash `h` continued over `n` bytes at `p` (start from kFnv1aBasis).
std::uint64_t fnv1a_update(std::uint64_t h, const void* p, std::size_t n);

/// 16 lowercase hex digits of the FNV-1a 64-bit hash of `text`.
std::string text_hash(const std::string& text);

/// The first line where a stored key `stored` and this run's key `current` differ:
/// "'LINE' where this run has 'LINE'" ("(end)" for a missing line), or "none".
std::string first_difference(const std::string& stored, const std::string& current);

}  // namespace roadvib
