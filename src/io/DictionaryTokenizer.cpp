#include "io/DictionaryTokenizer.hpp"

#include <cctype>
#include <charconv>
#include <string_view>
#include <system_error>
#include <utility>

#include "io/Dictionary.hpp"

namespace pfem::dictionary_detail {

namespace {

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// Characters that end a word (and a number): OpenFOAM's punctuation and quotes.
bool isDelimiter(char c) {
  return c == '\0' || isSpace(c) || c == ';' || c == '{' || c == '}' || c == '(' || c == ')' ||
         c == '[' || c == ']' || c == '"';
}

// Control characters other than white space are refused outside comments, so that no
// message echoes one to the terminal.
bool isControl(char c) {
  const auto code = static_cast<unsigned char>(c);
  return (code < 0x20 && !isSpace(c)) || code == 0x7f;
}

}  // namespace

bool parseNumber(const std::string& text, double& value) {
  std::size_t i = 0;
  const std::size_t n = text.size();
  if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < n && isDigit(text[i])) ++i, ++digits;
  if (i < n && text[i] == '.') {
    ++i;
    while (i < n && isDigit(text[i])) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
    std::size_t exponentDigits = 0;
    while (i < n && isDigit(text[i])) ++i, ++exponentDigits;
    if (exponentDigits == 0) return false;
  }
  if (i != n) return false;
  // std::from_chars does not take a leading '+'.
  const char* first = text.data() + (text[0] == '+' ? 1 : 0);
  double parsed = 0.0;
  const auto [end, errc] = std::from_chars(first, text.data() + n, parsed);
  if (errc != std::errc() || end != text.data() + n) return false;
  value = parsed;
  return true;
}

std::string Token::describe() const {
  switch (kind) {
    case Kind::word:
      return "word '" + text + "'";
    case Kind::string:
      return "string \"" + text + "\"";
    case Kind::number:
      return "number '" + text + "'";
    case Kind::punctuation:
      return "'" + text + "'";
    case Kind::directive:
      return "directive '#" + text + "'";
    case Kind::macro:
      return "macro '$" + text + "'";
    case Kind::end:
      return "end of file";
  }
  return "?";
}

Tokenizer::Tokenizer(std::string text, std::string fileName)
    : text_(std::move(text)), fileName_(std::move(fileName)) {}

const Token& Tokenizer::peek() {
  if (!havePeeked_) {
    peeked_ = lex();
    havePeeked_ = true;
  }
  return peeked_;
}

Token Tokenizer::next() {
  if (havePeeked_) {
    havePeeked_ = false;
    return std::move(peeked_);
  }
  return lex();
}

Tokenizer::RawText Tokenizer::expressionText(const Token& directive) {
  skipSpaceAndComments();
  RawText raw;
  if (at(0) == '"') {
    // The string is read as any other, so it ends on its own line.
    const Token string = lex();
    raw.text = string.text;
    raw.start = string.where;
    ++raw.start.column;  // after the opening quote
    raw.end = string.end;
    return raw;
  }
  if (at(0) != '{')
    throw SyntaxError{here(), "expected '{' or '\"' after '#" + directive.text +
                                  "' (as in #eval{ 2*$a } or #eval \"2*$a\"), found " +
                                  (position_ >= text_.size() ? std::string("end of file")
                                                             : "'" + std::string(1, at(0)) + "'")};
  const SourceLocation open = here();
  advance();
  raw.start = here();
  Token text;  // take() checks control characters and the length
  text.where = open;
  int depth = 1;
  while (true) {
    if (position_ >= text_.size())
      throw SyntaxError{open, "the '{' of '#" + directive.text +
                                  "' opened here is not closed: found end of file, expected '}'"};
    if (at(0) == '{') ++depth;
    if (at(0) == '}' && --depth == 0) break;
    take(text, "expression");
  }
  advance();
  raw.text = std::move(text.text);
  raw.end = here();
  return raw;
}

void Tokenizer::advance() {
  if (text_[position_] == '\n') {
    ++line_;
    column_ = 1;
  } else {
    ++column_;
  }
  ++position_;
}

