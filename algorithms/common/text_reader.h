// Reading of loader input from an in-memory byte buffer (a UTF-8 byte-order mark skipped): whitespace-separated tokens with
// line numbers (text formats) and big-endian fields with byte offsets (binary formats).
// Every failure is an InputError naming the source and the line or byte offset, so the
// loaders never report "bad file" without saying where. Counts are checked against the
// bytes that remain before anything is allocated.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace umvr::io {

// The whole file as bytes; InputError when it is missing, not a regular file or unreadable.
std::string readWholeFile(const std::string& path);

// Big-endian scalars at a byte position (the caller has checked the bounds).
inline std::uint32_t loadBigU32(const char* p) {
  const auto* b = reinterpret_cast<const unsigned char*>(p);
  return std::uint32_t(b[0]) << 24 | std::uint32_t(b[1]) << 16 | std::uint32_t(b[2]) << 8 | std::uint32_t(b[3]);
}
inline std::uint64_t loadBigU64(const char* p) { return std::uint64_t(loadBigU32(p)) << 32 | loadBigU32(p + 4); }
inline std::int32_t loadBigI32(const char* p) { return std::int32_t(loadBigU32(p)); }
inline float loadBigF32(const char* p) {
  const std::uint32_t u = loadBigU32(p);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}
inline double loadBigF64(const char* p) {
  const std::uint64_t u = loadBigU64(p);
  double d;
  std::memcpy(&d, &u, 8);
  return d;
}
void appendBigU32(std::string& out, std::uint32_t v);
void appendBigF64(std::string& out, double v);

// What a value is, for error messages: "x of vertex" + 17 -> "x of vertex 17"; built only
// when an error is reported.
struct What {
  What(std::string_view t) : text(t) {}
  What(const char* t) : text(t) {}
  What(const std::string& t) : text(t) {}
  What(std::string_view t, std::uint64_t i) : text(t), item(i), hasItem(true) {}
  std::string str() const { return hasItem ? std::string(text) + " " + std::to_string(item) : std::string(text); }
  std::string_view text;
  std::uint64_t item = 0;
  bool hasItem = false;
};

class TextReader {
 public:
  // `comment`: a character that starts a comment running to the end of the line ('\0': none).
  TextReader(std::string_view data, std::string source, char comment = '\0');

  const std::string& source() const { return source_; }
  // Line records (TetGen): tokens are then never taken from the next line, so a missing
  // column is reported on its own line; nextRecord() moves over blank and comment lines.
  void setLineRecords(bool on) { lineRecords_ = on; }
  void nextRecord();
  // Skip whitespace and comments; true when nothing but them remains.
  bool atEnd();
  // The next token; at the end of the input fails with "unexpected end of file, expected <what>".
  std::string_view token(const What& what);
  // The next token without consuming it; peekTokenOnLine looks only at the current line.
  std::string_view peekToken();
  std::string_view peekTokenOnLine();
  // A finite floating-point number (one below the smallest double is read as 0 or a denormal,
  // with a note) / an integer in [lo, hi].
  double real(const What& what);
  std::int64_t integer(const What& what, std::int64_t lo, std::int64_t hi);
  // The rest of the current line, raw (without '\r' and '\n'), and move past it.
  std::string_view line();
  // Only blanks and a comment may remain on the current line; move past its newline.
  void endOfLine();
  // Fail unless `items` records of `tokensPerItem` tokens can fit in the bytes left (each
  // token takes at least one byte), so an absurd count fails before anything is allocated.
  void requireTokens(std::uint64_t items, std::uint64_t tokensPerItem, const What& what);

  // Binary blocks (VTK BINARY): `bytes` raw bytes from the current position.
  const char* binary(std::uint64_t bytes, const What& what);
  // Byte offset that errors inside a binary block report (set per element by the caller).
  void markBinaryOffset(std::size_t offset) { mark_ = offset; }
  std::size_t offset() const { return pos_; }
  std::size_t remaining() const { return data_.size() - pos_; }
  std::size_t lineNumber() const { return tokenLine_; }

  // InputError at the last token's line (or the marked byte offset once binary data was read).
  [[noreturn]] void fail(const std::string& what) const;

 private:
  void skipBlanks(bool crossLines);
  std::string_view tokenAt(std::size_t p) const;
  std::string_view data_;
  std::string source_;
  char comment_;
  std::size_t pos_ = 0, line_ = 1, tokenLine_ = 1;
  bool binarySeen_ = false, lineRecords_ = false;
  std::size_t mark_ = 0;
  std::size_t underflows_ = 0;
};

}  // namespace umvr::io
