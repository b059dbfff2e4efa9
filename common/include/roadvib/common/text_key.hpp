// Identity texts ("keys") of runs and cached results: the canonical text of everything a result depends on,
// one "name = value" per line; its FNV-1a hash names files, and the first line where two keys differ says why
// a stored result is not this run's.
#pragma once

#include <string>

namespace roadvib {

/// 16 lowercase hex digits of the FNV-1a 64-bit hash of `text` (Fowler, Noll and Vo; offset basis
/// 14695981039346656037, prime 1099511628211).
std::string text_hash(const std::string& text);

/// The first line where a stored key `stored` and this run's key `current` differ:
/// "'LINE' where this run has 'LINE'" ("(end)" for a missing line), or "none".
std::string first_difference(const std::string& stored, const std::string& current);

}  // namespace roadvib
