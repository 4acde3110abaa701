#include "dcmstress/io/toml_nesting.hpp"

#include <string>
#include <vector>

#include "dcmstress/input_error.hpp"

namespace dcmstress::io {
namespace {

/// A scan of TOML text that tracks strings, comments, keys and brackets.
class NestingScan {
 public:
  NestingScan(std::string_view text, const std::filesystem::path& file, std::size_t max_depth)
      : text_(text), file_(file), max_depth_(max_depth) {}

  void run() {
    while (i_ < text_.size()) {
      if (open_.empty()) {
        line_start();
      } else {
        value_char();
      }
    }
  }

 private:
  char peek(std::size_t ahead = 0) const { return i_ + ahead < text_.size() ? text_[i_ + ahead] : '\0'; }

  void advance() {
    if (text_[i_] == '\n') ++line_;
    ++i_;
  }

  void check(std::size_t depth) const {
    if (depth <= max_depth_) return;
    throw InputError(file_.string() + ":" + std::to_string(line_) + ": nesting depth over " +
                     std::to_string(max_depth_) +
                     " (tables, dotted key parts, arrays and inline tables; allowed: at most " +
                     std::to_string(max_depth_) + " levels)");
  }

  void skip_blanks() {
    while (peek() == ' ' || peek() == '\t' || peek() == '\r') advance();
  }

  void skip_comment() {
    while (i_ < text_.size() && peek() != '\n') advance();
  }

  /// A string starting at the quote under the cursor (single- or multi-line, basic or literal).
  void skip_string() {
    const char quote = peek();
    const bool multi = peek(1) == quote && peek(2) == quote;
    for (int k = 0; k < (multi ? 3 : 1); ++k) advance();
    while (i_ < text_.size()) {
      if (quote == '"' && peek() == '\\') {
        advance();
        if (i_ < text_.size()) advance();
        continue;
      }
      if (!multi && peek() == '\n') return;  // unterminated: the parser reports it
      if (peek() == quote && (!multi || (peek(1) == quote && peek(2) == quote))) {
        for (int k = 0; k < (multi ? 3 : 1); ++k) advance();
        return;
      }
      advance();
    }
  }

  /// Key parts up to (not including) `end`, or to the end of the line; returns their count.
  std::size_t key_parts(char end) {
    std::size_t parts = 1;
    while (i_ < text_.size() && peek() != end && peek() != '\n') {
      if (peek() == '"' || peek() == '\'') {
        skip_string();
        continue;
      }
      if (peek() == '.') ++parts;
      if (peek() == '#') return parts;
      advance();
    }
    return parts;
  }

  /// A key (dotted) then '=' and its value's depth: `base` is the depth of the table holding it.
  void key_value(std::size_t base) {
    const std::size_t depth = base + key_parts('=');
    check(depth);
    if (peek() == '=') advance();
    value_depth_ = depth;
  }

  void line_start() {
    skip_blanks();
    if (i_ >= text_.size()) return;
    const char c = peek();
    if (c == '\n') {
      advance();
    } else if (c == '#') {
      skip_comment();
    } else if (c == '[') {
      const bool array_of_tables = peek(1) == '[';
      advance();
      if (array_of_tables) advance();
      table_depth_ = key_parts(']') + (array_of_tables ? 1 : 0);
      check(table_depth_);
      skip_comment();  // the rest of the header line
    } else {
      key_value(table_depth_);
      value_chars_on_line();
    }
  }

  /// The rest of a key's value on its line (a value that opens a bracket goes on in value_char()).
  void value_chars_on_line() {
    while (i_ < text_.size() && peek() != '\n') {
      value_char();
      if (open_.empty() && (peek() == '\n' || i_ >= text_.size())) return;
    }
  }

  /// One step inside a value: strings, comments and brackets.
  void value_char() {
    const char c = peek();
    if (c == '"' || c == '\'') {
      skip_string();
    } else if (c == '#') {
      skip_comment();
    } else if (c == '[' || c == '{') {
      advance();
      open_.push_back({c, value_depth_});
      ++value_depth_;
      check(value_depth_);
      if (c == '{') inline_key();
    } else if (c == ']' || c == '}') {
      advance();
      if (!open_.empty()) {
        value_depth_ = open_.back().depth;
        open_.pop_back();
      }
    } else if (c == ',') {
      advance();
      if (!open_.empty() && open_.back().bracket == '{') inline_key();
    } else {
      advance();
    }
  }

  /// A key inside an inline table, after its '{' or a ','.
  void inline_key() {
    skip_blanks();
    if (peek() == '}') return;
    key_value(open_.back().depth);
  }

  struct Open {
    char bracket;
    std::size_t depth;  ///< the value depth outside it
  };

  std::string_view text_;
  const std::filesystem::path& file_;
  std::size_t max_depth_;
  std::size_t i_ = 0;
  std::size_t line_ = 1;
  std::size_t table_depth_ = 0;  ///< of the current [table] header
  std::size_t value_depth_ = 0;  ///< of the value being read
  std::vector<Open> open_;
};

}  // namespace

void check_toml_nesting(std::string_view text, const std::filesystem::path& file, std::size_t max_depth) {
  NestingScan(text, file, max_depth).run();
}

}  // namespace dcmstress::io
