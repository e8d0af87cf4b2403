#include "text_reader.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "diagnostics.h"
#include "error.h"

namespace umvr::io {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

std::string printable(std::string_view t) { return printableText(t, 40); }

}  // namespace

std::string readWholeFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw inputError(path, 0, "no such file");
  if (!std::filesystem::is_regular_file(path, ec)) throw inputError(path, 0, "not a regular file");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw inputError(path, 0, "cannot open file");
  std::ostringstream ss;
  ss << f.rdbuf();
  if (f.bad()) throw inputError(path, 0, "read error");
  return std::move(ss).str();
}

void appendBigU32(std::string& out, std::uint32_t v) {
  const char b[4] = {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
  out.append(b, 4);
}

void appendBigF64(std::string& out, double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, 8);
  appendBigU32(out, std::uint32_t(u >> 32));
  appendBigU32(out, std::uint32_t(u));
}

TextReader::TextReader(std::string_view data, std::string source, char comment)
    : data_(data), source_(std::move(source)), comment_(comment) {
  // Editors on Windows start UTF-8 files with a byte-order mark; it is not part of the data.
  pos_ = data_.size() - withoutByteOrderMark(data_).size();
}

void TextReader::skipBlanks(bool crossLines) {
  while (pos_ < data_.size()) {
    const char c = data_[pos_];
    if (c == '\n') {
      if (!crossLines) return;
      ++line_;
      ++pos_;
    } else if (isBlank(c)) {
      ++pos_;
    } else if (comment_ && c == comment_) {
      while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
    } else {
      return;
    }
  }
}

void TextReader::nextRecord() { skipBlanks(true); }

bool TextReader::atEnd() {
  skipBlanks(true);
  return pos_ >= data_.size();
}

std::string_view TextReader::tokenAt(std::size_t p) const {
  std::size_t e = p;
  while (e < data_.size() && !isBlank(data_[e]) && !(comment_ && data_[e] == comment_)) ++e;
  return data_.substr(p, e - p);
}

std::string_view TextReader::peekToken() {
  const std::size_t pos = pos_, line = line_;
  skipBlanks(!lineRecords_);
  const std::string_view t = tokenAt(pos_);
  pos_ = pos;
  line_ = line;
  return t;
}

std::string_view TextReader::peekTokenOnLine() {
  std::size_t p = pos_;
  while (p < data_.size() && data_[p] != '\n' && isBlank(data_[p])) ++p;
  if (p >= data_.size() || data_[p] == '\n' || (comment_ && data_[p] == comment_)) return {};
  return tokenAt(p);
}

std::string_view TextReader::token(const What& what) {
  skipBlanks(!lineRecords_);
  const std::string_view t = tokenAt(pos_);
  tokenLine_ = line_;
  mark_ = pos_;
  if (t.empty() && pos_ < data_.size()) fail("the line ends where " + what.str() + " was expected");
  if (t.empty()) fail("unexpected end of file, expected " + what.str());
  pos_ += t.size();
  return t;
}

double TextReader::real(const What& what) {
  std::string_view t = token(what);
  std::string_view digits = t;
  if (digits.size() > 1 && digits[0] == '+') digits.remove_prefix(1);  // from_chars rejects '+'
  double v = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (ec == std::errc::result_out_of_range) {
    // Below the smallest double (1e-400) is read as strtod rounds it (0 or a denormal), with a
    // note; only a number too large for a double is refused.
    const std::string text(digits);
    const double tiny = std::strtod(text.c_str(), nullptr);
    if (!(std::fabs(tiny) < 1.0)) fail(what.str() + " '" + printable(t) + "' is out of range of a double");
    if (underflows_++ == 0)
      note(source_ + ":" + std::to_string(tokenLine_) + ": " + what.str() + " '" + printable(t) +
           "' is below the smallest double and was read as " + (tiny == 0 ? std::string("0") : "a denormal") +
           "; later such numbers in this file are read the same way");
    return tiny;
  }
  if (ec != std::errc() || end != digits.data() + digits.size())
    fail("expected a number (" + what.str() + "), got '" + printable(t) + "'");
  if (!std::isfinite(v)) fail(what.str() + " '" + printable(t) + "' is not a finite number");
  return v;
}

std::int64_t TextReader::integer(const What& what, std::int64_t lo, std::int64_t hi) {
  std::string_view t = token(what);
  std::string_view digits = t;
  if (digits.size() > 1 && digits[0] == '+') digits.remove_prefix(1);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (ec == std::errc::result_out_of_range) fail(what.str() + " '" + printable(t) + "' is out of range");
  if (ec != std::errc() || end != digits.data() + digits.size())
    fail("expected an integer (" + what.str() + "), got '" + printable(t) + "'");
  if (v < 0 && lo >= 0) fail(what.str() + " is " + std::to_string(v) + ", negative");
  if (v < lo || v > hi)
    fail(what.str() + " is " + std::to_string(v) + ", out of range " + std::to_string(lo) + ".." + std::to_string(hi));
  return v;
}

std::string_view TextReader::line() {
  tokenLine_ = line_;
  const std::size_t start = pos_;
  while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
  std::string_view l = data_.substr(start, pos_ - start);
  if (pos_ < data_.size()) {
    ++pos_;
    ++line_;
  }
  if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
  return l;
}

void TextReader::endOfLine() {
  while (pos_ < data_.size() && data_[pos_] != '\n' && isBlank(data_[pos_])) ++pos_;
  if (pos_ < data_.size() && comment_ && data_[pos_] == comment_)
    while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
  if (pos_ >= data_.size()) return;
  if (data_[pos_] != '\n') {
    tokenLine_ = line_;
    std::size_t e = pos_;
    while (e < data_.size() && !isBlank(data_[e])) ++e;
    fail("unexpected '" + printable(data_.substr(pos_, e - pos_)) + "' at the end of the line");
  }
  ++pos_;
  ++line_;
}

void TextReader::requireTokens(std::uint64_t items, std::uint64_t tokensPerItem, const What& what) {
  std::uint64_t tokens = 0;
  const std::uint64_t bytesLeft = remaining();
  // One byte per token is a loose bound on purpose: a count that is slightly off is then
  // reported where the data runs out, on its line; only an impossible count fails here.
  if (__builtin_mul_overflow(items, tokensPerItem, &tokens) || tokens > bytesLeft)
    fail(std::to_string(items) + " " + what.str() + " cannot fit in the " + std::to_string(bytesLeft) +
         " bytes left in the file (count too large or file truncated)");
}

const char* TextReader::binary(std::uint64_t bytes, const What& what) {
  binarySeen_ = true;
  mark_ = pos_;
  if (bytes > remaining())
    fail("truncated: " + what.str() + " needs " + std::to_string(bytes) + " bytes but only " + std::to_string(remaining()) +
         " remain");
  const char* p = data_.data() + pos_;
  pos_ += std::size_t(bytes);
  return p;
}

void TextReader::fail(const std::string& what) const {
  // inputError escapes the bytes of the file that `what` may quote.
  if (binarySeen_) throw inputError(source_, 0, "byte offset " + std::to_string(mark_) + ": " + what);
  throw inputError(source_, tokenLine_, what);
}

}  // namespace umvr::io
