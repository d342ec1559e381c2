#pragma once
/// @file
/// Internal helper of the text mesh readers (legacy VTK, ASCII STL): a file's whitespace-separated
/// tokens with their line numbers, and number parsing whose errors name the file and the line.
/// Not part of the public API.

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fascia/math/size_limits.hpp"
#include "fascia/mesh/mesh_file_error.hpp"

namespace fascia::detail {

/// Whitespace-separated tokens with their line numbers.
class TextTokens {
 public:
  TextTokens(const std::string& text, std::string name) : m_text(text), m_name(std::move(name)) {}

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw MeshFileError(m_name + ":" + std::to_string(line) + ": " + what);
  }

  /// The next whole line (without its end), for the header; false at the end of the file.
  bool next_line(std::string& line) {
    if (m_pos >= m_text.size()) return false;
    const std::size_t end = std::min(m_text.find('\n', m_pos), m_text.size());
    line = m_text.substr(m_pos, end - m_pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    m_pos = end + 1;
    ++m_line;
    return true;
  }

  /// Skips white space; false at the end of the file.
  bool more() {
    while (m_pos < m_text.size()) {
      const char c = m_text[m_pos];
      if (c == '\n') {
        ++m_line;
      } else if (c != ' ' && c != '\t' && c != '\r' && c != '\f' && c != '\v') {
        return true;
      }
      ++m_pos;
    }
    return false;
  }

  /// The next token; the end of the file is an error naming what was expected.
  std::string next(const std::string& expected) {
    if (!more()) fail(m_line, "unexpected end of file, expected " + expected);
    const std::size_t begin = m_pos;
    while (m_pos < m_text.size() && !std::isspace(static_cast<unsigned char>(m_text[m_pos]))) ++m_pos;
    m_token_line = m_line + 1;
    return m_text.substr(begin, m_pos - begin);
  }
  /// Line of the next token, 0 at the end of the file.
  int next_token_line() { return more() ? m_line + 1 : 0; }
  /// Line of the last token returned by next().
  int line() const { return m_token_line; }
  /// Bytes not read yet.
  long long remaining_bytes() const { return static_cast<long long>(m_text.size() - std::min(m_pos, m_text.size())); }
  /// Fails at the last token's line when `count` (numbers the file announces) exceeds `limit`
  /// (size_limits.hpp) or cannot fit in the rest of the file (a number and a separator take at
  /// least 2 bytes); checked before anything is read or allocated.
  void check_announced(long long count, long long numbers_each, std::int64_t limit, const std::string& what,
                       const char* items, double bytes_each) {
    std::string message;
    if (exceeds_size_limit(count, limit, items, bytes_each, " per mesh", message)) fail(m_token_line, what + ": the file " + message);
    if (count > 0 && numbers_each > 0 && count > (remaining_bytes() + 1) / (2 * numbers_each))
      fail(m_token_line, what + " is " + std::to_string(count) + ", but the rest of the file (" +
                             std::to_string(remaining_bytes()) + " bytes) cannot hold them");
  }

  long long integer(const std::string& what) {
    const std::string t = next(what);
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(t.c_str(), &end, 10);
    if (*end != '\0' || errno != 0) fail(m_token_line, what + " must be an integer, got '" + t + "'");
    return v;
  }
  long long count(const std::string& what) {
    const long long n = integer(what);
    if (n < 0) fail(m_token_line, what + " must be >= 0, got " + std::to_string(n));
    return n;
  }
  double number(const std::string& what) {
    const std::string t = next(what);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(t.c_str(), &end);
    if (*end != '\0' || (errno != 0 && std::abs(v) > 1.0) || !std::isfinite(v))
      fail(m_token_line, what + " must be a finite number, got '" + t + "'");
    return v;
  }

 private:
  const std::string& m_text;
  std::string m_name;
  std::size_t m_pos = 0;
  int m_line = 0;  // line ends before m_pos: the line at m_pos is m_line + 1
  int m_token_line = 0;
};

/// `s` in upper case (ASCII).
inline std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace fascia::detail
