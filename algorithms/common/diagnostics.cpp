#include "diagnostics.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <iostream>

namespace umvr {
namespace {

// Length of the valid UTF-8 sequence at `p` (0 when invalid or truncated); overlong forms
// and surrogates are invalid.
std::size_t utf8Length(std::string_view s, std::size_t p) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[p + k]); };
  const unsigned char c = b(0);
  std::size_t n = 0;
  std::uint32_t cp = 0;
  if (c >= 0xc2 && c <= 0xdf) n = 2, cp = c & 0x1f;
  else if (c >= 0xe0 && c <= 0xef) n = 3, cp = c & 0x0f;
  else if (c >= 0xf0 && c <= 0xf4) n = 4, cp = c & 0x07;
  else return 0;
  if (p + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((b(k) & 0xc0) != 0x80) return 0;
    cp = cp << 6 | (b(k) & 0x3f);
  }
  if ((n == 3 && (cp < 0x800 || (cp >= 0xd800 && cp <= 0xdfff))) || (n == 4 && (cp < 0x10000 || cp > 0x10ffff)))
    return 0;
  if (cp >= 0x80 && cp <= 0x9f) return 0;  // C1 controls (0x9b is CSI on some terminals)
  return n;
}

}  // namespace

std::string printableText(std::string_view t, std::size_t maxBytes) {
  std::string s;
  const std::size_t end = std::min(t.size(), maxBytes);
  for (std::size_t p = 0; p < end;) {
    const unsigned char c = static_cast<unsigned char>(t[p]);
    if (c >= 0x20 && c < 0x7f) {
      s += char(c);
      ++p;
      continue;
    }
    if (const std::size_t n = c >= 0x80 ? utf8Length(t, p) : 0; n && p + n <= end) {
      s.append(t.substr(p, n));
      p += n;
      continue;
    }
    char hex[8];
    std::snprintf(hex, sizeof hex, "\\x%02x", c);
    s += hex;
    ++p;
  }
  if (t.size() > end) s += "...";
  return s;
}

void note(const std::string& text) { std::cerr << "umvr: note: " << printableText(text) << "\n"; }

std::string_view withoutByteOrderMark(std::string_view text) {
  return text.substr(0, 3) == "\xEF\xBB\xBF" ? text.substr(3) : text;
}

}  // namespace umvr
