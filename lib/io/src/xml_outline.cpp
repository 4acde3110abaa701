#include "dcmstress/io/xml_outline.hpp"

#include <string>
#include <vector>

#include "dcmstress/input_error.hpp"

namespace dcmstress::io {
namespace {

bool name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == ':' ||
         c == '-' || c == '.' || static_cast<unsigned char>(c) >= 0x80;
}

class OutlineScan {
 public:
  OutlineScan(std::string_view text, const std::filesystem::path& file, const InputLimits& limits)
      : text_(text), file_(file), limits_(limits) {}

  void run() {
    while (i_ < text_.size()) {
      if (text_[i_] != '<') {
        advance();
      } else if (starts("<!--")) {
        skip_past("-->", "a comment '<!--'");
      } else if (starts("<![CDATA[")) {
        skip_past("]]>", "a CDATA section");
      } else if (starts("<?")) {
        skip_past("?>", "a processing instruction '<?'");
      } else if (starts("<!")) {
        fail(line_, "'<!' declarations (DOCTYPE, ENTITY) are not allowed (allowed: elements, comments, CDATA)");
      } else if (starts("</")) {
        close_tag();
      } else {
        open_tag();
      }
    }
    if (!open_.empty())
      fail(open_.back().line, "<" + open_.back().name + "> is never closed (expected </" + open_.back().name + ">)");
  }

 private:
  struct Open {
    std::string name;
    std::size_t line;
  };

  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw InputError(file_.string() + ":" + std::to_string(line) + ": XML: " + what);
  }

  bool starts(std::string_view s) const { return text_.substr(i_, s.size()) == s; }

  void advance() {
    if (text_[i_] == '\n') ++line_;
    ++i_;
  }

  void skip_past(std::string_view end, const std::string& what) {
    const std::size_t line = line_;
    while (i_ < text_.size() && !starts(end)) advance();
    if (i_ >= text_.size()) fail(line, what + " is not closed (expected '" + std::string(end) + "')");
    i_ += end.size();
  }

  std::string name() {
    const std::size_t start = i_;
    while (i_ < text_.size() && name_char(text_[i_])) ++i_;
    return std::string(text_.substr(start, i_ - start));
  }

  /// The attributes up to '>' or '/>'; returns whether the tag closes itself.
  bool attributes(const std::string& element, std::size_t line) {
    while (i_ < text_.size()) {
      const char c = text_[i_];
      if (c == '"' || c == '\'') {
        advance();
        while (i_ < text_.size() && text_[i_] != c) {
          if (text_[i_] == '<')
            fail(line_, "'<' inside an attribute value of <" + element + "> opened on line " + std::to_string(line) +
                            " (a quote missing?)");
          advance();
        }
        if (i_ >= text_.size()) break;
        advance();
      } else if (c == '>') {
        ++i_;
        return false;
      } else if (c == '/' && i_ + 1 < text_.size() && text_[i_ + 1] == '>') {
        i_ += 2;
        return true;
      } else if (c == '<') {
        fail(line_, "'<' inside the tag <" + element + "> opened on line " + std::to_string(line) +
                        " (a '>' or a quote missing?)");
      } else {
        advance();
      }
    }
    fail(line, "the tag <" + element + "> is not closed with '>'");
  }

  void open_tag() {
    const std::size_t line = line_;
    ++i_;
    const std::string element = name();
    if (element.empty()) fail(line, "'<' is not followed by an element name");
    if (++elements_ > limits_.max_elements && limits_.max_elements > 0)
      fail(line, "more than " + std::to_string(limits_.max_elements) + " elements (allowed: at most " +
                     std::to_string(limits_.max_elements) + ")");
    if (attributes(element, line)) return;
    open_.push_back({element, line});
    if (open_.size() > limits_.max_depth)
      fail(line, "elements nested " + std::to_string(open_.size()) + " deep (allowed: at most " +
                     std::to_string(limits_.max_depth) + ")");
  }

  void close_tag() {
    const std::size_t line = line_;
    i_ += 2;
    const std::string element = name();
    while (i_ < text_.size() && (text_[i_] == ' ' || text_[i_] == '\t' || text_[i_] == '\r' || text_[i_] == '\n'))
      advance();
    if (i_ >= text_.size() || text_[i_] != '>') fail(line, "the closing tag </" + element + "> is not closed with '>'");
    ++i_;
    if (open_.empty()) fail(line, "</" + element + "> closes no open element");
    if (open_.back().name != element)
      fail(line, "</" + element + "> closes <" + open_.back().name + "> opened on line " +
                     std::to_string(open_.back().line) + " (expected </" + open_.back().name + ">)");
    open_.pop_back();
  }

  std::string_view text_;
  const std::filesystem::path& file_;
  const InputLimits& limits_;
  std::size_t i_ = 0;
  std::size_t line_ = 1;
  std::size_t elements_ = 0;
  std::vector<Open> open_;
};

}  // namespace

void check_xml_outline(std::string_view text, const std::filesystem::path& file, const InputLimits& limits) {
  check_size_and_lines(text, file, limits);
  OutlineScan(text, file, limits).run();
}

}  // namespace dcmstress::io
