#pragma once
// The tokens of OpenFOAM dictionary syntax, read one at a time so that the parser can
// name the key being read when a token is malformed (Dictionary.cpp turns a
// SyntaxError into an InputError with the key path).
#include <string>

#include "core/InputError.hpp"

namespace pfem::dictionary_detail {

struct Token {
  enum class Kind { word, string, number, punctuation, directive, macro, end };
  Kind kind = Kind::end;
  // word; string contents; number as written; the punctuation character; directive name
  // without '#'; macro name without '$' (and without braces for ${name}).
  std::string text;
  double number = 0.0;
  bool isInteger = false;  // number written without '.', 'e' or 'E'
  SourceLocation where;    // first character
  SourceLocation end;      // just after the last character (where a missing ';' belongs)

  bool is(char punctuation) const {
    return kind == Kind::punctuation && text.size() == 1 && text[0] == punctuation;
  }
  std::string describe() const;  // "word 'abc'", "'}'", "end of file", ...
};

// A lexical problem at a place; the parser adds the key path.
struct SyntaxError {
  SourceLocation where;
  std::string message;
};

class Tokenizer {
 public:
  Tokenizer(std::string text, std::string fileName);

  const Token& peek();  // throws SyntaxError
  Token next();         // throws SyntaxError

  // The raw text of an `#eval` expression, read just after the directive token was taken
  // with next() (not while a token is peeked): `{ ... }` up to its matching '}' (the braces
  // of ${name} macros nest), or a "quoted string". Throws SyntaxError when neither follows
  // or it is not closed.
  struct RawText {
    std::string text;
    SourceLocation start;  // of the first character of text
    SourceLocation end;    // just after the closing '}' or '"'
  };
  RawText expressionText(const Token& directive);
  const std::string& fileName() const { return fileName_; }

 private:
  Token lex();
  void skipSpaceAndComments();
  SourceLocation here() const { return {fileName_, line_, column_}; }
  char at(std::size_t offset) const {
    return position_ + offset < text_.size() ? text_[position_ + offset] : '\0';
  }
  void advance();
  // Appends the current character to token.text: SyntaxError for a control character or
  // a token longer than DictionaryLimits::tokenLength (`what`: "word", "string", ...).
  void take(Token& token, const char* what);

  std::string text_, fileName_;
  std::size_t position_ = 0;
  int line_ = 1, column_ = 1;
  bool havePeeked_ = false;
  Token peeked_;
};

// Strict number syntax: [+-] (digits [. [digits]] | . digits) [(e|E) [+-] digits].
// Returns false (and leaves `value` alone) for anything else, including inf and nan.
bool parseNumber(const std::string& text, double& value);

}  // namespace pfem::dictionary_detail
