#pragma once
// Helpers shared by the rcrs_protocol tests: hex vectors, files, the capture folder.

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "rcrs_protocol/entity.h"

namespace rcrs::test {

/// Bytes from "00 00 00 2d 08 ..." (whitespace ignored).
inline Bytes hex(const std::string& text) {
  Bytes out;
  std::istringstream in(text);
  std::string tok;
  while (in >> tok) out.push_back(static_cast<std::uint8_t>(std::stoul(tok, nullptr, 16)));
  return out;
}

/// "00 01 ff" from bytes.
inline std::string to_hex(const Bytes& b) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (i) s += ' ';
    s += digits[b[i] >> 4];
    s += digits[b[i] & 15];
  }
  return s;
}

/// A whole file.
inline Bytes read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// The folder of the recorded kernel session.
inline std::filesystem::path capture_dir() {
  return std::filesystem::path(RCRS_SHARED_DIR) / "captures" / "testmap-fires-fb-session";
}

/// Bytes of a string.
inline Bytes bytes_of(const std::string& s) {
  return Bytes(s.begin(), s.end());
}

}  // namespace rcrs::test

/// Skips the test when the shared captures are absent.
#define RCRS_REQUIRE_CAPTURES()                                                                  \
  do {                                                                                           \
    if (!std::filesystem::is_directory(::rcrs::test::capture_dir()))                             \
      GTEST_SKIP() << "needs ../shared (captures/testmap-fires-fb-session) at " RCRS_SHARED_DIR; \
  } while (0)
