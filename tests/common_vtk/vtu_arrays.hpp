// The values of a .vtu file's DataArray elements, read back independently of the writer: the document
// parsed by expat (xml_tree.hpp), base64 inline binary decoded here (RFC 4648 section 4), ASCII by strtod.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "xml_tree.hpp"

namespace roadvib::test {

/// RFC 4648 §4 decoding, whitespace skipped.
inline std::string base64_decode(const std::string& s) {
  std::string out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (char ch : s) {
    int v = ch >= 'A' && ch <= 'Z' ? ch - 'A' : ch >= 'a' && ch <= 'z' ? ch - 'a' + 26
          : ch >= '0' && ch <= '9' ? ch - '0' + 52 : ch == '+' ? 62 : ch == '/' ? 63 : -1;
    if (v < 0) continue;  // '=', blanks
    acc = (acc << 6) | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((acc >> bits) & 0xff);
    }
  }
  return out;
}

/// The values of a DataArray as T, from either encoding.
template <class T>
std::vector<T> values(const test::XmlNode& a) {
  std::vector<T> v;
  if (a.attrs.at("format") == "ascii") {
    const char* p = a.text.c_str();
    char* end = nullptr;
    for (double x = std::strtod(p, &end); end != p; x = std::strtod(p, &end)) {
      v.push_back(static_cast<T>(x));
      p = end;
    }
  } else {
    EXPECT_EQ(a.attrs.at("format"), "binary");
    const std::string raw = base64_decode(a.text);
    std::uint64_t bytes = 0;
    std::memcpy(&bytes, raw.data(), sizeof bytes);  // header_type UInt64, native byte order
    EXPECT_EQ(bytes + sizeof bytes, raw.size());
    v.resize(bytes / sizeof(T));
    std::memcpy(v.data(), raw.data() + sizeof bytes, v.size() * sizeof(T));
  }
  return v;
}

}  // namespace roadvib::test
