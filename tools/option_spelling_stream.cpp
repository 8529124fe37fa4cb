#include "option_spelling_stream.h"

#include <iostream>
#include <streambuf>
#include <string>

namespace apart::cli {
namespace {

OptionSpelling current = OptionSpelling::command_line;
class SpellingBuffer;
SpellingBuffer* spelled_out = nullptr;  // std::cout's, once installed

// Holds a line, then writes it spelled to the stream's own buffer; a flush writes what is held
// (a progress line without its end), so nothing waits longer than it did.
class SpellingBuffer : public std::streambuf {
 public:
  explicit SpellingBuffer(std::streambuf* out) : out_(out) {}

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return sync() == 0 ? traits_type::not_eof(c) : traits_type::eof();
    line_ += traits_type::to_char_type(c);
    if (c == '\n' && !write_line()) return traits_type::eof();
    return c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    for (std::streamsize i = 0; i < n; ++i)
      if (traits_type::eq_int_type(overflow(traits_type::to_int_type(s[i])), traits_type::eof())) return i;
    return n;
  }
  int sync() override { return write_line() && out_->pubsync() == 0 ? 0 : -1; }

 public:
  bool write_as_is(std::string_view text) {
    return write_line() && out_->sputn(text.data(), static_cast<std::streamsize>(text.size())) == static_cast<std::streamsize>(text.size());
  }

 private:

 private:
  bool write_line() {
    if (line_.empty()) return true;
    // Only a line with a backtick can hold a reference: the rest passes as it is.
    const std::string text = line_.find('`') == std::string::npos ? line_ : spell_options(line_, current);
    line_.clear();
    return out_->sputn(text.data(), static_cast<std::streamsize>(text.size())) == static_cast<std::streamsize>(text.size());
  }
  std::streambuf* out_;
  std::string line_;
};

}  // namespace

void spell_options_on_output(OptionSpelling spelling) {
  current = spelling;
  static bool installed = false;
  if (installed) return;
  installed = true;
  // Never freed: the streams are flushed at exit after every static is gone, through these.
  spelled_out = new SpellingBuffer(std::cout.rdbuf());
  std::cout.rdbuf(spelled_out);
  std::cerr.rdbuf(new SpellingBuffer(std::cerr.rdbuf()));
}

void write_unspelled(std::string_view text) {
  if (!spelled_out || std::cout.rdbuf() != spelled_out) {
    std::cout << text;
    return;
  }
  if (!spelled_out->write_as_is(text)) std::cout.setstate(std::ios::badbit);
}

void print_json_document(const nlohmann::json& document) {
  write_unspelled(document.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

}  // namespace apart::cli