void Tokenizer::take(Token& token, const char* what) {
  const char c = at(0);
  if (isControl(c))
    throw SyntaxError{here(), "a control character (code " +
                                  std::to_string(static_cast<unsigned char>(c)) + ") in a " + what +
                                  ": dictionaries are plain text"};
  if (token.text.size() >= DictionaryLimits::tokenLength)
    throw SyntaxError{token.where, std::string("a ") + what + " longer than " +
                                       std::to_string(DictionaryLimits::tokenLength) +
                                       " characters, the reader's limit"};
  token.text += c;
  advance();
}

void Tokenizer::skipSpaceAndComments() {
  while (position_ < text_.size()) {
    const char c = at(0);
    if (isSpace(c)) {
      advance();
    } else if (c == '/' && at(1) == '/') {
      while (position_ < text_.size() && at(0) != '\n') advance();
    } else if (c == '/' && at(1) == '*') {
      const SourceLocation start = here();
      advance();
      advance();
      while (position_ < text_.size() && !(at(0) == '*' && at(1) == '/')) advance();
      if (position_ >= text_.size())
        throw SyntaxError{start, "unterminated comment: '/*' opened here has no closing '*/'"};
      advance();
      advance();
    } else {
      return;
    }
  }
}

Token Tokenizer::lex() {
  skipSpaceAndComments();
  Token token;
  token.where = here();
  if (position_ >= text_.size()) {
    token.kind = Token::Kind::end;
    token.end = token.where;
    return token;
  }
  // A word runs to the next delimiter or comment.
  auto readWord = [this, &token](const char* what) {
    while (position_ < text_.size() && !isDelimiter(at(0)) &&
           !(at(0) == '/' && (at(1) == '/' || at(1) == '*')))
      take(token, what);
  };
  const char c = at(0);
  if (c == ';' || c == '{' || c == '}' || c == '(' || c == ')' || c == '[' || c == ']') {
    token.kind = Token::Kind::punctuation;
    token.text = std::string(1, c);
    advance();
  } else if (c == '"') {
    // Only \" is an escape (as in OpenFOAM), so regex keys keep their backslashes. A
    // string ends on its own line: a forgotten quote is reported where it opened.
    token.kind = Token::Kind::string;
    advance();
    while (true) {
      if (position_ >= text_.size() || at(0) == '\n')
        throw SyntaxError{token.where,
                          "unterminated string: the '\"' opened here is not "
                          "closed on line " +
                              std::to_string(token.where.line)};
      if (at(0) == '\\' && at(1) == '"') {
        advance();  // the '"' is taken below
        take(token, "string");
      } else if (at(0) == '"') {
        advance();
        break;
      } else {
        take(token, "string");
      }
    }
  } else if (c == '#') {
    token.kind = Token::Kind::directive;
    advance();
    if (at(0) == '{') {
      token.text.assign(1, '{');
      advance();
    } else {
      readWord("directive name");
      if (token.text.empty()) throw SyntaxError{token.where, "expected a directive name after '#'"};
    }
  } else if (c == '$') {
    token.kind = Token::Kind::macro;
    advance();
    if (at(0) == '{') {
      advance();
      while (position_ < text_.size() && at(0) != '}' && !isSpace(at(0))) take(token, "macro name");
      if (at(0) != '}')
        throw SyntaxError{token.where, "unterminated macro: '${' opened here has no closing '}'"};
      advance();
    } else {
      readWord("macro name");
    }
    if (token.text.empty())
      throw SyntaxError{token.where, "expected a name after '$' (e.g. $name or $sub/key)"};
  } else {
    const bool startsNumber = isDigit(c) ||
                              ((c == '+' || c == '-' || c == '.') && isDigit(at(1))) ||
                              ((c == '+' || c == '-') && at(1) == '.' && isDigit(at(2)));
    readWord(startsNumber ? "number" : "word");
    if (token.text.empty())  // only a NUL byte gets here
      throw SyntaxError{token.where, "unexpected character (code " +
                                         std::to_string(static_cast<unsigned char>(c)) + ")"};
    if (startsNumber) {
      token.kind = Token::Kind::number;
      if (!parseNumber(token.text, token.number))
        throw SyntaxError{token.where, "bad number '" + token.text +
                                           "': expected a number such as 2, -0.5 or 1e-3"};
      token.isInteger = token.text.find_first_of(".eE") == std::string::npos;
    } else {
      token.kind = Token::Kind::word;
    }
  }
  token.end = here();
  return token;
}

}  // namespace pfem::dictionary_detail
